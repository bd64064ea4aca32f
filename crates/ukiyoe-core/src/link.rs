//! Link (paper §2.1.3 and §2.1.5): joining traced segments of edges that share a mesh vertex
//! into polylines, by a breadth-first search of each object's edge graph. With the chain
//! memory of the previous frame (see [`crate::memory`]) chains are seeded where they were and
//! prefer their previous neighbours, so they hold still from frame to frame.

use std::borrow::Cow;
use std::collections::hash_map::{Entry, HashMap};
use std::hash::{BuildHasherDefault, Hasher};

use glam::{Vec2, Vec3};

use crate::camera::{ProjectedEdge, Projector};
use crate::edges::EdgeGraph;
use crate::important::ImportantEdges;
use crate::memory::ObjectChains;
use crate::params::LineParams;
use crate::scan::VisibleEdges;
use crate::trace::{Segment, TracedEdge, TracedEdges};

/// A linked stroke path.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Polyline {
    /// Index of the object in the scene.
    pub object: u32,
    /// Points in pixels (reference pixels out of `link`, output pixels in a Frame).
    pub points: Vec<Vec2>,
    /// Global ids (as in the id image) of the edges it covers, in order.
    pub edges: Vec<u32>,
    /// Per edge: the indices in `points` where its part of the path begins and ends.
    pub edge_spans: Vec<[u32; 2]>,
    /// Per edge: true where the path runs along it from its end 1 to its end 0.
    pub edge_reversed: Vec<bool>,
    /// Indices `k` in `edges`, ascending, where edge `k` follows edge `k - 1` across a join of
    /// ends that met on screen only (see [`crate::join`]): no link of the mesh to make again.
    pub image_joins: Vec<u32>,
    /// The stroke's id, kept from frame to frame while its chain persists (0 until the chain
    /// memory stage assigns it).
    pub id: u64,
    /// The brush coordinate (output pixels of arc length) at the first point: chosen so that
    /// edges shared with the previous frame keep their place along the brush.
    pub arc_origin_px: f32,
    /// How much the brush is stretched along the stroke: its coordinate runs
    /// `1 + arc_stretch` pixels per pixel of arc length (0 but where the chain memory holds
    /// the brush on edges whose projected lengths change).
    pub arc_stretch: f32,
    /// Per edge: the brush coordinate where its part begins (empty until assigned).
    pub edge_arc_px: Vec<f32>,
    /// Per edge: its [`crate::important::kind`] flags this frame (empty until assigned).
    pub edge_kinds: Vec<u8>,
    /// Added to the minimum length it must have to be drawn, by the chain memory: negative
    /// lets a chain drawn last frame stay while it shrinks a little, positive holds back a
    /// short chain that is new this frame, so strokes near the minimum do not flicker.
    pub min_length_offset_px: f32,
    /// A hidden line: a chain of the occluded parts of edges (see [`crate::hidden`]).
    pub hidden: bool,
    /// Per point: the factor on the stroke width for its depth (empty: 1 everywhere; see
    /// [`crate::style::StrokeWeight::depth_factors`]).
    pub width_factors: Vec<f32>,
}

impl Polyline {
    /// `next` appended, its first point merged with this one's last where they coincide.
    pub fn append(&mut self, next: Polyline) {
        let joined = matches!(
            (self.points.last(), next.points.first()),
            (Some(a), Some(b)) if a.distance_squared(*b) <= SAME_POINT_PX * SAME_POINT_PX
        );
        let offset = self.points.len() as u32 - u32::from(joined);
        let skip = usize::from(joined);
        let base = self.edges.len() as u32;
        self.image_joins
            .extend(next.image_joins.into_iter().map(|k| k + base));
        self.points.extend(next.points.into_iter().skip(skip));
        self.edges.extend(next.edges);
        self.edge_reversed.extend(next.edge_reversed);
        self.edge_spans.extend(
            next.edge_spans
                .into_iter()
                .map(|[a, b]| [a + offset, b + offset]),
        );
        self.edge_arc_px.clear();
        self.edge_kinds.clear();
        self.width_factors.clear();
    }

    /// The same path travelled the other way (brush coordinates are left to the chain memory).
    pub fn reverse(&mut self) {
        let last = self.points.len().saturating_sub(1) as u32;
        self.points.reverse();
        self.edges.reverse();
        self.edge_reversed.reverse();
        for r in &mut self.edge_reversed {
            *r = !*r;
        }
        self.edge_spans.reverse();
        for span in &mut self.edge_spans {
            *span = [last - span[1], last - span[0]];
        }
        let count = self.edges.len() as u32;
        for k in &mut self.image_joins {
            *k = count - *k;
        }
        self.image_joins.reverse();
        self.edge_arc_px.clear();
        self.edge_kinds.reverse();
        self.width_factors.reverse();
    }
}

/// How far and how sharply the linker may turn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkParams {
    /// Breadth-first depth of the search in the edge graph (1 = directly connected edges).
    pub depth: u32,
    /// Largest direction change between two linked edges, in projected pixel space.
    pub max_angle_rad: f32,
    /// Longest straight gap (reference pixels) a link may bridge across skipped edges: from
    /// the polyline's end to the linked edge's end at the vertex the search reached.
    pub max_skip_px: f32,
    /// Farthest apart (reference pixels) two outline ends may be for [`crate::join`] to join
    /// them anew: the tracer's reach across a line, plus the pixel both ends may round into.
    pub join_px: f32,
}

impl LinkParams {
    /// The widest gap (reference pixels) in last frame's chain that is held closed:
    /// [`HELD_GAP_SKIPS`] skips.
    pub(crate) fn held_gap_px(&self) -> f32 {
        HELD_GAP_SKIPS * self.max_skip_px
    }
}

impl From<&LineParams> for LinkParams {
    fn from(p: &LineParams) -> Self {
        Self {
            depth: p.link_depth,
            max_angle_rad: p.max_link_angle_rad(),
            max_skip_px: max_skip_px(p.search_width_px, p.max_misses),
            join_px: p.search_width_px as f32 + 1.0,
        }
    }
}

/// The gap a link may bridge across skipped edges, for the tracer's leniency.
///
/// Skipping exists for edges lost at low resolution (paper §2.1.5): edges a pixel or two long
/// on screen whose pixels the neighbouring edges overwrote. An edge that is long on screen and
/// still absent is hidden, and a straight join across it would draw over visible faces. The
/// tracer already treats `max_misses` missing steps along a line and `search_width_px` pixels
/// across it as the same line, so a gap within that tolerance, plus the one pixel both ends
/// may round into, is one it could not have told apart from a lost edge either.
pub fn max_skip_px(search_width_px: u32, max_misses: u32) -> f32 {
    search_width_px as f32 + max_misses as f32 + 1.0
}

/// How wide (in `max_skip_px`) a gap in last frame's chain may open and still be held closed:
/// between the outer piece of an edge and a vertex where the chain went on, between two pieces
/// of an edge drawn whole, and beyond lost edges a replayed link steps over. Where edges meet,
/// or a near-parallel line runs close, the id image gives a few pixels of the edge to another
/// one, often more than a skip's worth: the trumpet's most common lost link was two strokes
/// whose ends faced each other across their shared vertex, farther apart than the skip. Two
/// skips at the vertex took the 0.25° orbit's moved ends from 3.83 to 3.60 % (teapot), 2.10 to
/// 1.90 (trumpet), 4.24 to 3.58 (spot), 1.50 to 1.22 (fandisk) in the Rust bench (three gained
/// at most 0.1 point more), inside an edge then to 3.14, 1.85, 3.38 and 1.22 %, beyond lost
/// edges to 3.12, 1.78, 3.24 and 1.22 %.
const HELD_GAP_SKIPS: f32 = 2.0;

/// Edges shorter than this on screen (reference pixels) are sub-pixel: the id image holds at
/// most a pixel of them, so they carry no direction and cost no link depth.
pub const SUB_PIXEL_PX: f32 = 1.0;

/// An object's mesh vertices as the linker's pixels, for following edges shorter than a pixel
/// by their projected geometry.
#[derive(Debug, Clone, Copy)]
pub struct VertexPixels<'a> {
    pub positions: &'a [Vec3],
    pub projector: Projector,
}

impl VertexPixels<'_> {
    /// Where `vertex` projects, if it is within the depth range.
    pub fn pixel(&self, vertex: u32) -> Option<Vec2> {
        let p = *self.positions.get(vertex as usize)?;
        Some(self.projector.project_point(p)?.truncate())
    }
}

/// One object as the linker sees it.
#[derive(Debug, Clone, Copy)]
pub struct LinkObject<'a> {
    /// Index of the object in the scene (copied into its polylines).
    pub object: u32,
    pub graph: &'a EdgeGraph,
    /// The object's important edges for this view, by local edge id.
    pub important: &'a ImportantEdges,
    /// Global id of local edge `e` is `id_offset + e + 1`.
    pub id_offset: u32,
    pub params: LinkParams,
    /// Where the mesh's vertices project; `None` counts every edge as a step of the depth
    /// and checks the angle of every edge, as the paper does.
    pub vertices: Option<VertexPixels<'a>>,
    /// The object's chains in the previous frame; `None` links as the paper does, from
    /// scene and camera alone.
    pub previous: Option<&'a ObjectChains>,
}

