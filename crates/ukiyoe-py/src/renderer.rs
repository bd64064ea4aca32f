//! The GPU renderer: one device per `Renderer`, every render call made without the GIL.

use std::sync::{Mutex, PoisonError};

use numpy::{PyArray2, PyArray3};
use pyo3::prelude::*;
use ukiyoe_core::frame::{Frame, RenderOptions};
use ukiyoe_core::render::Renderer;
use ukiyoe_core::style::Rgb;

use crate::arrays::{id_array, rgba_array};
use crate::convert::{timings_out, CameraDesc, PyPolylines, SceneDesc, TimingsOut};
use crate::error::{guard, BindResult};

/// Renderer options, by name: `ukiyoe.renderer` gives a dict of `width`, `height`,
/// `reference_scale`, `paper`, `background`, `depth_bias` and `depth_bias_slope`.
#[derive(FromPyObject)]
pub struct OptionsDesc {
    #[pyo3(item)]
    width: u32,
    #[pyo3(item)]
    height: u32,
    #[pyo3(item)]
    reference_scale: f32,
    #[pyo3(item)]
    paper: bool,
    #[pyo3(item)]
    background: Rgb,
    #[pyo3(item)]
    depth_bias: i32,
    #[pyo3(item)]
    depth_bias_slope: f32,
}

/// The core options an [`OptionsDesc`] describes.
pub fn render_options(desc: OptionsDesc) -> RenderOptions {
    RenderOptions {
        width: desc.width,
        height: desc.height,
        reference_scale: desc.reference_scale,
        paper: desc.paper,
        background: desc.background,
        depth_bias: desc.depth_bias,
        depth_bias_slope: desc.depth_bias_slope,
    }
}

/// Checks renderer options (sizes, reference scale, colours) without opening a device.
#[pyfunction]
pub fn validate_render_options(options: OptionsDesc) -> PyResult<()> {
    let options = render_options(options);
    Ok(guard(|| options.validate())?)
}

/// The adapter a renderer runs on: (name, backend, driver, driver_info, device_type,
/// max_texture_side, max_buffer_bytes).
type AdapterOut = (String, String, String, String, String, u32, u64);

/// One rendered frame: (image (h, w, 4) uint8, ids (h', w') uint32 or None, polylines,
/// timings as (stage, ms) pairs).
type FrameOut<'py> = (
    Bound<'py, PyArray3<u8>>,
    Option<Bound<'py, PyArray2<u32>>>,
    Bound<'py, PyPolylines>,
    TimingsOut,
);

/// A GPU renderer. Calls from several threads take turns; none holds the GIL while it
/// renders.
#[pyclass(name = "Renderer", module = "ukiyoe._ukiyoe", frozen)]
pub struct PyRenderer {
    inner: Mutex<Renderer>,
}

impl PyRenderer {
    /// Runs a core call on the renderer, catching panics.
    fn with<T>(&self, call: impl FnOnce(&mut Renderer) -> ukiyoe_core::Result<T>) -> BindResult<T> {
        // A panic is caught inside the lock, so the mutex is never poisoned by one.
        let mut renderer = self.inner.lock().unwrap_or_else(PoisonError::into_inner);
        guard(|| call(&mut renderer))
    }
}

#[pymethods]
impl PyRenderer {
    #[new]
    fn new(py: Python<'_>, options: OptionsDesc) -> PyResult<Self> {
        let options = render_options(options);
        let renderer = py.detach(|| guard(|| Renderer::new(options)))?;
        Ok(Self {
            inner: Mutex::new(renderer),
        })
    }

    /// Changes the options, keeping the device and the uploaded meshes.
    fn set_options(&self, py: Python<'_>, options: OptionsDesc) -> PyResult<()> {
        let options = render_options(options);
        Ok(py.detach(|| self.with(|r| r.set_options(options)))?)
    }

