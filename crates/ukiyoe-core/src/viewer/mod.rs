//! The interactive viewer: a winit window presenting through a wgpu surface, with orbit, pan
//! and zoom, live keyboard controls of the line and colour parameters, fps and stage timings in
//! the title bar, screenshots, and a scripted orbit (`frames`) for tests and measurements.
//!
//! The camera maths ([`orbit`]), the key bindings and their edits ([`controls`]) and the
//! statistics ([`stats`]) are plain functions, tested without a window.

pub mod controls;
pub mod orbit;
mod png;
pub mod stats;
mod surface;
mod window;

pub use controls::{Controls, Key, ViewMode};
pub use orbit::{scripted_camera, Orbit};
pub use stats::RunReport;
pub use window::{check_display_env, default_camera, run, ViewerConfig};
