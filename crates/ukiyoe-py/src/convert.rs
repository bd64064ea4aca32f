//! Argument conversion between the Python package's plain descriptions (tuples and numpy
//! arrays, built in `python/ukiyoe`) and the core's types. No rendering logic lives here.

use glam::{Mat4, Vec2, Vec3};
use numpy::ndarray::{Array2, Array3};
use numpy::{
    Element, IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray2, PyReadonlyArray3,
    PyUntypedArrayMethods,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use ukiyoe_core::camera::{Camera, Projection};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::link::Polyline;
use ukiyoe_core::params::{EdgeKindSwitches, LineParams};
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::{Light, Object, Scene};
use ukiyoe_core::style::{
    Brush, BuiltinPattern, ColourStyle, Fill, Image, LineStyle, Noise, PatternSource, Rgb, Shading,
};
use ukiyoe_core::{Error, Result};

use crate::scene::PyMesh;

/// A camera: (eye, target, up, orthographic, fov_y_deg or height, near, far).
#[derive(FromPyObject)]
pub struct CameraDesc([f32; 3], [f32; 3], [f32; 3], bool, f32, f32, f32);

impl CameraDesc {
    /// The validated core camera.
    pub fn to_core(&self) -> Result<Camera> {
        let CameraDesc(eye, target, up, orthographic, size, near, far) = *self;
        Camera::look_at(
            eye.into(),
            target.into(),
            up.into(),
            projection(orthographic, size),
            near,
            far,
        )
    }
}

/// The projection a camera description names.
pub fn projection(orthographic: bool, size: f32) -> Projection {
    if orthographic {
        Projection::Orthographic { height: size }
    } else {
        Projection::Perspective { fov_y_deg: size }
    }
}

/// The camera description of a core camera (the inverse of [`CameraDesc::to_core`]).
pub type CameraOut = ([f32; 3], [f32; 3], [f32; 3], bool, f32, f32, f32);

pub fn camera_out(camera: &Camera) -> CameraOut {
    let (orthographic, size) = match camera.projection {
        Projection::Perspective { fov_y_deg } => (false, fov_y_deg),
        Projection::Orthographic { height } => (true, height),
    };
    (
        camera.eye.to_array(),
        camera.target.to_array(),
        camera.up.to_array(),
        orthographic,
        size,
        camera.near,
        camera.far,
    )
}

/// A colour block: (colour, fill, (noise strength, noise scale)); the fill is one of
/// ("flat",), ("pattern", name or (h, w, 4) uint8 motif, ink, scale),
/// ("bokashi1", shade, strength_mod, offset, rate, view_mod) and
/// ("bokashi2", "gouraud" | "phong", shade).
pub struct ColourDesc(ColourStyle);

impl<'a, 'py> FromPyObject<'a, 'py> for ColourDesc {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        let (colour, fill, (strength, scale)): (Rgb, Bound<'py, PyTuple>, (f32, f32)) =
            obj.extract()?;
        Ok(ColourDesc(ColourStyle {
            colour,
            fill: fill_from(&fill)?,
            noise: Noise { strength, scale },
        }))
    }
}

impl ColourDesc {
    pub fn into_core(self) -> ColourStyle {
        self.0
    }
}

fn fill_from(fill: &Bound<'_, PyTuple>) -> PyResult<Fill> {
    let kind: String = fill.get_item(0)?.extract()?;
    let rest = fill.get_slice(1, fill.len());
    Ok(match kind.as_str() {
        "flat" => Fill::Flat,
        "pattern" => {
            let (motif, ink, scale): (Bound<'_, PyAny>, Rgb, f32) = rest.extract()?;
            let source = match motif.extract::<String>() {
                Ok(name) => PatternSource::Builtin(BuiltinPattern::from_name(&name).map_err(bad)?),
                Err(_) => PatternSource::Image(image_from(motif.extract()?)?),
            };
            Fill::Pattern { source, ink, scale }
        }
        "bokashi1" => {
            let (shade, strength_mod, offset, rate, view_mod) = rest.extract()?;
            Fill::Bokashi1 {
                shade,
                strength_mod,
                offset,
                rate,
                view_mod,
            }
        }
        "bokashi2" => {
            let (shading, shade): (String, Rgb) = rest.extract()?;
            let shading = match shading.as_str() {
                "gouraud" => Shading::Gouraud,
                "phong" => Shading::Phong,
                other => {
                    return Err(bad(Error::param("shading", other, "gouraud or phong")));
                }
            };
            Fill::Bokashi2 { shading, shade }
        }
        other => {
            return Err(bad(Error::param(
                "fill",
                other,
                "flat, pattern, bokashi1 or bokashi2",
            )))
        }
    })
}

/// A keyblock: (enabled, ink, brush or None, (boundaries, creases, silhouettes),
/// crease_angle_deg, search_width_px, max_misses, link_depth, max_link_angle_deg,
/// stroke_width_px, min_length_px, scale_limit).
#[derive(FromPyObject)]
pub struct LineDesc<'py>(
    bool,
    Rgb,
    Option<PyReadonlyArray3<'py, u8>>,
    (bool, bool, bool),
    f32,
    u32,
    u32,
    u32,
    f32,
    f32,
    f32,
    f32,
);

impl LineDesc<'_> {
    pub fn into_core(self) -> PyResult<LineStyle> {
        let LineDesc(
            enabled,
            ink,
            brush,
            (boundaries, creases, silhouettes),
            crease_angle_deg,
            search_width_px,
            max_misses,
            link_depth,
            max_link_angle_deg,
            stroke_width_px,
            min_length_px,
            scale_limit,
        ) = self;
        let brush = match brush {
            Some(image) => Brush::Image(image_from(image)?),
            None => Brush::Ink,
        };
        Ok(LineStyle {
            params: LineParams {
                kinds: EdgeKindSwitches {
                    boundaries,
                    creases,
                    silhouettes,
                },
                crease_angle_deg,
                search_width_px,
                max_misses,
                link_depth,
                max_link_angle_deg,
                stroke_width_px,
                min_length_px,
                scale_limit,
            },
            ink,
            brush,
            enabled,
        })
    }
}

