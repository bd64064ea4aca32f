//! Strips (paper §2.1.6): a ribbon of triangles along each polyline, in output pixels,
//! ready for the stroke pass's vertex and index buffers.

use glam::Vec2;

use crate::camera::PixelGrid;
use crate::important::dominant_kind;
use crate::link::Polyline;
use crate::params::{KindWidths, LineParams};

/// One ribbon vertex. Keep in sync with the stroke pass's vertex layout.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct StripVertex {
    /// Output pixels (y down).
    pub position: [f32; 2],
    /// Arc length from the polyline's start, in output pixels (u of the stroke texture).
    pub along_px: f32,
    /// −1 on the left of the direction of travel, +1 on the right (v of the stroke texture).
    pub across: f32,
    /// The polyline's total length in output pixels.
    pub length_px: f32,
    /// The stroke width in output pixels.
    pub width_px: f32,
    /// The brush coordinate here less `along_px` (the polyline's `arc_origin_px` where its
    /// brush is not stretched): the shader adds the two, and interpolating both along the
    /// ribbon keeps a stretched brush exact.
    pub arc_origin_px: f32,
    /// Index of the polyline in the slice given to [`build_strips`].
    pub polyline: u32,
    /// Index of the object in the scene.
    pub object: u32,
    /// The polyline's kind of line ([`dominant_kind`] of its edges; 0 for none), for its
    /// ink and width, with [`HIDDEN_STROKE`] for a hidden line.
    pub kind: u32,
}

/// Ribbons of all polylines: a triangle list, two triangles per polyline segment.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Strips {
    pub vertices: Vec<StripVertex>,
    pub indices: Vec<u32>,
}

/// How one object's ribbons are shaped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripParams {
    /// Ribbon width in output pixels.
    pub width_px: f32,
    /// Factors on the width by the stroke's kind of line.
    pub kind_widths: KindWidths,
    /// Polylines shorter than this (output pixels) are dropped.
    pub min_length_px: f32,
    /// Cap on the mitre scale of corner ribs (at least 1).
    pub scale_limit: f32,
    /// Factor on the width of hidden lines.
    pub hidden_width_scale: f32,
}

impl From<&LineParams> for StripParams {
    fn from(p: &LineParams) -> Self {
        Self {
            width_px: p.stroke_width_px,
            kind_widths: p.kind_widths,
            min_length_px: p.min_length_px,
            scale_limit: p.scale_limit,
            hidden_width_scale: 1.0,
        }
    }
}

/// The flag added to a strip vertex's `kind` for a hidden line, which the stroke pass draws
/// dashed in the hidden ink.
pub const HIDDEN_STROKE: u32 = 8;

/// Per-axis factor from reference to output pixels (the two may differ in aspect).
pub fn resolution_scale(reference: PixelGrid, output: PixelGrid) -> Vec2 {
    Vec2::new(
        output.width as f32 / reference.width.max(1) as f32,
        output.height as f32 / reference.height.max(1) as f32,
    )
}

/// Consecutive points closer than this (output pixels) are merged.
const SAME_POINT_PX: f32 = 1e-3;