/// Links the traced segments of every visible edge into polylines (in reference pixels).
///
/// - With `previous` chains, each of them is first linked again, in order, from its first
///   edge that is still linkable: from each edge, the link to its previous neighbour is made
///   again while it is allowed (see `Linker::replayed`; across a neighbour lost from the id
///   image, to the next edge of the chain that is there), and the edges of previous chains
///   are left to their own chains by every search.
/// - Then polylines are started from unused visible ids in ascending order; every edge is
///   linked at most once, and every traced segment lands in exactly one polyline.
/// - From a segment connected to an end vertex, the search walks the object's edge graph
///   breadth-first up to `depth`, through important, unused, unvisited edges (visible or
///   not, so edges lost at low resolution are stepped over). The first visible (traced, with
///   segments), unused edge whose direction differs by less than `max_angle_rad` is the link;
///   a visible edge that turns too sharply is not followed further.
/// - A link through skipped edges is taken only when the straight gap from the polyline's
///   end to the linked edge's near end is at most `max_skip_px`: short skipped edges were
///   lost at low resolution, long ones are hidden and must not be drawn across. A rejected
///   edge is not followed further either. Directly adjacent links have no gap.
/// - With `vertices`, skipped edges shorter than [`SUB_PIXEL_PX`] cost no depth while they
///   stay within `max_skip_px` of the polyline's end, and edges that short have no angle to
///   check: a finely tessellated outline seen small stays one stroke.
/// - Directions are compared in 2D, on the projected edges: strokes are drawn in the image,
///   so an edge that bends only in depth still reads as a straight stroke.
/// - Of the linked edge's segments (Figure 5): one at the shared vertex extends the polyline
///   (joined straight across any skipped edges), and if it runs to the far end too, linking
///   goes on from there; one only at the far end starts a new polyline linked onward from
///   there; one at neither end is a polyline of its own.
/// - A segment connected at both ends is extended both ways, so a long line or a closed loop
///   is one polyline.
///
/// With `previous` chains (even none), polylines whose ends meet are then joined wherever the
/// rules above allow a link between their end edges, so the result does not depend on which
/// of them was started first, and a still scene links again into the chains it gave.
///
/// Polylines come out in the order they were started, so the next frame seeds them in the
/// same order. Links never cross objects: each search stays in one object's graph.
pub fn link(
    objects: &[LinkObject<'_>],
    traced: &TracedEdges,
    visible: &VisibleEdges,
) -> Vec<Polyline> {
    let mut linker = Linker::new(objects, traced, visible);
    for (index, object) in objects.iter().enumerate() {
        let Some(previous) = object.previous else {
            continue;
        };
        for chain in previous.chains() {
            // Every edge not yet taken: a chain cut where a link no longer holds goes on.
            for (&local, &reversed) in chain.edges.iter().zip(&chain.reversed) {
                linker.start_local(index, local, Some(reversed));
            }
        }
    }
    for &id in visible.ids() {
        linker.start(id, None);
    }
    if objects.iter().any(|o| o.previous.is_some()) {
        linker.join_ends();
    }
    linker.out
}

/// How much further than `max_angle_rad` a link of the previous frame may turn and still be
/// made again: views that turn slowly move projected angles a little each frame, and a link
/// near the limit would otherwise break and mend from frame to frame.
pub(crate) const REPLAY_ANGLE_MARGIN_RAD: f32 = 10.0 * std::f32::consts::PI / 180.0;

/// How many lost edges of a previous chain a replayed link may step over.
const MAX_REPLAY_SKIPS: usize = 2;

/// Consecutive points closer than this (pixels) are one point.
const SAME_POINT_PX: f32 = 1e-4;
/// Directions shorter than this (pixels) have no angle to check.
const NO_DIRECTION_PX: f32 = 1e-6;

/// The traced part of one edge in a polyline, in travel order.
#[derive(Debug, Clone, Copy)]
struct Piece {
    id: u32,
    from: Vec2,
    to: Vec2,
    /// Travelling from the edge's end 1 to its end 0.
    reversed: bool,
    /// Whether `from` and `to` are connected to the edge's ends there.
    touches: [bool; 2],
}

impl Piece {
    /// A segment travelled away from edge end `near`.
    fn of(id: u32, segment: &Segment, near: usize) -> Self {
        Self {
            id,
            from: segment.p[near],
            to: segment.p[1 - near],
            reversed: near == 1,
            touches: [segment.touches[near], segment.touches[1 - near]],
        }
    }
}

/// A polyline being grown.
#[derive(Debug, Default)]
struct Chain {
    pieces: Vec<Piece>,
    /// As [`Polyline::image_joins`], indexing `pieces`.
    image_joins: Vec<u32>,
}

impl Chain {
    fn of(piece: Piece) -> Self {
        Self {
            pieces: vec![piece],
            image_joins: Vec::new(),
        }
    }

    /// `self` run on by `next`.
    fn extend(&mut self, next: Chain) {
        let base = self.pieces.len() as u32;
        self.pieces.extend(next.pieces);
        self.image_joins
            .extend(next.image_joins.into_iter().map(|k| k + base));
    }

    fn end(&self) -> Option<Vec2> {
        self.pieces.last().map(|p| p.to)
    }

    fn reverse(&mut self) {
        self.pieces.reverse();
        for p in &mut self.pieces {
            std::mem::swap(&mut p.from, &mut p.to);
            p.reversed = !p.reversed;
            p.touches.reverse();
        }
        let count = self.pieces.len() as u32;
        for k in &mut self.image_joins {
            *k = count - *k;
        }
        self.image_joins.reverse();
    }

    /// Whether the first piece starts and the last piece ends at an edge end (so the polyline
    /// may be joined there).
    fn open_ends(&self) -> [bool; 2] {
        [
            self.pieces.first().is_some_and(|p| p.touches[0]),
            self.pieces.last().is_some_and(|p| p.touches[1]),
        ]
    }

    fn into_polyline(self, object: u32) -> Polyline {
        let n = self.pieces.len();
        let mut line = Polyline {
            object,
            points: Vec::with_capacity(n + 1),
            edges: Vec::with_capacity(n),
            edge_spans: Vec::with_capacity(n),
            edge_reversed: Vec::with_capacity(n),
            image_joins: self.image_joins,
            ..Polyline::default()
        };
        let push = |points: &mut Vec<Vec2>, p: Vec2| {
            if points
                .last()
                .is_none_or(|q| q.distance_squared(p) > SAME_POINT_PX * SAME_POINT_PX)
            {
                points.push(p);
            }
        };
        for piece in self.pieces {
            push(&mut line.points, piece.from);
            let start = line.points.len() as u32 - 1;
            push(&mut line.points, piece.to);
            line.edge_spans.push([start, line.points.len() as u32 - 1]);
            line.edges.push(piece.id);
            line.edge_reversed.push(piece.reversed);
        }
        line
    }
}

/// A segment that reaches only the far end of a linked edge: a new polyline from there.
#[derive(Clone, Copy)]
struct Restart {
    object: usize,
    edge: u32,
    vertex: u32,
    direction: Vec2,
    piece: Piece,
}

/// The cosines of the largest turns an object's links may make, taken once per frame.
#[derive(Debug, Clone, Copy)]
struct TurnLimits {
    link: f32,
    /// A link of the previous frame made again (see [`REPLAY_ANGLE_MARGIN_RAD`]).
    replay: f32,
}

struct Linker<'a> {
    objects: &'a [LinkObject<'a>],
    /// Per object.
    turns: Vec<TurnLimits>,
    /// Object indices by ascending id_offset, for the id → object lookup.
    order: Vec<usize>,
    traced: &'a TracedEdges,
    visible: &'a VisibleEdges,
    /// Bitset over global ids; only visible ids are ever used.
    used: Vec<u64>,
    /// Search stamps by local edge id, shared by all objects; a new stamp per search.
    visited: Vec<u32>,
    stamp: u32,
    frontier: Vec<u32>,
    next: Vec<u32>,
    restarts: Vec<Restart>,
    /// Polylines of their own found while following, finished after the one being grown.
    pending: Vec<(usize, Chain)>,
    out: Vec<Polyline>,
    /// Per polyline of `out`: its object's index in `objects`, and whether its head and tail
    /// are at edge ends.
    out_objects: Vec<usize>,
    open: Vec<[bool; 2]>,
}

