//! Join (beyond the paper): outline polylines of one object whose ends meet in the image,
//! running on in the same direction, are joined into one, after the graph search of
//! [`crate::link`] (the driver, [`crate::lines::link_traced`], runs one after the other).
//!
//! On a dense or scanned mesh the silhouette edges zig-zag and fold over one another: the
//! visible outline is made of pieces of the contour that touch on screen but lie far apart in
//! the mesh's edge graph (behind each small fold the contour runs on hidden), beyond any link
//! depth. The bunny's outline came out as about 90 strokes of median length 11 px, the
//! shortest dropped. Here the ends themselves are matched: two free silhouette ends of one
//! connected part of the mesh, not on edges that meet (those are the linker's), within
//! [`crate::link::LinkParams::join_px`], whose directions (measured over [`TANGENT_SPAN_PX`],
//! across the zig-zag) turn by less than half the link angle, with the gap between them running
//! that way too. Pairs joined last frame come first, then the nearest; each end is joined once,
//! never into a loop, so the result depends on the polylines and the memory alone. A pair
//! joined last frame (see [`crate::memory::ObjectChains::image_joined`]) holds within the reach
//! and angle of a replayed link, and its parts keep the direction they ran. The joins are
//! marked in [`Polyline::image_joins`], so that the next frame's linker does not take them for
//! links of the mesh.

use glam::Vec2;

use crate::important::kind;
use crate::link::{run_balance, turn_below, LinkObject, Polyline, REPLAY_ANGLE_MARGIN_RAD};

/// The span (reference pixels along a polyline from its end) over which an end's direction is
/// measured: a dense mesh's outline edges are a pixel or two long and zig-zag, so the last
/// edge alone says little about where the line goes.
pub const TANGENT_SPAN_PX: f32 = 4.0;

/// The share of the link angle a new join may turn by; one made last frame holds up to the
/// angle of a replayed link. The band between keeps joins from breaking and mending as a
/// dense outline's directions waver: at a 0.25° orbit, links kept went from 99.47–99.79 %
/// (share 1) to 99.57–99.83 % on spot and 99.35–99.46 to 99.43–99.57 % on the trumpet.
const NEW_JOIN_ANGLE_SHARE: f32 = 0.5;

/// Gaps shorter than this (reference pixels) have no direction of their own to check.
const GAP_DIRECTION_PX: f32 = 1.0;

/// Directions shorter than this (pixels) have no angle to check.
const NO_DIRECTION_PX: f32 = 1e-6;

/// One free end of a polyline.
#[derive(Debug, Clone)]
struct FreeEnd {
    /// The polyline's index and which end (0: first point, 1: last).
    polyline: usize,
    side: usize,
    point: Vec2,
    /// Pointing out of the polyline (zero where it has no direction).
    outward: Vec2,
    /// The vertices of the edge the end is on, and their connected part.
    vertices: [u32; 2],
    part: u32,
    /// The index in `objects` of the polyline's object.
    object: usize,
    /// With chain memory: the end's last [`REMEMBERED_EDGES`] edges (local ids).
    window: Vec<u32>,
    /// How many more of the polyline's edges run the way they ran last frame than against it.
    balance: i64,
}

/// How many edges from an end inwards tell which remembered chains the end continues: on a
/// dense mesh the outline passes from edge to edge as the view turns, and the end edge of a
/// join is seldom the same two frames running.
const REMEMBERED_EDGES: usize = 16;

