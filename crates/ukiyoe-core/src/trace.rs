//! Trace (paper §2.1.4, segment identification): walk a projected edge through the id image
//! with Bresenham's algorithm and collect the runs of pixels that carry its id.

use glam::Vec2;

use crate::camera::ProjectedEdge;
use crate::params::LineParams;
use crate::scan::IdImage;

/// Leniency of the tracer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TraceParams {
    /// Pixels also checked on each side of the traced pixel, across the dominant axis.
    pub search_width_px: u32,
    /// A gap of up to this many successive missing steps is bridged; one more ends a segment.
    pub max_misses: u32,
}

impl From<&LineParams> for TraceParams {
    fn from(p: &LineParams) -> Self {
        Self {
            search_width_px: p.search_width_px,
            max_misses: p.max_misses,
        }
    }
}

/// A visible piece of an edge, in reference pixels, oriented from the edge's end 0 to end 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// End points: the exact projected edge end where the segment reaches it, else the
    /// centre of the first or last traced pixel that carried the id.
    pub p: [Vec2; 2],
    /// Whether the segment is connected to edge end `i` (and so may be linked there). Only
    /// exact ends (true projections of mesh vertices, not clip points) connect.
    pub touches: [bool; 2],
}

/// The segments of `edge` (carrying `id` in `image`), ordered from end 0 to end 1.
pub fn trace(image: &IdImage, id: u32, edge: &ProjectedEdge, params: TraceParams) -> Vec<Segment> {
    let mut out = Vec::new();
    trace_into(image, id, edge, params, &mut out);
    out
}

/// [`trace`], appending to `out` so callers can reuse one buffer for many edges.
pub fn trace_into(
    image: &IdImage,
    id: u32,
    edge: &ProjectedEdge,
    params: TraceParams,
    out: &mut Vec<Segment>,
) {
    trace_joined_into(image, id, edge, params, [&[], &[]], out);
}

