//! Which links the chain memory loses: an orbit of one shared model at 720p analysed with
//! chain memory, each link of the frame before (consecutive edges of a stroke, both drawn in
//! both frames, as the coherence bench counts them) that no stroke of this frame makes, sorted
//! by where its two edges are now and what lay between them:
//!
//! ```text
//! cargo run --release -p ukiyoe-core --example broken_links -- [MODEL] [FRAMES] [STEP_DEG] [--gpu]
//! ```

#[path = "../benches/models/mod.rs"]
#[allow(dead_code)]
mod models;
mod orbit;
#[path = "../benches/raster/mod.rs"]
mod raster;

use std::collections::BTreeMap;

use glam::Vec2;
use orbit::OrbitArgs;
use ukiyoe_core::camera::Projector;
use ukiyoe_core::coherence::{links, places};
use ukiyoe_core::lines::max_edge_id;
use ukiyoe_core::link::{max_skip_px, Polyline};
use ukiyoe_core::memory::ChainMemory;
use ukiyoe_core::params::LineParams;
use ukiyoe_core::scan::scan;

/// The stroke end at position `k` of `p` (its first or last point), if `k` is an end edge.
fn end_at(p: &Polyline, k: usize) -> Option<Vec2> {
    if k == 0 {
        p.points.first().copied()
    } else if k + 1 == p.edges.len() {
        p.points.last().copied()
    } else {
        None
    }
}

fn main() {
    let mut orbit = OrbitArgs::parse(std::env::args().skip(1));
    let defaults = LineParams::default();
    let skip = max_skip_px(defaults.search_width_px, defaults.max_misses);
    let mut memory = ChainMemory::default();
    let mut before: Option<Vec<Polyline>> = None;
    let mut causes: BTreeMap<String, u32> = BTreeMap::new();
    let (mut total, mut lost) = (0u32, 0u32);
    for i in 0..orbit.frames {
        let (camera, edges, ids) = orbit.frame(i);
        let strokes = orbit.strokes(&camera, &edges, &ids, &mut memory);
        if let Some(old) = &before {
            let object = &orbit.scene.objects[0];
            let graph = object.mesh.edges().edges();
            let offset = edges[0].id_offset;
            let projector = Projector::new(&camera, object.transform, orbit.output);
            let pixel = |v: u32| {
                projector
                    .project_point(object.mesh.positions()[v as usize])
                    .map(|p| p.truncate())
            };
            let length = |id: u32| {
                let v = graph[(id - offset - 1) as usize].v;
                Some(pixel(v[0])?.distance(pixel(v[1])?))
            };
            let visible = scan(&ids, max_edge_id(&orbit.scene));
            let (then, now) = (places(old), places(&strokes));
            for ((s, ka, kb), kept) in links(old, &strokes, &then, &now) {
                let p = &old[s];
                let (a, b) = (p.edges[ka], p.edges[kb]);
                total += 1;
                if kept {
                    continue;
                }
                lost += 1;
                let between = &p.edges[ka + 1..kb];
                let gone = between.iter().filter(|&&e| !visible.contains(e)).count();
                let sub_pixel = between
                    .iter()
                    .filter(|&&e| length(e).is_some_and(|l| l < 1.0))
                    .count();
                let ((sa, na), (sb, nb)) = (now[&a], now[&b]);
                let cause = if sa == sb {
                    "one stroke, apart".to_string()
                } else {
                    let ends = [end_at(&strokes[sa], na), end_at(&strokes[sb], nb)];
                    let gap = match ends {
                        [Some(p), Some(q)] if p.distance(q) <= skip => ", ends within the skip",
                        [Some(_), Some(_)] => ", ends farther apart than the skip",
                        _ => "",
                    };
                    let at = |e: Option<Vec2>, end: &'static str| e.map_or("inside", |_| end);
                    format!(
                        "two strokes, first {} / second {}{gap}",
                        at(ends[0], "at an end"),
                        at(ends[1], "at an end")
                    )
                };
                let between = match between.len() {
                    0 => "adjacent".to_string(),
                    n => format!("{n} between ({gone} not in the id image, {sub_pixel} sub-pixel)"),
                };
                *causes.entry(format!("{cause}; {between}")).or_default() += 1;
            }
        }
        before = Some(strokes);
    }
    println!(
        "{}, {} deg orbit: {lost} of {total} links lost ({:.2} % kept)",
        orbit.name,
        orbit.step_deg,
        100.0 * (total - lost) as f64 / total.max(1) as f64
    );
    let mut causes: Vec<_> = causes.into_iter().collect();
    causes.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    for (cause, n) in causes {
        println!(
            "  {n:>5}  {:>5.1} %  {cause}",
            100.0 * n as f64 / lost.max(1) as f64
        );
    }
}