/// Builds the ribbons of `polylines` (in `reference` pixels) in `output` pixels, each shaped
/// by `params[polyline.object]` (polylines of objects without params are skipped).
///
/// Points are scaled to the output first (x and y separately), non-finite and repeated points
/// dropped, segments shorter than the stroke width merged into their neighbours (see
/// [`merge_short_segments`]), and polylines shorter than the minimum length (plus their
/// `min_length_offset_px`) dropped. A rib at each vertex is perpendicular to v[i+1] − v[i−1]
/// (the single segment at the ends), half the width on each side, and corner ribs are
/// lengthened by f = |r| / (r · n), with n the mean of the two adjacent segment normals
/// (exactly the mitre when the two segments are equally long), capped by the scale limit. The
/// brush runs along the arc length from the polyline's `arc_origin_px`, stretched by its
/// `arc_stretch`.
pub fn build_strips(
    polylines: &[Polyline],
    reference: PixelGrid,
    output: PixelGrid,
    params: &[StripParams],
) -> Strips {
    let scale = resolution_scale(reference, output);
    let mut strips = Strips::default();
    let mut path = StrokePath::default();
    for (index, polyline) in polylines.iter().enumerate() {
        let Some(p) = params.get(polyline.object as usize) else {
            continue;
        };
        let kind = dominant_kind(&polyline.edge_kinds);
        let hidden = if polyline.hidden {
            p.hidden_width_scale
        } else {
            1.0
        };
        let width = p.width_px * p.kind_widths.of(kind) * hidden;
        let width = if width.is_finite() {
            width.max(0.0)
        } else {
            0.0
        };
        path.build(polyline.points.iter().map(|&q| q * scale), width);
        let (points, along) = (&path.points, &path.along);
        if points.len() < 2 {
            continue;
        }
        let total = along[along.len() - 1];
        let min_length = (p.min_length_px + polyline.min_length_offset_px).max(0.0);
        if !(total.is_finite() && total >= min_length) {
            continue;
        }
        let limit = if p.scale_limit.is_finite() {
            p.scale_limit.max(1.0)
        } else {
            1.0
        };
        let Ok(base) = u32::try_from(strips.vertices.len()) else {
            break;
        };
        let arc_origin_px = if polyline.arc_origin_px.is_finite() {
            polyline.arc_origin_px
        } else {
            0.0
        };
        let stretch = if polyline.arc_stretch.is_finite() {
            polyline.arc_stretch
        } else {
            0.0
        };
        let n = points.len();
        for i in 0..n {
            let factor = polyline
                .width_factors
                .get(path.input_of[i])
                .copied()
                .filter(|f| f.is_finite())
                .unwrap_or(1.0);
            let width = width * factor.max(0.0);
            let (rib, f) = rib(points, i, limit);
            let offset = rib * (0.5 * width * f);
            for (position, across) in [(points[i] + offset, -1.0), (points[i] - offset, 1.0)] {
                strips.vertices.push(StripVertex {
                    position: position.to_array(),
                    along_px: along[i],
                    across,
                    length_px: total,
                    width_px: width,
                    arc_origin_px: arc_origin_px + stretch * along[i],
                    polyline: index as u32,
                    object: polyline.object,
                    kind: u32::from(kind) | if polyline.hidden { HIDDEN_STROKE } else { 0 },
                });
            }
        }
        for i in 0..n as u32 - 1 {
            let (l0, r0, l1, r1) = (
                base + 2 * i,
                base + 2 * i + 1,
                base + 2 * i + 2,
                base + 2 * i + 3,
            );
            strips.indices.extend_from_slice(&[l0, r0, l1, r0, r1, l1]);
        }
    }
    strips
}

/// A polyline as the stroke pass draws it, with buffers kept between polylines.
#[derive(Debug, Default)]
pub struct StrokePath {
    points: Vec<Vec2>,
    /// Arc length at each of `points`.
    along: Vec<f32>,
    /// Arc length at each input point.
    input_arc: Vec<f32>,
    /// The finite, distinct input points, and per input point the one it fell on.
    distinct: Vec<Vec2>,
    distinct_of: Vec<usize>,
    /// Per distinct point: whether it is kept after merging, its arc length and the first
    /// input point on it.
    kept: Vec<bool>,
    distinct_arc: Vec<f32>,
    distinct_input: Vec<usize>,
    /// Per point of `points`: the input point it is.
    input_of: Vec<usize>,
}

impl StrokePath {
    /// The arc length (output pixels) at every point of `points` (output pixels) along the
    /// path the stroke pass draws for a stroke `width_px` wide: points merged away by
    /// [`merge_short_segments`] take the arc length of the kept point before them plus their
    /// distance from it, so every point has the coordinate the brush has there.
    pub fn arc_lengths(&mut self, points: &[Vec2], width_px: f32) -> &[f32] {
        self.build(points.iter().copied(), width_px);
        &self.input_arc
    }

