//! Hidden lines (after the trace, for objects that ask for them): the parts of important edges
//! inside the frame that the id image does not show, because a surface in front hides them.
//! The tracer has found where each edge is in the id image; what is left of the edge is its
//! hidden part, made into segments the linker chains as it chains the visible ones.

use glam::Vec2;

use crate::camera::{Camera, ProjectedEdge, Projector};
use crate::lines::{link_traced, ObjectEdges};
use crate::link::{max_skip_px, Polyline};
use crate::scan::{IdImage, VisibleEdges};
use crate::scene::Scene;
use crate::trace::{Segment, TracedEdges};

/// How far (reference pixels) past the centre of its last traced pixel a visible segment is
/// taken to reach: the pixel's half width, so a fully visible edge leaves nothing hidden.
const PIXEL_REACH_PX: f32 = 0.5;

/// A stretch whose pixels hold other edges' ids this often is lost under those lines (two
/// lines a pixel or two apart, or many edges shorter than a pixel), not hidden: a surface in
/// front leaves the id image empty there, but for lines crossing.
const UNDER_OTHER_LINES: f32 = 0.9;

/// The hidden parts of the important edges of every object whose line style asks for hidden
/// lines, given the frame's trace of the visible ones (`traced`, in `grid`, the id image's
/// pixels): per edge, the stretches of its projection inside the image that no visible
/// segment covers. Of an edge partly seen, a stretch shorter than the linker's skip (search
/// width + misses + 1) is left out: where edges meet or cross, the id image holds only one of
/// them, and the others miss a few pixels there without being hidden. So is a stretch whose
/// pixels mostly hold other edges (see [`UNDER_OTHER_LINES`]).
pub fn hidden_segments(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    image: &IdImage,
    traced: &TracedEdges,
) -> (TracedEdges, VisibleEdges) {
    let grid = image.grid();
    let mut hidden = TracedEdges::new();
    let mut ids = Vec::new();
    let mut pieces = Vec::new();
    let mut max_id = 0;
    for e in edges {
        let Some(object) = scene.objects.get(e.object as usize) else {
            continue;
        };
        if !(object.visible && object.lines.enabled && object.lines.hidden.enabled) {
            continue;
        }
        let params = &object.lines.params;
        let shortest = max_skip_px(params.search_width_px, params.max_misses);
        let projector = Projector::new(camera, object.transform, grid);
        let positions = object.mesh.positions();
        for (id, edge) in e.with_ids(&object.mesh) {
            let [a, b] = edge.v.map(|v| positions[v as usize]);
            let Some(projected) = projector.project_edge(a, b) else {
                continue;
            };
            let seen = traced.get(id).map_or(&[][..], |t| t.segments);
            pieces.clear();
            uncovered(&projected, seen, shortest, &mut pieces);
            pieces.retain(|s| !under_other_lines(image, id, s.p));
            if !pieces.is_empty() {
                hidden.insert(id, &projected, &pieces);
                ids.push(id);
                max_id = max_id.max(id);
            }
        }
    }
    (hidden, VisibleEdges::from_ids(&ids, max_id))
}

/// The stretches of `edge` that no segment of `seen` covers, from end 0 to end 1, connected
/// at the edge's exact ends they reach: all of it when nothing of it was seen, else each
/// stretch at least `shortest` pixels long.
fn uncovered(edge: &ProjectedEdge, seen: &[Segment], shortest: f32, out: &mut Vec<Segment>) {
    let [a, b] = edge.p;
    let length = a.distance(b);
    if !length.is_finite() {
        return;
    }
    if seen.is_empty() {
        out.push(Segment {
            p: edge.p,
            touches: edge.exact,
        });
        return;
    }
    let along = |p: Vec2| (p - a).dot(b - a) / (length * length);
    let reach = PIXEL_REACH_PX / length;
    let mut covered: Vec<[f32; 2]> = seen
        .iter()
        .map(|s| {
            let (t0, t1) = (along(s.p[0]), along(s.p[1]));
            [t0.min(t1) - reach, t0.max(t1) + reach]
        })
        .collect();
    covered.sort_by(|x, y| x[0].total_cmp(&y[0]));
    let mut from = 0.0f32;
    let mut push = |t0: f32, t1: f32| {
        if (t1 - t0) * length >= shortest {
            out.push(Segment {
                p: [a.lerp(b, t0), a.lerp(b, t1)],
                touches: [t0 <= 0.0 && edge.exact[0], t1 >= 1.0 && edge.exact[1]],
            });
        }
    };
    for [t0, t1] in covered {
        if t0 > from {
            push(from, t0.min(1.0));
        }
        from = from.max(t1);
        if from >= 1.0 {
            return;
        }
    }
    push(from, 1.0);
}

