//! Coherence measures: how much the strokes of a frame change from those of the frame before,
//! by their edges and ends alone (no stroke ids), so stateless and coherent renders, and other
//! line renderers' strokes, are measured alike.

use std::collections::{HashMap, HashSet};

use glam::Vec2;

use crate::link::Polyline;
use crate::memory::{ends_apart, match_chains, path_ends, MatchScratch};

/// What changed between two consecutive frames' strokes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FrameChange {
    /// Consecutive edge pairs of the earlier frame's strokes, counting only edges drawn in both
    /// frames.
    pub links: u32,
    /// Of those, the pairs consecutive in a stroke of the later frame too.
    pub links_kept: u32,
    /// Edges drawn in both frames.
    pub shared_edges: u32,
    /// Of those, the edges whose stroke holds the same shared edges in both frames.
    pub same_chain: u32,
    /// Stroke ends (two per stroke) in the later frame.
    pub ends: u32,
    /// Of those, the ends with no end of the earlier frame within the tolerance.
    pub ends_moved: u32,
    /// Strokes sharing at least two edges with the earlier stroke they continue.
    pub persisting: u32,
    /// Of those, the strokes that run the other way.
    pub reversed: u32,
    /// Per edge shared by a stroke and the one it continues: how far the brush coordinate at
    /// the edge's start moved, in pixels.
    pub slides_px: Vec<f32>,
}

/// The stroke and position of each edge's first appearance.
pub fn places(strokes: &[Polyline]) -> HashMap<u32, (usize, usize)> {
    let mut places = HashMap::new();
    for (s, p) in strokes.iter().enumerate() {
        for (k, &e) in p.edges.iter().enumerate() {
            places.entry(e).or_insert((s, k));
        }
    }
    places
}

fn ends(strokes: &[Polyline]) -> Vec<Vec2> {
    strokes
        .iter()
        .filter_map(|p| Some([*p.points.first()?, *p.points.last()?]))
        .flatten()
        .collect()
}

/// The links of `earlier`'s strokes, as (stroke, position of one edge, position of the next),
/// each with whether a stroke of `later` makes it too: consecutive edges of a stroke, counting
/// only edges drawn in both frames (`before` and `after` are the [`places`] of the two), so
/// that an edge that appears between two others, or drops out, does not break their link.
pub fn links(
    earlier: &[Polyline],
    later: &[Polyline],
    before: &HashMap<u32, (usize, usize)>,
    after: &HashMap<u32, (usize, usize)>,
) -> Vec<((usize, usize, usize), bool)> {
    let shared_links = |strokes: &[Polyline], other: &HashMap<u32, (usize, usize)>| {
        let mut links = Vec::new();
        for (s, p) in strokes.iter().enumerate() {
            let shared: Vec<usize> = (0..p.edges.len())
                .filter(|&k| other.contains_key(&p.edges[k]))
                .collect();
            links.extend(shared.windows(2).map(|w| (s, w[0], w[1])));
        }
        links
    };
    let pair = |strokes: &[Polyline], (s, a, b): (usize, usize, usize)| {
        let (a, b) = (strokes[s].edges[a], strokes[s].edges[b]);
        (a.min(b), a.max(b))
    };
    let kept: HashSet<(u32, u32)> = shared_links(later, before)
        .into_iter()
        .map(|link| pair(later, link))
        .collect();
    shared_links(earlier, after)
        .into_iter()
        .map(|link| (link, kept.contains(&pair(earlier, link))))
        .collect()
}

/// Compares the strokes of `earlier` and `later` (output pixels, edges as global ids). An end
/// has moved when no end of `earlier` lies within `end_tolerance_px` of it. Strokes are
/// paired as the chain memory pairs them (most shared edges first).
pub fn compare(earlier: &[Polyline], later: &[Polyline], end_tolerance_px: f32) -> FrameChange {
    let before = places(earlier);
    let after = places(later);
    let mut change = FrameChange::default();

    for (_, kept) in links(earlier, later, &before, &after) {
        change.links += 1;
        change.links_kept += u32::from(kept);
    }

    // Same chain: every shared edge of its earlier stroke is in its later stroke and back.
    let mut by_earlier: HashMap<usize, u32> = HashMap::new();
    let mut by_later: HashMap<usize, u32> = HashMap::new();
    let mut by_both: HashMap<(usize, usize), u32> = HashMap::new();
    let shared: Vec<(usize, usize)> = before
        .iter()
        .filter_map(|(e, &(s, _))| Some((s, after.get(e)?.0)))
        .collect();
    for &(s, t) in &shared {
        *by_earlier.entry(s).or_default() += 1;
        *by_later.entry(t).or_default() += 1;
        *by_both.entry((s, t)).or_default() += 1;
    }
    change.shared_edges = shared.len() as u32;
    change.same_chain = shared
        .iter()
        .filter(|&&(s, t)| by_both[&(s, t)] == by_earlier[&s] && by_both[&(s, t)] == by_later[&t])
        .count() as u32;

    let earlier_ends = ends(earlier);
    let tolerance_sq = end_tolerance_px * end_tolerance_px;
    for end in ends(later) {
        change.ends += 1;
        let near = earlier_ends
            .iter()
            .any(|q| q.distance_squared(end) <= tolerance_sq);
        change.ends_moved += u32::from(!near);
    }

    let mut scratch = MatchScratch::default();
    let matched = match_chains(
        later.iter().map(|p| p.edges.as_slice()),
        |e, out: &mut Vec<u32>| out.extend(before.get(&e).map(|&(s, _)| s as u32)),
        earlier.len(),
        |m, c| ends_apart(path_ends(&later[m]), path_ends(&earlier[c])),
        &mut scratch,
    );
    for (p, &m) in later.iter().zip(matched) {
        let Some(s) = m else {
            continue;
        };
        let old = &earlier[s];
        // Positions in the earlier stroke of the shared edges, in the later stroke's order.
        let mut positions = Vec::new();
        for (k, e) in p.edges.iter().enumerate() {
            let Some(&(os, ok)) = before.get(e) else {
                continue;
            };
            if os != s {
                continue;
            }
            positions.push(ok);
            if let (Some(a), Some(b)) = (p.edge_arc_px.get(k), old.edge_arc_px.get(ok)) {
                change.slides_px.push((a - b).abs());
            }
        }
        if positions.len() >= 2 {
            change.persisting += 1;
            let falls = positions.windows(2).filter(|w| w[1] < w[0]).count();
            change.reversed += u32::from(2 * falls > positions.len() - 1);
        }
    }
    change
}

