//! Chain memory: what a renderer keeps of each object's chains from one frame to the next, so
//! strokes hold together and hold still in motion (after Kalnins et al., "Coherent stylized
//! silhouettes", 2003).
//!
//! The next frame's linker links these chains again first, keeping each remembered link while
//! the paper's rules still allow it and leaving remembered edges to their own chain (see
//! [`crate::link::link`]). After linking, [`ChainMemory::carry`] matches the new chains to the
//! old ones by the edges they share: a matched chain keeps its stroke id and direction, and
//! its brush coordinate origin is chosen by a robust vote (the median) over the shared edges,
//! so that they keep their place along the brush. An end on the same edge as last frame stays
//! where it was along the edge while the traced end is within [`END_HOLD_PX`] of it, and
//! otherwise follows it at that distance, a few pixels a frame at most; an end that grew past
//! its old edge comes out along the new edges at that pace or half of what it withholds a
//! frame, whichever is more, so a growing outline's ink is held back a frame or two, not more.
//! A short chain that shares no edge with the frame before waits a frame before it is drawn,
//! so pieces of an outline that flash into the id image for one frame do not blink.

use glam::Vec2;

use crate::lines::{self, ObjectEdges};
use crate::link::Polyline;
use crate::params::LineParams;
use crate::scene::{Object, Scene};
use crate::strips::StrokePath;

/// How far (output pixels along its edge) a stroke end may stay behind where it was traced.
/// Where an occluding outline crosses an edge at a shallow angle, or an edge near the outline
/// is now whole and now partly hidden in the id image, the end of its visible part moves by a
/// few pixels from frame to frame, back and forth; the held end absorbs that and follows real
/// motion smoothly, this far behind.
pub const END_HOLD_PX: f32 = 2.0;

/// The share of the minimum stroke length a chain drawn last frame may lose and still be
/// drawn: strokes near the minimum would otherwise flicker as their length wavers.
const LENGTH_GRACE: f32 = 0.5;

/// The length (output pixels) a chain sharing no edge with the previous frame's must have to
/// be drawn at once; a shorter one is drawn from its [`NEW_CHAIN_FRAMES`]th frame on, if it is
/// still there. Short pieces of an outline that are in the id image for a frame or two (most
/// of those that appear at all) would otherwise blink.
const NEW_CHAIN_MIN_PX: f32 = 16.0;
/// From the third frame: waiting one frame more than the second took ends moving > 3 px at a
/// 0.25° orbit from 5.50 to 5.19 % on the teapot, 5.41 to 5.11 % on spot (Rust bench); a
/// fourth frame gains almost nothing more (5.15, 5.10 %).
const NEW_CHAIN_FRAMES: u32 = 3;

/// The most (output pixels along its edge) a held stroke end moves in a frame: an end whose
/// traced place wavers by more than the hold follows it this slowly, so it does not jump.
const END_STEP_PX: f32 = 2.0;

/// The share of what a grown end still withholds that it gives out each frame, at the least
/// (and at least [`END_STEP_PX`]): a stroke whose outline grows faster than the step, as at a
/// 1° orbit, would otherwise withhold the ink for many frames. At 1° steps (640×360) it took
/// the bunny's recall in motion from 0.988 to 0.994 at azimuth 120 (fresh: 0.994) and the
/// cow's from 0.979 to 0.991 at 240 (0.995); at 0.25°, ends moving > 3 px went 2.91 → 3.23 a
/// frame on spot and 7.80 → 9.26 on the trumpet.
const GROWTH_CATCH_UP: f32 = 0.5;

/// Beyond this (output pixels along the edge) an end has moved for real (its visible part
/// grew or shrank) and is taken as traced.
const END_SNAP_PX: f32 = 8.0;

/// A chain that grew at an end by more than this (output pixels of path) since last frame is
/// drawn as traced; less, and its end comes out along the new edges (see `hold_growth`),
/// [`END_HOLD_PX`] behind the traced end.
const GROWTH_SNAP_PX: f32 = 32.0;

/// How many edges (from an end inwards) are looked through for the edge a chain ended on
/// last frame.
const GROWTH_MAX_EDGES: usize = 8;

/// Shared edges at least this far apart along a stroke (output pixels) measure how much its
/// brush must stretch to stay on them; closer ones measure the trace's noise.
const STRETCH_SPAN_PX: f32 = 8.0;

/// The share of a brush's stretch given up each frame, so that a stroke that stops
/// lengthening or shortening slowly returns to the brush's own scale (a stroke of 200 px
/// stretched by 2 % slides 0.08 px a frame at its far end for it).
const STRETCH_EASE: f32 = 0.02;

/// The most a brush is stretched or squeezed along a stroke: beyond it the texture would
/// visibly change scale, and the stroke slides instead.
const MAX_STRETCH: f32 = 0.25;

/// Ends on edges shorter than this (output pixels) are not held.
const MIN_EDGE_PX: f32 = 0.01;

/// Added to how far apart a chain and a previous chain that was not drawn are, so that of
/// previous chains sharing as many edges with it a chain continues one that was drawn: a
/// short piece that was not drawn (pieces of one edge share its id) would otherwise hold it
/// back as new while the drawn stroke it continues vanishes.
const UNDRAWN_APART_PX: f32 = 1.0e6;

/// Where a mesh vertex of scene object `object` projects, in output pixels.
pub type VertexPixelsOf<'a> = dyn Fn(usize, u32) -> Option<Vec2> + 'a;

/// One chain of the previous frame.
#[derive(Debug, Clone, PartialEq)]
pub struct RememberedChain {
    /// Its stroke id.
    pub id: u64,
    /// Local edge ids of the object's mesh, in travel order.
    pub edges: Vec<u32>,
    /// Per edge: travelled from its end 1 to its end 0.
    pub reversed: Vec<bool>,
    /// Its first and last points (output pixels).
    pub ends: [Vec2; 2],
    /// The brush coordinate (output pixels) at its first point.
    pub origin_px: f32,
    /// Its brush's stretch (see [`Polyline::arc_stretch`]).
    pub stretch: f32,
    /// Per edge: the arc length (output pixels) from the first point to where its part began.
    pub arc_px: Vec<f32>,
    /// Where it ran across joins of ends that met on screen only ([`Polyline::image_joins`]).
    pub image_joins: Vec<u32>,
    /// Whether it was drawn (long enough).
    pub drawn: bool,
    /// How many frames in a row it has been remembered (1: it was new).
    pub frames: u32,
    /// Per end (first, last): where along its edge the end lay, as the fraction from the
    /// edge's end 0 (`None` for a closed chain).
    pub ends_along: [Option<f32>; 2],
}

/// One object's chains of the previous frame, with what they were made from.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ObjectChains {
    mesh: u64,
    params: LineParams,
    chains: Vec<RememberedChain>,
    /// Where each local edge lies in the chains, (chain, position) in chain order, for edge
    /// `e` at `places[place_start[e]..place_start[e + 1]]` (an edge traced in pieces is in
    /// several chains): looked up for every edge the linker and the carry touch, so indexed
    /// by edge rather than searched.
    place_start: Vec<u32>,
    places: Vec<(u32, u32)>,
}