/// Whether the pixels along `a`–`b` (one a pixel) hold edges other than `id` at least
/// [`UNDER_OTHER_LINES`] of the time.
fn under_other_lines(image: &IdImage, id: u32, [a, b]: [Vec2; 2]) -> bool {
    let steps = a.distance(b).ceil().max(1.0) as u32;
    let others = (0..=steps)
        .filter(|&k| {
            let p = a.lerp(b, k as f32 / steps as f32);
            let found = image.get(p.x.floor() as i32, p.y.floor() as i32);
            found != 0 && found != id
        })
        .count();
    others as f32 >= UNDER_OTHER_LINES * (steps + 1) as f32
}

/// The hidden lines of a frame: [`hidden_segments`] linked by each object's rules, without
/// chain memory, in the id image's pixels, each marked [`Polyline::hidden`].
pub fn hidden_polylines(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    image: &IdImage,
    traced: &TracedEdges,
) -> Vec<Polyline> {
    let (hidden, ids) = hidden_segments(scene, camera, edges, image, traced);
    if ids.is_empty() {
        return Vec::new();
    }
    let mut polylines = link_traced(scene, camera, edges, &hidden, &ids, image.grid(), None);
    for p in &mut polylines {
        p.hidden = true;
    }
    polylines
}

/// Per edge of `p`, the arc length (pixels along its points) where the edge's part begins:
/// hidden lines' brush coordinate, from 0 at their first point each frame.
pub fn arc_at_edges(p: &Polyline) -> Vec<f32> {
    let mut at = Vec::with_capacity(p.points.len());
    let mut total = 0.0;
    for (k, q) in p.points.iter().enumerate() {
        if k > 0 {
            total += q.distance(p.points[k - 1]);
        }
        at.push(total);
    }
    p.edge_spans
        .iter()
        .map(|&[s, _]| at.get(s as usize).copied().unwrap_or(0.0))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edge(x0: f32, x1: f32) -> ProjectedEdge {
        ProjectedEdge {
            p: [Vec2::new(x0, 10.0), Vec2::new(x1, 10.0)],
            exact: [true, true],
        }
    }

    fn seen(x0: f32, x1: f32, touches: [bool; 2]) -> Segment {
        Segment {
            p: [Vec2::new(x0, 10.0), Vec2::new(x1, 10.0)],
            touches,
        }
    }

    /// Each segment's x range, to a thousandth of a pixel, and its connections.
    fn xs(out: &[Segment]) -> Vec<(f32, f32, [bool; 2])> {
        let round = |x: f32| (x * 1000.0).round() / 1000.0;
        out.iter()
            .map(|s| (round(s.p[0].x), round(s.p[1].x), s.touches))
            .collect()
    }

    #[test]
    fn an_edge_not_seen_at_all_is_hidden_end_to_end() {
        let mut out = Vec::new();
        uncovered(&edge(0.0, 40.0), &[], 5.0, &mut out);
        assert_eq!(xs(&out), vec![(0.0, 40.0, [true, true])]);
    }

    #[test]
    fn the_gap_between_visible_parts_is_hidden_and_connected_to_neither_end() {
        let mut out = Vec::new();
        let visible = [
            seen(0.0, 10.5, [true, false]),
            seen(29.5, 40.0, [false, true]),
        ];
        uncovered(&edge(0.0, 40.0), &visible, 5.0, &mut out);
        assert_eq!(xs(&out), vec![(11.0, 29.0, [false, false])]);
        // A visible edge leaves nothing; short gaps (lost under other edges) are not hidden.
        out.clear();
        uncovered(
            &edge(0.0, 40.0),
            &[seen(0.0, 40.0, [true, true])],
            5.0,
            &mut out,
        );
        assert!(out.is_empty());
        uncovered(
            &edge(0.0, 40.0),
            &[
                seen(0.0, 18.5, [true, false]),
                seen(21.5, 40.0, [false, true]),
            ],
            5.0,
            &mut out,
        );
        assert!(out.is_empty());
    }

    #[test]
    fn a_hidden_end_touches_its_vertex_unless_clipped() {
        let mut out = Vec::new();
        let mut clipped = edge(0.0, 40.0);
        clipped.exact = [true, false];
        uncovered(&clipped, &[seen(15.5, 25.5, [false, false])], 5.0, &mut out);
        assert_eq!(
            xs(&out),
            vec![(0.0, 15.0, [true, false]), (26.0, 40.0, [false, false])]
        );
    }
}