/// One object: (mesh, 16 floats of the object → world matrix in row-major order, colour
/// block, keyblock, visible).
#[derive(FromPyObject)]
pub struct ObjectDesc<'py>(
    Bound<'py, PyMesh>,
    [f32; 16],
    ColourDesc,
    LineDesc<'py>,
    bool,
);

/// A scene: (objects, lights as (position, strength)).
#[derive(FromPyObject)]
pub struct SceneDesc<'py>(Vec<ObjectDesc<'py>>, Vec<([f32; 3], f32)>);

impl SceneDesc<'_> {
    /// The core scene, not yet validated (the core validates it where it is used).
    pub fn into_core(self) -> PyResult<Scene> {
        let SceneDesc(objects, lights) = self;
        let objects = objects
            .into_iter()
            .map(|ObjectDesc(mesh, rows, colour, lines, visible)| {
                Ok(Object {
                    mesh: mesh.get().shared(),
                    transform: mat4_from_rows(rows),
                    colour: colour.into_core(),
                    lines: lines.into_core()?,
                    visible,
                })
            })
            .collect::<PyResult<Vec<_>>>()?;
        let lights = lights
            .into_iter()
            .map(|(position, strength)| Light {
                position: position.into(),
                strength,
            })
            .collect();
        Ok(Scene { objects, lights })
    }
}

/// A row-major 4×4 matrix (numpy's order) as glam's column-major `Mat4`.
pub fn mat4_from_rows(rows: [f32; 16]) -> Mat4 {
    Mat4::from_cols_array(&rows).transpose()
}

fn bad(error: Error) -> PyErr {
    PyValueError::new_err(error.to_string())
}

/// A `(h, w, 4)` uint8 array as a core image.
pub fn image_from(array: PyReadonlyArray3<'_, u8>) -> PyResult<Image> {
    let shape = array.shape();
    if shape[2] != 4 {
        return Err(PyValueError::new_err(format!(
            "image must be (h, w, 4) uint8 RGBA, got shape {shape:?}"
        )));
    }
    let (height, width) = (dimension(shape[0])?, dimension(shape[1])?);
    let rgba = array.as_slice().map_err(contiguous)?.to_vec();
    Image::new(width, height, rgba).map_err(bad)
}

