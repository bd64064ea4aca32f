//! Data laid out for the GPU: uniforms and instance records.
//!
//! Keep in sync with `shaders/common.wgsl` (`FrameUniforms`, `ObjectUniforms`) and the vertex
//! layouts in `reference.rs`; `tests/shaders.rs` compares the sizes with naga's layout.

use bytemuck::{Pod, Zeroable};

/// Per-frame values, bind group 0.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct FrameUniforms {
    pub output_size: [f32; 2],
    pub reference_size: [f32; 2],
    pub background: [f32; 4],
    pub eye: [f32; 4],
    pub paper: u32,
    /// The reference depth's bias: `RenderOptions::depth_bias` and `depth_bias_slope`.
    pub depth_bias: f32,
    pub depth_bias_slope: f32,
    pub _pad: u32,
}

/// Per-object values: bind group 1, as one uniform slot per object or a storage array of them.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct ObjectUniforms {
    pub clip_from_object: [[f32; 4]; 4],
    pub reference_clip_from_object: [[f32; 4]; 4],
    pub world_from_object: [[f32; 4]; 4],
    pub colour: [f32; 4],
    pub shade: [f32; 4],
    pub pattern_ink: [f32; 4],
    pub line_ink: [f32; 4],
    pub silhouette_ink: [f32; 4],
    pub boundary_ink: [f32; 4],
    pub crease_ink: [f32; 4],
    /// Hidden lines: ink with its opacity as alpha; dash and gap lengths (output pixels).
    pub hidden_ink: [f32; 4],
    pub hidden_dash_px: [f32; 4],
    /// The stroke taper: start and end lengths (output pixels, −1 for the brush's own),
    /// pressure curve, minimum width (output pixels).
    pub taper: [f32; 4],
    /// xyz: world centre, w: world radius.
    pub centre: [f32; 4],
    /// xyz: Σ d̂ s / |d|² over the lights (eq. 10), d from the centre to the light.
    pub light_sum: [f32; 4],
    pub centre_px: [f32; 2],
    pub noise_tile_px: f32,
    pub pattern_tile_px: f32,
    pub gradation_point_px: [f32; 2],
    pub light_dir_px: [f32; 2],
    pub gradation_width_px: f32,
    pub noise_strength: f32,
    pub _pad: [u32; 2],
}

/// One end of an important edge for the reference pass: its position in object space, the
/// edge's global id and the index of its object.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct EdgeVertex {
    pub position: [f32; 3],
    pub id: u32,
    pub object: u32,
}

/// WGSL struct name → size of the Rust struct.
pub(crate) const HOST_STRUCT_SIZES: [(&str, usize); 2] = [
    ("FrameUniforms", std::mem::size_of::<FrameUniforms>()),
    ("ObjectUniforms", std::mem::size_of::<ObjectUniforms>()),
];