impl ObjectChains {
    fn new(mesh: u64, params: LineParams, chains: Vec<RememberedChain>) -> Self {
        let edges = || chains.iter().flat_map(|chain| chain.edges.iter().copied());
        let slots = edges().max().map_or(0, |e| e as usize + 1);
        // Counts, summed into where each edge's places end, then filled backwards so that
        // each entry ends where its edge's places begin.
        let mut place_start = vec![0u32; slots + 1];
        for e in edges() {
            place_start[e as usize] += 1;
        }
        for k in 1..place_start.len() {
            place_start[k] += place_start[k - 1];
        }
        let mut places = vec![(0, 0); place_start[slots] as usize];
        for (c, chain) in chains.iter().enumerate().rev() {
            for (k, &e) in chain.edges.iter().enumerate().rev() {
                let slot = &mut place_start[e as usize];
                *slot -= 1;
                places[*slot as usize] = (c as u32, k as u32);
            }
        }
        Self {
            mesh,
            params,
            chains,
            place_start,
            places,
        }
    }

    /// Where local edge `edge` was: (chain, position) in chain order.
    fn places_of(&self, edge: u32) -> impl Iterator<Item = (usize, usize)> + '_ {
        let e = edge as usize;
        let span = match (self.place_start.get(e), self.place_start.get(e + 1)) {
            (Some(&from), Some(&to)) => from as usize..to as usize,
            _ => 0..0,
        };
        self.places[span]
            .iter()
            .map(|&(c, k)| (c as usize, k as usize))
    }

    /// The chains, in the order they were linked.
    pub fn chains(&self) -> &[RememberedChain] {
        &self.chains
    }

    /// The neighbour that local edge `edge` had in its previous chain at its end vertex
    /// `vertex` (`ends` are the edge's two vertices), if any, with the end of the neighbour
    /// (0 or 1) that the chain met there: a chain run the other way meets it where it left.
    /// Only links of the mesh: see [`ObjectChains::continuation_at`] for image joins too.
    pub fn neighbour_at(&self, edge: u32, ends: [u32; 2], vertex: u32) -> Option<(u32, usize)> {
        self.places_of(edge)
            .find_map(|(c, k)| match self.link_at(c, k, ends, vertex)? {
                (next, n, false) => Some((next, n)),
                _ => None,
            })
    }

    /// [`ObjectChains::neighbour_at`], or the edge the chain went on to there across a join of
    /// ends that met on screen (then true).
    pub fn continuation_at(
        &self,
        edge: u32,
        ends: [u32; 2],
        vertex: u32,
    ) -> Option<(u32, usize, bool)> {
        self.places_of(edge)
            .find_map(|(c, k)| self.link_at(c, k, ends, vertex))
    }

    /// Where chain `c` went on from its `k`th edge (with vertices `ends`) at `vertex`: the
    /// neighbour, its end the chain met, and whether that was an image join.
    fn link_at(
        &self,
        c: usize,
        k: usize,
        ends: [u32; 2],
        vertex: u32,
    ) -> Option<(u32, usize, bool)> {
        let chain = &self.chains[c];
        // The end the chain entered the edge from.
        let entry = if chain.reversed[k] { ends[1] } else { ends[0] };
        let joined_at = |j: usize| chain.image_joins.binary_search(&(j as u32)).is_ok();
        if vertex == entry {
            let j = k.checked_sub(1)?;
            Some((
                chain.edges[j],
                usize::from(!chain.reversed[j]),
                joined_at(k),
            ))
        } else {
            let j = k + 1;
            let next = *chain.edges.get(j)?;
            Some((next, usize::from(chain.reversed[j]), joined_at(j)))
        }
    }

    /// Whether the first chain holding local edge `edge` ran along it from its end 1.
    pub fn travelled_reversed(&self, edge: u32) -> Option<bool> {
        let (c, k) = self.places_of(edge).next()?;
        Some(self.chains[c].reversed[k])
    }

    /// Whether local edge `edge` was in exactly one place of the chains: traced in one piece.
    pub fn in_one_piece(&self, edge: u32) -> bool {
        let mut places = self.places_of(edge);
        places.next().is_some() && places.next().is_none()
    }

    /// Whether a chain ran across an image join from one of local edges `from` to one of
    /// `to`, each within `window` edges of it.
    pub fn image_joined(&self, from: &[u32], to: &[u32], window: usize) -> bool {
        let near = |k: usize, seam: usize| {
            if k < seam {
                (seam - k <= window).then_some(false)
            } else {
                (k - seam < window).then_some(true)
            }
        };
        from.iter().any(|&a| {
            self.places_of(a).any(|(c, k)| {
                self.chains[c].image_joins.iter().any(|&seam| {
                    let seam = seam as usize;
                    let Some(after) = near(k, seam) else {
                        return false;
                    };
                    to.iter().any(|&b| {
                        self.places_of(b)
                            .any(|(d, m)| d == c && near(m, seam) == Some(!after))
                    })
                })
            })
        })
    }

    /// Whether local edge `edge` was in one of the chains.
    pub fn remembers(&self, edge: u32) -> bool {
        self.places_of(edge).next().is_some()
    }

    /// Whether local edge `edge` was in one of the chains that were drawn.
    fn drew(&self, edge: u32) -> bool {
        self.places_of(edge).any(|(c, _)| self.chains[c].drawn)
    }
}

/// The chains of every object in the last frame a renderer drew, and the next stroke id.
#[derive(Debug, Clone, PartialEq)]
pub struct ChainMemory {
    objects: Vec<Option<ObjectChains>>,
    next_id: u64,
    /// What an object without remembered chains links with.
    none: ObjectChains,
}

impl Default for ChainMemory {
    fn default() -> Self {
        Self {
            objects: Vec::new(),
            next_id: 1,
            none: ObjectChains::default(),
        }
    }
}

impl ChainMemory {
    /// Forgets every chain; stroke ids start again from 1.
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// Whether no chain is remembered.
    pub fn is_empty(&self) -> bool {
        self.objects
            .iter()
            .all(|o| o.as_ref().is_none_or(|o| o.chains.is_empty()))
    }

    /// The chains scene object `index` drew last frame, if it still has the same mesh and
    /// line parameters (a changed mesh or line style starts it afresh).
    pub fn previous(&self, index: usize, object: &Object) -> Option<&ObjectChains> {
        self.objects
            .get(index)?
            .as_ref()
            .filter(|o| o.mesh == object.mesh.id() && o.params == object.lines.params)
    }

    /// [`ChainMemory::previous`], or no chains: what object `index` links with this frame.
    pub fn chains_for(&self, index: usize, object: &Object) -> &ObjectChains {
        self.previous(index, object).unwrap_or(&self.none)
    }

