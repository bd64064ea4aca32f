//! The WGSL of every pass, compiled into the binary (the Python wheel reads no files at run
//! time). Each pass's source is `shaders/common.wgsl` followed by `shaders/<pass>.wgsl`.

use super::gpu_data;

/// The shared declarations prepended to every pass.
pub const COMMON: &str = include_str!("../../../../shaders/common.wgsl");

/// The file name of [`COMMON`] in `shaders/`.
pub const COMMON_FILE: &str = "common.wgsl";

/// Every pass's name (the stem of its file in `shaders/`) and its own source.
pub const PASSES: [(&str, &str); 6] = [
    (
        "reference",
        include_str!("../../../../shaders/reference.wgsl"),
    ),
    ("paper", include_str!("../../../../shaders/paper.wgsl")),
    ("colour", include_str!("../../../../shaders/colour.wgsl")),
    ("strokes", include_str!("../../../../shaders/strokes.wgsl")),
    ("plain", include_str!("../../../../shaders/plain.wgsl")),
    (
        "debug_ids",
        include_str!("../../../../shaders/debug_ids.wgsl"),
    ),
];

/// Joins the shared declarations and a pass's own source, as the loader compiles them.
pub fn join(common: &str, pass_source: &str) -> String {
    format!("{common}\n{pass_source}")
}

/// The full source of a pass by name, as compiled.
pub fn source(pass: &str) -> Option<String> {
    PASSES
        .iter()
        .find(|(name, _)| *name == pass)
        .map(|(_, src)| join(COMMON, src))
}

/// The WGSL struct names of the uniforms and vertex records shared with the host, and the size
/// of their Rust twins in bytes, for the layout test in `tests/shaders.rs`.
pub fn host_struct_sizes() -> [(&'static str, usize); 2] {
    gpu_data::HOST_STRUCT_SIZES
}
