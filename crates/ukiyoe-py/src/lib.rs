//! `ukiyoe._ukiyoe`: the thin binding of ukiyoe-core. Each function converts its arguments,
//! calls the core (without the GIL where it renders) and converts the result back; errors
//! map to Python exceptions in `error.rs`. The public API is the `ukiyoe` Python package.

mod analysis;
mod arrays;
mod camera;
mod coherence;
mod convert;
mod error;
mod image;
mod mesh;
mod renderer;
mod scene;
mod viewer;

/// Native core of ukiyoe (private: use the ``ukiyoe`` package).
#[pyo3::pymodule]
mod _ukiyoe {
    #[pymodule_export]
    use super::analysis::{analyse, important_edges, link, max_edge_id, scan, strips, trace};
    #[pymodule_export]
    use super::camera::{fit_camera, project_points, validate_camera};
    #[pymodule_export]
    use super::coherence::coherence;
    #[pymodule_export]
    use super::convert::PyPolylines;
    #[pymodule_export]
    use super::error::_raise_for_test;
    #[pymodule_export]
    use super::image::PyImage;
    #[pymodule_export]
    use super::mesh::PyMesh;
    #[pymodule_export]
    use super::renderer::{list_adapters, validate_render_options, PyRenderer};
    #[pymodule_export]
    use super::scene::{
        scene_bounds, validate_colour_style, validate_scene, validate_transform, PyLineStyle,
        PySceneObject,
    };
    #[pymodule_export]
    use super::viewer::show;

    use pyo3::prelude::*;

    /// The core's defaults, so that the Python package derives its own from them.
    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        use ukiyoe_core::frame::{RenderOptions, Timings, PAPER_COLOUR};
        use ukiyoe_core::scene::DEFAULT_LIGHT_OFFSET;

        let defaults = RenderOptions::default();
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        m.add("PAPER_COLOUR", PAPER_COLOUR)?;
        m.add("STAGES", Timings::NAMES)?;
        m.add("DEFAULT_LIGHT_OFFSET", DEFAULT_LIGHT_OFFSET.to_array())?;
        m.add(
            "DEFAULT_DEPTH_BIAS",
            (defaults.depth_bias, defaults.depth_bias_slope),
        )
    }
}
