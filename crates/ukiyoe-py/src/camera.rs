//! Cameras: validation, framing and projection, all by the core's one camera mapping.

use numpy::{PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;
use ukiyoe_core::camera::{Camera, PixelGrid, Projector};
use ukiyoe_core::Error;

use crate::arrays::{points3, rows_array};
use crate::convert::{camera_out, mat4_from_rows, projection, CameraDesc, CameraOut};
use crate::error::guard;

/// Checks a camera description (eye ≠ target, up not along the view, near < far, ...).
#[pyfunction]
pub fn validate_camera(camera: CameraDesc) -> PyResult<()> {
    Ok(guard(|| camera.to_core().map(drop))?)
}

/// A camera on a sphere about ``centre`` that frames a bounding sphere of ``radius``.
#[pyfunction]
#[pyo3(signature = (centre, radius, azimuth_deg, elevation_deg, projection_kind, fov_y_deg, angle_deg, depth_scale, strength, aspect))]
#[allow(clippy::too_many_arguments)]
pub fn fit_camera(
    centre: [f32; 3],
    radius: f32,
    azimuth_deg: f32,
    elevation_deg: f32,
    projection_kind: &str,
    fov_y_deg: f32,
    angle_deg: f32,
    depth_scale: f32,
    strength: f32,
    aspect: f32,
) -> PyResult<CameraOut> {
    // For parallel framing the core chooses the height; the size given here is unused.
    let camera = guard(|| {
        Camera::fit(
            centre.into(),
            radius,
            azimuth_deg,
            elevation_deg,
            projection(
                projection_kind,
                fov_y_deg,
                [angle_deg, depth_scale, strength],
            )?,
            aspect,
        )
    })?;
    Ok(camera_out(&camera))
}

/// Projects ``(n, 3) float32`` points of an object placed by ``transform`` (16 floats,
/// row-major) to pixels of a ``width`` × ``height`` image: ``(n, 3) float32`` of x, y
/// (pixel centres at +0.5, y down) and depth in [0, 1]; NaN rows for points outside the
/// depth range.
#[pyfunction]
pub fn project_points<'py>(
    py: Python<'py>,
    camera: CameraDesc,
    transform: [f32; 16],
    points: PyReadonlyArray2<'py, f32>,
    width: u32,
    height: u32,
) -> PyResult<Bound<'py, PyArray2<f32>>> {
    let camera = guard(|| {
        for (name, side) in [("width", width), ("height", height)] {
            if side == 0 {
                return Err(Error::param(name, side, "at least 1 pixel"));
            }
        }
        camera.to_core()
    })?;
    let grid = PixelGrid { width, height };
    let projector = Projector::new(&camera, mat4_from_rows(transform), grid);
    let projected: Vec<[f32; 3]> = points3(&points, "points")?
        .iter()
        .map(|&p| {
            projector
                .project_point(p.into())
                .map_or([f32::NAN; 3], |q| q.to_array())
        })
        .collect();
    rows_array::<f32, 3>(py, bytemuck::cast_slice(&projected))
}