/// [`trace_into`], where near each exact end the pixels of `end_ids[i]` (the edges meeting
/// this one at end `i`) count as the edge's own for keeping a segment connected.
///
/// Rules (paper §2.1.4), with n = `max_misses`:
/// - the walk goes from the pixel of `p[0]` to the pixel of `p[1]`; at each step the pixel
///   and `search_width_px` pixels on each side across the dominant axis are checked;
/// - a segment ends after n + 1 successive misses, so a gap of n steps is bridged;
/// - a segment whose first hit has at most n misses before it is at the start, one still
///   open at the last step (at most n trailing misses) is at the end; such ends take the exact
///   projected point and are connected when that point is exact;
/// - segments covering a single pixel are dropped, unless they reach both ends (the whole
///   line, up to the allowed misses), which gives `p[0]`→`p[1]`, as does a one-pixel line.
///
/// Where edges meet, the id image holds only one of them, so the last pixels of the others
/// are lost under it and their segments miss the shared vertex by a pixel or two, now and
/// then: strokes there would break and join from frame to frame. So near an exact end (within
/// the search width plus n plus one steps), a pixel of one of `end_ids[i]` is no miss: it
/// extends a segment and bridges to the end, but does not start one or move its traced end.
///
/// Other ends are the centres of the pixels on the Bresenham line, not of the neighbour the
/// search found, so segments stay on the edge's own line.
pub fn trace_joined_into(
    image: &IdImage,
    id: u32,
    edge: &ProjectedEdge,
    params: TraceParams,
    end_ids: [&[u32]; 2],
    out: &mut Vec<Segment>,
) {
    let Some(edge) = clip_to_image(edge, image) else {
        return;
    };
    let [x0, y0] = pixel_of(edge.p[0]);
    let [x1, y1] = pixel_of(edge.p[1]);
    let (dx, dy) = ((x1 - x0).abs(), (y1 - y0).abs());
    let (sx, sy) = ((x1 - x0).signum(), (y1 - y0).signum());
    let x_major = dx >= dy;
    let width = params.search_width_px.min(i32::MAX as u32) as i32;
    let allowed = params.max_misses;
    let hit = |x: i32, y: i32| probe(image, id, x, y, width, x_major);

    if dx == 0 && dy == 0 {
        if hit(x0, y0) {
            out.push(Segment {
                p: edge.p,
                touches: edge.exact,
            });
        }
        return;
    }

    let (major, minor) = if x_major { (dx, dy) } else { (dy, dx) };
    let near_end = params
        .search_width_px
        .saturating_add(allowed)
        .saturating_add(1);
    let joined = |x: i32, y: i32, step: u32| {
        let ends = [
            edge.exact[0] && step <= near_end,
            edge.exact[1] && (major as u32).saturating_sub(step) <= near_end,
        ];
        (0..2).any(|i| {
            ends[i]
                && end_ids[i]
                    .iter()
                    .any(|&other| probe(image, other, x, y, width, x_major))
        })
    };
    let mut err = 2 * minor - major;
    let (mut x, mut y) = (x0, y0);
    // The open segment: its first and last hit as (step, x, y), and misses since the last.
    let mut first: Option<(u32, i32, i32)> = None;
    let mut last = (0u32, x0, y0);
    let mut misses = 0u32;
    // Misses before the first hit of the walk; u32::MAX once a segment has closed.
    let mut lead = 0u32;
    let emit = |first: (u32, i32, i32),
                last: (u32, i32, i32),
                at_start: bool,
                at_end: bool,
                out: &mut Vec<_>| {
        if first.0 == last.0 && !(at_start && at_end) {
            return;
        }
        let p0 = if at_start {
            edge.p[0]
        } else {
            centre(first.1, first.2)
        };
        let p1 = if at_end {
            edge.p[1]
        } else {
            centre(last.1, last.2)
        };
        out.push(Segment {
            p: [p0, p1],
            touches: [at_start && edge.exact[0], at_end && edge.exact[1]],
        });
    };

    let mut open_at_start = false;
    for step in 0..=major as u32 {
        if hit(x, y) {
            if first.is_none() {
                first = Some((step, x, y));
                open_at_start = lead <= allowed;
            }
            last = (step, x, y);
            misses = 0;
        } else if joined(x, y, step) {
            misses = 0;
        } else if let Some(open) = first {
            misses += 1;
            if misses > allowed {
                emit(open, last, open_at_start, false, out);
                first = None;
                lead = u32::MAX;
            }
        } else {
            lead = lead.saturating_add(1);
        }
        if err > 0 {
            if x_major {
                y += sy;
            } else {
                x += sx;
            }
            err -= 2 * major;
        }
        err += 2 * minor;
        if x_major {
            x += sx;
        } else {
            y += sy;
        }
    }
    if let Some(open) = first {
        emit(open, last, open_at_start, true, out);
    }
}

/// Whether pixel `(x, y)` or one of the `width` pixels on each side across the dominant axis
/// holds `id`.
#[inline]
fn probe(image: &IdImage, id: u32, x: i32, y: i32, width: i32, x_major: bool) -> bool {
    if image.get(x, y) == id {
        return true;
    }
    (1..=width).any(|o| {
        if x_major {
            image.get(x, y.saturating_sub(o)) == id || image.get(x, y.saturating_add(o)) == id
        } else {
            image.get(x.saturating_sub(o), y) == id || image.get(x.saturating_add(o), y) == id
        }
    })
}

/// The pixel holding a continuous coordinate (float → int `as` saturates).
#[inline]
fn pixel_of(p: Vec2) -> [i32; 2] {
    [p.x.floor() as i32, p.y.floor() as i32]
}

#[inline]
fn centre(x: i32, y: i32) -> Vec2 {
    Vec2::new(x as f32 + 0.5, y as f32 + 0.5)
}

/// Clips an edge to the image rectangle (as `Projector::project_edge` does), so hand-made
/// input cannot make the walk longer than the image or put points outside it. A clipped end
/// is no longer exact. `None` when nothing of it is inside or a point is not finite.
fn clip_to_image(edge: &ProjectedEdge, image: &IdImage) -> Option<ProjectedEdge> {
    let [a, b] = edge.p;
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    let (w, h) = (image.width as f32, image.height as f32);
    let d = b - a;
    let (mut s0, mut s1) = (0.0f32, 1.0f32);
    for (da, db) in [
        (a.x, b.x),
        (w - a.x, w - b.x),
        (a.y, b.y),
        (h - a.y, h - b.y),
    ] {
        if da < 0.0 && db < 0.0 {
            return None;
        }
        if da < 0.0 {
            s0 = s0.max(da / (da - db));
        } else if db < 0.0 {
            s1 = s1.min(da / (da - db));
        }
    }
    if s0 > s1 {
        return None;
    }
    let inside = |p: Vec2| p.clamp(Vec2::ZERO, Vec2::new(w, h) - Vec2::splat(1e-3));
    let at = |s: f32| {
        if s == 0.0 {
            a
        } else if s == 1.0 {
            b
        } else {
            a + d * s
        }
    };
    Some(ProjectedEdge {
        p: [inside(at(s0)), inside(at(s1))],
        exact: [edge.exact[0] && s0 == 0.0, edge.exact[1] && s1 == 1.0],
    })
}