/// [`FrameChange`]s summed over a sequence of frames.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Coherence {
    /// Frame pairs compared.
    pub pairs: u32,
    pub total: FrameChange,
}

impl Coherence {
    /// Compares every frame of `frames` with the one before.
    pub fn of_sequence(frames: &[Vec<Polyline>], end_tolerance_px: f32) -> Self {
        let mut out = Self::default();
        for w in frames.windows(2) {
            out.add(compare(&w[0], &w[1], end_tolerance_px));
        }
        out
    }

    pub fn add(&mut self, change: FrameChange) {
        let t = &mut self.total;
        self.pairs += 1;
        t.links += change.links;
        t.links_kept += change.links_kept;
        t.shared_edges += change.shared_edges;
        t.same_chain += change.same_chain;
        t.ends += change.ends;
        t.ends_moved += change.ends_moved;
        t.persisting += change.persisting;
        t.reversed += change.reversed;
        t.slides_px.extend(change.slides_px);
    }

    /// Share of links kept (1 when there were none to keep).
    pub fn links_kept(&self) -> f64 {
        share(self.total.links_kept, self.total.links)
    }

    /// Share of shared edges in the same chain.
    pub fn same_chain(&self) -> f64 {
        share(self.total.same_chain, self.total.shared_edges)
    }

    /// Stroke ends that moved, per frame pair.
    pub fn ends_moved_per_frame(&self) -> f64 {
        self.total.ends_moved as f64 / self.pairs.max(1) as f64
    }

    /// Share of stroke ends that moved.
    pub fn ends_moved(&self) -> f64 {
        1.0 - share(self.total.ends - self.total.ends_moved, self.total.ends)
    }

    /// Quantile `q` in [0, 1] of the arc-length slides (0 when there were none).
    pub fn slide_px(&self, q: f64) -> f64 {
        let mut s = self.total.slides_px.clone();
        if s.is_empty() {
            return 0.0;
        }
        s.sort_by(f32::total_cmp);
        let at = ((s.len() - 1) as f64 * q.clamp(0.0, 1.0)).round() as usize;
        s[at] as f64
    }
}

fn share(part: u32, whole: u32) -> f64 {
    if whole == 0 {
        1.0
    } else {
        part as f64 / whole as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stroke(edges: &[u32], x0: f32, arc0: f32) -> Polyline {
        Polyline {
            points: (0..=edges.len())
                .map(|k| Vec2::new(x0 + 10.0 * k as f32, 0.0))
                .collect(),
            edges: edges.to_vec(),
            edge_arc_px: (0..edges.len()).map(|k| arc0 + 10.0 * k as f32).collect(),
            ..Polyline::default()
        }
    }

    #[test]
    fn identical_frames_change_nothing() {
        let frame = vec![stroke(&[1, 2, 3], 0.0, 0.0), stroke(&[7, 8], 100.0, 0.0)];
        let change = compare(&frame, &frame, 3.0);
        assert_eq!((change.links, change.links_kept), (3, 3));
        assert_eq!((change.shared_edges, change.same_chain), (5, 5));
        assert_eq!((change.ends, change.ends_moved), (4, 0));
        assert_eq!((change.persisting, change.reversed), (2, 0));
        assert_eq!(change.slides_px, vec![0.0; 5]);
    }

    #[test]
    fn a_break_a_reversal_and_a_slide_are_each_counted() {
        let earlier = vec![
            stroke(&[1, 2, 3, 4], 0.0, 0.0),
            stroke(&[7, 8, 9], 100.0, 0.0),
        ];
        // 1–2–3–4 breaks between 2 and 3; 7–8–9 runs backwards; the brush slid 2 px.
        let later = vec![
            stroke(&[1, 2], 0.0, 2.0),
            stroke(&[3, 4], 20.0, 20.0),
            stroke(&[9, 8, 7], 100.0, 0.0),
        ];
        let change = compare(&earlier, &later, 3.0);
        assert_eq!((change.links, change.links_kept), (5, 4));
        // 1, 2, 3 and 4 lost chain-mates; 7, 8 and 9 kept theirs.
        assert_eq!((change.shared_edges, change.same_chain), (7, 3));
        // Two new ends at x = 20 (the break); the rest are where ends were.
        assert_eq!((change.ends, change.ends_moved), (6, 2));
        // 1–2 continues the first stroke (ties go to the earlier); 3–4 is new.
        assert_eq!((change.persisting, change.reversed), (2, 1));
        let mut c = Coherence::default();
        c.add(change);
        assert!((c.links_kept() - 0.8).abs() < 1e-9);
        assert_eq!(c.ends_moved_per_frame(), 2.0);
        assert_eq!(c.slide_px(0.0), 0.0);
        assert_eq!(c.slide_px(1.0), 20.0);
    }
}
