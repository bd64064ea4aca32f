//! ukiyoe-core: ukiyo-e woodblock-print rendering of triangle meshes, after Brown &
//! Arandjelović (2020). Modules follow the pipeline: mesh (with its repair) → important edges → reference →
//! scan → trace → link → join → chain memory → hidden lines → strips → passes.

pub mod camera;
pub mod coherence;
pub mod edges;
pub mod error;
pub mod frame;
pub mod hidden;
pub mod important;
pub mod join;
pub mod lines;
pub mod link;
pub mod memory;
pub mod mesh;
pub mod params;
#[cfg(feature = "render")]
pub mod render;
pub mod repair;
pub mod scan;
pub mod scene;
pub mod strips;
pub mod style;
pub mod trace;
#[cfg(feature = "viewer")]
pub mod viewer;

pub use error::{Error, Result};
