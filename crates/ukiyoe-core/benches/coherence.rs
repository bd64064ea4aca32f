//! Coherence of the strokes in motion, and what the chain memory costs: orbits of the shared
//! models at 720p (reference images from the CPU rasteriser, so no GPU), analysed without
//! memory (the paper's stateless linking) and with it (a coherent renderer). The measures are
//! printed once per model and step (see `ukiyoe_core::coherence`); criterion times one frame's
//! analysis in each mode, the coherent one continuing from the frame before.

mod models;
mod raster;

use std::hint::black_box;
use std::time::Instant;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

use models::{configured, framed, grid, load, orbit_camera};
use ukiyoe_core::camera::PixelGrid;
use ukiyoe_core::coherence::Coherence;
use ukiyoe_core::frame::Timings;
use ukiyoe_core::lines::{analyse, scene_important_edges, LineArt, ObjectEdges};
use ukiyoe_core::link::Polyline;
use ukiyoe_core::memory::ChainMemory;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::Scene;

const MODELS: [&str; 4] = ["teapot", "trumpet", "spot", "fandisk"];
const FRAMES: usize = 36;
const STEPS_DEG: [f32; 2] = [0.25, 2.0];

/// One frame of an orbit: its camera's important edges and reference image.
struct OrbitFrame {
    camera: ukiyoe_core::camera::Camera,
    edges: Vec<ObjectEdges>,
    ids: IdImage,
}

impl OrbitFrame {
    /// The frame's analysis, continuing from `memory` when given.
    fn analyse(
        &self,
        scene: &Scene,
        output: PixelGrid,
        memory: Option<&mut ChainMemory>,
    ) -> LineArt {
        let mut timings = Timings::default();
        analyse(
            scene,
            &self.camera,
            &self.edges,
            &self.ids,
            output,
            memory,
            &mut timings,
        )
        .expect("valid frame")
    }
}

fn orbit(scene: &Scene, step_deg: f32, frames: usize, output: PixelGrid) -> Vec<OrbitFrame> {
    (0..frames)
        .map(|i| {
            let camera = orbit_camera(scene, 30.0 + i as f32 * step_deg, output);
            let edges = scene_important_edges(scene, &camera).expect("valid scene");
            let ids = raster::reference_image(scene, &camera, &edges, output);
            OrbitFrame { camera, edges, ids }
        })
        .collect()
}

fn strokes(
    scene: &Scene,
    frames: &[OrbitFrame],
    output: PixelGrid,
    mut memory: Option<&mut ChainMemory>,
) -> Vec<Vec<Polyline>> {
    frames
        .iter()
        .map(|f| f.analyse(scene, output, memory.as_deref_mut()).polylines)
        .collect()
}

fn report(name: &str, step: f32, mode: &str, c: &Coherence) {
    eprintln!(
        "{name:<8} {step:>5} {mode:<9} links {:>6.2}%  same chain {:>5.1}%  ends>3px {:>5.2}/frame \
         ({:>5.2}%)  reversed {:>3} of {:>4}  slide median {:.2} p95 {:.2} px",
        100.0 * c.links_kept(),
        100.0 * c.same_chain(),
        c.ends_moved_per_frame(),
        100.0 * c.ends_moved(),
        c.total.reversed,
        c.total.persisting,
        c.slide_px(0.5),
        c.slide_px(0.95),
    );
}

/// Median analysis time of the orbit's frames without and with memory, each frame analysed in
/// both modes back to back (so the machine's load falls on both alike), repeated.
fn cost(name: &str, scene: &Scene, frames: &[OrbitFrame], output: PixelGrid) {
    const ROUNDS: usize = 8;
    let mut times = [Vec::new(), Vec::new()];
    let mut memory = ChainMemory::default();
    for _ in 0..ROUNDS {
        for f in frames {
            for (k, coherent) in [false, true].into_iter().enumerate() {
                let start = Instant::now();
                black_box(f.analyse(scene, output, coherent.then_some(&mut memory)));
                times[k].push(start.elapsed().as_secs_f64() * 1e3);
            }
        }
    }
    let [stateless, coherent] = times.map(|mut t| {
        t.sort_by(f64::total_cmp);
        t[t.len() / 2]
    });
    eprintln!(
        "{name:<8} analysis median {stateless:.3} ms stateless, {coherent:.3} ms coherent ({:+.0}%)",
        100.0 * (coherent / stateless - 1.0)
    );
}

fn bench_coherence(c: &mut Criterion) {
    let output = grid(1280, 720);
    let mut group = configured(c, "chain_memory_720p");
    for name in MODELS {
        let Some(mesh) = load(name) else {
            continue;
        };
        let (scene, _) = framed(mesh, output);
        for step in STEPS_DEG {
            let frames = orbit(&scene, step, FRAMES, output);
            let stateless = strokes(&scene, &frames, output, None);
            let coherent = strokes(&scene, &frames, output, Some(&mut ChainMemory::default()));
            report(
                name,
                step,
                "stateless",
                &Coherence::of_sequence(&stateless, 3.0),
            );
            report(
                name,
                step,
                "coherent",
                &Coherence::of_sequence(&coherent, 3.0),
            );
        }
        cost(
            name,
            &scene,
            &orbit(&scene, STEPS_DEG[0], FRAMES, output),
            output,
        );
        // One frame's analysis, the coherent one continuing from its neighbour each time.
        let frames = orbit(&scene, STEPS_DEG[0], 2, output);
        for (mode, coherent) in [("stateless", false), ("coherent", true)] {
            group.bench_function(BenchmarkId::new(mode, name), |b| {
                let mut memory = ChainMemory::default();
                let mut k = 0;
                b.iter(|| {
                    k += 1;
                    let f = &frames[k % 2];
                    let memory = coherent.then_some(&mut memory);
                    let ids = black_box(&f.ids);
                    let mut timings = Timings::default();
                    black_box(analyse(
                        &scene,
                        &f.camera,
                        &f.edges,
                        ids,
                        output,
                        memory,
                        &mut timings,
                    ))
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_coherence);
criterion_main!(benches);
