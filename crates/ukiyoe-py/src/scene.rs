//! Styles and scenes: validation through the core.

use pyo3::prelude::*;
use ukiyoe_core::style::{ColourStyle, Rgb};

use crate::arrays::vec3_out;
use crate::convert::{mat4_from_rows, FillDesc, LineDesc, NoiseDesc, SceneDesc};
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

/// Checks a ``ukiyoe.LineStyle``, raising ValueError naming the first bad field.
#[pyfunction]
pub fn validate_line_style(lines: LineDesc<'_>) -> PyResult<()> {
    let style = lines.into_core();
    Ok(guard(|| style.validate())?)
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
