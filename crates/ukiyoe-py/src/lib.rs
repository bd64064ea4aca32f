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
    use super::error::_raise_for_test;
    #[pymodule_export]
    use super::image::PyImage;
    #[pymodule_export]
    use super::mesh::PyMesh;
    #[pymodule_export]
    use super::renderer::{list_adapters, validate_render_options, PyRenderer};
    #[pymodule_export]
    use super::scene::{
        scene_bounds, validate_colour_style, validate_line_style, validate_scene,
        validate_transform,
    };
    #[pymodule_export]
    use super::viewer::show;

    use pyo3::prelude::*;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add("__version__", env!("CARGO_PKG_VERSION"))
    }
}
