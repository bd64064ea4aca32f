//! What the chain memory costs, in instructions rather than milliseconds (the shared machine
//! is too noisy for a few per cent): an orbit of one shared model at 720p (reference images
//! from the benches' CPU rasteriser), each frame analysed without memory and then with it, in
//! two functions that callgrind can count apart:
//!
//! ```text
//! cargo build --release -p ukiyoe-core --example memory_cost
//! for mode in stateless coherent; do
//!   valgrind --tool=callgrind --toggle-collect="memory_cost::analyse_$mode" \
//!     target/release/examples/memory_cost [MODEL] [STEP_DEG] 2>&1 | grep Collected
//! done
//! ```
//!
//! `STEP_DEG` is the orbit's step (0.25° by default); 0 renders one still view 12 times, as a
//! viewer does while nobody moves it.

#[path = "../benches/models/mod.rs"]
#[allow(dead_code)]
mod models;
#[path = "../benches/raster/mod.rs"]
mod raster;

use std::hint::black_box;

use models::{framed, grid, load, orbit_camera};
use ukiyoe_core::camera::{Camera, PixelGrid};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::lines::{analyse, scene_important_edges, ObjectEdges};
use ukiyoe_core::memory::ChainMemory;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::Scene;

const FRAMES: usize = 12;

struct Frame {
    camera: Camera,
    edges: Vec<ObjectEdges>,
    ids: IdImage,
}

fn analyse_frame(scene: &Scene, f: &Frame, output: PixelGrid, memory: Option<&mut ChainMemory>) {
    let mut timings = Timings::default();
    let art = analyse(
        scene,
        &f.camera,
        &f.edges,
        &f.ids,
        output,
        memory,
        &mut timings,
    );
    black_box(art.expect("valid frame"));
}

#[inline(never)]
fn analyse_stateless(scene: &Scene, f: &Frame, output: PixelGrid) {
    analyse_frame(scene, f, output, None);
}

#[inline(never)]
fn analyse_coherent(scene: &Scene, f: &Frame, output: PixelGrid, memory: &mut ChainMemory) {
    analyse_frame(scene, f, output, Some(memory));
}

fn main() {
    let name = std::env::args().nth(1).unwrap_or_else(|| "trumpet".into());
    let step_deg: f32 = std::env::args()
        .nth(2)
        .map_or(0.25, |a| a.parse().expect("a step in degrees"));
    let output = grid(1280, 720);
    let Some(mesh) = load(&name) else {
        std::process::exit(1);
    };
    let (scene, _) = framed(mesh, output);
    let frames: Vec<Frame> = (0..FRAMES)
        .map(|i| {
            let camera = orbit_camera(&scene, 30.0 + i as f32 * step_deg, output);
            let edges = scene_important_edges(&scene, &camera).expect("valid scene");
            let ids = raster::reference_image(&scene, &camera, &edges, output);
            Frame { camera, edges, ids }
        })
        .collect();
    let mut memory = ChainMemory::default();
    for f in &frames {
        analyse_stateless(&scene, f, output);
        analyse_coherent(&scene, f, output, &mut memory);
    }
}