    /// Gives `polylines` (output pixels, as linked with this memory's hints) their stroke ids,
    /// brush origins and per-edge brush coordinates, then remembers them as the chains of
    /// this frame. `edges` are the frame's important edges (for the global → local ids).
    ///
    /// A new chain takes the id of the previous chain it shares the most edges with, the
    /// largest overlaps matched first, each previous chain once; ties go to the earlier
    /// chain. Its brush is fitted to keep the shared edges travelled the same way on their
    /// old brush coordinates (an origin and a stretch, see `carried_brush`). Unmatched chains
    /// get new ids. A matched chain's ends on the same edges as before are held (see
    /// [`END_HOLD_PX`]); `pixel_of` gives where each object's vertices project, to place them
    /// along their edges.
    pub fn carry(
        &mut self,
        scene: &Scene,
        edges: &[ObjectEdges],
        pixel_of: &VertexPixelsOf<'_>,
        polylines: &mut Vec<Polyline>,
    ) {
        let edges_of = lines::by_object(edges);
        let members = ObjectMembers::of(polylines, scene.objects.len());
        let mut next = Vec::with_capacity(scene.objects.len());
        let mut next_id = self.next_id;
        let mut path = StrokePath::default();
        let mut scratch = BrushScratch::default();
        let mut match_scratch = MatchScratch::default();
        let mut ranked: Vec<(usize, usize, Vec<f32>, Option<usize>)> = Vec::new();
        // Polylines continuing a previous chain come in its order, new ones after them.
        let mut order: Vec<(usize, usize, usize)> = (0..polylines.len())
            .map(|i| (usize::MAX, usize::MAX, i))
            .collect();
        for (index, object) in scene.objects.iter().enumerate() {
            let offset = edges_of
                .get(index)
                .copied()
                .flatten()
                .map_or(0, |e| e.id_offset);
            let local = |id: u32| id.wrapping_sub(offset).wrapping_sub(1);
            let width = object.lines.params.stroke_width_px;
            let mine = members.of_object(index);
            let previous = self.previous(index, object);
            let matches = match previous {
                Some(previous) => match_chains(
                    mine.iter().map(|&i| polylines[i].edges.as_slice()),
                    |e, out: &mut Vec<u32>| {
                        out.extend(previous.places_of(local(e)).map(|(c, _)| c as u32))
                    },
                    previous.chains.len(),
                    |m, c| {
                        let chain = &previous.chains[c];
                        let undrawn = if chain.drawn { 0.0 } else { UNDRAWN_APART_PX };
                        ends_apart(path_ends(&polylines[mine[m]]), chain.ends) + undrawn
                    },
                    &mut match_scratch,
                ),
                None => {
                    match_scratch.matched.clear();
                    match_scratch.matched.resize(mine.len(), None);
                    &match_scratch.matched
                }
            };
            let graph = object.mesh.edges();
            let edge_pixels = |local_edge: u32| {
                let edge = graph.edges().get(local_edge as usize)?;
                Some([pixel_of(index, edge.v[0])?, pixel_of(index, edge.v[1])?])
            };
            if let Some(previous) = previous {
                for (&i, &matched) in mine.iter().zip(matches) {
                    // A new stroke cut from an old chain runs its way too.
                    let along = matched.or_else(|| most_shared(previous, &polylines[i], local));
                    if along.is_some_and(|c| runs_against(previous, c, &polylines[i], local)) {
                        polylines[i].reverse();
                    }
                    let undrawn_young = |c: usize| {
                        let old = &previous.chains[c];
                        !old.drawn && old.frames + 1 < NEW_CHAIN_FRAMES
                    };
                    if along.is_none() || matched.is_some_and(undrawn_young) {
                        polylines[i].min_length_offset_px =
                            (NEW_CHAIN_MIN_PX - object.lines.params.min_length_px).max(0.0);
                    }
                    if let Some(c) = matched {
                        let old = &previous.chains[c];
                        let p = &mut polylines[i];
                        if old.drawn {
                            p.min_length_offset_px =
                                -LENGTH_GRACE * object.lines.params.min_length_px;
                        }
                        for side in [End::First, End::Last] {
                            let k = side.edge_index(p.edges.len());
                            let (Some(&e), Some(held)) =
                                (p.edges.get(k), old.ends_along[side as usize])
                            else {
                                continue;
                            };
                            let old_k = side.edge_index(old.edges.len());
                            let (Some(&old_end), Some(&old_reversed)) =
                                (old.edges.get(old_k), old.reversed.get(old_k))
                            else {
                                continue;
                            };
                            let Some(ab) = edge_pixels(old_end) else {
                                continue;
                            };
                            let same_end = old_end == local(e)
                                && p.edge_reversed.get(k) == Some(&old_reversed);
                            if same_end {
                                hold_end(p, side, ab, held);
                            } else {
                                let growth = Growth {
                                    was_end: &|e, r| local(e) == old_end && r == old_reversed,
                                    was_drawn: &|e| previous.drew(local(e)),
                                };
                                hold_growth(p, side, &growth, ab, held, old.ends[side as usize]);
                            }
                        }
                    }
                }
            }
            // With the arc length (output pixels) where each edge's part begins.
            ranked.clear();
            ranked.extend(mine.iter().zip(matches).map(|(&i, &matched)| {
                let p = &polylines[i];
                let at = path.arc_lengths(&p.points, width);
                let arc = p
                    .edge_spans
                    .iter()
                    .map(|&[s, _]| at.get(s as usize).copied().unwrap_or(0.0))
                    .collect();
                (matched.unwrap_or(usize::MAX), i, arc, matched)
            }));
            ranked.sort_unstable_by_key(|r| (r.0, r.1));
            let mut remembered = Vec::with_capacity(mine.len());
            for (rank, i, arc, matched) in ranked.drain(..) {
                order[i] = (index, rank, i);
                let p = &mut polylines[i];
                let (id, (origin, stretch)) = match (matched, previous) {
                    (Some(c), Some(previous)) => {
                        let old = &previous.chains[c];
                        let brush = carried_brush(previous, c, p, &arc, local, &mut scratch);
                        (old.id, brush)
                    }
                    _ => {
                        let id = next_id;
                        next_id += 1;
                        (id, (0.0, 0.0))
                    }
                };
                p.id = id;
                p.arc_origin_px = origin;
                p.arc_stretch = stretch;
                p.edge_arc_px = arc.iter().map(|a| origin + (1.0 + stretch) * a).collect();

                let p = &polylines[i];
                let ends_along = [End::First, End::Last].map(|side| {
                    let &e = p.edges.get(side.edge_index(p.edges.len()))?;
                    end_along(p, side, edge_pixels(local(e))?)
                });
                remembered.push(RememberedChain {
                    id,
                    edges: p.edges.iter().map(|&e| local(e)).collect(),
                    reversed: p.edge_reversed.clone(),
                    ends: path_ends(p),
                    origin_px: origin,
                    stretch,
                    arc_px: arc,
                    image_joins: p.image_joins.clone(),
                    drawn: false,
                    frames: match (matched, previous) {
                        (Some(c), Some(previous)) => previous.chains[c].frames + 1,
                        _ => 1,
                    },
                    ends_along,
                });
            }
            next.push(Some(ObjectChains::new(
                object.mesh.id(),
                object.lines.params,
                remembered,
            )));
        }
        self.objects = next;
        self.next_id = next_id;
        order.sort_unstable();
        let mut taken: Vec<Option<Polyline>> = polylines.drain(..).map(Some).collect();
        polylines.extend(order.into_iter().filter_map(|(_, _, i)| taken[i].take()));
    }
}

