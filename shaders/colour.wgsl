// Colour pass (DESIGN.md, colour): each object's block with its own fill, combined with a noise
// texture looked up in screen space relative to the object's projected centre (eq. 6, 7), so the
// grain follows the object without 3D texture distortion.

// An object drawn alone has its values at a dynamic offset: on CPU drivers a uniform read
// costs a fragment less than a storage read and a flat varying. A run of objects sharing a
// mesh, fill and pattern is one instanced draw that reads the array instead, since a draw can
// cost more than all of a small object's fragments (render/colour.rs). Each entry point uses
// one of the two.
@group(1) @binding(0) var<uniform> object_data: ObjectUniforms;
@group(1) @binding(0) var<storage, read> objects: array<ObjectUniforms>;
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

// ColourOut and the index of the object in `objects` (entry point IO cannot nest structs).
struct InstancedColourOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) sphere_normal: vec3<f32>,
    @location(1) vertex_light: f32,
    @location(2) @interpolate(flat) object: u32,
}

fn instanced_in(in: InstancedColourOut) -> ColourOut {
    return ColourOut(in.clip, in.sphere_normal, in.vertex_light);
}

// eq. 10 summed over the lights and clamped: f = Σ (n̂ · d̂) s / |d|² = n̂ · Σ d̂ s / |d|², the
// sum being the object's (render/objects.rs).
fn sphere_light(n: vec3<f32>, o: ObjectUniforms) -> f32 {
    return clamp(dot(n, o.light_sum.xyz), 0.0, 1.0);
}

fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let l2 = dot(v, v);
    if l2 > 1e-24 {
        return v * inverseSqrt(l2);
    }
    return vec3<f32>(0.0);
}

fn colour_vertex(position: vec3<f32>, o: ObjectUniforms) -> ColourOut {
    var out: ColourOut;
    out.clip = o.clip_from_object * vec4<f32>(position, 1.0);
    let world = (o.world_from_object * vec4<f32>(position, 1.0)).xyz;
    out.sphere_normal = safe_normalize(world - o.centre.xyz);
    out.vertex_light = 0.0;
    if FILL == FILL_BOKASHI2 && !PHONG {
        out.vertex_light = sphere_light(out.sphere_normal, o);
    }
    return out;
}

@vertex
fn vs_colour(@location(0) position: vec3<f32>) -> ColourOut {
    return colour_vertex(position, object_data);
}

// `object` is the instance's entry of the draw order (a per-instance attribute), so that runs
// keep the nearest-first order.
@vertex
fn vs_colour_instanced(
    @location(0) position: vec3<f32>,
    @location(1) object: u32,
) -> InstancedColourOut {
    let out = colour_vertex(position, objects[object]);
    return InstancedColourOut(out.clip, out.sphere_normal, out.vertex_light, object);
}

@fragment
fn fs_colour(in: ColourOut) -> @location(0) vec4<f32> {
    return colour_block(in, object_data);
}

@fragment
fn fs_colour_instanced(in: InstancedColourOut) -> @location(0) vec4<f32> {
    return colour_block(instanced_in(in), objects[in.object]);
}

struct ColourAndDepth {
    @location(0) colour: vec4<f32>,
    @location(1) reference_depth: f32,
}

// At reference scale 1 the colour pass also lays down the reference pass's biased depth, so
// the meshes are rasterised once a frame (render/renderer.rs).
@fragment
fn fs_colour_and_depth(in: ColourOut) -> ColourAndDepth {
    return ColourAndDepth(colour_block(in, object_data), reference_depth(in.clip));
}

@fragment
fn fs_colour_and_depth_instanced(in: InstancedColourOut) -> ColourAndDepth {
    let colour = colour_block(instanced_in(in), objects[in.object]);
    return ColourAndDepth(colour, reference_depth(in.clip));
}

// `texture` tiled every `tile_px` output pixels, at `px`. The gradients are given, one pixel
// being 1 / tile_px of a tile either way: implicit ones would difference neighbouring
// fragments, and CPU drivers give the helper fragments beside a triangle no storage reads.
fn tiled(texture: texture_2d<f32>, px: vec2<f32>, tile_px: f32) -> vec4<f32> {
    let step = vec2<f32>(1.0 / tile_px, 0.0);
    return textureSampleGrad(texture, repeat_sampler, px / tile_px, step, step.yx);
}

fn colour_block(in: ColourOut, o: ObjectUniforms) -> vec4<f32> {
    let px = in.clip.xy;
    let from_centre = px - o.centre_px;
    let noise = tiled(noise_texture, from_centre, o.noise_tile_px).r;

    let colour = o.colour.rgb;
    var base = colour;
    switch FILL {
        case FILL_PATTERN: {
            let motif = tiled(pattern_texture, from_centre, o.pattern_tile_px);
            // Dark, opaque texels of the motif carry the ink.
            let coverage = motif.a * (1.0 - luma(motif.rgb));
            base = mix(colour, o.pattern_ink.rgb, coverage);
        }
        case FILL_BOKASHI1: {
            // eq. 8, 9: distance past the gradation line, towards the light, in gradation widths.
            let t = dot(px - o.gradation_point_px, o.light_dir_px) / o.gradation_width_px;
            base = mix(o.shade.rgb, colour, clamp(0.5 + t, 0.0, 1.0));
        }
        case FILL_BOKASHI2: {
            var f = in.vertex_light;
            if PHONG {
                f = sphere_light(safe_normalize(in.sphere_normal), o);
            }
            base = mix(o.shade.rgb, colour, f);
        }
        default: {}
    }
    base = base + (noise - 0.5) * o.noise_strength * NOISE_AMPLITUDE;
    if frame_data.paper != 0u {
        let grain = luma(paper_at(px)) / PAPER_MEAN_LUMA;
        base = base * mix(1.0, grain, PAPER_SHOW_THROUGH);
    }
    return vec4<f32>(encode_output(clamp(base, vec3<f32>(0.0), vec3<f32>(1.0))), 1.0);
}