impl<'a> Linker<'a> {
    fn new(
        objects: &'a [LinkObject<'a>],
        traced: &'a TracedEdges,
        visible: &'a VisibleEdges,
    ) -> Self {
        let mut order: Vec<usize> = (0..objects.len()).collect();
        order.sort_by_key(|&i| (objects[i].id_offset, i));
        let largest_visible = visible.ids().last().copied().unwrap_or(0);
        let most_edges = objects.iter().map(|o| o.graph.len()).max().unwrap_or(0);
        let turns = objects
            .iter()
            .map(|o| {
                let replay = o.params.max_angle_rad + REPLAY_ANGLE_MARGIN_RAD;
                TurnLimits {
                    link: o.params.max_angle_rad.cos(),
                    replay: replay.min(std::f32::consts::PI).cos(),
                }
            })
            .collect();
        Self {
            objects,
            turns,
            order,
            traced,
            visible,
            used: vec![0; largest_visible as usize / 64 + 1],
            visited: vec![0; most_edges],
            stamp: 0,
            frontier: Vec::new(),
            next: Vec::new(),
            restarts: Vec::new(),
            pending: Vec::new(),
            out: Vec::new(),
            out_objects: Vec::new(),
            open: Vec::new(),
        }
    }

    fn is_used(&self, id: u32) -> bool {
        self.used
            .get((id >> 6) as usize)
            .is_some_and(|w| (w >> (id & 63)) & 1 != 0)
    }

    fn set_used(&mut self, id: u32) {
        if let Some(w) = self.used.get_mut((id >> 6) as usize) {
            *w |= 1 << (id & 63);
        }
    }

    /// The object holding global `id` and its local edge id.
    fn object_of(&self, id: u32) -> Option<(usize, u32)> {
        let objects = self.objects;
        let after = self.order.partition_point(|&i| objects[i].id_offset < id);
        let &i = self.order.get(after.checked_sub(1)?)?;
        let local = id - objects[i].id_offset - 1;
        ((local as usize) < objects[i].graph.len()).then_some((i, local))
    }

    /// The trace of a linkable edge: visible, unused and with at least one segment.
    fn linkable(&self, id: u32) -> Option<TracedEdge<'a>> {
        if !self.visible.contains(id) || self.is_used(id) {
            return None;
        }
        let traced: &'a TracedEdges = self.traced;
        traced.get(id).filter(|t| !t.segments.is_empty())
    }

    /// `d` as a direction to compare: none for an edge too short on screen to have one.
    fn direction(&self, object: usize, d: Vec2) -> Vec2 {
        let shortest = if self.objects[object].vertices.is_some() {
            SUB_PIXEL_PX
        } else {
            NO_DIRECTION_PX
        };
        if d.length() < shortest {
            Vec2::ZERO
        } else {
            d
        }
    }

    fn finish(&mut self, object: usize, chain: Chain) {
        self.open.push(chain.open_ends());
        self.out_objects.push(object);
        self.out
            .push(chain.into_polyline(self.objects[object].object));
    }

    fn finish_pending(&mut self) {
        for (object, chain) in std::mem::take(&mut self.pending) {
            self.finish(object, chain);
        }
    }

    /// A fresh search stamp: edges marked with it were visited by this search.
    fn new_stamp(&mut self) -> u32 {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.visited.fill(0);
            self.stamp = 1;
        }
        self.stamp
    }

    /// [`Linker::start`] for local edge `local` of object `object`.
    fn start_local(&mut self, object: usize, local: u32, reversed: Option<bool>) -> bool {
        match self.objects[object].id_offset.checked_add(local + 1) {
            Some(id) => self.start(id, reversed),
            None => false,
        }
    }

    /// Starts polylines from the segments of visible edge `id`, if it is still unused; with
    /// `reversed` (a seed from the previous frame), one connected at both ends follows the
    /// way the edge was run first. (The chain memory turns polylines round to run as before.)
    /// Returns whether anything was started.
    fn start(&mut self, id: u32, reversed: Option<bool>) -> bool {
        let Some((object, local)) = self.object_of(id) else {
            return false;
        };
        let Some(traced) = self.linkable(id) else {
            return false;
        };
        if !self.objects[object].important.contains(local) {
            return false;
        }
        self.set_used(id);
        let [v0, v1] = self.objects[object].graph.edges()[local as usize].v;
        let direction = self.direction(object, traced.edge.p[1] - traced.edge.p[0]);
        let pieces = self.pieces(object, local, &traced);
        for k in 0..pieces.len() {
            let seg = &self.settle(object, local, &traced.edge, &pieces, k);
            let mut chain = Chain::of(Piece::of(id, seg, 0));
            match seg.touches {
                [true, true] => {
                    // The remembered way first, so it takes back its old continuation.
                    let (ahead, behind, along) = if reversed == Some(true) {
                        chain.reverse();
                        (v0, v1, -direction)
                    } else {
                        (v1, v0, direction)
                    };
                    self.follow(object, local, ahead, along, &mut chain);
                    let mut back = Chain::default();
                    self.follow(object, local, behind, -along, &mut back);
                    if !back.pieces.is_empty() {
                        back.reverse();
                        back.extend(chain);
                        chain = back;
                    }
                }
                [false, true] => self.follow(object, local, v1, direction, &mut chain),
                [true, false] => {
                    chain.reverse();
                    self.follow(object, local, v0, -direction, &mut chain);
                }
                [false, false] => {}
            }
            self.finish(object, chain);
        }
        self.finish_pending();
        let mut i = 0;
        while i < self.restarts.len() {
            let r = self.restarts[i];
            let mut chain = Chain::of(r.piece);
            self.follow(r.object, r.edge, r.vertex, r.direction, &mut chain);
            self.finish(r.object, chain);
            self.finish_pending();
            i += 1;
        }
        self.restarts.clear();
        true
    }

    /// Grows `chain`, which ends at `vertex` of local `edge` travelling along `direction`,
    /// for as long as linked edges are fully visible.
    fn follow(
        &mut self,
        object: usize,
        mut edge: u32,
        mut vertex: u32,
        mut direction: Vec2,
        chain: &mut Chain,
    ) {
        let o = self.objects[object];
        while let Some((local, near, image_join)) =
            self.replayed(object, edge, vertex, chain).or_else(|| {
                let (local, near) = self.search(object, edge, vertex, direction, chain)?;
                Some((local, near, false))
            })
        {
            let id = o.id_offset + local + 1;
            let Some(traced) = self.linkable(id) else {
                return;
            };
            self.set_used(id);
            let ends = o.graph.edges()[local as usize].v;
            let (n, f) = if ends[0] == near { (0, 1) } else { (1, 0) };
            let along = traced.edge.p[f] - traced.edge.p[n];
            let heading = self.direction(object, along);
            let mut goes_on = false;
            let pieces = self.pieces(object, local, &traced);
            let count = pieces.len();
            for k in 0..count {
                // Segments in travel order, from the near end outwards.
                let k = if n == 0 { k } else { count - 1 - k };
                let outermost = k == if n == 0 { 0 } else { count - 1 };
                let seg = &self.settle(object, local, &traced.edge, &pieces, k);
                let piece = Piece::of(id, seg, n);
                // A join of last frame's made again: its outer piece runs on from the chain's
                // end as the join stage drew it, from where it was traced.
                let rejoined = image_join
                    && outermost
                    && chain
                        .end()
                        .is_some_and(|e| e.distance(piece.from) <= o.params.held_gap_px());
                if rejoined {
                    chain.image_joins.push(chain.pieces.len() as u32);
                }
                if seg.touches[n] || rejoined {
                    chain.pieces.push(piece);
                    goes_on = seg.touches[f];
                } else if seg.touches[f] {
                    self.restarts.push(Restart {
                        object,
                        edge: local,
                        vertex: ends[f],
                        direction: heading,
                        piece,
                    });
                } else {
                    self.pending.push((object, Chain::of(piece)));
                }
            }
            if !goes_on {
                return;
            }
            edge = local;
            vertex = ends[f];
            if heading != Vec2::ZERO {
                direction = heading;
            }
        }
    }

    /// The traced segments of local `edge` to link: with chain memory, consecutive ones at most
    /// [`HELD_GAP_SKIPS`] skips apart are one where the previous frame traced the edge in one
    /// piece. A gap that opens inside a stroke's edge (a few line pixels lost to the depth
    /// test or to another line, or an occluder's first sliver) holds closed until it is wider
    /// than that, as a gap at its vertex does (see `settle`); once open it stays open until
    /// the trace closes it.
    fn pieces(&self, object: usize, edge: u32, traced: &TracedEdge<'a>) -> Cow<'a, [Segment]> {
        let segments = traced.segments;
        let o = self.objects[object];
        let max_gap = o.params.held_gap_px();
        let gap = |a: &Segment, b: &Segment| a.p[1].distance(b.p[0]);
        let holds = |w: &[Segment]| gap(&w[0], &w[1]) <= max_gap;
        if segments.len() < 2
            || !o.previous.is_some_and(|p| p.in_one_piece(edge))
            || !segments.windows(2).any(holds)
        {
            return Cow::Borrowed(segments);
        }
        let mut joined: Vec<Segment> = Vec::with_capacity(segments.len());
        for s in segments {
            match joined.last_mut() {
                Some(last) if gap(last, s) <= max_gap => {
                    last.p[1] = s.p[1];
                    last.touches[1] = s.touches[1];
                }
                _ => joined.push(*s),
            }
        }
        Cow::Owned(joined)
    }

    /// Piece `k` of local edge `edge` (projected as `edge_px`), connected to each end where the
    /// edge's previous chain went on from that end and the piece, the outermost one there,
    /// stops short of it by at most [`HELD_GAP_SKIPS`] skips (then it runs to the exact end).
    /// A stroke that was joined there holds together while the traced pixels near the vertex
    /// come and go; the paper's rule decides everywhere else. (An inner piece is left alone:
    /// the gap between two pieces of one edge is no gap at its end, and the chain that went on
    /// there is the outer one's.)
    fn settle(
        &self,
        object: usize,
        edge: u32,
        edge_px: &ProjectedEdge,
        pieces: &[Segment],
        k: usize,
    ) -> Segment {
        let seg = &pieces[k];
        let o = self.objects[object];
        let Some(previous) = o.previous else {
            return *seg;
        };
        let ends = o.graph.edges()[edge as usize].v;
        let outermost = [k == 0, k + 1 == pieces.len()];
        let mut settled = *seg;
        for i in 0..2 {
            if outermost[i]
                && !seg.touches[i]
                && edge_px.exact[i]
                && seg.p[i].distance(edge_px.p[i]) <= o.params.held_gap_px()
                && previous.neighbour_at(edge, ends, ends[i]).is_some()
            {
                settled.touches[i] = true;
                settled.p[i] = edge_px.p[i];
            }
        }
        settled
    }

    /// The link the previous frame made from local `edge` at its end `vertex`, if it is still
    /// allowed: its next edge is linkable (or, past up to [`MAX_REPLAY_SKIPS`] of the chain's
    /// edges that are gone from the id image and in no polyline, the first one that is), its
    /// end the chain met is within [`HELD_GAP_SKIPS`] skips of the chain's end when the link
    /// stepped over edges (plus the stepped-over edges' length on screen, where the linker
    /// knows where the vertices project), and the two edges' own directions turn by less than
    /// the maximum angle plus [`REPLAY_ANGLE_MARGIN_RAD`] (edges shorter than a pixel have no
    /// direction). Both edges' own directions, not the direction carried along the chain, so a
    /// chain replays alike in either direction and a still scene gives back the chains it gave.
    fn replayed(
        &self,
        object: usize,
        edge: u32,
        vertex: u32,
        chain: &Chain,
    ) -> Option<(u32, u32, bool)> {
        let o = self.objects[object];
        let previous = o.previous?;
        let edges = o.graph.edges();
        let (mut next, mut n, image_join) =
            previous.continuation_at(edge, edges.get(edge as usize)?.v, vertex)?;
        // Lost edges are stepped over as a search steps over them (and not counted against
        // the depth, as sub-pixel ones are not): an edge that drops out of the id image between
        // two drawn ones does not cut the chain, nor hand its end to another. The gap it leaves
        // is its own length on screen; only what lies beyond that must be within reach, as a
        // gap held closed inside an edge.
        let mut skipped = 0;
        let mut skipped_px = 0.0;
        let t = loop {
            if !o.important.contains(next) {
                return None;
            }
            let id = o.id_offset.checked_add(next + 1)?;
            if let Some(t) = self.linkable(id) {
                break t;
            }
            if image_join
                || skipped == MAX_REPLAY_SKIPS
                || self.is_used(id)
                || self.visible.contains(id)
            {
                return None;
            }
            skipped += 1;
            let v = edges.get(next as usize)?.v;
            skipped_px += o
                .vertices
                .and_then(|p| Some(p.pixel(v[0])?.distance(p.pixel(v[1])?)))
                .unwrap_or(0.0);
            (next, n) = previous.neighbour_at(next, v, v[1 - n])?;
        };
        let this = self.traced.get(o.id_offset + edge + 1)?.edge;
        let end = chain.end()?;
        let v = edges.get(next as usize)?.v;
        if v[n] != vertex && end.distance(t.edge.p[n]) > o.params.held_gap_px() + skipped_px {
            return None;
        }
        let at = usize::from(edges[edge as usize].v[1] == vertex);
        let arriving = self.direction(object, this.p[at] - this.p[1 - at]);
        let leaving = self.direction(object, t.edge.p[1 - n] - t.edge.p[n]);
        turn_below(arriving, leaving, self.turns[object].replay).then_some((next, v[n], image_join))
    }

    /// Whether local edge `x` belongs to a chain of the previous frame (which takes it back
    /// itself, so no other chain may).
    fn reserved(&self, object: usize, x: u32) -> bool {
        self.objects[object]
            .previous
            .is_some_and(|p| p.remembers(x))
    }

    /// Breadth-first search from `vertex` (reached along local `edge`, travelling along
    /// `direction`, `chain` ending there) for the link: the local edge id and its end vertex
    /// the search reached.
    fn search(
        &mut self,
        object: usize,
        edge: u32,
        vertex: u32,
        direction: Vec2,
        chain: &Chain,
    ) -> Option<(u32, u32)> {
        let o = self.objects[object];
        let edges = o.graph.edges();
        if o.params.depth == 0 || edge as usize >= edges.len() {
            return None;
        }
        let stamp = self.new_stamp();
        self.visited[edge as usize] = stamp;
        let cos_max = self.turns[object].link;
        let end = chain.end();
        let max_skip_sq = o.params.max_skip_px * o.params.max_skip_px;
        let near_end = |p: Vec2| end.is_some_and(|e| e.distance_squared(p) <= max_skip_sq);
        let mut frontier = std::mem::take(&mut self.frontier);
        let mut next = std::mem::take(&mut self.next);
        frontier.clear();
        frontier.push(vertex);
        let mut found = None;
        'depth: for _ in 0..o.params.depth {
            next.clear();
            // Sub-pixel edges add their far vertex to this level, so the list can grow.
            let mut k = 0;
            while k < frontier.len() {
                let u = frontier[k];
                k += 1;
                for &x in o.graph.vertex_edges(u) {
                    if self.visited[x as usize] == stamp || !o.important.contains(x) {
                        continue;
                    }
                    let Some(id) = o.id_offset.checked_add(x + 1) else {
                        continue;
                    };
                    if self.is_used(id) {
                        continue;
                    }
                    self.visited[x as usize] = stamp;
                    let ends = edges[x as usize].v;
                    let far = if ends[0] == u { ends[1] } else { ends[0] };
                    if let Some(t) = self.linkable(id) {
                        let (n, f) = if ends[0] == u { (0, 1) } else { (1, 0) };
                        let short_gap = u == vertex || near_end(t.edge.p[n]);
                        let turn = self.direction(object, t.edge.p[f] - t.edge.p[n]);
                        if short_gap
                            && turn_below(direction, turn, cos_max)
                            && !self.reserved(object, x)
                        {
                            found = Some((x, u));
                            break 'depth;
                        }
                        // Too sharp a turn, too long a skip or another chain's: no deeper.
                        continue;
                    }
                    let sub_pixel = o.vertices.and_then(|v| Some((v.pixel(u)?, v.pixel(far)?)));
                    match sub_pixel {
                        Some((a, b)) if a.distance(b) < SUB_PIXEL_PX && near_end(b) => {
                            frontier.push(far)
                        }
                        _ => next.push(far),
                    }
                }
            }
            if next.is_empty() {
                break;
            }
            std::mem::swap(&mut frontier, &mut next);
        }
        self.frontier = frontier;
        self.next = next;
        found
    }
}