const NOT_TRACED: u32 = u32::MAX;

/// The traced visible edges of a frame, keyed by global edge id, in one flat buffer (no
/// allocation per edge). The linker reads these and never traces again.
#[derive(Debug, Clone, Default)]
pub struct TracedEdges {
    /// Global id → index into `ids`, [`NOT_TRACED`] where absent.
    slots: Vec<u32>,
    ids: Vec<u32>,
    edges: Vec<ProjectedEdge>,
    ranges: Vec<[u32; 2]>,
    segments: Vec<Segment>,
}

/// One traced edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TracedEdge<'a> {
    /// Global edge id.
    pub id: u32,
    /// The projected edge that was walked.
    pub edge: ProjectedEdge,
    /// Its segments, from end 0 to end 1 (possibly none).
    pub segments: &'a [Segment],
}

impl TracedEdges {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Traces edge `id` along `edge` and records it. An id already recorded keeps its first
    /// trace.
    pub fn trace(&mut self, image: &IdImage, id: u32, edge: &ProjectedEdge, params: TraceParams) {
        self.trace_joined(image, id, edge, params, [&[], &[]]);
    }

    /// [`TracedEdges::trace`] with the ids of the edges meeting it at each end (see
    /// [`trace_joined_into`]).
    pub fn trace_joined(
        &mut self,
        image: &IdImage,
        id: u32,
        edge: &ProjectedEdge,
        params: TraceParams,
        end_ids: [&[u32]; 2],
    ) {
        if self.get(id).is_some() {
            return;
        }
        let start = self.segments.len() as u32;
        trace_joined_into(image, id, edge, params, end_ids, &mut self.segments);
        self.record(id, edge, start);
    }

    /// Records `segments` (ordered from end 0 to end 1) as the trace of edge `id` along
    /// `edge`, as if traced; an id already recorded keeps its first trace.
    pub fn insert(&mut self, id: u32, edge: &ProjectedEdge, segments: &[Segment]) {
        if self.get(id).is_some() {
            return;
        }
        let start = self.segments.len() as u32;
        self.segments.extend_from_slice(segments);
        self.record(id, edge, start);
    }

    fn record(&mut self, id: u32, edge: &ProjectedEdge, start: u32) {
        let end = self.segments.len() as u32;
        let slot = id as usize;
        if slot >= self.slots.len() {
            self.slots.resize(slot + 1, NOT_TRACED);
        }
        self.slots[slot] = self.ids.len() as u32;
        self.ids.push(id);
        self.edges.push(*edge);
        self.ranges.push([start, end]);
    }

    /// The trace of edge `id`, if it was traced.
    #[inline]
    pub fn get(&self, id: u32) -> Option<TracedEdge<'_>> {
        let slot = *self.slots.get(id as usize)?;
        (slot != NOT_TRACED).then(|| self.at(slot as usize))
    }

    fn at(&self, i: usize) -> TracedEdge<'_> {
        let [start, end] = self.ranges[i];
        TracedEdge {
            id: self.ids[i],
            edge: self.edges[i],
            segments: &self.segments[start as usize..end as usize],
        }
    }

    /// The traced ids in the order they were traced.
    pub fn ids(&self) -> &[u32] {
        &self.ids
    }

    /// Every traced edge, in the order traced.
    pub fn iter(&self) -> impl Iterator<Item = TracedEdge<'_>> + '_ {
        (0..self.ids.len()).map(|i| self.at(i))
    }

    /// How many edges were traced.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// True when nothing was traced.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// Segments over all traced edges.
    pub fn segment_count(&self) -> usize {
        self.segments.len()
    }
}