impl ChainMemory {
    /// `count` stroke ids never given before (to strokes the memory does not follow, such as
    /// hidden lines): the first of them.
    pub fn take_ids(&mut self, count: usize) -> u64 {
        let first = self.next_id;
        self.next_id += count as u64;
        first
    }

    /// Notes which of this frame's chains were drawn (by stroke id), after the strips.
    pub fn set_drawn(&mut self, ids: impl IntoIterator<Item = u64>) {
        let mut ids: Vec<u64> = ids.into_iter().collect();
        ids.sort_unstable();
        for chain in self
            .objects
            .iter_mut()
            .flatten()
            .flat_map(|o| &mut o.chains)
        {
            chain.drawn = ids.binary_search(&chain.id).is_ok();
        }
    }
}

/// A polyline's first or last end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum End {
    First = 0,
    Last = 1,
}

impl End {
    /// The index of the edge at this end, of `count` edges.
    fn edge_index(self, count: usize) -> usize {
        match self {
            End::First => 0,
            End::Last => count.saturating_sub(1),
        }
    }
}

/// The end's point and the point where its edge's part of the path ends on the inside, by
/// index in `p.points`.
fn end_and_inner(p: &Polyline, side: End) -> Option<(usize, usize)> {
    let span = p.edge_spans.get(side.edge_index(p.edges.len()))?;
    let (end, inner) = match side {
        End::First => (span[0], span[1]),
        End::Last => (span[1], span[0]),
    };
    Some((end as usize, inner as usize)).filter(|&(e, i)| e != i && e.max(i) < p.points.len())
}

/// Fraction along edge `a`→`b` (pixels) of `q`'s projection onto it.
fn fraction_along([a, b]: [Vec2; 2], q: Vec2) -> f32 {
    let d = b - a;
    (q - a).dot(d) / d.length_squared()
}

/// Where along its edge (projected to `ab`) the `side` end of `p` lies, as the fraction from
/// the edge's end 0; `None` for a closed path or an edge shorter than [`MIN_EDGE_PX`].
fn end_along(p: &Polyline, side: End, ab: [Vec2; 2]) -> Option<f32> {
    let (end, _) = end_and_inner(p, side)?;
    let closed = p.points.first() == p.points.last();
    let t = fraction_along(ab, p.points[end]);
    (!closed && ab[0].distance(ab[1]) > MIN_EDGE_PX && t.is_finite()).then_some(t)
}

/// Moves the `side` end of `p` (on an edge projected to `ab`) to where it was last frame
/// (`held`, fraction along the edge) while the traced end is within [`END_HOLD_PX`] of it,
/// else to that distance behind the traced end; it stays between the edge's outer vertex and
/// a pixel short of the path's next point. An end that moved in by more than [`END_SNAP_PX`],
/// or out by more than [`GROWTH_SNAP_PX`], stays where it was traced.
fn hold_end(p: &mut Polyline, side: End, ab: [Vec2; 2], held: f32) {
    let Some(traced) = end_along(p, side, ab) else {
        return;
    };
    let Some((end, inner)) = end_and_inner(p, side) else {
        return;
    };
    let length = ab[0].distance(ab[1]);
    let (now, before) = (traced * length, held * length);
    let moved = now - before;
    let inner_at = fraction_along(ab, p.points[inner]) * length;
    let grown = if inner_at > now { -moved } else { moved };
    if moved.abs() > END_SNAP_PX && !(0.0..=GROWTH_SNAP_PX).contains(&grown) {
        return;
    }
    let wanted = if moved.abs() <= END_HOLD_PX {
        before
    } else {
        let behind = now - END_HOLD_PX.copysign(moved);
        before + (behind - before).clamp(-END_STEP_PX, END_STEP_PX)
    };
    let (low, high) = if inner_at > now {
        (0.0, inner_at - 1.0)
    } else {
        (inner_at + 1.0, length)
    };
    if low <= high && wanted.is_finite() {
        // Along the edge only, and never past the traced end where that lies beyond the
        // bounds (a traced end can overshoot its vertex by a fraction of a reference pixel),
        // so an end that did not move stays exactly where it was traced: the same view
        // twice gives the same strokes at any reference scale.
        let shift = wanted.clamp(low.min(now), high.max(now)) - now;
        p.points[end] += (ab[1] - ab[0]) * (shift / length);
    }
}

/// What a chain's growth is told of the previous frame, by global edge id.
struct Growth<'a> {
    /// Whether the edge, run this way (reversed or not), is the one the chain ended on.
    was_end: &'a dyn Fn(u32, bool) -> bool,
    /// Whether the edge was in a chain that was drawn.
    was_drawn: &'a dyn Fn(u32) -> bool,
}