    /// Finite, distinct points of `input`, short segments merged (`min_segment_px`, see
    /// [`merge_short_segments`]), with their arc lengths.
    fn build(&mut self, input: impl Iterator<Item = Vec2>, min_segment_px: f32) {
        self.distinct.clear();
        self.distinct_of.clear();
        self.distinct_input.clear();
        for (j, q) in input.enumerate() {
            if q.is_finite()
                && self
                    .distinct
                    .last()
                    .is_none_or(|l| l.distance_squared(q) > SAME_POINT_PX * SAME_POINT_PX)
            {
                self.distinct.push(q);
                self.distinct_input.push(j);
            }
            self.distinct_of.push(self.distinct.len().saturating_sub(1));
        }
        merge_short_segments(&self.distinct, min_segment_px, &mut self.kept);
        self.points.clear();
        self.along.clear();
        self.input_of.clear();
        self.distinct_arc.clear();
        // Arc length at every distinct point, merged ones placed after their kept point.
        let all = &self.distinct;
        let mut total = 0.0f32;
        let mut last_kept: Option<usize> = None;
        for (i, &q) in all.iter().enumerate() {
            if self.kept[i] {
                if let Some(k) = last_kept {
                    total += all[k].distance(q);
                }
                last_kept = Some(i);
                self.points.push(q);
                self.input_of.push(self.distinct_input[i]);
                self.along.push(total);
                self.distinct_arc.push(total);
            } else {
                let from = last_kept.map_or(0.0, |k| all[k].distance(q));
                self.distinct_arc.push(total + from);
            }
        }
        // A merged point lies before the next kept one along the path.
        let mut next_kept = total;
        for i in (0..all.len()).rev() {
            if self.kept[i] {
                next_kept = self.distinct_arc[i];
            } else {
                self.distinct_arc[i] = self.distinct_arc[i].min(next_kept);
            }
        }
        let arcs = &self.distinct_arc;
        let first = arcs.first().copied().unwrap_or(0.0);
        self.input_arc.clear();
        self.input_arc.extend(
            self.distinct_of
                .iter()
                .map(|&d| arcs.get(d).copied().unwrap_or(first)),
        );
    }
}

/// Marks in `kept` the points of `points` that stay: inner vertices closer than
/// `min_segment_px` to the previous kept vertex go, and so do inner vertices before the last
/// point closer than that to it; both end points always stay.
///
/// A segment shorter than the stroke is wide has no direction the ribbon can show, only
/// jitter (a pixel centre beside the true line, a short join across a lost edge): its ribs
/// turn with it and, lengthened by the mitre at a sharp turn, fold over their neighbours into
/// a small wedge, most visibly at a stroke's end, where the end rib takes the tiny segment's
/// direction alone. Merging it moves the path by less than one stroke width.
fn merge_short_segments(points: &[Vec2], min_segment_px: f32, kept: &mut Vec<bool>) {
    let n = points.len();
    kept.clear();
    kept.resize(n, true);
    // A NaN or non-positive width merges nothing.
    if n <= 2 || min_segment_px.is_nan() || min_segment_px <= 0.0 {
        return;
    }
    let min_sq = min_segment_px * min_segment_px;
    let last = points[n - 1];
    let mut previous = 0;
    for i in 1..n - 1 {
        if points[i].distance_squared(points[previous]) >= min_sq {
            previous = i;
        } else {
            kept[i] = false;
        }
    }
    // The end stays; kept inner vertices too close to it go, so the last segment is long too.
    let mut i = n - 2;
    while i > 0 {
        if kept[i] {
            if points[i].distance_squared(last) >= min_sq {
                break;
            }
            kept[i] = false;
        }
        i -= 1;
    }
}

