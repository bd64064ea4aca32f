//! Where the stroke ends that move come from: an orbit of one shared model at 720p (reference
//! images from the benches' CPU rasteriser, or with `--gpu` the renderer's: see `orbit`)
//! analysed with chain memory, each end that moved more than 3 px against the frame before
//! sorted by what happened to its stroke:
//!
//! ```text
//! cargo run --release -p ukiyoe-core --example moved_ends -- [MODEL] [FRAMES] [STEP_DEG] [--gpu]
//! ```

#[path = "../benches/models/mod.rs"]
#[allow(dead_code)]
mod models;
mod orbit;
#[path = "../benches/raster/mod.rs"]
mod raster;

use std::collections::{BTreeMap, HashMap, HashSet};

use glam::Vec2;
use orbit::OrbitArgs;
use ukiyoe_core::lines::max_edge_id;
use ukiyoe_core::link::Polyline;
use ukiyoe_core::memory::{path_ends, ChainMemory};
use ukiyoe_core::scan::{scan, VisibleEdges};

/// The coherence bench's tolerance for an end that stayed.
const MOVED_PX: f32 = 3.0;

/// Why an end of `stroke` (its head or tail) moved, given the strokes of the frame before
/// (`old`, by id), their edges, and this frame's visible ids, important edges (by global id) and
/// drawn edges (by stroke id).
fn cause(
    stroke: &Polyline,
    head: bool,
    old: &HashMap<u64, &Polyline>,
    old_edges: &HashSet<u32>,
    visible: &VisibleEdges,
    important: &dyn Fn(u32) -> bool,
    drawn: &HashMap<u32, u64>,
) -> String {
    // What became of edge `n`, which went on from the end in the old stroke `old_id`.
    let fate = |n: u32, old_id: u64| match drawn.get(&n) {
        _ if !visible.contains(n) && !important(n) => "no longer a feature edge",
        _ if !visible.contains(n) => "hidden now",
        Some(&id) if id == old_id => "in the old stroke still",
        Some(_) => "in another stroke",
        None => "visible but not drawn",
    };
    let end_edge = |p: &Polyline| {
        if head {
            p.edges[0]
        } else {
            p.edges[p.edges.len() - 1]
        }
    };
    let edge = end_edge(stroke);
    let Some(before) = old.get(&stroke.id) else {
        if !stroke.edges.iter().any(|e| old_edges.contains(e)) {
            return "new id on new edges (fragment)".into();
        }
        // Split off: how the old stroke went on from this end's edge, outside this stroke.
        let Some(s) = old.values().find(|s| s.edges.contains(&edge)) else {
            return "split off, its end edge new".into();
        };
        let k = s.edges.iter().position(|&e| e == edge).unwrap();
        let beyond = [k.checked_sub(1), Some(k + 1)]
            .into_iter()
            .flatten()
            .filter_map(|k| s.edges.get(k))
            .find(|n| !stroke.edges.contains(n));
        return match beyond {
            None => "split off, at the old stroke's end".into(),
            Some(&n) => format!("split off, the old link's edge {}", fate(n, s.id)),
        };
    };
    if end_edge(before) == edge {
        return "same end edge (slid along it)".into();
    }
    let Some(k) = before.edges.iter().position(|&e| e == edge) else {
        return "grown onto new edges".into();
    };
    // The chain shrank: what became of the edge it went on to before.
    let next = if head { k.checked_sub(1) } else { Some(k + 1) };
    match next.and_then(|k| before.edges.get(k)) {
        None => "shrunk (end edge now run the other way)".into(),
        Some(&n) => format!("shrunk, its next edge {}", fate(n, stroke.id)),
    }
}

fn main() {
    let mut orbit = OrbitArgs::parse(std::env::args().skip(1));
    let mut memory = ChainMemory::default();
    let mut before: Option<Vec<Polyline>> = None;
    let mut causes: BTreeMap<String, u32> = BTreeMap::new();
    let mut ends = 0u32;
    for i in 0..orbit.frames {
        let (camera, edges, ids) = orbit.frame(i);
        let strokes = orbit.strokes(&camera, &edges, &ids, &mut memory);
        if let Some(old) = &before {
            let old_ends: Vec<Vec2> = old.iter().flat_map(path_ends).collect();
            let old_by_id: HashMap<u64, &Polyline> = old.iter().map(|p| (p.id, p)).collect();
            let old_edges: HashSet<u32> = old.iter().flat_map(|p| p.edges.clone()).collect();
            let visible = scan(&ids, max_edge_id(&orbit.scene));
            let important = |id: u32| {
                let e = &edges[0];
                id.checked_sub(e.id_offset + 1)
                    .is_some_and(|local| e.important.contains(local))
            };
            let drawn: HashMap<u32, u64> = strokes
                .iter()
                .flat_map(|p| p.edges.iter().map(move |&e| (e, p.id)))
                .collect();
            for p in &strokes {
                for (end, head) in path_ends(p).into_iter().zip([true, false]) {
                    ends += 1;
                    if old_ends.iter().all(|q| q.distance(end) > MOVED_PX) {
                        let c = cause(
                            p, head, &old_by_id, &old_edges, &visible, &important, &drawn,
                        );
                        *causes.entry(c).or_default() += 1;
                    }
                }
            }
        }
        before = Some(strokes);
    }
    let moved: u32 = causes.values().sum();
    println!(
        "{}, {} deg orbit: {moved} of {ends} stroke ends moved > {MOVED_PX} px ({:.2} %)",
        orbit.name,
        orbit.step_deg,
        100.0 * moved as f64 / ends.max(1) as f64
    );
    for (c, n) in &causes {
        println!(
            "  {n:>5}  {:>5.1} %  {c}",
            100.0 * *n as f64 / moved.max(1) as f64
        );
    }
}