/// Where a chain has grown at its `side` end past the edge it ended on last frame (the first
/// edge from that end for which `was_end` holds, projected to `ab`, where the end lay at
/// fraction `held`) into edges no stroke drew then, cuts it so that its end comes out from where
/// it was by [`END_STEP_PX`] or [`GROWTH_CATCH_UP`] of what it withholds a frame, whichever is
/// more, staying [`END_HOLD_PX`] behind the traced end;
/// growth beyond [`GROWTH_SNAP_PX`] is taken as traced. (Joined to another chain, it keeps
/// what that one drew.) Where that edge is no longer in the chain but its path passes within
/// [`END_HOLD_PX`] of the old end (`old_end`), the end comes out from there alike.
fn hold_growth(
    p: &mut Polyline,
    side: End,
    growth: &Growth<'_>,
    ab: [Vec2; 2],
    held: f32,
    old_end: Vec2,
) {
    if side == End::First {
        p.reverse();
        let turned = Growth {
            was_end: &|e, r| (growth.was_end)(e, !r),
            was_drawn: growth.was_drawn,
        };
        hold_growth(p, End::Last, &turned, ab, held, old_end);
        p.reverse();
        return;
    }
    let count = p.edges.len();
    let ended_on = (1..count.min(GROWTH_MAX_EDGES + 1))
        .map(|m| count - 1 - m)
        .find(|&j| (growth.was_end)(p.edges[j], p.edge_reversed[j]));
    // Where the end was, and the points of the path it may be found on: along the edge it
    // ended on, or, where that edge is in no longer (the end moved onto other edges, as a
    // silhouette does when it passes from one edge to the next), the old end itself anywhere
    // on the path (growth past GROWTH_SNAP_PX is taken as traced below).
    let (before, points) = match ended_on {
        Some(j) => {
            let [from, to] = p.edge_spans[j].map(|i| i as usize);
            (ab[0].lerp(ab[1], held), from + 1..=to)
        }
        None => (old_end, 1..=p.points.len().saturating_sub(1)),
    };
    let mut arc = 0.0;
    let mut best = (f32::INFINITY, 0.0, 0);
    for k in 1..p.points.len() {
        let (a, b) = (p.points[k - 1], p.points[k]);
        let length = a.distance(b);
        if points.contains(&k) && length > 0.0 {
            let t = ((before - a).dot(b - a) / (length * length)).clamp(0.0, 1.0);
            let d = before.distance_squared(a.lerp(b, t));
            if d < best.0 {
                best = (d, arc + t * length, k);
            }
        }
        arc += length;
    }
    let (was, now) = (best.1, arc);
    let grown = now - was;
    if !best.0.is_finite() || !(0.0..=GROWTH_SNAP_PX).contains(&grown) {
        return;
    }
    // Off its old edge, only a path through the old end itself holds it there.
    let beyond = match ended_on {
        Some(j) => j + 1,
        None if best.0 <= END_HOLD_PX * END_HOLD_PX => p
            .edge_spans
            .iter()
            .take_while(|s| (s[1] as usize) < best.2)
            .count(),
        None => return,
    };
    if p.edges[beyond.min(count)..]
        .iter()
        .any(|&e| (growth.was_drawn)(e))
    {
        return;
    }
    let behind = (grown - END_HOLD_PX).max(0.0);
    cut_last(
        p,
        was + behind.min(END_STEP_PX.max(GROWTH_CATCH_UP * behind)),
    );
}

/// Shortens `p` to its first `keep` pixels of path (the last point moved to that place), with
/// the edges that then have no part of it left dropped.
fn cut_last(p: &mut Polyline, keep: f32) {
    let mut arc = 0.0;
    for k in 1..p.points.len() {
        let (a, b) = (p.points[k - 1], p.points[k]);
        let length = a.distance(b);
        if arc + length >= keep {
            let t = if length > 0.0 {
                (keep - arc) / length
            } else {
                0.0
            };
            // No point twice: a cut at a point ends there.
            let last = if t > 0.0 {
                p.points.truncate(k + 1);
                p.points[k] = a.lerp(b, t);
                k as u32
            } else {
                p.points.truncate(k);
                k as u32 - 1
            };
            let kept = p
                .edge_spans
                .iter()
                .take_while(|s| s[0] < last)
                .count()
                .max(1);
            p.edges.truncate(kept);
            p.image_joins.retain(|&k| (k as usize) < kept);
            p.edge_reversed.truncate(kept);
            p.edge_spans.truncate(kept);
            if let Some(span) = p.edge_spans.last_mut() {
                span[1] = span[1].min(last);
            }
            return;
        }
        arc += length;
    }
}

/// For each chain (its edge ids), the previous chain it continues: the one it shares the most
/// edges with (`previous_of` adds an edge's previous chains to a list), the largest overlaps
/// matched first, each previous chain at most once; between equal overlaps the nearer pair
/// (`apart` gives how far chain m lies from previous chain c: pieces of one edge share its
/// id), then the earlier chain on either side. The answer lives in `scratch`, whose buffers
/// serve one call after another.
pub fn match_chains<'a, 's>(
    chains: impl Iterator<Item = &'a [u32]>,
    previous_of: impl Fn(u32, &mut Vec<u32>),
    previous_count: usize,
    apart: impl Fn(usize, usize) -> f32,
    scratch: &'s mut MatchScratch,
) -> &'s [Option<usize>] {
    let MatchScratch {
        overlaps,
        shared,
        taken,
        matched,
    } = scratch;
    // (shared edges, chain, previous chain), largest overlaps first.
    overlaps.clear();
    let mut count = 0;
    for (m, edges) in chains.enumerate() {
        count += 1;
        shared.clear();
        for &e in edges {
            previous_of(e, shared);
        }
        shared.sort_unstable();
        for run in shared.chunk_by(|a, b| a == b) {
            let c = run[0] as usize;
            overlaps.push((run.len() as u32, m, c, apart(m, c)));
        }
    }
    overlaps.sort_by(|a, b| {
        b.0.cmp(&a.0)
            .then(a.3.total_cmp(&b.3))
            .then(a.1.cmp(&b.1))
            .then(a.2.cmp(&b.2))
    });
    taken.clear();
    taken.resize(previous_count, false);
    matched.clear();
    matched.resize(count, None);
    for &(_, m, c, _) in overlaps.iter() {
        if matched[m].is_none() && c < previous_count && !taken[c] {
            matched[m] = Some(c);
            taken[c] = true;
        }
    }
    matched
}

/// The polylines of each object, as indices in order: counted, then placed, rather than a
/// vector an object.
struct ObjectMembers {
    starts: Vec<usize>,
    indices: Vec<usize>,
}

impl ObjectMembers {
    fn of(polylines: &[Polyline], objects: usize) -> Self {
        let mut starts = vec![0; objects + 1];
        for p in polylines.iter().filter(|p| (p.object as usize) < objects) {
            starts[p.object as usize + 1] += 1;
        }
        for k in 1..starts.len() {
            starts[k] += starts[k - 1];
        }
        let mut next = starts.clone();
        let mut indices = vec![0; starts[objects]];
        for (i, p) in polylines.iter().enumerate() {
            let object = p.object as usize;
            if object < objects {
                indices[next[object]] = i;
                next[object] += 1;
            }
        }
        Self { starts, indices }
    }

    fn of_object(&self, object: usize) -> &[usize] {
        &self.indices[self.starts[object]..self.starts[object + 1]]
    }
}

/// The buffers of [`match_chains`], kept from one call to the next.
#[derive(Debug, Default)]
pub struct MatchScratch {
    overlaps: Vec<(u32, usize, usize, f32)>,
    shared: Vec<u32>,
    taken: Vec<bool>,
    matched: Vec<Option<usize>>,
}

/// A polyline's first and last points.
pub fn path_ends(p: &Polyline) -> [Vec2; 2] {
    [
        p.points.first().copied().unwrap_or_default(),
        p.points.last().copied().unwrap_or_default(),
    ]
}

/// How far apart two paths' ends are, in pixels (the sum at both ends, either way round).
pub fn ends_apart(a: [Vec2; 2], b: [Vec2; 2]) -> f32 {
    let along = a[0].distance(b[0]) + a[1].distance(b[1]);
    let against = a[0].distance(b[1]) + a[1].distance(b[0]);
    along.min(against)
}

