//! The wgpu renderer: reference pass, colour pass, stroke pass and readback (headless; the viewer
//! draws into its own surface texture through [`Renderer::render_to_texture`]).
//!
//! Each pass is a file paired with its WGSL in `shaders/`: `reference`, `paper`, `colour`,
//! `strokes`, `plain` (the baseline) and `debug_ids`.

mod bindings;
mod colour;
pub(crate) mod context;
mod debug_ids;
pub(crate) mod gpu_data;
mod meshes;
mod paper;
mod pipelines;
mod plain;
pub(crate) mod readback;
mod reference;
mod renderer;
pub mod shaders;
mod strokes;
mod targets;
mod textures;
mod uniforms;

pub use context::{list_adapters, AdapterSummary, RenderContext, ADAPTER_ENV};
pub use renderer::{DebugView, Renderer, OUTPUT_FORMAT};