/// The unit rib direction at vertex `i` (pointing left of travel) and its mitre scale.
fn rib(points: &[Vec2], i: usize, limit: f32) -> (Vec2, f32) {
    let n = points.len();
    let left = |d: Vec2| Vec2::new(d.y, -d.x).normalize_or_zero();
    if i == 0 {
        return (left(points[1] - points[0]), 1.0);
    }
    if i == n - 1 {
        return (left(points[n - 1] - points[n - 2]), 1.0);
    }
    let (incoming, outgoing) = (points[i] - points[i - 1], points[i + 1] - points[i]);
    let across = points[i + 1] - points[i - 1];
    // A hairpin (back where it came from) has no neighbour direction: use the way in.
    let r = if across.length() > SAME_POINT_PX {
        left(across)
    } else {
        left(incoming)
    };
    let normal = (left(incoming) + left(outgoing)) * 0.5;
    let cos = r.dot(normal);
    let f = if cos > 1.0 / limit { 1.0 / cos } else { limit };
    (r, f.min(limit))
}

#[cfg(test)]
mod tests {
    use super::*;

    const GRID: PixelGrid = PixelGrid {
        width: 100,
        height: 100,
    };

    fn polyline(object: u32, points: &[(f32, f32)]) -> Polyline {
        Polyline {
            object,
            points: points.iter().map(|&(x, y)| Vec2::new(x, y)).collect(),
            ..Polyline::default()
        }
    }

    fn params(width_px: f32, min_length_px: f32, scale_limit: f32) -> StripParams {
        StripParams {
            width_px,
            kind_widths: KindWidths::default(),
            min_length_px,
            scale_limit,
            hidden_width_scale: 1.0,
        }
    }

    /// The rib at vertex `i` of the single polyline in `strips`: left − right.
    fn rib_at(strips: &Strips, i: usize) -> Vec2 {
        let l = Vec2::from(strips.vertices[2 * i].position);
        let r = Vec2::from(strips.vertices[2 * i + 1].position);
        l - r
    }

    #[test]
    fn vertex_layout_is_tight_and_pod() {
        assert_eq!(std::mem::size_of::<StripVertex>(), 40);
        let strips = build_strips(
            &[polyline(0, &[(0., 0.), (10., 0.)])],
            GRID,
            GRID,
            &[params(2., 0., 3.)],
        );
        let bytes: &[u8] = bytemuck::cast_slice(&strips.vertices);
        assert_eq!(bytes.len(), 4 * 40);
    }

    #[test]
    fn a_stretched_brush_runs_faster_along_the_ribbon() {
        let mut p = polyline(0, &[(0., 0.), (10., 0.), (30., 0.)]);
        (p.arc_origin_px, p.arc_stretch) = (5.0, 0.1);
        let strips = build_strips(&[p], GRID, GRID, &[params(2., 0., 3.)]);
        // What the stroke shader takes as the brush coordinate: origin + along.
        let brush: Vec<f32> = strips
            .vertices
            .iter()
            .map(|v| v.arc_origin_px + v.along_px)
            .collect();
        assert_eq!(brush, vec![5.0, 5.0, 16.0, 16.0, 38.0, 38.0]);
    }

