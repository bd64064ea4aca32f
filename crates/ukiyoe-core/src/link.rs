//! Link: joining traced segments of edges that share a mesh vertex into polylines.
//! (Contract written by the lead; the implementation is the analysis owner's.)

use glam::Vec2;

/// A linked stroke path.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// Index of the object in the scene.
    pub object: u32,
    /// Points in pixels (reference pixels out of `link`, output pixels in a Frame).
    pub points: Vec<Vec2>,
    /// Global ids (as in the id image) of the edges it covers, in order.
    pub edges: Vec<u32>,
}
