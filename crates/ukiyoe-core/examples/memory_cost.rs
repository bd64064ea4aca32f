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
//! viewer does while nobody moves it. `MODEL` `boxes-N` is N boxes sharing one mesh on a grid,
//! as the scaling study's objects series (`ukiyoe bench --scaling`).

#[path = "../benches/models/mod.rs"]
#[allow(dead_code)]
mod models;
#[path = "../benches/raster/mod.rs"]
mod raster;

use std::hint::black_box;
use std::sync::Arc;

use glam::{Mat4, Vec3};
use models::{framed, grid, load, orbit_camera, support};
use ukiyoe_core::camera::{Camera, PixelGrid};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::lines::{analyse, scene_important_edges, ObjectEdges};
use ukiyoe_core::memory::ChainMemory;
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::{Object, Scene};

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

/// `count` unit boxes sharing one mesh, 1.6 apart on a cubic grid.
fn boxes(count: usize) -> Scene {
    let mesh: Arc<Mesh> = support::cuboid(Vec3::splat(0.5));
    let side = (count as f64).cbrt().ceil() as usize;
    let objects = (0..count)
        .map(|k| {
            let cell = Vec3::new(
                (k / (side * side)) as f32,
                ((k / side) % side) as f32,
                (k % side) as f32,
            );
            let mut object = Object::new(Arc::clone(&mesh));
            object.transform = Mat4::from_translation(cell * 1.6);
            object
        })
        .collect();
    Scene {
        objects,
        lights: vec![],
    }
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
    let scene = match name.strip_prefix("boxes-") {
        Some(count) => boxes(count.parse().expect("boxes-N with N a count")),
        None => {
            let Some(mesh) = load(&name) else {
                std::process::exit(1);
            };
            framed(mesh, output).0
        }
    };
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