    #[test]
    fn ribs_are_perpendicular_to_the_neighbour_direction() {
        let points = [(10., 10.), (30., 14.), (45., 40.), (47., 80.)];
        let strips = build_strips(&[polyline(0, &points)], GRID, GRID, &[params(4., 0., 100.)]);
        let v: Vec<Vec2> = points.iter().map(|&(x, y)| Vec2::new(x, y)).collect();
        assert_eq!(strips.vertices.len(), 8);
        // Ends: perpendicular to their one segment, exactly the width long.
        for (i, d) in [(0, v[1] - v[0]), (3, v[3] - v[2])] {
            let r = rib_at(&strips, i);
            assert!(r.dot(d).abs() < 1e-3, "end {i}: {r} · {d}");
            assert!((r.length() - 4.0).abs() < 1e-4);
        }
        // Inside: perpendicular to v[i+1] − v[i−1], centred on the vertex.
        for i in 1..3 {
            let r = rib_at(&strips, i);
            assert!(r.dot(v[i + 1] - v[i - 1]).abs() < 1e-3, "vertex {i}");
            let mid = (Vec2::from(strips.vertices[2 * i].position)
                + Vec2::from(strips.vertices[2 * i + 1].position))
                * 0.5;
            assert!(mid.distance(v[i]) < 1e-4);
        }
        // Left of travel: moving +x on a y-down image, left is −y.
        assert!(strips.vertices[0].position[1] < strips.vertices[1].position[1]);
        assert_eq!(
            (strips.vertices[0].across, strips.vertices[1].across),
            (-1.0, 1.0)
        );
    }

    #[test]
    fn a_right_angle_corner_scales_by_sqrt_2_up_to_the_limit() {
        let corner = [polyline(0, &[(10., 10.), (30., 10.), (30., 30.)])];
        let strips = build_strips(&corner, GRID, GRID, &[params(2., 0., 3.)]);
        assert!((rib_at(&strips, 1).length() - 2.0 * 2f32.sqrt()).abs() < 1e-4);
        let capped = build_strips(&corner, GRID, GRID, &[params(2., 0., 1.2)]);
        assert!((rib_at(&capped, 1).length() - 2.4).abs() < 1e-4);
        // A straight run is not scaled.
        let straight = [polyline(0, &[(10., 10.), (20., 10.), (30., 10.)])];
        let strips = build_strips(&straight, GRID, GRID, &[params(2., 0., 3.)]);
        assert!((rib_at(&strips, 1).length() - 2.0).abs() < 1e-5);
        // A hairpin is capped, and finite.
        let hairpin = [polyline(0, &[(10., 10.), (30., 10.), (10., 10.)])];
        let strips = build_strips(&hairpin, GRID, GRID, &[params(2., 0., 3.)]);
        assert!((rib_at(&strips, 1).length() - 6.0).abs() < 1e-4);
    }

    #[test]
    fn short_polylines_are_dropped_and_indices_kept() {
        let lines = [
            polyline(0, &[(10., 10.), (13., 10.)]),
            polyline(0, &[(10., 20.), (15., 20.), (15., 21.)]),
            polyline(0, &[(50., 50.)]),
        ];
        let strips = build_strips(&lines, GRID, GRID, &[params(0.5, 4., 3.)]);
        assert_eq!(strips.vertices.len(), 6);
        assert!(strips.vertices.iter().all(|v| v.polyline == 1));
        assert_eq!(strips.indices, vec![0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4]);
        let last = strips.vertices.last().unwrap();
        assert_eq!((last.along_px, last.length_px), (6.0, 6.0));
        // With no minimum the first is kept too; a single point never makes a strip.
        let all = build_strips(&lines, GRID, GRID, &[params(0.5, 0., 3.)]);
        assert_eq!(all.vertices.len(), 10);
    }

    /// Whether every rib points left of both segments it bounds, i.e. no quad of the ribbon
    /// is folded over.
    fn unfolded(strips: &Strips) -> bool {
        let centres: Vec<Vec2> = (0..strips.vertices.len() / 2)
            .map(|i| {
                (Vec2::from(strips.vertices[2 * i].position)
                    + Vec2::from(strips.vertices[2 * i + 1].position))
                    * 0.5
            })
            .collect();
        (0..centres.len() - 1).all(|i| {
            let d = centres[i + 1] - centres[i];
            let left = Vec2::new(d.y, -d.x);
            rib_at(strips, i).dot(left) > 0.0 && rib_at(strips, i + 1).dot(left) > 0.0
        })
    }

