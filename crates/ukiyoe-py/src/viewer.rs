//! The interactive viewer window, run without the GIL.

use std::path::PathBuf;

use pyo3::prelude::*;
use ukiyoe_core::viewer::{self, ViewerConfig};

use crate::convert::{CameraDesc, SceneDesc};
use crate::error::guard;
use crate::renderer::{render_options, OptionsDesc};

/// What the viewer measured: (frames presented, fps, median ms per stage as (stage, ms)).
type ReportOut = (u32, f64, Vec<(&'static str, f64)>);

/// Opens a window on a scene description and runs until it is closed (or, with ``frames``,
/// for that many frames of a scripted orbit). ``camera`` None frames the whole scene.
/// ``screenshot`` is where S saves and where the last scripted frame is written.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (scene, camera, options, vsync, frames, screenshot, title))]
pub fn show(
    py: Python<'_>,
    scene: SceneDesc<'_>,
    camera: Option<CameraDesc>,
    options: OptionsDesc,
    vsync: bool,
    frames: Option<u32>,
    screenshot: Option<PathBuf>,
    title: String,
) -> PyResult<ReportOut> {
    let scene = scene.into_core();
    let camera = camera.map(|c| guard(|| c.to_core())).transpose()?;
    let config = ViewerConfig {
        title,
        options: render_options(options),
        vsync,
        frames,
        screenshot,
    };
    let report = py.detach(|| guard(|| viewer::run(scene, camera, config)))?;
    Ok((report.frames, report.fps, report.median_ms))
}
