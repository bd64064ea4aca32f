// Shared declarations, prepended by the loader (render/shaders.rs) to every pass.
// Keep the structs in sync with crates/ukiyoe-core/src/render/gpu_data.rs.
//
// Colours are sRGB-encoded values throughout; `encode_output` decodes them only when the
// target is an sRGB format (the viewer's surface), so every target shows the same colours.
// Passes specialise their pipelines with `override` constants rather than branching on
// uniforms: CPU drivers (lavapipe) pay for every instruction of a shader.

// Whether the target stores linear values (an sRGB format), set per pipeline.
override LINEAR_OUTPUT: bool = false;

struct FrameUniforms {
    output_size: vec2<f32>,
    reference_size: vec2<f32>,
    background: vec4<f32>,
    // World position of the camera centre.
    eye: vec4<f32>,
    paper: u32,
    // The reference depth's bias (RenderOptions): steps of Depth32Float at the fragment's
    // depth, and multiples of the face's depth slope per pixel.
    depth_bias: f32,
    depth_bias_slope: f32,
    _pad0: u32,
}

struct ObjectUniforms {
    // Both from camera::Projector, for the output and the reference grid.
    clip_from_object: mat4x4<f32>,
    reference_clip_from_object: mat4x4<f32>,
    world_from_object: mat4x4<f32>,
    colour: vec4<f32>,
    shade: vec4<f32>,
    pattern_ink: vec4<f32>,
    // Stroke inks: the style's, then by the stroke's kind (KIND_* in strokes.wgsl).
    line_ink: vec4<f32>,
    silhouette_ink: vec4<f32>,
    boundary_ink: vec4<f32>,
    crease_ink: vec4<f32>,
    // Hidden lines: ink with its opacity as alpha; xy: dash and gap lengths, output pixels.
    hidden_ink: vec4<f32>,
    hidden_dash_px: vec4<f32>,
    // Stroke taper: start and end lengths (output pixels, -1 for the brush's own), pressure
    // curve, minimum width (output pixels).
    taper: vec4<f32>,
    // xyz: world centre, w: world radius.
    centre: vec4<f32>,
    // xyz: eq. 10's sum over the lights of d̂ s / |d|², d from the centre to the light, so
    // that the sphere shading is one dot product with the normal.
    light_sum: vec4<f32>,
    // The projected centre in output pixels (eq. 6, 7).
    centre_px: vec2<f32>,
    noise_tile_px: f32,
    pattern_tile_px: f32,
    // Bokashi 1 (eq. 8, 9), in output pixels.
    gradation_point_px: vec2<f32>,
    light_dir_px: vec2<f32>,
    gradation_width_px: f32,
    noise_strength: f32,
    _pad0: u32,
    _pad1: u32,
}

@group(0) @binding(0) var<uniform> frame_data: FrameUniforms;
@group(0) @binding(1) var repeat_sampler: sampler;
@group(0) @binding(2) var clamp_sampler: sampler;
@group(0) @binding(3) var noise_texture: texture_2d<f32>;
@group(0) @binding(4) var paper_texture: texture_2d<f32>;
// Group 1 holds the objects' values: as a uniform at a dynamic offset, one object a draw, in
// passes that read them in every fragment (colour, plain), or as a storage array indexed by
// the instance or a vertex attribute in passes that read them per vertex (reference, strokes)
// and in the colour and plain passes' runs of objects alike (render/pipelines.rs).

// The depth the edges are tested against (LessEqual) where a face covers a pixel: its own,
// pushed away as the polygon offset of Vulkan would (a constant number of the depth format's
// steps at that depth, plus a multiple of the face's steepest depth change per pixel), so that
// the face's own edges are not hidden by it. It is written beside the colour pass's exact
// depth rather than being the depth buffer, so faces keep their exact depth and occlusion.
fn reference_depth(fragment: vec4<f32>) -> f32 {
    let z = fragment.z;
    let slope = max(abs(dpdx(z)), abs(dpdy(z)));
    // z 2^-23 is between one and two steps of Depth32Float at z: cheaper than its exponent.
    return z + (frame_data.depth_bias * 1.1920929e-7) * z + frame_data.depth_bias_slope * slope;
}

// Output pixels (y down) to clip space: the inverse of camera::PixelGrid::ndc_to_pixel.
fn pixel_to_clip(p: vec2<f32>) -> vec4<f32> {
    let ndc = vec2<f32>(p.x / frame_data.output_size.x * 2.0 - 1.0, 1.0 - p.y / frame_data.output_size.y * 2.0);
    return vec4<f32>(ndc, 0.0, 1.0);
}

// A triangle covering the whole target, from vertex indices 0, 1, 2.
fn fullscreen_clip(vertex_index: u32) -> vec4<f32> {
    let uv = vec2<f32>(f32((vertex_index << 1u) & 2u), f32(vertex_index & 2u));
    return vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);
}

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let low = c / 12.92;
    let high = pow((c + 0.055) / 1.055, vec3<f32>(2.4));
    return select(high, low, c <= vec3<f32>(0.04045));
}

fn encode_output(srgb: vec3<f32>) -> vec3<f32> {
    if LINEAR_OUTPUT {
        return srgb_to_linear(srgb);
    }
    return srgb;
}

fn luma(c: vec3<f32>) -> f32 {
    return dot(c, vec3<f32>(0.299, 0.587, 0.114));
}

// The washi paper under a pixel: tiled 1:1 in screen space, fixed to the print. The sheet's
// sides are powers of two, so wrapping is a mask (integer division is slow on CPU drivers).
fn paper_at(px: vec2<f32>) -> vec3<f32> {
    let mask = vec2<u32>(textureDimensions(paper_texture)) - vec2<u32>(1u);
    let wrapped = vec2<u32>(vec2<i32>(floor(px))) & mask;
    return textureLoad(paper_texture, wrapped, 0).rgb;
}
