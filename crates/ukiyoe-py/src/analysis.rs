//! The CPU stages of the line analysis, each callable on its own on an id image (from
//! `Renderer.reference_image` or a frame rendered with `keep_ids`). Every stage re-derives
//! its inputs from the earlier stages with the same core functions the renderer uses
//! (`lines::traced_stages`, `lines::linked_stages`); this file only converts.

use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;
use ukiyoe_core::camera::{Camera, PixelGrid};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::lines;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::Scene;

use crate::arrays::{id_image_from, rows_array};
use crate::convert::{polylines_out, timings_out, CameraDesc, PolylineOut, SceneDesc, TimingsOut};
use crate::error::guard;

/// One object's important edges: (object, id_offset, local ids (k,) uint32, kinds (k,) uint8).
type EdgesOut<'py> = (
    u32,
    u32,
    Bound<'py, PyArray1<u32>>,
    Bound<'py, PyArray1<u8>>,
);

/// One traced edge: (global id, segment ends (s, 2, 2) float32 reference pixels, whether each
/// end touches its edge end (s, 2) bool).
type TracedOut<'py> = (u32, Bound<'py, PyArray3<f32>>, Bound<'py, PyArray2<bool>>);

/// Ribbons: (vertices (n, 10) uint32, triangles (t, 3) uint32). A vertex row is the core's
/// `StripVertex` as it goes to the GPU: x, y, along_px, across, length_px, width_px,
/// arc_origin_px as float32 bits, then polyline, object and kind.
type StripsOut<'py> = (Bound<'py, PyArray2<u32>>, Bound<'py, PyArray2<u32>>);

fn core_inputs(scene: SceneDesc<'_>, camera: CameraDesc) -> PyResult<(Scene, Camera)> {
    let scene = scene.into_core();
    let camera = guard(|| camera.to_core())?;
    Ok((scene, camera))
}

/// [`core_inputs`] and the id image the stages start from.
fn stage_inputs(
    scene: SceneDesc<'_>,
    camera: CameraDesc,
    ids: PyReadonlyArray2<'_, u32>,
) -> PyResult<(Scene, Camera, IdImage)> {
    let (scene, camera) = core_inputs(scene, camera)?;
    Ok((scene, camera, id_image_from(ids)?))
}

/// Important edges of every object for a camera (paper Algorithm 1).
#[pyfunction]
pub fn important_edges<'py>(
    py: Python<'py>,
    scene: SceneDesc<'py>,
    camera: CameraDesc,
) -> PyResult<Vec<EdgesOut<'py>>> {
    let (scene, camera) = core_inputs(scene, camera)?;
    let edges = py.detach(|| guard(|| lines::scene_important_edges(&scene, &camera)))?;
    Ok(edges
        .iter()
        .map(|e| {
            (
                e.object,
                e.id_offset,
                PyArray1::from_slice(py, &e.important.ids),
                PyArray1::from_slice(py, &e.important.kinds),
            )
        })
        .collect())
}

/// The largest edge id of a scene (ids run from 1 to it).
#[pyfunction]
pub fn max_edge_id(scene: SceneDesc<'_>) -> PyResult<u32> {
    let scene = scene.into_core();
    Ok(guard(|| Ok(lines::max_edge_id(&scene)))?)
}

/// The ids present in an id image, ascending (0 and ids above ``max_id`` ignored).
#[pyfunction]
pub fn scan<'py>(
    py: Python<'py>,
    ids: PyReadonlyArray2<'py, u32>,
    max_id: u32,
) -> PyResult<Bound<'py, PyArray1<u32>>> {
    let image = id_image_from(ids)?;
    let visible = py.detach(|| guard(|| Ok(ukiyoe_core::scan::scan(&image, max_id))))?;
    Ok(PyArray1::from_slice(py, visible.ids()))
}

/// Every visible important edge traced through the id image, in ascending id order.
#[pyfunction]
pub fn trace<'py>(
    py: Python<'py>,
    scene: SceneDesc<'py>,
    camera: CameraDesc,
    ids: PyReadonlyArray2<'py, u32>,
) -> PyResult<Vec<TracedOut<'py>>> {
    let (scene, camera, image) = stage_inputs(scene, camera, ids)?;
    let (_, _, traced) = py.detach(|| guard(|| lines::traced_stages(&scene, &camera, &image)))?;
    traced
        .iter()
        .map(|t| {
            let ends: Vec<f32> = t
                .segments
                .iter()
                .flat_map(|s| [s.p[0].x, s.p[0].y, s.p[1].x, s.p[1].y])
                .collect();
            let touches: Vec<bool> = t.segments.iter().flat_map(|s| s.touches).collect();
            let ends = rows_array::<f32, 4>(py, &ends)?.reshape([t.segments.len(), 2, 2])?;
            Ok((t.id, ends, rows_array::<bool, 2>(py, &touches)?))
        })
        .collect()
}

/// Traced segments linked into polylines, in reference pixels.
#[pyfunction]
pub fn link<'py>(
    py: Python<'py>,
    scene: SceneDesc<'py>,
    camera: CameraDesc,
    ids: PyReadonlyArray2<'py, u32>,
) -> PyResult<Vec<PolylineOut<'py>>> {
    let (scene, camera, image) = stage_inputs(scene, camera, ids)?;
    let polylines = py.detach(|| guard(|| lines::linked_stages(&scene, &camera, &image)))?;
    polylines_out(py, &polylines)
}

/// The stroke ribbons of the linked polylines, for a ``width`` × ``height`` output.
#[pyfunction]
pub fn strips<'py>(
    py: Python<'py>,
    scene: SceneDesc<'py>,
    camera: CameraDesc,
    ids: PyReadonlyArray2<'py, u32>,
    width: u32,
    height: u32,
) -> PyResult<StripsOut<'py>> {
    let (scene, camera, image) = stage_inputs(scene, camera, ids)?;
    let strips = py.detach(|| {
        guard(|| {
            let output = PixelGrid::output(width, height)?;
            let polylines = lines::linked_stages(&scene, &camera, &image)?;
            Ok(lines::line_strips(&scene, &polylines, image.grid(), output))
        })
    })?;
    let words: &[u32] = bytemuck::cast_slice(&strips.vertices);
    Ok((
        rows_array::<u32, 10>(py, words)?,
        rows_array::<u32, 3>(py, &strips.indices)?,
    ))
}

/// The whole analysis of an id image: polylines in output pixels and the stage timings.
#[pyfunction]
pub fn analyse<'py>(
    py: Python<'py>,
    scene: SceneDesc<'py>,
    camera: CameraDesc,
    ids: PyReadonlyArray2<'py, u32>,
    width: u32,
    height: u32,
) -> PyResult<(Vec<PolylineOut<'py>>, TimingsOut)> {
    let (scene, camera, image) = stage_inputs(scene, camera, ids)?;
    let (art, timings) = py.detach(|| {
        guard(|| {
            let output = PixelGrid::output(width, height)?;
            let edges = lines::scene_important_edges(&scene, &camera)?;
            let mut timings = Timings::default();
            let art = lines::analyse(&scene, &camera, &edges, &image, output, None, &mut timings)?;
            Ok((art, timings))
        })
    })?;
    Ok((polylines_out(py, &art.polylines)?, timings_out(&timings)))
}
