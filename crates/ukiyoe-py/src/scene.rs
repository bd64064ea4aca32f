//! Styles and scenes: validation through the core, and the native copies of line styles and
//! scene objects that every frame reads instead of their Python attributes.

use pyo3::prelude::*;
use ukiyoe_core::scene::Object;
use ukiyoe_core::style::{ColourStyle, LineStyle, Rgb};

use crate::arrays::vec3_out;
use crate::convert::{mat4_from_rows, FillDesc, LineDesc, NoiseDesc, ObjectDesc, SceneDesc};
use crate::error::guard;

/// Checks a colour block (an object colour, a ``ukiyoe`` fill and its ``Noise``), raising
/// ValueError naming the first bad field.
#[pyfunction]
pub fn validate_colour_style(colour: Rgb, fill: FillDesc, noise: NoiseDesc) -> PyResult<()> {
    let style = ColourStyle {
        colour,
        fill: fill.into_core(),
        noise: noise.into_core(),
    };
    Ok(guard(|| style.validate())?)
}

/// A ``ukiyoe.SceneObject``'s mesh and styles converted once (``SceneObject._core``, made
/// again when one of them is set): a frame reads this rather than each object's attributes.
#[pyclass(name = "SceneObject", module = "ukiyoe._ukiyoe", frozen)]
pub struct PySceneObject {
    object: Object,
}

impl PySceneObject {
    /// The core object, at the origin.
    pub fn object(&self) -> &Object {
        &self.object
    }
}

#[pymethods]
impl PySceneObject {
    #[new]
    fn new(object: ObjectDesc<'_>) -> Self {
        Self {
            object: object.into_core(),
        }
    }
}

/// A ``ukiyoe.LineStyle`` converted and checked once: the frozen style holds it, so that a
/// frame reads one attribute of each object's keyblock rather than its 33 fields.
#[pyclass(name = "LineStyle", module = "ukiyoe._ukiyoe", frozen)]
pub struct PyLineStyle {
    style: LineStyle,
}

impl PyLineStyle {
    /// The core style; a brush image's pixels are shared, not copied.
    pub fn style(&self) -> LineStyle {
        self.style.clone()
    }
}

#[pymethods]
impl PyLineStyle {
    /// Converts a ``ukiyoe.LineStyle``, raising ValueError naming the first bad field.
    #[new]
    fn new(lines: LineDesc<'_>) -> PyResult<Self> {
        let style = lines.into_core();
        guard(|| style.validate())?;
        Ok(Self { style })
    }
}

/// Checks an object transform (16 floats, row-major), raising ValueError when it is not
/// finite and invertible.
#[pyfunction]
pub fn validate_transform(rows: [f32; 16]) -> PyResult<()> {
    Ok(guard(|| {
        ukiyoe_core::camera::validate_transform(&mat4_from_rows(rows))
    })?)
}

/// Checks a whole scene description, raising ValueError naming the first bad part.
#[pyfunction]
pub fn validate_scene(scene: SceneDesc<'_>) -> PyResult<()> {
    let scene = scene.into_core();
    Ok(guard(|| scene.validate())?)
}

/// The bounding sphere ``(centre, radius)`` of the visible objects, or None when there are
/// none.
#[pyfunction]
pub fn scene_bounds(scene: SceneDesc<'_>) -> PyResult<Option<([f32; 3], f32)>> {
    let scene = scene.into_core();
    let bounds = guard(|| Ok(scene.bounding_sphere()))?;
    Ok(bounds.map(|(centre, radius)| (vec3_out(centre), radius)))
}