/// A polyline's first (head) or last (tail) end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum End {
    Head = 0,
    Tail = 1,
}

/// The open polyline ends of a frame by (object, vertex), each vertex's in the order they
/// were added (a search from an end takes the first it meets).
struct OpenEnds {
    /// (polyline, end, the next entry at the same vertex or [`OpenEnds::LAST`]).
    entries: Vec<(usize, End, u32)>,
    /// Per vertex: its first and last entries.
    at_vertex: HashMap<(usize, u32), (u32, u32), BuildHasherDefault<VertexHasher>>,
}

/// A multiplicative hash of (object, vertex) keys, as rustc's own `FxHasher`: the linker looks
/// up thousands of them a frame, where SipHash's resistance to chosen keys buys nothing and
/// cost a fifth of what the chain memory adds to the analysis.
#[derive(Default)]
struct VertexHasher(u64);

impl VertexHasher {
    fn add(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

impl Hasher for VertexHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.add(u64::from(b));
        }
    }

    fn write_u32(&mut self, n: u32) {
        self.add(u64::from(n));
    }

    fn write_usize(&mut self, n: usize) {
        self.add(n as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

impl OpenEnds {
    const LAST: u32 = u32::MAX;

    /// Room for `ends` ends without growing.
    fn with_capacity(ends: usize) -> Self {
        Self {
            entries: Vec::with_capacity(ends),
            at_vertex: HashMap::with_capacity_and_hasher(ends, Default::default()),
        }
    }

    fn push(&mut self, vertex: (usize, u32), polyline: usize, end: End) {
        let k = self.entries.len() as u32;
        self.entries.push((polyline, end, Self::LAST));
        match self.at_vertex.entry(vertex) {
            Entry::Occupied(mut o) => {
                let last = &mut o.get_mut().1;
                self.entries[*last as usize].2 = k;
                *last = k;
            }
            Entry::Vacant(v) => {
                v.insert((k, k));
            }
        }
    }

    /// The ends at `vertex`.
    fn at(&self, vertex: (usize, u32)) -> impl Iterator<Item = (usize, End)> + '_ {
        let mut k = self
            .at_vertex
            .get(&vertex)
            .map_or(Self::LAST, |&(first, _)| first);
        std::iter::from_fn(move || {
            let &(polyline, end, next) = self.entries.get(k as usize)?;
            k = next;
            Some((polyline, end))
        })
    }
}

impl End {
    fn other(self) -> Self {
        match self {
            End::Head => End::Tail,
            End::Tail => End::Head,
        }
    }
}

impl Linker<'_> {
    /// The vertex at `end` of polyline `i`, with the direction pointing out of it there (along
    /// its end edge) and the end point.
    fn end_of(&self, i: usize, end: End) -> Option<(u32, Vec2, Vec2)> {
        let p = &self.out[i];
        let o = self.objects[self.out_objects[i]];
        let k = match end {
            End::Head => 0,
            End::Tail => p.edges.len().checked_sub(1)?,
        };
        let id = *p.edges.get(k)?;
        let local = id.checked_sub(o.id_offset + 1)?;
        let v = o.graph.edges().get(local as usize)?.v;
        let edge = self.traced.get(id)?.edge;
        // Travel runs from edge end `a` to end `b`.
        let (a, b) = if p.edge_reversed[k] { (1, 0) } else { (0, 1) };
        Some(match end {
            End::Head => (v[a], edge.p[a] - edge.p[b], *p.points.first()?),
            End::Tail => (v[b], edge.p[b] - edge.p[a], *p.points.last()?),
        })
    }

    /// Joins polylines whose open ends can be linked under the linker's rules (see [`link`]):
    /// in output order, each polyline's tail and then its head takes the first end met by a
    /// breadth-first search from its end vertex (through important edges in no polyline, as
    /// the linker steps over lost edges), and again from the joined polyline's new end.
    fn join_ends(&mut self) {
        let mut alive = vec![true; self.out.len()];
        // Counted when a search first meets the polyline: most are never met.
        let mut balance: Vec<Option<i64>> = vec![None; self.out.len()];
        let mut ends = OpenEnds::with_capacity(2 * self.out.len());
        for i in 0..self.out.len() {
            for end in [End::Head, End::Tail] {
                if self.open[i][end as usize] {
                    if let Some((v, _, _)) = self.end_of(i, end) {
                        ends.push((self.out_objects[i], v), i, end);
                    }
                }
            }
        }
        for i in 0..self.out.len() {
            for end in [End::Tail, End::Head] {
                while alive[i] && self.open[i][end as usize] {
                    let Some((j, other)) = self.partner(i, end, &alive, &mut balance, &ends) else {
                        break;
                    };
                    let mut joined = std::mem::take(&mut self.out[j]);
                    alive[j] = false;
                    // Orient the partner to run on from `end`.
                    let turned = (end == End::Tail) == (other == End::Tail);
                    if turned {
                        joined.reverse();
                    }
                    // Counted again from the joined edges when it is next needed.
                    balance[i] = None;
                    let far = self.open[j][other.other() as usize];
                    let mine = std::mem::take(&mut self.out[i]);
                    self.out[i] = match end {
                        End::Tail => {
                            let mut p = mine;
                            p.append(joined);
                            p
                        }
                        End::Head => {
                            joined.append(mine);
                            joined
                        }
                    };
                    self.open[i][end as usize] = far;
                    if far {
                        if let Some((v, _, _)) = self.end_of(i, end) {
                            ends.push((self.out_objects[i], v), i, end);
                        }
                    }
                }
            }
        }

        let mut k = 0;
        self.out.retain(|_| {
            k += 1;
            alive[k - 1]
        });
    }

    /// [`run_balance`] of polyline `i`: above 0, turning it round would run it against the way
    /// its edges ran in the previous frame.
    fn balance(&self, i: usize) -> i64 {
        run_balance(&self.objects[self.out_objects[i]], &self.out[i])
    }

    /// The first open end of another live polyline that `end` of polyline `i` may link to
    /// (`balance` holds [`Linker::balance`] of the polylines counted so far).
    fn partner(
        &mut self,
        i: usize,
        end: End,
        alive: &[bool],
        balance: &mut [Option<i64>],
        ends: &OpenEnds,
    ) -> Option<(usize, End)> {
        let object = self.out_objects[i];
        let o = self.objects[object];
        let (vertex, out_dir, point) = self.end_of(i, end)?;
        let out_dir = self.direction(object, out_dir);
        let cos_max = self.turns[object].link;
        let max_skip_sq = o.params.max_skip_px * o.params.max_skip_px;
        let stamp = self.new_stamp();
        let mut frontier = std::mem::take(&mut self.frontier);
        let mut next = std::mem::take(&mut self.next);
        frontier.clear();
        frontier.push(vertex);
        let mut found = None;
        'depth: for _ in 0..o.params.depth.max(1) {
            next.clear();
            let mut k = 0;
            while k < frontier.len() {
                let u = frontier[k];
                k += 1;
                // Where `u` projects, once it is needed.
                let mut at_u = None;
                for (j, other) in ends.at((object, u)) {
                    if j == i || !alive[j] || !self.open[j][other as usize] {
                        continue;
                    }
                    // Meeting head to head or tail to tail, the partner is turned round: not
                    // when that runs it against the way its edges ran in the previous frame.
                    if (end == End::Tail) == (other == End::Tail)
                        && *balance[j].get_or_insert_with(|| self.balance(j)) > 0
                    {
                        continue;
                    }
                    let Some((w, d, q)) = self.end_of(j, other) else {
                        continue;
                    };
                    let gap_ok = u == vertex || point.distance_squared(q) <= max_skip_sq;
                    // Into the partner: against its outward direction.
                    if w == u && gap_ok && turn_below(out_dir, -self.direction(object, d), cos_max)
                    {
                        found = Some((j, other));
                        break 'depth;
                    }
                }
                for &x in o.graph.vertex_edges(u) {
                    if self.visited[x as usize] == stamp || !o.important.contains(x) {
                        continue;
                    }
                    self.visited[x as usize] = stamp;
                    let Some(id) = o.id_offset.checked_add(x + 1) else {
                        continue;
                    };
                    // Drawn edges end the search; lost ones are stepped over.
                    if self.is_used(id) || self.linkable(id).is_some() {
                        continue;
                    }
                    let ends = o.graph.edges()[x as usize].v;
                    let far = if ends[0] == u { ends[1] } else { ends[0] };
                    // A partner's end must lie within the skip of this one: no need to look
                    // farther.
                    let at_u = *at_u.get_or_insert_with(|| o.vertices.and_then(|v| v.pixel(u)));
                    match at_u.zip(o.vertices.and_then(|v| v.pixel(far))) {
                        Some((_, b)) if point.distance_squared(b) > max_skip_sq => {}
                        Some((a, b)) if a.distance(b) < SUB_PIXEL_PX => frontier.push(far),
                        _ => next.push(far),
                    }
                }
            }
            if next.is_empty() {
                break;
            }
            std::mem::swap(&mut frontier, &mut next);
        }
        self.frontier = frontier;
        self.next = next;
        found
    }
}