/// The previous chain that shares the most edges with `p` (the earliest of equals).
fn most_shared(previous: &ObjectChains, p: &Polyline, local: impl Fn(u32) -> u32) -> Option<usize> {
    let mut chains: Vec<usize> = p
        .edges
        .iter()
        .flat_map(|&e| previous.places_of(local(e)).map(|(c, _)| c))
        .collect();
    chains.sort_unstable();
    chains
        .chunk_by(|a, b| a == b)
        .max_by(|a, b| a.len().cmp(&b.len()).then(b[0].cmp(&a[0])))
        .map(|run| run[0])
}

/// Whether `p` runs along more of the edges it shares with previous chain `c` against their
/// old direction than with it: then it is turned round, so that the brush keeps its direction
/// on the model even where the linker reached a chain from its other end.
fn runs_against(
    previous: &ObjectChains,
    c: usize,
    p: &Polyline,
    local: impl Fn(u32) -> u32,
) -> bool {
    let old = &previous.chains[c];
    let (mut with, mut against) = (0u32, 0u32);
    for (&e, &reversed) in p.edges.iter().zip(&p.edge_reversed) {
        if let Some((_, k)) = previous.places_of(local(e)).find(|&(chain, _)| chain == c) {
            if old.reversed[k] == reversed {
                with += 1;
            } else {
                against += 1;
            }
        }
    }
    against > with
}

/// The brush for polyline `p` (arc lengths `arc` where its edges' parts begin) matched to
/// previous chain `c`: its origin and stretch, so that the edges both travel the same way
/// keep their brush coordinates (Kalnins et al. 2003 fit both, as a turning view lengthens
/// and shortens the projected edges: an origin alone leaves the far end of a long stroke
/// sliding). The stretch is the median of how far the old coordinates ran per pixel of arc
/// between shared edges at least [`STRETCH_SPAN_PX`] apart, eased towards none by
/// [`STRETCH_EASE`] a frame and kept within ±[`MAX_STRETCH`]; the origin is then the median
/// of what each shared edge asks. Exactly the old brush when no edge moved along the stroke.
fn carried_brush(
    previous: &ObjectChains,
    c: usize,
    p: &Polyline,
    arc: &[f32],
    local: impl Fn(u32) -> u32,
    scratch: &mut BrushScratch,
) -> (f32, f32) {
    let old = &previous.chains[c];
    let was = |k: usize| old.origin_px + (1.0 + old.stretch) * old.arc_px[k];
    // (arc length now, brush coordinate then) of each shared edge, in this polyline's order,
    // and whether every one of them is where it was.
    let mut still = true;
    let BrushScratch { shared, values } = scratch;
    shared.clear();
    shared.extend(
        p.edges
            .iter()
            .zip(&p.edge_reversed)
            .zip(arc)
            .filter_map(|((&e, &reversed), &a)| {
                let (_, k) = previous
                    .places_of(local(e))
                    .find(|&(chain, _)| chain == c)?;
                still &= a == old.arc_px[k];
                (old.reversed[k] == reversed).then(|| (a, was(k)))
            })
            .filter(|(a, b)| a.is_finite() && b.is_finite()),
    );
    let Some(&first) = shared.first() else {
        return (0.0, 0.0);
    };
    // A stroke that did not move keeps its brush exactly, eased or not: a still view after a
    // turn stays still.
    if still && shared.len() == p.edges.len() {
        return (old.origin_px, old.stretch);
    }
    values.clear();
    let mut anchor = first;
    for &(a, b) in &shared[1..] {
        if (a - anchor.0).abs() >= STRETCH_SPAN_PX {
            values.push((b - anchor.1) / (a - anchor.0));
            anchor = (a, b);
        }
    }
    let stretch = match median(values) {
        Some(rate) if rate.is_finite() => rate - 1.0,
        _ => old.stretch,
    };
    let stretch = (stretch * (1.0 - STRETCH_EASE)).clamp(-MAX_STRETCH, MAX_STRETCH);
    values.clear();
    values.extend(shared.iter().map(|&(a, b)| b - (1.0 + stretch) * a));
    (median(values).unwrap_or(0.0), stretch)
}

/// The buffers [`carried_brush`] fills, kept from one chain to the next.
#[derive(Default)]
struct BrushScratch {
    shared: Vec<(f32, f32)>,
    values: Vec<f32>,
}

/// The median of `values` (the upper one of an even count), sorting them.
fn median(values: &mut [f32]) -> Option<f32> {
    values.sort_by(f32::total_cmp);
    values.get(values.len() / 2).copied()
}