    #[test]
    fn a_short_sharply_turning_end_segment_leaves_no_wedge() {
        // A long run east, then a last segment of 1.4 px (less than the 4 px width) turning
        // 45°: its inner vertex goes, the true end stays, and the end rib is square to the run.
        let end = (41., 11.);
        let line = [polyline(0, &[(10., 10.), (40., 10.), end])];
        let strips = build_strips(&line, GRID, GRID, &[params(4., 0., 3.)]);
        assert_eq!(strips.vertices.len(), 4, "{strips:?}");
        let run = Vec2::new(31., 1.);
        for i in 0..2 {
            let r = rib_at(&strips, i);
            assert!((r.length() - 4.0).abs() < 1e-4, "rib {i}: {r}");
            assert!(r.dot(run).abs() < 1e-3, "rib {i}: {r}");
        }
        let last = &strips.vertices[2..];
        let centre = (Vec2::from(last[0].position) + Vec2::from(last[1].position)) * 0.5;
        assert!(centre.distance(Vec2::new(end.0, end.1)) < 1e-4);
        assert!((last[0].length_px - run.length()).abs() < 1e-3);
        // The same at the start.
        let reversed = [polyline(0, &[end, (40., 10.), (10., 10.)])];
        let strips = build_strips(&reversed, GRID, GRID, &[params(4., 0., 3.)]);
        assert_eq!(strips.vertices.len(), 4, "{strips:?}");
        // A thinner stroke keeps the segment: it is longer than the stroke is wide.
        let thin = build_strips(&line, GRID, GRID, &[params(1., 0., 3.)]);
        assert_eq!(thin.vertices.len(), 6);
    }

    #[test]
    fn a_short_zigzag_inside_a_stroke_is_not_folded_over() {
        // A 2.1 px step back between two long runs (as a short join across a lost edge makes
        // it, seen on the teapot lid), under a 3 px stroke.
        let points = [
            (22.72, 13.09),
            (24.51, 21.8),
            (23.19, 20.13),
            (30.2, 28.81),
            (42.63, 37.23),
        ];
        let line = [polyline(0, &points)];
        let strips = build_strips(&line, GRID, GRID, &[params(3., 0., 3.)]);
        assert!(unfolded(&strips), "{strips:?}");
        assert_eq!(strips.vertices.len(), 8);
        let first =
            Vec2::from(strips.vertices[0].position) + Vec2::from(strips.vertices[1].position);
        assert!((first * 0.5).distance(Vec2::new(22.72, 13.09)) < 1e-4);
        // Every vertex kept is a stroke width from the one before.
        let centres: Vec<Vec2> = strips
            .vertices
            .chunks(2)
            .map(|c| (Vec2::from(c[0].position) + Vec2::from(c[1].position)) * 0.5)
            .collect();
        assert!(centres.windows(2).all(|w| w[0].distance(w[1]) >= 3.0));
    }

    #[test]
    fn coordinates_scale_from_reference_to_output_per_axis() {
        let reference = PixelGrid {
            width: 640,
            height: 360,
        };
        let output = PixelGrid {
            width: 1280,
            height: 1080,
        };
        assert_eq!(resolution_scale(reference, output), Vec2::new(2.0, 3.0));
        let line = [polyline(0, &[(10., 10.), (20., 10.), (20., 20.)])];
        let strips = build_strips(&line, reference, output, &[params(0., 25.0, 3.)]);
        let centres: Vec<[f32; 2]> = strips
            .vertices
            .iter()
            .step_by(2)
            .map(|v| v.position)
            .collect();
        assert_eq!(centres, vec![[20., 30.], [40., 30.], [40., 60.]]);
        assert_eq!(strips.vertices.last().unwrap().length_px, 50.0);
        // 50 output pixels long although only 20 reference pixels: kept at min 25, not at 60.
        assert!(
            build_strips(&line, reference, output, &[params(0., 60.0, 3.)])
                .vertices
                .is_empty()
        );
    }