/// How many more of `line`'s edges (of object `o`) run the way they ran in the previous frame
/// than against it (0 without memory).
pub(crate) fn run_balance(o: &LinkObject<'_>, line: &Polyline) -> i64 {
    let Some(previous) = o.previous else {
        return 0;
    };
    line.edges
        .iter()
        .zip(&line.edge_reversed)
        .filter_map(|(&e, &reversed)| {
            let was = previous.travelled_reversed(e.checked_sub(o.id_offset + 1)?)?;
            Some(if was == reversed { 1 } else { -1 })
        })
        .sum()
}

/// Whether the angle between `a` and `b` is below the angle whose cosine is `cos_max`;
/// true when either has no direction.
pub(crate) fn turn_below(a: Vec2, b: Vec2, cos_max: f32) -> bool {
    let (la, lb) = (a.length(), b.length());
    if la <= NO_DIRECTION_PX || lb <= NO_DIRECTION_PX {
        return true;
    }
    a.dot(b) / (la * lb) > cos_max
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    use glam::{Mat4, Vec3};

    use crate::camera::{Camera, PixelGrid, ProjectedEdge, Projection};
    use crate::important::kind;
    use crate::join::join_meeting_ends;
    use crate::lines::ObjectEdges;
    use crate::memory::tests::flat;
    use crate::memory::{ChainMemory, ObjectChains};
    use crate::mesh::Mesh;
    use crate::scan::{scan, IdImage};
    use crate::scene::{Object, Scene};
    use crate::trace::testing::paint_line;
    use crate::trace::TraceParams;

    const W: u32 = 48;
    const H: u32 = 32;
    const TRACE: TraceParams = TraceParams {
        search_width_px: 1,
        max_misses: 2,
    };

    fn params(depth: u32, max_angle_deg: f32) -> LinkParams {
        LinkParams {
            depth,
            max_angle_rad: max_angle_deg.to_radians(),
            max_skip_px: max_skip_px(TRACE.search_width_px, TRACE.max_misses),
            join_px: TRACE.search_width_px as f32 + 1.0,
        }
    }

    /// Looking along +z with y down the image: vertex (x, y, 0) at pixel (x, y).
    fn image_plane() -> Projector {
        let camera = Camera::look_at(
            Vec3::new(W as f32 / 2.0, H as f32 / 2.0, -10.0),
            Vec3::new(W as f32 / 2.0, H as f32 / 2.0, 0.0),
            Vec3::NEG_Y,
            Projection::Orthographic { height: H as f32 },
            1.0,
            20.0,
        )
        .unwrap();
        Projector::new(&camera, Mat4::IDENTITY, PixelGrid::output(W, H).unwrap())
    }

    /// Objects lying in the image plane: vertex (x, y) projects to pixel (x, y).
    struct Scenario {
        objects: Vec<(Arc<Mesh>, ImportantEdges)>,
        ids: Vec<u32>,
        trace: TraceParams,
        /// Whether the linker knows where the vertices project (as a renderer's does).
        vertices: bool,
    }

    impl Scenario {
        fn new() -> Self {
            Self {
                objects: Vec::new(),
                ids: vec![0; (W * H) as usize],
                trace: TRACE,
                vertices: false,
            }
        }

        /// Adds a flat object whose edges `important` (vertex pairs) are important.
        fn add(&mut self, points: &[[f32; 2]], triangles: &[[u32; 3]], important: &[(u32, u32)]) {
            self.add_kind(points, triangles, important, kind::BOUNDARY);
        }

        /// [`Scenario::add`], the important edges of kind `flag`.
        fn add_kind(
            &mut self,
            points: &[[f32; 2]],
            triangles: &[[u32; 3]],
            important: &[(u32, u32)],
            flag: u8,
        ) {
            let positions: Vec<[f32; 3]> = points.iter().map(|p| [p[0], p[1], 0.0]).collect();
            let mesh = Mesh::new(&positions, triangles).unwrap();
            let mut flags = vec![0u8; mesh.edges().len()];
            for &(a, b) in important {
                flags[local(&mesh, a, b) as usize] = flag;
            }
            let ids = (0..flags.len() as u32)
                .filter(|&e| flags[e as usize] != 0)
                .collect();
            let kinds = flags.iter().copied().filter(|&f| f != 0).collect();
            self.objects
                .push((Arc::new(mesh), ImportantEdges { ids, kinds, flags }));
        }

        fn offset(&self, object: usize) -> u32 {
            self.objects[..object]
                .iter()
                .map(|(m, _)| m.edges().len() as u32)
                .sum()
        }

        fn global(&self, object: usize, a: u32, b: u32) -> u32 {
            self.offset(object) + local(&self.objects[object].0, a, b) + 1
        }

        fn projected(&self, object: usize, e: u32) -> ProjectedEdge {
            let mesh = &self.objects[object].0;
            let v = mesh.edges().edges()[e as usize].v;
            ProjectedEdge {
                p: v.map(|i| mesh.positions()[i as usize].truncate()),
                exact: [true, true],
            }
        }

        /// Draws edge a–b of `object` with its id, on the pixels the tracer walks.
        fn paint(&mut self, object: usize, a: u32, b: u32) {
            let id = self.global(object, a, b);
            let e = local(&self.objects[object].0, a, b);
            let [a, b] = self.projected(object, e).p;
            paint_line(&mut self.ids, W, a, b, id);
        }

        /// Clears pixels `xs` of row `y` (an occluder).
        fn erase(&mut self, xs: std::ops::Range<u32>, y: u32) {
            for x in xs {
                self.ids[(y * W + x) as usize] = 0;
            }
        }

        /// Scans, traces every visible edge, links and joins (as [`crate::lines::link_traced`]
        /// does), checking on the way that every traced
        /// segment lands in exactly one polyline (or, with remembered chains, with the other
        /// pieces of its edge) and no polyline mixes objects.
        fn link(&self, params: LinkParams) -> Vec<Polyline> {
            self.link_with(params, &[])
        }

        /// [`Scenario::link`] with `before` (polylines of this scenario in an earlier frame)
        /// remembered as the previous frame's chains.
        fn link_after(&self, params: LinkParams, before: &[Polyline]) -> Vec<Polyline> {
            let scene = Scene {
                objects: self
                    .objects
                    .iter()
                    .map(|(mesh, _)| Object::new(mesh.clone()))
                    .collect(),
                lights: vec![],
            };
            let edges: Vec<ObjectEdges> = (0..self.objects.len())
                .map(|i| ObjectEdges {
                    object: i as u32,
                    id_offset: self.offset(i),
                    important: self.objects[i].1.clone(),
                })
                .collect();
            let mut memory = ChainMemory::default();
            memory.carry(&scene, &edges, &flat(&scene), &mut before.to_vec());
            let previous: Vec<_> = (0..self.objects.len())
                .map(|i| memory.previous(i, &scene.objects[i]))
                .collect();
            self.link_with(params, &previous)
        }

        fn link_with(
            &self,
            params: LinkParams,
            previous: &[Option<&ObjectChains>],
        ) -> Vec<Polyline> {
            let image = IdImage::new(W, H, self.ids.clone()).unwrap();
            let total: u32 = self.offset(self.objects.len());
            let visible = scan(&image, total);
            let mut traced = TracedEdges::new();
            for &id in visible.ids() {
                let object = (0..self.objects.len())
                    .rev()
                    .find(|&o| self.offset(o) < id)
                    .unwrap();
                let e = id - self.offset(object) - 1;
                traced.trace(&image, id, &self.projected(object, e), self.trace);
            }
            let objects: Vec<LinkObject> = self
                .objects
                .iter()
                .enumerate()
                .map(|(i, (mesh, important))| LinkObject {
                    object: i as u32,
                    graph: mesh.edges(),
                    important,
                    id_offset: self.offset(i),
                    params,
                    vertices: self.vertices.then(|| VertexPixels {
                        positions: mesh.positions(),
                        projector: image_plane(),
                    }),
                    previous: previous.get(i).copied().flatten(),
                })
                .collect();
            let mut polylines = link(&objects, &traced, &visible);
            join_meeting_ends(&objects, &mut polylines);
            for t in traced.iter() {
                let uses = polylines
                    .iter()
                    .flat_map(|p| &p.edges)
                    .filter(|&&e| e == t.id)
                    .count();
                // Remembered chains may hold an edge's pieces together as one.
                let pieces = if previous.is_empty() {
                    t.segments.len()..=t.segments.len()
                } else {
                    t.segments.len().min(1)..=t.segments.len()
                };
                assert!(pieces.contains(&uses), "edge {} in {polylines:?}", t.id);
            }
            for p in &polylines {
                let o = p.object as usize;
                let range = self.offset(o)..self.offset(o + 1);
                assert!(p.edges.iter().all(|e| range.contains(&(e - 1))), "{p:?}");
                let mut sorted = p.edges.clone();
                sorted.sort_unstable();
                sorted.dedup();
                assert_eq!(sorted.len(), p.edges.len(), "an edge twice in {p:?}");
            }
            polylines
        }
    }

    /// Object, points and edges of each polyline.
    fn paths(lines: &[Polyline]) -> Vec<(u32, Vec<Vec2>, Vec<u32>)> {
        lines
            .iter()
            .map(|p| (p.object, p.points.clone(), p.edges.clone()))
            .collect()
    }

    fn local(mesh: &Mesh, a: u32, b: u32) -> u32 {
        let v = [a.min(b), a.max(b)];
        mesh.edges().edges().iter().position(|e| e.v == v).unwrap() as u32
    }

    fn pt(x: f32, y: f32) -> Vec2 {
        Vec2::new(x, y)
    }

    /// Four vertices 0–3 along row 4 (x = 2.5, 12.5, 22.5, 32.5), a strip of triangles below
    /// (vertices 4–6), the three top edges important.
    fn chain(s: &mut Scenario) {
        s.add(
            &[
                [2.5, 4.5],
                [12.5, 4.5],
                [22.5, 4.5],
                [32.5, 4.5],
                [7.5, 14.5],
                [17.5, 14.5],
                [27.5, 14.5],
            ],
            &[[0, 1, 4], [1, 2, 5], [2, 3, 6]],
            &[(0, 1), (1, 2), (2, 3)],
        );
    }

    const A: [Vec2; 4] = [
        Vec2::new(2.5, 4.5),
        Vec2::new(12.5, 4.5),
        Vec2::new(22.5, 4.5),
        Vec2::new(32.5, 4.5),
    ];

    fn painted_chain() -> Scenario {
        let mut s = Scenario::new();
        chain(&mut s);
        for (a, b) in [(0, 1), (1, 2), (2, 3)] {
            s.paint(0, a, b);
        }
        s
    }

    #[test]
    fn figure_5a_fully_visible_links_at_both_ends() {
        let s = painted_chain();
        let lines = s.link(params(1, 30.0));
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(lines[0].points, A.to_vec());
        assert_eq!(
            lines[0].edges,
            vec![s.global(0, 0, 1), s.global(0, 1, 2), s.global(0, 2, 3)]
        );
    }

    #[test]
    fn figure_5b_touching_neither_end_is_its_own_polyline() {
        let mut s = painted_chain();
        s.erase(12..15, 4);
        s.erase(20..23, 4);
        let lines = s.link(params(1, 30.0));
        let (e0, e1, e2) = (s.global(0, 0, 1), s.global(0, 1, 2), s.global(0, 2, 3));
        assert_eq!(
            paths(&lines),
            vec![
                // In the order started; the middle piece, found from e0, after e0's own.
                (0, vec![A[0], A[1]], vec![e0]),
                (0, vec![pt(15.5, 4.5), pt(19.5, 4.5)], vec![e1]),
                (0, vec![A[2], A[3]], vec![e2]),
            ]
        );
    }

    #[test]
    fn figure_5c_two_segments_each_link_at_their_end() {
        let mut s = painted_chain();
        s.erase(16..19, 4);
        let lines = s.link(params(1, 30.0));
        let (e0, e1, e2) = (s.global(0, 0, 1), s.global(0, 1, 2), s.global(0, 2, 3));
        assert_eq!(
            paths(&lines),
            vec![
                (0, vec![A[0], A[1], pt(15.5, 4.5)], vec![e0, e1]),
                (0, vec![pt(19.5, 4.5), A[2], A[3]], vec![e1, e2]),
            ]
        );
    }

    #[test]
    fn only_the_outer_piece_of_an_edge_is_held_at_its_vertex() {
        // Edge 1–2 traced in two pieces, the inner one ending 5 px (within the skip) short of
        // vertex 2, where the outer piece links on: remembered, the same view links the same
        // way, rather than stretching the inner piece onto vertex 2 and joining the two lines.
        let mut s = painted_chain();
        s.trace = TraceParams {
            search_width_px: 3,
            max_misses: 1,
        };
        let params = LinkParams {
            max_skip_px: max_skip_px(3, 1),
            ..params(1, 30.0)
        };
        s.erase(18..20, 4);
        let first = s.link(params);
        let (e0, e1, e2) = (s.global(0, 0, 1), s.global(0, 1, 2), s.global(0, 2, 3));
        assert_eq!(
            paths(&first),
            vec![
                (0, vec![A[0], A[1], pt(17.5, 4.5)], vec![e0, e1]),
                (0, vec![pt(20.5, 4.5), A[2], A[3]], vec![e1, e2]),
            ]
        );
        assert!(A[2].distance(pt(17.5, 4.5)) <= params.max_skip_px);
        assert_eq!(paths(&s.link_after(params, &first)), paths(&first));
    }

    #[test]
    fn a_stroke_joined_at_a_vertex_holds_there_across_up_to_two_skips_of_lost_pixels() {
        let whole = painted_chain().link(params(1, 30.0));
        assert_eq!(whole.len(), 1, "{whole:?}");
        // Edge 1–2 loses its last 7 px before vertex 2 (the skip is 4): a fresh linker splits
        // the line there, the chain that went on at vertex 2 holds.
        let mut lost = painted_chain();
        lost.erase(15..22, 4);
        assert_eq!(lost.link(params(1, 30.0)).len(), 2);
        assert_eq!(
            paths(&lost.link_after(params(1, 30.0), &whole)),
            paths(&whole)
        );
        // 9 px, more than two skips: split.
        let mut far = painted_chain();
        far.erase(13..22, 4);
        assert_eq!(far.link_after(params(1, 30.0), &whole).len(), 2);
    }

    #[test]
    fn a_gap_opening_inside_an_edge_drawn_whole_holds_closed_until_wider_than_two_skips() {
        let whole = painted_chain().link(params(1, 30.0));
        assert_eq!(whole.len(), 1, "{whole:?}");
        // Three pixels lost in the middle of edge 1–2: pieces 4 px apart (the skip).
        let mut narrow = painted_chain();
        narrow.erase(16..19, 4);
        let split = narrow.link(params(1, 30.0));
        assert_eq!(split.len(), 2, "{split:?}");
        let held = narrow.link_after(params(1, 30.0), &whole);
        assert_eq!(paths(&held), paths(&whole));
        // Once the stroke has split, it stays split until the trace closes the gap itself.
        assert_eq!(
            paths(&narrow.link_after(params(1, 30.0), &split)),
            paths(&split)
        );
        // Six pixels lost, pieces 7 px apart: within two skips, held too.
        let mut wider = painted_chain();
        wider.erase(14..20, 4);
        assert_eq!(wider.link(params(1, 30.0)).len(), 2);
        assert_eq!(
            paths(&wider.link_after(params(1, 30.0), &whole)),
            paths(&whole)
        );
        // Pieces 11 px apart inside an 18 px edge: wider than two skips, it opens.
        let long = three_in_line(30.5, true);
        let whole = long.link(params(1, 30.0));
        assert_eq!(whole.len(), 1, "{whole:?}");
        let mut wide = long;
        wide.erase(16..26, 4);
        assert_eq!(wide.link_after(params(1, 30.0), &whole).len(), 2);
    }

    #[test]
    fn figure_5d_one_segment_links_and_one_stands_alone() {
        let mut s = painted_chain();
        s.erase(15..18, 4);
        s.erase(20..23, 4);
        let lines = s.link(params(1, 30.0));
        let (e0, e1, e2) = (s.global(0, 0, 1), s.global(0, 1, 2), s.global(0, 2, 3));
        assert_eq!(
            paths(&lines),
            vec![
                (0, vec![A[0], A[1], pt(14.5, 4.5)], vec![e0, e1]),
                (0, vec![pt(18.5, 4.5), pt(19.5, 4.5)], vec![e1]),
                (0, vec![A[2], A[3]], vec![e2]),
            ]
        );
    }

    /// Three edges in a line east, 0–1, 1–2 (ending at `x2`) and 2–3, painted but for the
    /// middle one unless `middle`.
    fn three_in_line(x2: f32, middle: bool) -> Scenario {
        let mut s = Scenario::new();
        s.add(
            &[
                [2.5, 4.5],
                [12.5, 4.5],
                [x2, 4.5],
                [x2 + 10.0, 4.5],
                [12.5, 14.5],
            ],
            &[[0, 1, 4], [1, 2, 4], [2, 3, 4]],
            &[(0, 1), (1, 2), (2, 3)],
        );
        s.paint(0, 0, 1);
        if middle {
            s.paint(0, 1, 2);
        }
        s.paint(0, 2, 3);
        s
    }

    #[test]
    fn a_chain_replays_past_a_short_edge_lost_between_two_drawn_ones() {
        // Depth 1: a fresh linker cannot reach 2–3 across the lost 1–2; the chain that ran
        // through it last frame steps over it while the gap is within reach.
        let before = three_in_line(14.5, true).link(params(1, 30.0));
        assert_eq!(before.len(), 1, "{before:?}");
        let lost = three_in_line(14.5, false);
        assert_eq!(lost.link(params(1, 30.0)).len(), 2);
        let (e0, e2) = (lost.global(0, 0, 1), lost.global(0, 2, 3));
        assert_eq!(
            paths(&lost.link_after(params(1, 30.0), &before)),
            vec![(
                0,
                vec![pt(2.5, 4.5), pt(12.5, 4.5), pt(14.5, 4.5), pt(24.5, 4.5)],
                vec![e0, e2]
            )]
        );
        // A lost edge longer than two skips (12 px against 8) is a gap the chain must not
        // cross where the linker does not know how long the edge is on screen...
        let before = three_in_line(24.5, true).link(params(1, 30.0));
        assert_eq!(before.len(), 1, "{before:?}");
        let mut long = three_in_line(24.5, false);
        assert_eq!(long.link_after(params(1, 30.0), &before).len(), 2);
        // ...and where it does, a gap longer than two skips plus the lost edge.
        long.vertices = true;
        assert_eq!(long.link_after(params(1, 30.0), &before).len(), 1);
        // Most of 0–1 hidden too (too far from vertex 1 to be held there): its end 21 px from
        // vertex 2, 9 more than the lost edge.
        let mut far = three_in_line(24.5, false);
        far.vertices = true;
        far.erase(4..13, 4);
        assert_eq!(far.link_after(params(1, 30.0), &before).len(), 2);
    }

    /// A right-angle turn at vertex 1, then straight on east from vertex 2.
    fn corner(depth_beyond: bool) -> Scenario {
        let mut s = Scenario::new();
        s.add(
            &[[2.5, 4.5], [12.5, 4.5], [12.5, 14.5], [22.5, 14.5]],
            &[[0, 1, 2], [1, 3, 2]],
            &[(0, 1), (1, 2), (2, 3)],
        );
        s.paint(0, 0, 1);
        s.paint(0, 1, 2);
        if depth_beyond {
            s.paint(0, 2, 3);
        }
        s
    }

    #[test]
    fn the_angle_limit_decides_a_right_angle() {
        let s = corner(false);
        let sharp = s.link(params(1, 60.0));
        assert_eq!(sharp.len(), 2, "{sharp:?}");
        let wide = s.link(params(1, 100.0));
        assert_eq!(wide.len(), 1, "{wide:?}");
        assert_eq!(
            wide[0].points,
            vec![pt(2.5, 4.5), pt(12.5, 4.5), pt(12.5, 14.5)]
        );
    }

    #[test]
    fn a_link_of_the_previous_frame_holds_a_little_past_the_angle_limit() {
        let s = corner(false);
        let before = s.link(params(1, 100.0));
        assert_eq!(before.len(), 1, "{before:?}");
        // The right angle is 5 degrees past an 85 degree limit: alone it splits, remembered it
        // holds; 15 degrees past, it splits either way.
        assert_eq!(s.link(params(1, 85.0)).len(), 2);
        assert_eq!(
            paths(&s.link_after(params(1, 85.0), &before)),
            paths(&before)
        );
        assert_eq!(s.link_after(params(1, 75.0), &before).len(), 2);
    }

    #[test]
    fn an_edge_rejected_for_its_angle_is_not_searched_through() {
        // East along 0–1; 1–2 turns south (rejected); 2–3 runs east again, reachable at
        // depth 2 only through 1–2. It must not be linked to 0–1.
        let s = corner(true);
        let lines = s.link(params(2, 60.0));
        let first = s.global(0, 0, 1);
        let with_first = lines.iter().find(|p| p.edges.contains(&first)).unwrap();
        assert_eq!(with_first.edges, vec![first], "{lines:?}");
    }

    /// Like [`chain`], but the middle edge 1–2 is `middle` pixels long.
    fn chain_with_middle(s: &mut Scenario, middle: f32) {
        let x2 = 12.5 + middle;
        s.add(
            &[
                [2.5, 4.5],
                [12.5, 4.5],
                [x2, 4.5],
                [x2 + 10.0, 4.5],
                [7.5, 14.5],
                [12.5 + 0.5 * middle, 14.5],
                [x2 + 5.0, 14.5],
            ],
            &[[0, 1, 4], [1, 2, 5], [2, 3, 6]],
            &[(0, 1), (1, 2), (2, 3)],
        );
    }

    #[test]
    fn depth_2_steps_over_an_edge_lost_at_low_resolution_and_depth_1_does_not() {
        // Edge 1–2 is two pixels long and absent from the image (its pixels went to its
        // neighbours), within the 4-pixel bound of search width 1 and 2 misses.
        let mut s = Scenario::new();
        chain_with_middle(&mut s, 2.0);
        s.paint(0, 0, 1);
        s.paint(0, 2, 3);
        let (e0, e2) = (s.global(0, 0, 1), s.global(0, 2, 3));
        assert_eq!(s.link(params(1, 30.0)).len(), 2);
        let lines = s.link(params(2, 30.0));
        assert_eq!(
            paths(&lines),
            vec![(
                0,
                vec![A[0], A[1], pt(14.5, 4.5), pt(24.5, 4.5)],
                vec![e0, e2]
            )]
        );
    }

    #[test]
    fn a_hidden_edge_long_on_screen_is_not_stepped_over() {
        // Edge 1–2 is 10 pixels long and absent: hidden, not lost. Joining 0–1 to 2–3 would
        // draw a stroke over whatever hides it.
        let mut s = Scenario::new();
        chain(&mut s);
        s.paint(0, 0, 1);
        s.paint(0, 2, 3);
        let (e0, e2) = (s.global(0, 0, 1), s.global(0, 2, 3));
        let lines = s.link(params(3, 30.0));
        assert_eq!(
            paths(&lines),
            vec![
                (0, vec![A[0], A[1]], vec![e0]),
                (0, vec![A[2], A[3]], vec![e2]),
            ]
        );
        // Just over the bound is too far; at it, the link is made.
        let bound = max_skip_px(TRACE.search_width_px, TRACE.max_misses);
        for (middle, count) in [(bound + 0.25, 2), (bound, 1)] {
            let mut s = Scenario::new();
            chain_with_middle(&mut s, middle);
            s.paint(0, 0, 1);
            s.paint(0, 2, 3);
            assert_eq!(s.link(params(3, 30.0)).len(), count, "middle {middle}");
        }
    }

    #[test]
    fn a_skipped_path_is_bounded_by_its_straight_gap_through_several_edges() {
        // Depth 3 through two absent edges 1–2 and 2–3 (each 2 pixels, 4 in all): linked at
        // a 4-pixel bound, not at a 3-pixel one.
        let mut s = Scenario::new();
        s.add(
            &[
                [2.5, 4.5],
                [12.5, 4.5],
                [14.5, 4.5],
                [16.5, 4.5],
                [26.5, 4.5],
                [8.5, 14.5],
                [14.5, 14.5],
                [21.5, 14.5],
            ],
            &[[0, 1, 5], [1, 2, 6], [2, 3, 6], [3, 4, 7]],
            &[(0, 1), (1, 2), (2, 3), (3, 4)],
        );
        s.paint(0, 0, 1);
        s.paint(0, 3, 4);
        assert_eq!(s.link(params(3, 30.0)).len(), 1);
        let tight = LinkParams {
            max_skip_px: 3.0,
            ..params(3, 30.0)
        };
        assert_eq!(s.link(tight).len(), 2);
        // Two absent edges need depth 3.
        assert_eq!(s.link(params(2, 30.0)).len(), 2);
    }

    #[test]
    fn the_search_only_steps_through_important_edges() {
        let mut s = Scenario::new();
        s.add(
            &[
                [2.5, 4.5],
                [12.5, 4.5],
                [22.5, 4.5],
                [32.5, 4.5],
                [7.5, 14.5],
                [17.5, 14.5],
                [27.5, 14.5],
            ],
            &[[0, 1, 4], [1, 2, 5], [2, 3, 6]],
            &[(0, 1), (2, 3)],
        );
        s.paint(0, 0, 1);
        s.paint(0, 2, 3);
        assert_eq!(s.link(params(5, 30.0)).len(), 2);
    }

    #[test]
    fn links_never_cross_objects() {
        // Two copies of the chain in the same place: object 0 shows edge 0–1, object 1 shows
        // edge 1–2. Collinear and sharing a projected vertex, but on different meshes.
        let mut s = Scenario::new();
        chain(&mut s);
        chain(&mut s);
        s.paint(0, 0, 1);
        s.paint(1, 1, 2);
        let lines = s.link(params(3, 30.0));
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert_eq!(lines[0].edges, vec![s.global(0, 0, 1)]);
        assert_eq!(
            (lines[1].object, lines[1].edges.clone()),
            (1, vec![s.global(1, 1, 2)])
        );
        // The same two edges on one object do link.
        let mut one = Scenario::new();
        chain(&mut one);
        one.paint(0, 0, 1);
        one.paint(0, 1, 2);
        assert_eq!(one.link(params(3, 30.0)).len(), 1);
    }

    #[test]
    fn each_edge_is_linked_once_at_a_fork() {
        // West edge 0–1 meets two east edges 1–2 and 1–3 within the angle limit.
        let mut s = Scenario::new();
        s.add(
            &[
                [4.5, 10.5],
                [20.5, 10.5],
                [40.5, 10.5],
                [40.5, 20.5],
                [12.5, 2.5],
            ],
            &[[0, 1, 4], [1, 2, 3]],
            &[(0, 1), (1, 2), (1, 3)],
        );
        s.paint(0, 0, 1);
        s.paint(0, 1, 2);
        s.paint(0, 1, 3);
        let lines = s.link(params(1, 45.0));
        assert_eq!(lines.len(), 2, "{lines:?}");
        // The first valid link in ascending edge order wins; the other is alone.
        assert_eq!(lines[0].edges, vec![s.global(0, 0, 1), s.global(0, 1, 2)]);
        assert_eq!(lines[1].edges, vec![s.global(0, 1, 3)]);
    }

    #[test]
    fn a_closed_loop_is_one_polyline() {
        let mut s = Scenario::new();
        s.add(
            &[[4.5, 4.5], [24.5, 4.5], [24.5, 24.5], [4.5, 24.5]],
            &[[0, 1, 2], [0, 2, 3]],
            &[(0, 1), (1, 2), (2, 3), (3, 0)],
        );
        for (a, b) in [(0, 1), (1, 2), (2, 3), (3, 0)] {
            s.paint(0, a, b);
        }
        let lines = s.link(params(1, 100.0));
        assert_eq!(lines.len(), 1, "{lines:?}");
        let points = &lines[0].points;
        assert_eq!(points.len(), 5);
        assert_eq!(points.first(), points.last());
        assert_eq!(lines[0].edges.len(), 4);
    }

    #[test]
    fn a_line_started_in_its_middle_extends_both_ways() {
        // Path 2 → 0 → 1 → 3: edge (0, 1), the lowest id, lies in the middle.
        let mut s = Scenario::new();
        s.add(
            &[
                [17.5, 4.5],
                [27.5, 4.5],
                [7.5, 4.5],
                [37.5, 4.5],
                [22.5, 14.5],
            ],
            &[[2, 0, 4], [0, 1, 4], [1, 3, 4]],
            &[(2, 0), (0, 1), (1, 3)],
        );
        for (a, b) in [(2, 0), (0, 1), (1, 3)] {
            s.paint(0, a, b);
        }
        let lines = s.link(params(1, 30.0));
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(
            lines[0].points,
            vec![pt(7.5, 4.5), pt(17.5, 4.5), pt(27.5, 4.5), pt(37.5, 4.5)]
        );
        assert_eq!(
            lines[0].edges,
            vec![s.global(0, 2, 0), s.global(0, 0, 1), s.global(0, 1, 3)]
        );
    }

    #[test]
    fn linking_is_deterministic() {
        let mut s = painted_chain();
        s.erase(16..19, 4);
        let first = s.link(params(3, 60.0));
        for _ in 0..3 {
            assert_eq!(s.link(params(3, 60.0)), first);
        }
    }

    #[test]
    fn depth_0_links_nothing() {
        let s = painted_chain();
        assert_eq!(s.link(params(0, 90.0)).len(), 3);
    }

    /// Two important edges of kind `flag`: 0–1 along row 8 from x = 2 to 20, and 2–3 from
    /// `b[0]` to `b[1]`, joined only through unimportant faces (`connected`) or not at all:
    /// pieces of one outline that meet on screen but not in the mesh.
    fn pieces_apart(b: [[f32; 2]; 2], flag: u8, connected: bool) -> Scenario {
        let mut s = Scenario::new();
        let points = [
            [2.0, 8.0],
            [20.0, 8.0],
            b[0],
            b[1],
            [2.0, 20.0],
            [40.0, 24.0],
            [21.0, 26.0],
        ];
        let bridged: &[[u32; 3]] = &[[0, 1, 4], [1, 6, 4], [1, 2, 6], [2, 5, 6], [2, 3, 5]];
        let apart: &[[u32; 3]] = &[[0, 1, 4], [2, 3, 5]];
        let triangles = if connected { bridged } else { apart };
        s.add_kind(&points, triangles, &[(0, 1), (2, 3)], flag);
        s.paint(0, 0, 1);
        s.paint(0, 2, 3);
        s
    }

    /// [`pieces_apart`], the second piece starting 1.5 px beyond vertex 1 and running to
    /// `b_end`.
    fn meeting_pieces(b_end: [f32; 2], flag: u8, connected: bool) -> Scenario {
        pieces_apart([[21.5, 8.0], b_end], flag, connected)
    }

    #[test]
    fn outline_pieces_that_meet_on_screen_are_one_stroke() {
        let s = meeting_pieces([40.0, 8.0], kind::SILHOUETTE, true);
        let lines = s.link(params(3, 30.0));
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(lines[0].edges, vec![s.global(0, 0, 1), s.global(0, 2, 3)]);
        assert_eq!(
            lines[0].points,
            vec![pt(2.0, 8.0), pt(20.0, 8.0), pt(21.5, 8.0), pt(40.0, 8.0)]
        );
    }

    #[test]
    fn meeting_ends_that_turn_or_lie_on_creases_or_other_parts_stay_apart() {
        let cases = [
            (
                "a right angle",
                meeting_pieces([21.5, 28.0], kind::SILHOUETTE, true),
            ),
            ("creases", meeting_pieces([40.0, 8.0], kind::CREASE, true)),
            (
                "separate parts",
                meeting_pieces([40.0, 8.0], kind::SILHOUETTE, false),
            ),
        ];
        for (case, s) in cases {
            assert_eq!(s.link(params(3, 30.0)).len(), 2, "{case}");
        }
    }

    #[test]
    fn ends_side_by_side_are_not_joined_back_over_themselves() {
        let s = pieces_apart([[19.0, 10.0], [40.0, 10.0]], kind::SILHOUETTE, true);
        assert_eq!(s.link(params(3, 30.0)).len(), 2);
    }

    #[test]
    fn a_joined_outline_seen_again_is_the_same_stroke_marked_as_an_image_join() {
        let s = meeting_pieces([40.0, 8.0], kind::SILHOUETTE, true);
        let first = s.link(params(3, 30.0));
        assert_eq!(first[0].image_joins, vec![1]);
        let again = s.link_after(params(3, 30.0), &first);
        assert_eq!(paths(&again), paths(&first));
        assert_eq!(again[0].image_joins, vec![1]);
    }

    #[test]
    fn a_join_of_last_frame_holds_across_a_gap_too_wide_for_a_new_one() {
        let near = meeting_pieces([40.0, 8.0], kind::SILHOUETTE, true);
        let joined = near.link(params(3, 30.0));
        assert_eq!(joined.len(), 1);
        // The second piece's near end 3.5 px from the first's: beyond a new join's reach (the
        // search width + 1 = 2 px here), within a held one's.
        let apart = pieces_apart([[23.5, 8.0], [40.0, 8.0]], kind::SILHOUETTE, true);
        assert_eq!(apart.link(params(3, 30.0)).len(), 2);
        let held = apart.link_after(params(3, 30.0), &joined);
        assert_eq!(held.len(), 1, "{held:?}");
        assert_eq!(held[0].image_joins, vec![1]);
    }

    #[test]
    fn image_joins_follow_a_polyline_turned_round_and_appended() {
        let s = meeting_pieces([40.0, 8.0], kind::SILHOUETTE, true);
        let mut line = s.link(params(3, 30.0)).remove(0);
        line.reverse();
        assert_eq!(line.image_joins, vec![1]);
        let mut head = line.clone();
        head.append(line);
        assert_eq!(head.image_joins, vec![1, 3]);
    }
}