#[cfg(test)]
pub(crate) mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::important::ImportantEdges;
    use crate::mesh::Mesh;

    /// A strip of five edges 0–1–2–3–4–5 along x (10 px each), as one object.
    fn scene() -> Scene {
        let p: Vec<[f32; 3]> = (0..6)
            .map(|i| [i as f32 * 10.0, 0.0, 0.0])
            .chain((0..5).map(|i| [i as f32 * 10.0 + 5.0, 10.0, 0.0]))
            .collect();
        let t: Vec<[u32; 3]> = (0..5).map(|i| [i, i + 1, 6 + i]).collect();
        Scene {
            objects: vec![Object::new(Arc::new(Mesh::new(&p, &t).unwrap()))],
            lights: vec![],
        }
    }

    fn edges() -> Vec<ObjectEdges> {
        vec![ObjectEdges {
            object: 0,
            id_offset: 0,
            important: ImportantEdges::default(),
        }]
    }

    /// Vertices projected by dropping z: mesh units are pixels.
    pub(crate) fn flat(scene: &Scene) -> impl Fn(usize, u32) -> Option<Vec2> + '_ {
        |o, v| {
            Some(
                scene
                    .objects
                    .get(o)?
                    .mesh
                    .positions()
                    .get(v as usize)?
                    .truncate(),
            )
        }
    }

    /// A polyline over global edge ids `ids`, 10 px per edge from `x0`.
    fn line(x0: f32, ids: &[u32]) -> Polyline {
        Polyline {
            object: 0,
            points: (0..=ids.len())
                .map(|k| Vec2::new(x0 + 10.0 * k as f32, 0.0))
                .collect(),
            edges: ids.to_vec(),
            edge_spans: (0..ids.len() as u32).map(|k| [k, k + 1]).collect(),
            edge_reversed: vec![false; ids.len()],
            ..Polyline::default()
        }
    }

    #[test]
    fn a_chain_that_grows_at_its_head_keeps_its_id_and_brush_place() {
        let scene = scene();
        let mut memory = ChainMemory::default();
        let mut first = vec![line(20.0, &[3, 4, 5])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut first);
        assert_eq!((first[0].id, first[0].arc_origin_px), (1, 0.0));
        assert_eq!(first[0].edge_arc_px, vec![0.0, 10.0, 20.0]);
        // One more edge in front: the old edges keep their coordinates, and the head comes
        // out along the new edge by half of what it withholds (10 px less the hold).
        let mut second = vec![line(10.0, &[2, 3, 4, 5])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut second);
        let step = END_STEP_PX.max(GROWTH_CATCH_UP * (10.0 - END_HOLD_PX));
        assert_eq!(second[0].id, 1);
        assert_eq!(second[0].points[0].x, 20.0 - step);
        assert_eq!(second[0].arc_origin_px, -step);
        assert_eq!(second[0].edge_arc_px, vec![-step, 0.0, 10.0, 20.0]);
        // The chain is 1, 2, 3, 4 (local ids), travelled from each edge's end 0.
        let previous = memory.previous(0, &scene.objects[0]).unwrap();
        let ends = scene.objects[0].mesh.edges().edges()[2].v;
        assert_eq!(previous.neighbour_at(2, ends, ends[0]), Some((1, 1)));
        assert_eq!(previous.neighbour_at(2, ends, ends[1]), Some((3, 0)));
        assert!(previous.remembers(1) && !previous.remembers(0));
    }

    #[test]
    fn a_grown_end_comes_out_in_a_few_frames_unless_it_grew_far_or_joined_a_drawn_chain() {
        let scene = scene();
        // The edges from x = 10 k to 10 k + 10.
        let strip: Vec<u32> = (0..5).map(|k| edge_between(&scene, k, k + 1)).collect();
        let traced = |from: usize| line(10.0 * from as f32, &strip[from..]);
        let head_after = |p: Polyline, memory: &mut ChainMemory| {
            let mut p = vec![p];
            memory.carry(&scene, &edges(), &flat(&scene), &mut p);
            memory.set_drawn(p.iter().map(|p| p.id));
            (p[0].points[0].x, p[0].edges.len())
        };
        let mut memory = ChainMemory::default();
        assert_eq!(head_after(traced(4), &mut memory), (40.0, 1));
        // Grown by two edges (20 px): out by half of what it withholds (18 px) a frame or a
        // step, whichever is more, until the hold behind the traced end.
        let xs: Vec<f32> = (0..6)
            .map(|_| head_after(traced(2), &mut memory).0)
            .collect();
        assert!((xs[0] - 31.0).abs() < 1e-4, "{xs:?}");
        for w in xs.windows(2) {
            let withheld = w[0] - 22.0;
            assert!(w[1] <= w[0] - END_STEP_PX.min(withheld) + 1e-4, "{xs:?}");
        }
        assert!(xs[4..].iter().all(|&x| (x - 22.0).abs() < 1e-4), "{xs:?}");
        assert_eq!(head_after(traced(2), &mut memory).1, 3);
        // Farther than the snap in one frame: taken as traced.
        let mut memory = ChainMemory::default();
        let mut short = traced(4);
        short.points[0].x = 48.0;
        head_after(short, &mut memory);
        assert_eq!(head_after(traced(0), &mut memory), (0.0, 5));
        // Joined to a chain drawn last frame: what that one drew stays.
        let mut memory = ChainMemory::default();
        let mut apart = vec![line(0.0, &strip[..2]), traced(3)];
        memory.carry(&scene, &edges(), &flat(&scene), &mut apart);
        memory.set_drawn(apart.iter().map(|p| p.id));
        assert_eq!(head_after(traced(0), &mut memory), (0.0, 5));
    }

    #[test]
    fn an_end_that_moved_onto_other_edges_holds_where_its_path_passes_the_old_end() {
        let scene = scene();
        // Global id, and whether run from its end 1, of the edge run from vertex a to b.
        let edge = |a: u32, b: u32| {
            let graph = scene.objects[0].mesh.edges().edges();
            let local = graph.iter().position(|e| e.v == [a, b] || e.v == [b, a]);
            let local = local.unwrap();
            (local as u32 + 1, graph[local].v[0] != a)
        };
        let along = |pairs: &[(u32, u32)], points: &[(f32, f32)]| Polyline {
            object: 0,
            points: points.iter().map(|&(x, y)| Vec2::new(x, y)).collect(),
            edges: pairs.iter().map(|&(a, b)| edge(a, b).0).collect(),
            edge_spans: (0..pairs.len() as u32).map(|k| [k, k + 1]).collect(),
            edge_reversed: pairs.iter().map(|&(a, b)| edge(a, b).1).collect(),
            ..Polyline::default()
        };
        let mut memory = ChainMemory::default();
        let mut first = vec![along(
            &[(0, 1), (1, 2), (2, 3)],
            &[(0., 0.), (10., 0.), (20., 0.), (30., 0.)],
        )];
        memory.carry(&scene, &edges(), &flat(&scene), &mut first);
        memory.set_drawn([first[0].id]);
        // Now the path leaves the edge it ended on (2–3) for 2–8–3, through the old end at
        // x = 30, and on along 3–4: the end comes out from x = 30, by half of the 8 px it
        // withholds.
        let mut second = vec![along(
            &[(0, 1), (1, 2), (2, 8), (8, 3), (3, 4)],
            &[
                (0., 0.),
                (10., 0.),
                (20., 0.),
                (25., 10.),
                (30., 0.),
                (40., 0.),
            ],
        )];
        memory.carry(&scene, &edges(), &flat(&scene), &mut second);
        assert_eq!(second[0].id, first[0].id);
        assert_eq!(
            *second[0].points.last().unwrap(),
            Vec2::new(
                30.0 + END_STEP_PX.max(GROWTH_CATCH_UP * (10.0 - END_HOLD_PX)),
                0.0
            )
        );
    }

    #[test]
    fn a_split_chain_keeps_its_id_on_the_larger_part() {
        let scene = scene();
        let mut memory = ChainMemory::default();
        let mut first = vec![line(0.0, &[1, 2, 3, 4, 5])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut first);
        let mut second = vec![line(0.0, &[1]), line(10.0, &[2, 3, 4, 5])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut second);
        // The continuing chain comes first, in the old chain's place.
        assert_eq!(
            (second[0].edges.len(), second[0].id, second[1].id),
            (4, 1, 2)
        );
        assert_eq!(second[0].arc_origin_px, 10.0);
    }

    #[test]
    fn a_changed_mesh_or_line_style_starts_afresh() {
        let mut scene = scene();
        let mut memory = ChainMemory::default();
        memory.carry(
            &scene,
            &edges(),
            &flat(&scene),
            &mut vec![line(0.0, &[1, 2])],
        );
        assert!(memory.previous(0, &scene.objects[0]).is_some());
        scene.objects[0].lines.params.link_depth = 1;
        assert!(memory.previous(0, &scene.objects[0]).is_none());
        let mut other = self::scene();
        other.objects[0].lines.params.link_depth = 1;
        assert!(memory.previous(0, &other.objects[0]).is_none());
        memory.clear();
        assert!(memory.is_empty());
        let mut again = vec![line(0.0, &[1, 2])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut again);
        assert_eq!(again[0].id, 1);
    }

    /// Global id of the edge between vertices `a` and `b` of the test scene.
    fn edge_between(scene: &Scene, a: u32, b: u32) -> u32 {
        let graph = scene.objects[0].mesh.edges();
        let local = graph.edges().iter().position(|e| e.v == [a, b]).unwrap();
        local as u32 + 1
    }

    #[test]
    fn an_end_that_wavers_along_its_edge_holds_still_and_follows_real_motion() {
        let scene = scene();
        let ids = [edge_between(&scene, 1, 2), edge_between(&scene, 2, 3)];
        let mut memory = ChainMemory::default();
        let end_after = |traced: f32, memory: &mut ChainMemory| {
            let mut p = vec![line(0.0, &ids)];
            p[0].points = vec![
                Vec2::new(traced, 0.0),
                Vec2::new(20.0, 0.0),
                Vec2::new(30.0, 0.0),
            ];
            memory.carry(&scene, &edges(), &flat(&scene), &mut p);
            p[0].points[0].x
        };
        assert_eq!(end_after(13.0, &mut memory), 13.0);
        // Within the hold: stays.
        assert_eq!(end_after(14.5, &mut memory), 13.0);
        assert_eq!(end_after(11.5, &mut memory), 13.0);
        // Further: follows, the hold behind, at most a step a frame.
        assert_eq!(end_after(17.0, &mut memory), 17.0 - END_HOLD_PX);
        assert_eq!(end_after(11.5, &mut memory), 11.5 + END_HOLD_PX);
        assert_eq!(end_after(18.5, &mut memory), 13.5 + END_STEP_PX);
        // Moved in for real: taken as traced; out, it comes out a step a frame.
        memory.clear();
        assert_eq!(end_after(10.5, &mut memory), 10.5);
        assert_eq!(end_after(19.0, &mut memory), 19.0);
        assert_eq!(end_after(10.5, &mut memory), 19.0 - END_STEP_PX);
    }

    #[test]
    fn a_chain_drawn_last_frame_may_shrink_a_little_below_the_minimum_length() {
        let scene = scene();
        let mut memory = ChainMemory::default();
        let mut first = vec![line(0.0, &[1, 2])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut first);
        assert_eq!(first[0].min_length_offset_px, 0.0);
        memory.set_drawn([first[0].id]);
        let mut second = vec![line(0.0, &[1, 2])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut second);
        let min_length = scene.objects[0].lines.params.min_length_px;
        assert_eq!(second[0].min_length_offset_px, -LENGTH_GRACE * min_length);
        // Not drawn in the frame before: no grace.
        memory.set_drawn([]);
        let mut third = vec![line(0.0, &[1, 2])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut third);
        assert_eq!(third[0].min_length_offset_px, 0.0);
    }

    /// Last frame's chain over local edges 0–4 with its brush at `arc_px` (origin 0,
    /// `stretch`), as the only chain.
    fn remembered(arc_px: Vec<f32>, stretch: f32) -> ObjectChains {
        let chain = RememberedChain {
            id: 1,
            edges: vec![0, 1, 2, 3, 4],
            reversed: vec![false; 5],
            ends: [Vec2::ZERO, Vec2::new(50.0, 0.0)],
            origin_px: 0.0,
            stretch,
            arc_px,
            image_joins: Vec::new(),
            drawn: true,
            frames: 2,
            ends_along: [None, None],
        };
        ObjectChains::new(0, LineParams::default(), vec![chain])
    }

    #[test]
    fn a_lengthening_stroke_stretches_its_brush_to_keep_its_edges_in_place() {
        let tens = vec![0.0, 10.0, 20.0, 30.0, 40.0];
        let p = line(0.0, &[1, 2, 3, 4, 5]);
        // The edges now project 11 px long: an origin alone would leave the stroke's ends
        // 2 px off their brush coordinates; stretched, every edge stays within 0.1 px.
        let elevens: Vec<f32> = (0..5).map(|k| 11.0 * k as f32).collect();
        let brush = |previous: &ObjectChains, arc: &[f32]| {
            carried_brush(
                previous,
                0,
                &p,
                arc,
                |e| e - 1,
                &mut BrushScratch::default(),
            )
        };
        let (origin, stretch) = brush(&remembered(tens.clone(), 0.0), &elevens);
        assert!(stretch < 0.0 && stretch > -MAX_STRETCH, "{stretch}");
        for (a, was) in elevens.iter().zip(&tens) {
            assert!((origin + (1.0 + stretch) * a - was).abs() < 0.1);
        }
        // Unmoved, the brush is the old one exactly, stretched or not; moved, a stretch eases
        // off a little a frame.
        let stretched = remembered(tens.clone(), 0.1);
        assert_eq!(brush(&stretched, &tens), (0.0, 0.1));
        let shifted: Vec<f32> = tens.iter().map(|a| a + 1.0).collect();
        let (_, eased) = brush(&stretched, &shifted);
        assert!((eased - 0.1 * (1.0 - STRETCH_EASE)).abs() < 1e-6, "{eased}");
    }

    #[test]
    fn a_chain_continues_the_drawn_stroke_rather_than_an_undrawn_piece_nearer_to_it() {
        let scene = scene();
        let mut memory = ChainMemory::default();
        // A drawn stroke over edge 1 and a piece of edge 2 too short to be drawn.
        let mut first = vec![line(0.0, &[1]), line(10.0, &[2])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut first);
        memory.set_drawn([first[0].id]);
        // Both edges in one chain whose ends lie nearer the piece's than the stroke's.
        let mut joined = line(0.0, &[1, 2]);
        joined.points[0].x = 2.0;
        let mut next = vec![joined];
        memory.carry(&scene, &edges(), &flat(&scene), &mut next);
        assert_eq!(next[0].id, first[0].id);
        let min_length = scene.objects[0].lines.params.min_length_px;
        assert_eq!(next[0].min_length_offset_px, -LENGTH_GRACE * min_length);
    }

    #[test]
    fn a_short_new_chain_is_drawn_from_its_third_frame() {
        let scene = scene();
        let min_length = scene.objects[0].lines.params.min_length_px;
        let mut memory = ChainMemory::default();
        // The first frame of an object is drawn as without memory.
        let mut first = vec![line(0.0, &[1])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut first);
        assert_eq!(first[0].min_length_offset_px, 0.0);
        memory.set_drawn([first[0].id]);
        // A chain sharing no edge with the frame before must be long to be drawn at once,
        // and still in its second frame, when it was not drawn in the first.
        let mut id = None;
        for _ in 1..NEW_CHAIN_FRAMES {
            let mut next = vec![line(0.0, &[1]), line(30.0, &[4])];
            memory.carry(&scene, &edges(), &flat(&scene), &mut next);
            assert_eq!(next[1].min_length_offset_px, NEW_CHAIN_MIN_PX - min_length);
            assert!(id.is_none_or(|id| id == next[1].id));
            id = Some(next[1].id);
            memory.set_drawn([next[0].id]);
        }
        // Still there: no longer new.
        let mut last = vec![line(0.0, &[1]), line(30.0, &[4])];
        memory.carry(&scene, &edges(), &flat(&scene), &mut last);
        assert_eq!(Some(last[1].id), id);
        assert_eq!(last[1].min_length_offset_px, 0.0);
    }
}