/// Joins polylines of `linked` whose ends meet (see the module docs); `objects` are the
/// linker's, for each object's rules and remembered chains. A joined polyline takes the place of
/// its first member and runs that member's way.
pub fn join_meeting_ends(objects: &[LinkObject<'_>], linked: &mut Vec<Polyline>) {
    let ends = free_ends(objects, linked);
    if ends.len() < 2 {
        return;
    }
    // The farthest a pair may be: a join of last frame's reaches farther than a new one.
    let reach = objects
        .iter()
        .map(|o| match o.previous {
            Some(_) => o.params.held_gap_px(),
            None => o.params.join_px,
        })
        .fold(0.0f32, f32::max);
    if reach <= 0.0 {
        return;
    }
    let candidates = candidate_pairs(objects, &ends, reach);
    if candidates.is_empty() {
        return;
    }
    // Each end once, never into a loop: a union-find over the polylines.
    let mut group: Vec<usize> = (0..linked.len()).collect();
    let mut partner: Vec<Option<usize>> = vec![None; 2 * linked.len()];
    let slot = |e: &FreeEnd| 2 * e.polyline + e.side;
    for (_, _, a, b) in candidates {
        let (ea, eb) = (&ends[a], &ends[b]);
        let (sa, sb) = (slot(ea), slot(eb));
        if partner[sa].is_some() || partner[sb].is_some() {
            continue;
        }
        let (ra, rb) = (root(&mut group, ea.polyline), root(&mut group, eb.polyline));
        if ra == rb {
            continue;
        }
        group[ra.max(rb)] = ra.min(rb);
        partner[sa] = Some(sb);
        partner[sb] = Some(sa);
    }
    assemble(linked, &partner);
}

/// The polylines' free silhouette ends: of open polylines with two points or more.
fn free_ends(objects: &[LinkObject<'_>], linked: &[Polyline]) -> Vec<FreeEnd> {
    let mut ends = Vec::new();
    for (i, p) in linked.iter().enumerate() {
        let (Some(&first), Some(&last)) = (p.points.first(), p.points.last()) else {
            continue;
        };
        let Some(object) = objects.iter().position(|o| o.object == p.object) else {
            continue;
        };
        if p.points.len() < 2 || first.distance(last) <= NO_DIRECTION_PX {
            continue;
        }
        let o = &objects[object];
        let local = |id: u32| id.checked_sub(o.id_offset + 1);
        // Only outlines fold: creases and boundaries lie on the mesh, and their joins are its.
        let outline = |e: u32| {
            o.important
                .flags
                .get(e as usize)
                .is_some_and(|&f| f & kind::SILHOUETTE != 0)
        };
        let mut balance = None;
        for side in 0..2 {
            let end_edge = if side == 0 {
                p.edges.first()
            } else {
                p.edges.last()
            };
            let Some(edge) = end_edge.and_then(|&e| local(e)).filter(|&e| outline(e)) else {
                continue;
            };
            let Some(vertices) = o.graph.edges().get(edge as usize).map(|e| e.v) else {
                continue;
            };
            let Some(part) = o.graph.part(vertices[0]) else {
                continue;
            };
            let (point, outward) = end_direction(&p.points, side);
            let window = match o.previous {
                Some(_) if side == 0 => p
                    .edges
                    .iter()
                    .take(REMEMBERED_EDGES)
                    .filter_map(|&e| local(e))
                    .collect(),
                Some(_) => p
                    .edges
                    .iter()
                    .rev()
                    .take(REMEMBERED_EDGES)
                    .filter_map(|&e| local(e))
                    .collect(),
                None => Vec::new(),
            };
            ends.push(FreeEnd {
                polyline: i,
                side,
                point,
                outward,
                vertices,
                part,
                object,
                window,
                balance: *balance.get_or_insert_with(|| run_balance(o, p)),
            });
        }
    }
    ends
}

/// End `side` of `points` and the direction out of it, from the point [`TANGENT_SPAN_PX`]
/// inwards (or the far end of a shorter polyline).
fn end_direction(points: &[Vec2], side: usize) -> (Vec2, Vec2) {
    let inwards: Box<dyn Iterator<Item = &Vec2>> = if side == 0 {
        Box::new(points.iter())
    } else {
        Box::new(points.iter().rev())
    };
    let mut inwards = inwards.copied();
    let end = inwards.next().unwrap_or(Vec2::ZERO);
    let mut back = end;
    for q in inwards {
        back = q;
        if end.distance(q) >= TANGENT_SPAN_PX {
            break;
        }
    }
    let outward = end - back;
    let outward = if outward.length() <= NO_DIRECTION_PX {
        Vec2::ZERO
    } else {
        outward
    };
    (end, outward)
}

/// Pairs of ends (indices into `ends`) that may be joined: those joined last frame first, then
/// nearest first, ties by index.
fn candidate_pairs(
    objects: &[LinkObject<'_>],
    ends: &[FreeEnd],
    reach: f32,
) -> Vec<(bool, f32, usize, usize)> {
    let cell_of = |p: Vec2| {
        let c = (p / reach).floor();
        (c.x as i64, c.y as i64)
    };
    let mut cells: Vec<((i64, i64), usize)> = ends
        .iter()
        .enumerate()
        .map(|(k, e)| (cell_of(e.point), k))
        .collect();
    cells.sort_unstable();
    let mut out = Vec::new();
    for (a, end) in ends.iter().enumerate() {
        let (cx, cy) = cell_of(end.point);
        // Cells sort by column, then row: each column's three rows are one run.
        for x in cx - 1..=cx + 1 {
            let from = cells.partition_point(|c| c.0 < (x, cy - 1));
            let near = cells[from..].iter().take_while(|c| c.0 <= (x, cy + 1));
            for &(_, b) in near {
                if b <= a || end.point.distance_squared(ends[b].point) > reach * reach {
                    continue;
                }
                if let Some((remembered, gap)) = joinable(objects, end, &ends[b]) {
                    out.push((!remembered, gap, a, b));
                }
            }
        }
    }
    out.sort_unstable_by(|x, y| {
        (x.0.cmp(&y.0))
            .then(x.1.total_cmp(&y.1))
            .then((x.2, x.3).cmp(&(y.2, y.3)))
    });
    out
}

/// Whether `a` and `b` were joined last frame and how far apart they are, if they may be
/// joined.
fn joinable(objects: &[LinkObject<'_>], a: &FreeEnd, b: &FreeEnd) -> Option<(bool, f32)> {
    if a.polyline == b.polyline || a.object != b.object {
        return None;
    }
    let o = &objects[a.object];
    let gap = b.point - a.point;
    let distance = gap.length();
    // Ends on one edge, or on two that meet, are the tracer's and the linker's to join; a
    // contour folds on one surface, and separate parts of a mesh are separate shapes.
    if a.vertices.iter().any(|v| b.vertices.contains(v)) || a.part != b.part {
        return None;
    }
    // A join runs one of the two the other way when the ends are alike (head to head, tail
    // to tail): not where that runs it against the way its edges ran last frame.
    let turned = a.side == b.side;
    let agree = a.balance.signum() * b.balance.signum();
    if agree != 0 && (agree < 0) != turned {
        return None;
    }
    let runs_on = |max_angle: f32| {
        let cos_max = max_angle.min(std::f32::consts::PI).cos();
        turn_below(a.outward, -b.outward, cos_max)
            && (distance < GAP_DIRECTION_PX
                || (turn_below(a.outward, gap, cos_max) && turn_below(gap, -b.outward, cos_max)))
    };
    // What was joined last frame is looked up only where it could decide.
    if distance > o.params.held_gap_px()
        || !runs_on(o.params.max_angle_rad + REPLAY_ANGLE_MARGIN_RAD)
    {
        return None;
    }
    let remembered = o
        .previous
        .is_some_and(|p| p.image_joined(&a.window, &b.window, REMEMBERED_EDGES));
    let joins = remembered
        || (distance <= o.params.join_px && runs_on(NEW_JOIN_ANGLE_SHARE * o.params.max_angle_rad));
    joins.then_some((remembered, distance))
}

fn root(group: &mut [usize], mut i: usize) -> usize {
    while group[i] != i {
        group[i] = group[group[i]];
        i = group[i];
    }
    i
}

/// Rebuilds `linked` with the polylines whose ends are partners (slot `2 i + side`) joined in
/// paths, each at the place of its first member.
fn assemble(linked: &mut Vec<Polyline>, partner: &[Option<usize>]) {
    let mut taken: Vec<Option<Polyline>> = linked.drain(..).map(Some).collect();
    for i in 0..taken.len() {
        if taken[i].is_none() {
            continue;
        }
        // Walk out of i's first end to the path's extremity: its free slot there.
        let mut free = 2 * i;
        while let Some(next) = partner[free] {
            free = next ^ 1;
        }
        let mut path = Vec::new();
        let mut entered = free;
        loop {
            let j = entered / 2;
            path.push((j, entered % 2 == 1));
            match partner[entered ^ 1] {
                Some(next) => entered = next,
                None => break,
            }
        }
        // The first member keeps its own direction.
        let turned = path.iter().any(|&(j, reversed)| j == i && reversed);
        if turned {
            path.reverse();
            for step in &mut path {
                step.1 = !step.1;
            }
        }
        let mut joined: Option<Polyline> = None;
        for (j, reversed) in path {
            let Some(mut p) = taken[j].take() else {
                continue;
            };
            if reversed {
                p.reverse();
            }
            match joined.as_mut() {
                Some(line) => {
                    line.image_joins.push(line.edges.len() as u32);
                    line.append(p);
                }
                None => joined = Some(p),
            }
        }
        linked.extend(joined);
    }
}