    #[test]
    fn repeated_and_non_finite_points_are_dropped() {
        let clean = build_strips(
            &[polyline(0, &[(10., 10.), (20., 10.), (20., 20.)])],
            GRID,
            GRID,
            &[params(2., 0., 3.)],
        );
        let messy = polyline(
            0,
            &[
                (10., 10.),
                (10., 10.),
                (f32::NAN, 3.),
                (20., 10.),
                (20., 10.0001),
                (f32::INFINITY, 1.),
                (20., 20.),
            ],
        );
        let strips = build_strips(&[messy], GRID, GRID, &[params(2., 0., 3.)]);
        assert_eq!(strips.vertices.len(), clean.vertices.len());
        for (a, b) in strips.vertices.iter().zip(&clean.vertices) {
            assert!(Vec2::from(a.position).distance(Vec2::from(b.position)) < 1e-2);
        }
        assert!(strips
            .vertices
            .iter()
            .all(|v| v.position.iter().all(|c| c.is_finite())));
    }

    #[test]
    fn params_are_per_object() {
        let lines = [
            polyline(0, &[(0., 0.), (10., 0.)]),
            polyline(1, &[(0., 5.), (10., 5.)]),
            polyline(7, &[(0., 9.), (10., 9.)]),
        ];
        let strips = build_strips(
            &lines,
            GRID,
            GRID,
            &[params(2., 0., 3.), params(6., 0., 3.)],
        );
        let widths: Vec<(u32, f32)> = strips
            .vertices
            .iter()
            .step_by(2)
            .map(|v| (v.object, v.width_px))
            .collect();
        assert_eq!(widths, vec![(0, 2.0), (0, 2.0), (1, 6.0), (1, 6.0)]);
        assert!((rib_at(&strips, 2).length() - 6.0).abs() < 1e-5);
    }

    #[test]
    fn a_stroke_is_as_wide_as_its_kind_asks_and_carries_its_kind() {
        use crate::important::kind;

        let grid = PixelGrid {
            width: 64,
            height: 64,
        };
        let mut line = polyline(0, &[(4.0, 4.0), (40.0, 4.0)]);
        line.edges = vec![1, 2];
        let widths = KindWidths {
            silhouette: 2.0,
            boundary: 1.0,
            crease: 0.5,
        };
        let p = StripParams {
            kind_widths: widths,
            ..params(3.0, 0.0, 3.0)
        };
        for (flags, width, dominant) in [
            (vec![kind::SILHOUETTE, kind::CREASE], 6.0, kind::SILHOUETTE),
            (vec![kind::CREASE, kind::CREASE], 1.5, kind::CREASE),
            (vec![], 3.0, 0),
        ] {
            line.edge_kinds = flags;
            let strips = build_strips(std::slice::from_ref(&line), grid, grid, &[p]);
            assert!(strips
                .vertices
                .iter()
                .all(|v| v.width_px == width && v.kind == u32::from(dominant)));
        }
    }

    #[test]
    fn a_stroke_is_as_wide_at_each_point_as_its_depth_factor_asks() {
        let grid = PixelGrid {
            width: 64,
            height: 64,
        };
        let mut line = polyline(0, &[(4.0, 4.0), (24.0, 4.0), (44.0, 4.0)]);
        line.width_factors = vec![2.0, 1.0, 0.5];
        let strips = build_strips(
            std::slice::from_ref(&line),
            grid,
            grid,
            &[params(3.0, 0.0, 3.0)],
        );
        let widths: Vec<f32> = strips
            .vertices
            .iter()
            .step_by(2)
            .map(|v| v.width_px)
            .collect();
        assert_eq!(widths, vec![6.0, 3.0, 1.5]);
        assert_eq!(rib_at(&strips, 0).length(), 6.0);
        assert_eq!(rib_at(&strips, 2).length(), 1.5);
    }
}