    /// (name, backend, driver, driver_info, device_type, max_texture_side, max_buffer_bytes).
    #[getter]
    fn adapter(&self) -> PyResult<AdapterOut> {
        let a = self.with(|r| Ok(r.adapter().clone()))?;
        Ok((
            a.name,
            a.backend,
            a.driver,
            a.driver_info,
            a.device_type,
            a.max_texture_side,
            a.max_buffer_bytes,
        ))
    }

    /// Whether each frame continues the strokes of the one before.
    #[getter]
    fn coherent(&self) -> PyResult<bool> {
        Ok(self.with(|r| Ok(r.coherent()))?)
    }

    #[setter]
    fn set_coherent(&self, coherent: bool) -> PyResult<()> {
        Ok(self.with(|r| {
            r.set_coherent(coherent);
            Ok(())
        })?)
    }

    /// Forgets the remembered chains.
    fn reset(&self) -> PyResult<()> {
        Ok(self.with(|r| {
            r.reset();
            Ok(())
        })?)
    }

    /// (width, height) of the reference id image.
    #[getter]
    fn reference_size(&self) -> PyResult<(u32, u32)> {
        Ok(self.with(|r| Ok(r.options().reference_size()))?)
    }

    /// Renders one frame of a scene description seen by a camera description.
    fn render_frame<'py>(
        &self,
        py: Python<'py>,
        scene: SceneDesc<'py>,
        camera: CameraDesc,
        keep_ids: bool,
    ) -> PyResult<FrameOut<'py>> {
        self.render_frame_ahead(py, scene, camera, None, keep_ids)
    }

    /// One frame of a sequence, the next one (the same scene seen by `next_camera`) submitted
    /// to the GPU before this one's analysis.
    fn render_frame_ahead<'py>(
        &self,
        py: Python<'py>,
        scene: SceneDesc<'py>,
        camera: CameraDesc,
        next_camera: Option<CameraDesc>,
        keep_ids: bool,
    ) -> PyResult<FrameOut<'py>> {
        let scene = scene.into_core();
        let camera = guard(|| camera.to_core())?;
        let next_camera = next_camera.map(|c| guard(|| c.to_core())).transpose()?;
        let next = next_camera.as_ref().map(|c| (&scene, c));
        let frame =
            py.detach(|| self.with(|r| r.render_frame_ahead(&scene, &camera, next, keep_ids)))?;
        frame_out(py, frame)
    }

    /// The reference pass alone: the (h, w) uint32 id image.
    fn reference_image<'py>(
        &self,
        py: Python<'py>,
        scene: SceneDesc<'py>,
        camera: CameraDesc,
    ) -> PyResult<Bound<'py, PyArray2<u32>>> {
        let scene = scene.into_core();
        let camera = guard(|| camera.to_core())?;
        let ids = py.detach(|| self.with(|r| r.reference_image(&scene, &camera)))?;
        id_array(py, ids)
    }

    /// The plain Lambert render alone (the baseline): (h, w, 4) uint8.
    fn render_plain<'py>(
        &self,
        py: Python<'py>,
        scene: SceneDesc<'py>,
        camera: CameraDesc,
    ) -> PyResult<Bound<'py, PyArray3<u8>>> {
        let scene = scene.into_core();
        let camera = guard(|| camera.to_core())?;
        let (width, height, image) = py.detach(|| {
            self.with(|r| {
                let image = r.render_plain(&scene, &camera)?;
                Ok((r.options().width, r.options().height, image))
            })
        })?;
        rgba_array(py, width, height, image)
    }
}

/// A rendered frame as Python takes it.
fn frame_out(py: Python<'_>, frame: Frame) -> PyResult<FrameOut<'_>> {
    Ok((
        rgba_array(py, frame.width, frame.height, frame.image)?,
        frame.ids.map(|ids| id_array(py, ids)).transpose()?,
        Bound::new(py, PyPolylines::new(frame.polylines))?,
        timings_out(&frame.timings),
    ))
}

/// Every adapter this machine offers, best first, as "name (backend, device type)".
#[pyfunction]
pub fn list_adapters(py: Python<'_>) -> PyResult<Vec<String>> {
    Ok(py.detach(|| guard(|| Ok(ukiyoe_core::render::list_adapters())))?)
}