/// A `(h, w)` uint32 array as a core id image.
pub fn id_image_from(array: PyReadonlyArray2<'_, u32>) -> PyResult<IdImage> {
    let shape = array.shape();
    let (height, width) = (dimension(shape[0])?, dimension(shape[1])?);
    let ids = array.as_slice().map_err(contiguous)?.to_vec();
    IdImage::new(width, height, ids).map_err(bad)
}

fn dimension(n: usize) -> PyResult<u32> {
    u32::try_from(n).map_err(|_| PyValueError::new_err(format!("array side {n} is too large")))
}

pub fn contiguous(e: numpy::AsSliceError) -> PyErr {
    PyValueError::new_err(format!("array must be C-contiguous ({e})"))
}

/// An `(n, 3)` float32 array as a slice of points.
pub fn points3<'a>(array: &'a PyReadonlyArray2<'_, f32>, name: &str) -> PyResult<&'a [[f32; 3]]> {
    let shape = array.shape();
    if shape[1] != 3 {
        return Err(PyValueError::new_err(format!(
            "{name} must be (n, 3) float32, got shape {shape:?}"
        )));
    }
    let flat = array.as_slice().map_err(contiguous)?;
    Ok(bytemuck::cast_slice(flat))
}

/// RGBA8 bytes as a `(height, width, 4)` uint8 array.
pub fn rgba_array<'py>(
    py: Python<'py>,
    width: u32,
    height: u32,
    rgba: Vec<u8>,
) -> PyResult<Bound<'py, PyArray3<u8>>> {
    let array = Array3::from_shape_vec((height as usize, width as usize, 4), rgba)
        .map_err(|e| internal(format!("image of {width}x{height} has the wrong size: {e}")))?;
    Ok(array.into_pyarray(py))
}

/// An id image as a `(height, width)` uint32 array.
pub fn id_array(py: Python<'_>, ids: IdImage) -> PyResult<Bound<'_, PyArray2<u32>>> {
    let (width, height) = (ids.width, ids.height);
    let array =
        Array2::from_shape_vec((height as usize, width as usize), ids.ids).map_err(|e| {
            internal(format!(
                "id image of {width}x{height} has the wrong size: {e}"
            ))
        })?;
    Ok(array.into_pyarray(py))
}

/// A flat slice as an `(n, DIMS)` array (points, triangles, normals).
pub fn rows_array<'py, T: Element + Clone, const DIMS: usize>(
    py: Python<'py>,
    flat: &[T],
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let array = Array2::from_shape_vec((flat.len() / DIMS, DIMS), flat.to_vec())
        .map_err(|e| internal(format!("array of {DIMS}-rows: {e}")))?;
    Ok(array.into_pyarray(py))
}

/// One polyline: (object index, (k, 2) float32 points, (m,) uint32 global edge ids, stroke
/// id, brush origin in pixels, (m,) float32 brush coordinate of each edge's start).
pub type PolylineOut<'py> = (
    u32,
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<u32>>,
    u64,
    f32,
    Bound<'py, PyArray1<f32>>,
);

pub fn polylines_out<'py>(
    py: Python<'py>,
    polylines: &[Polyline],
) -> PyResult<Vec<PolylineOut<'py>>> {
    polylines
        .iter()
        .map(|p| {
            let points = rows_array::<f32, 2>(py, bytemuck::cast_slice::<Vec2, f32>(&p.points))?;
            Ok((
                p.object,
                points,
                PyArray1::from_slice(py, &p.edges),
                p.id,
                p.arc_origin_px,
                PyArray1::from_slice(py, &p.edge_arc_px),
            ))
        })
        .collect()
}

/// Stage timings as (stage, milliseconds), in pipeline order.
pub type TimingsOut = Vec<(&'static str, f64)>;

pub fn timings_out(timings: &Timings) -> TimingsOut {
    timings.stages().to_vec()
}

/// A point as a plain array.
pub fn vec3_out(v: Vec3) -> [f32; 3] {
    v.to_array()
}

fn internal(message: String) -> PyErr {
    crate::error::BindError::Panic(message).into()
}