/// Helpers for tests of this and later stages.
#[cfg(test)]
pub(crate) mod testing {
    use glam::Vec2;

    /// Draws `a`–`b` into a row-major `width`-wide id buffer with `id`, one pixel per step
    /// along the dominant axis (pixels outside the buffer are skipped).
    pub fn paint_line(ids: &mut [u32], width: u32, a: Vec2, b: Vec2, id: u32) {
        let height = ids.len() as u32 / width;
        let steps = (b - a).abs().max_element().ceil().max(1.0) as u32;
        for s in 0..=steps {
            let q = a + (b - a) * (s as f32 / steps as f32);
            let (x, y) = (q.x.floor(), q.y.floor());
            if x >= 0.0 && y >= 0.0 && (x as u32) < width && (y as u32) < height {
                ids[(y as u32 * width + x as u32) as usize] = id;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ID: u32 = 7;

    /// A `w`×`h` image with `id` at the listed pixels.
    fn painted(w: u32, h: u32, pixels: impl IntoIterator<Item = (u32, u32)>, id: u32) -> IdImage {
        let mut ids = vec![0; (w * h) as usize];
        for (x, y) in pixels {
            ids[(y * w + x) as usize] = id;
        }
        IdImage::new(w, h, ids).unwrap()
    }

    /// Row `y` painted with ID at the x in `xs`.
    fn row(w: u32, y: u32, xs: impl IntoIterator<Item = u32>) -> IdImage {
        painted(w, 8, xs.into_iter().map(|x| (x, y)), ID)
    }

    fn exact(a: (f32, f32), b: (f32, f32)) -> ProjectedEdge {
        ProjectedEdge {
            p: [Vec2::new(a.0, a.1), Vec2::new(b.0, b.1)],
            exact: [true, true],
        }
    }

    fn params(search_width_px: u32, max_misses: u32) -> TraceParams {
        TraceParams {
            search_width_px,
            max_misses,
        }
    }

    /// The edge along row 3 from x = 0.5 to 15.5.
    fn row_edge() -> ProjectedEdge {
        exact((0.3, 3.5), (15.7, 3.5))
    }

    #[test]
    fn fully_visible_edge_is_one_segment_with_exact_ends() {
        let edge = row_edge();
        let segs = trace(&row(16, 3, 0..16), ID, &edge, params(0, 0));
        assert_eq!(
            segs,
            vec![Segment {
                p: edge.p,
                touches: [true, true]
            }]
        );
    }

    #[test]
    fn search_width_finds_a_line_one_pixel_off() {
        let image = row(16, 4, 0..16);
        let edge = row_edge();
        assert!(trace(&image, ID, &edge, params(0, 2)).is_empty());
        let segs = trace(&image, ID, &edge, params(1, 2));
        assert_eq!(segs.len(), 1);
        assert_eq!(segs[0].touches, [true, true]);
        // Two pixels off needs a width of 2.
        let far = row(16, 5, 0..16);
        assert!(trace(&far, ID, &edge, params(1, 2)).is_empty());
        assert_eq!(trace(&far, ID, &edge, params(2, 2)).len(), 1);
    }

    #[test]
    fn search_is_across_the_dominant_axis() {
        // A vertical edge searches sideways (x), so a column one pixel right is found…
        let column = painted(8, 16, (0..16).map(|y| (4, y)), ID);
        let vertical = exact((3.5, 0.5), (3.5, 15.5));
        assert_eq!(trace(&column, ID, &vertical, params(1, 0)).len(), 1);
        assert!(trace(&column, ID, &vertical, params(0, 0)).is_empty());
        // …while pixels beyond the end, along the dominant axis, are not searched.
        let beyond = row(16, 3, 6..8);
        let short = exact((0.3, 3.5), (5.7, 3.5));
        assert!(trace(&beyond, ID, &short, params(2, 0)).is_empty());
    }

    #[test]
    fn n_misses_bridge_a_gap_of_n_and_not_n_plus_1() {
        let edge = row_edge();
        for n in 0..4u32 {
            // A gap of n pixels at x = 6 .. 6 + n.
            let gap_n = row(16, 3, (0..16).filter(|&x| !(6..6 + n).contains(&x)));
            let segs = trace(&gap_n, ID, &edge, params(0, n));
            assert_eq!(segs.len(), 1, "n = {n}, gap {n}");
            assert_eq!(segs[0].touches, [true, true]);
            // A gap of n + 1 splits the edge: end 0 → pixel 5, pixel 7 + n → end 1.
            let gap_n1 = row(16, 3, (0..16).filter(|&x| !(6..7 + n).contains(&x)));
            let segs = trace(&gap_n1, ID, &edge, params(0, n));
            assert_eq!(segs.len(), 2, "n = {n}, gap {}", n + 1);
            assert_eq!(segs[0].p, [edge.p[0], Vec2::new(5.5, 3.5)]);
            assert_eq!(segs[0].touches, [true, false]);
            assert_eq!(segs[1].p, [Vec2::new(7.5 + n as f32, 3.5), edge.p[1]]);
            assert_eq!(segs[1].touches, [false, true]);
        }
    }

    #[test]
    fn ends_connect_within_n_misses_at_both_ends() {
        let edge = row_edge();
        // Two missing pixels at each end, n = 2: connected, with the exact end points.
        let image = row(16, 3, 2..14);
        let segs = trace(&image, ID, &edge, params(0, 2));
        assert_eq!(
            segs,
            vec![Segment {
                p: edge.p,
                touches: [true, true]
            }]
        );
        // n = 1: not connected; ends are the first and last painted pixel centres.
        let segs = trace(&image, ID, &edge, params(0, 1));
        assert_eq!(
            segs,
            vec![Segment {
                p: [Vec2::new(2.5, 3.5), Vec2::new(13.5, 3.5)],
                touches: [false, false]
            }]
        );
        // Only the start end within reach.
        let segs = trace(&row(16, 3, 1..10), ID, &edge, params(0, 1));
        assert_eq!(segs[0].touches, [true, false]);
        assert_eq!(segs[0].p, [edge.p[0], Vec2::new(9.5, 3.5)]);
        // Only the end.
        let segs = trace(&row(16, 3, 9..15), ID, &edge, params(0, 1));
        assert_eq!(segs[0].touches, [false, true]);
        assert_eq!(segs[0].p, [Vec2::new(9.5, 3.5), edge.p[1]]);
    }

    #[test]
    fn segments_run_from_end_0_to_end_1_in_both_directions() {
        let image = row(16, 3, (0..4).chain(9..16));
        let forward = trace(&image, ID, &row_edge(), params(0, 0));
        let reversed_edge = exact((15.7, 3.5), (0.3, 3.5));
        let backward = trace(&image, ID, &reversed_edge, params(0, 0));
        assert_eq!(forward.len(), 2);
        assert_eq!(backward.len(), 2);
        assert_eq!(forward[0].p[0].x, 0.3);
        assert_eq!(backward[0].p[0].x, 15.7);
        assert_eq!(backward[0].p[1], Vec2::new(9.5, 3.5));
        assert_eq!(backward[1].p, [Vec2::new(3.5, 3.5), reversed_edge.p[1]]);
    }

    #[test]
    fn diagonal_edges_follow_bresenham() {
        // The 45° diagonal (i, i).
        let image = painted(8, 8, (0..8).map(|i| (i, i)), ID);
        let edge = exact((0.5, 0.5), (7.5, 7.5));
        assert_eq!(trace(&image, ID, &edge, params(0, 0)).len(), 1);
        // A shallow slope: pixels of the integer Bresenham line from (0,0) to (15,3).
        let mut pixels = Vec::new();
        let (dx, dy) = (15i32, 3i32);
        let (mut y, mut err) = (0i32, 2 * dy - dx);
        for x in 0..=dx {
            pixels.push((x as u32, y as u32));
            if err > 0 {
                y += 1;
                err -= 2 * dx;
            }
            err += 2 * dy;
        }
        let image = painted(16, 8, pixels, ID);
        let segs = trace(&image, ID, &exact((0.5, 0.5), (15.5, 3.5)), params(0, 0));
        assert_eq!(segs.len(), 1);
        assert_eq!(segs[0].touches, [true, true]);
    }

    #[test]
    fn one_pixel_segments_are_dropped_unless_the_line_is_one_pixel() {
        let edge = row_edge();
        // A lone pixel in the middle, far from both ends, is dropped.
        assert!(trace(&row(16, 3, [8]), ID, &edge, params(0, 2)).is_empty());
        // A lone pixel at an end is dropped too (one pixel, reaching only one end).
        assert!(trace(&row(16, 3, [0]), ID, &edge, params(0, 2)).is_empty());
        // Two pixels make a segment.
        assert_eq!(trace(&row(16, 3, [8, 9]), ID, &edge, params(0, 2)).len(), 1);
        // A line inside one pixel gives the exact end points.
        let tiny = exact((4.2, 3.1), (4.8, 3.9));
        let segs = trace(&row(16, 3, [4]), ID, &tiny, params(0, 0));
        assert_eq!(
            segs,
            vec![Segment {
                p: tiny.p,
                touches: [true, true]
            }]
        );
        assert!(trace(&row(16, 3, [5]), ID, &tiny, params(0, 0)).is_empty());
        // A three-pixel line whose only own pixel is the middle one (the ends drawn over by
        // neighbouring edges) reaches both ends within the misses: kept as the whole line.
        let short = exact((4.5, 3.5), (6.5, 3.5));
        let segs = trace(&row(16, 3, [5]), ID, &short, params(0, 1));
        assert_eq!(
            segs,
            vec![Segment {
                p: short.p,
                touches: [true, true]
            }]
        );
        assert!(trace(&row(16, 3, [5]), ID, &short, params(0, 0)).is_empty());
    }

    #[test]
    fn a_clipped_end_is_never_connected() {
        let mut edge = row_edge();
        edge.exact = [false, true];
        let segs = trace(&row(16, 3, 0..16), ID, &edge, params(0, 2));
        assert_eq!(segs.len(), 1);
        // It still runs to the clip point, but cannot be linked there.
        assert_eq!(segs[0].p, edge.p);
        assert_eq!(segs[0].touches, [false, true]);
        edge.exact = [false, false];
        let segs = trace(&row(16, 3, 0..16), ID, &edge, params(0, 2));
        assert_eq!(segs[0].touches, [false, false]);
        // One-pixel line with clipped ends.
        let tiny = ProjectedEdge {
            p: [Vec2::new(4.2, 3.1), Vec2::new(4.8, 3.9)],
            exact: [true, false],
        };
        assert_eq!(
            trace(&row(16, 3, [4]), ID, &tiny, params(0, 0))[0].touches,
            [true, false]
        );
    }

    #[test]
    fn edges_outside_the_image_are_clipped_and_lose_exactness() {
        let image = row(16, 3, 0..16);
        let edge = exact((-100.0, 3.5), (1e9, 3.5));
        let segs = trace(&image, ID, &edge, params(0, 0));
        assert_eq!(segs.len(), 1);
        assert_eq!(segs[0].touches, [false, false]);
        assert!(segs[0].p.iter().all(|p| p.x >= 0.0 && p.x < 16.0));
        assert!(trace(&image, ID, &exact((-5.0, -5.0), (-1.0, -9.0)), params(2, 2)).is_empty());
        assert!(trace(
            &image,
            ID,
            &exact((f32::NAN, 3.5), (4.0, 3.5)),
            params(2, 2)
        )
        .is_empty());
    }

    #[test]
    fn other_ids_are_not_hits() {
        let image = painted(16, 8, (0..16).map(|x| (x, 3)), ID + 1);
        assert!(trace(&image, ID, &row_edge(), params(2, 2)).is_empty());
    }

    #[test]
    fn traced_edges_keep_one_trace_per_id() {
        let image = row(16, 3, (0..4).chain(9..16));
        let mut traced = TracedEdges::new();
        traced.trace(&image, ID, &row_edge(), params(0, 0));
        traced.trace(&image, ID + 1, &row_edge(), params(0, 0));
        traced.trace(&image, ID, &exact((0.5, 5.5), (3.5, 5.5)), params(0, 0));
        assert_eq!(traced.ids(), &[ID, ID + 1]);
        let t = traced.get(ID).unwrap();
        assert_eq!(t.edge, row_edge());
        assert_eq!(
            t.segments,
            trace(&image, ID, &row_edge(), params(0, 0)).as_slice()
        );
        assert!(traced.get(ID + 1).unwrap().segments.is_empty());
        assert!(traced.get(3).is_none() && traced.get(u32::MAX).is_none());
        assert_eq!(traced.segment_count(), 2);
        assert_eq!(traced.iter().count(), 2);
    }
}
