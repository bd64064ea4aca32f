// Colour pass (DESIGN.md, colour): each object's block with its own fill, combined with a noise
// texture looked up in screen space relative to the object's projected centre (eq. 6, 7), so the
// grain follows the object without 3D texture distortion.

// One object a draw, its values at a dynamic offset: on CPU drivers a uniform read costs a
// fragment less than a storage read or a flat varying (render/colour.rs).
@group(1) @binding(0) var<uniform> object_data: ObjectUniforms;
@group(2) @binding(0) var pattern_texture: texture_2d<f32>;

const FILL_FLAT: u32 = 0u;
const FILL_PATTERN: u32 = 1u;
const FILL_BOKASHI1: u32 = 2u;
const FILL_BOKASHI2: u32 = 3u;

// The object's fill, and per-fragment (Phong) rather than per-vertex (Gouraud) Bokashi 2;
// one pipeline per value (render/colour.rs).
override FILL: u32 = FILL_FLAT;
override PHONG: bool = false;

// How far the noise moves a colour component at full strength.
const NOISE_AMPLITUDE: f32 = 0.35;
// How much of the paper's own grain shows through the colour.
const PAPER_SHOW_THROUGH: f32 = 0.55;
// The paper's mean brightness, so show-through keeps the colour's average.
const PAPER_MEAN_LUMA: f32 = 0.905;

struct ColourOut {
    @builtin(position) clip: vec4<f32>,
    // Sphere normal (eq. 10): from the object centre to the vertex, in world space.
    @location(0) sphere_normal: vec3<f32>,
    // Gouraud shading factor of eq. 10.
    @location(1) vertex_light: f32,
}

// eq. 10 summed over the lights and clamped: f = Σ (n̂ · d̂) s / |d|² = n̂ · Σ d̂ s / |d|², the
// sum being the object's (render/objects.rs).
fn sphere_light(n: vec3<f32>) -> f32 {
    return clamp(dot(n, object_data.light_sum.xyz), 0.0, 1.0);
}

fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let l2 = dot(v, v);
    if l2 > 1e-24 {
        return v * inverseSqrt(l2);
    }
    return vec3<f32>(0.0);
}

@vertex
fn vs_colour(@location(0) position: vec3<f32>) -> ColourOut {
    var out: ColourOut;
    out.clip = object_data.clip_from_object * vec4<f32>(position, 1.0);
    let world = (object_data.world_from_object * vec4<f32>(position, 1.0)).xyz;
    out.sphere_normal = safe_normalize(world - object_data.centre.xyz);
    out.vertex_light = 0.0;
    if FILL == FILL_BOKASHI2 && !PHONG {
        out.vertex_light = sphere_light(out.sphere_normal);
    }
    return out;
}

@fragment
fn fs_colour(in: ColourOut) -> @location(0) vec4<f32> {
    return colour_block(in);
}

struct ColourAndDepth {
    @location(0) colour: vec4<f32>,
    @location(1) reference_depth: f32,
}

// At reference scale 1 the colour pass also lays down the reference pass's biased depth, so
// the meshes are rasterised once a frame (render/renderer.rs).
@fragment
fn fs_colour_and_depth(in: ColourOut) -> ColourAndDepth {
    return ColourAndDepth(colour_block(in), reference_depth(in.clip));
}

fn colour_block(in: ColourOut) -> vec4<f32> {
    let px = in.clip.xy;
    let from_centre = px - object_data.centre_px;
    let noise = textureSample(noise_texture, repeat_sampler, from_centre / object_data.noise_tile_px).r;

    let colour = object_data.colour.rgb;
    var base = colour;
    switch FILL {
        case FILL_PATTERN: {
            let motif = textureSample(pattern_texture, repeat_sampler, from_centre / object_data.pattern_tile_px);
            // Dark, opaque texels of the motif carry the ink.
            let coverage = motif.a * (1.0 - luma(motif.rgb));
            base = mix(colour, object_data.pattern_ink.rgb, coverage);
        }
        case FILL_BOKASHI1: {
            // eq. 8, 9: distance past the gradation line, towards the light, in gradation widths.
            let t = dot(px - object_data.gradation_point_px, object_data.light_dir_px) / object_data.gradation_width_px;
            base = mix(object_data.shade.rgb, colour, clamp(0.5 + t, 0.0, 1.0));
        }
        case FILL_BOKASHI2: {
            var f = in.vertex_light;
            if PHONG {
                f = sphere_light(safe_normalize(in.sphere_normal));
            }
            base = mix(object_data.shade.rgb, colour, f);
        }
        default: {}
    }
    base = base + (noise - 0.5) * object_data.noise_strength * NOISE_AMPLITUDE;
    if frame_data.paper != 0u {
        let grain = luma(paper_at(px)) / PAPER_MEAN_LUMA;
        base = base * mix(1.0, grain, PAPER_SHOW_THROUGH);
    }
    return vec4<f32>(encode_output(clamp(base, vec3<f32>(0.0), vec3<f32>(1.0))), 1.0);
}
