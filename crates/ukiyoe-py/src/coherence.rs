//! Coherence measures over a sequence of frames' strokes (`ukiyoe bench --coherence`).

use glam::Vec2;
use numpy::{PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use ukiyoe_core::coherence::Coherence;
use ukiyoe_core::link::Polyline;

use crate::arrays::contiguous;

/// One stroke: ((k, 2) float32 points, (m,) uint32 edge ids, (m,) float32 brush coordinates).
type StrokeIn<'py> = (
    PyReadonlyArray2<'py, f32>,
    PyReadonlyArray1<'py, u32>,
    PyReadonlyArray1<'py, f32>,
);

/// (frame pairs, links kept, same chain, ends moved per frame, ends moved share, persisting
/// strokes, reversed strokes, arc-length slide median and p95 in pixels).
type CoherenceOut = (u32, f64, f64, f64, f64, u32, u32, f64, f64);

fn polyline(stroke: StrokeIn<'_>) -> PyResult<Polyline> {
    let (points, edges, arcs) = stroke;
    if points.shape()[1] != 2 {
        return Err(PyValueError::new_err(format!(
            "stroke points must be (k, 2) float32, got {:?}",
            points.shape()
        )));
    }
    let edges = edges.as_slice().map_err(contiguous)?.to_vec();
    let arcs = arcs.as_slice().map_err(contiguous)?.to_vec();
    if arcs.len() != edges.len() {
        return Err(PyValueError::new_err(format!(
            "edge_arc_px must have one value per edge ({}), got {}",
            edges.len(),
            arcs.len()
        )));
    }
    let flat = points.as_slice().map_err(contiguous)?;
    Ok(Polyline {
        points: flat
            .chunks_exact(2)
            .map(|p| Vec2::new(p[0], p[1]))
            .collect(),
        edges,
        edge_arc_px: arcs,
        ..Polyline::default()
    })
}

/// How much each frame's strokes change from the frame before, summed over `frames`.
#[pyfunction]
pub fn coherence(frames: Vec<Vec<StrokeIn<'_>>>, end_tolerance_px: f32) -> PyResult<CoherenceOut> {
    let frames = frames
        .into_iter()
        .map(|f| f.into_iter().map(polyline).collect())
        .collect::<PyResult<Vec<Vec<Polyline>>>>()?;
    let c = Coherence::of_sequence(&frames, end_tolerance_px);
    Ok((
        c.pairs,
        c.links_kept(),
        c.same_chain(),
        c.ends_moved_per_frame(),
        c.ends_moved(),
        c.total.persisting,
        c.total.reversed,
        c.slide_px(0.5),
        c.slide_px(0.95),
    ))
}
