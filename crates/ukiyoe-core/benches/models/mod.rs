//! The shared test models as benchmark scenes (from `../shared/models` beside the project;
//! each one missing is skipped with a message), framed as the benchmarks view them. Loading
//! and framing are `tests/support`, shared with the tests and examples.

#[path = "../../tests/support/mod.rs"]
pub mod support;

use std::sync::Arc;
use std::time::Duration;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion};

use ukiyoe_core::camera::{Camera, PixelGrid};
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::scene::{Object, Scene};

/// All parts of a model merged into one mesh, or `None` (with a message) when unavailable.
pub fn load(name: &str) -> Option<Arc<Mesh>> {
    match support::load_model(name) {
        Ok(Some(mesh)) => Some(mesh),
        Ok(None) => {
            eprintln!(
                "skipping {name}: {} not found",
                support::model_path(name).display()
            );
            None
        }
        Err(e) => {
            eprintln!("skipping {name}: {e}");
            None
        }
    }
}

/// One object with default lines, framed by `Camera::fit` from 30° azimuth, 20° up.
pub fn framed(mesh: Arc<Mesh>, grid: PixelGrid) -> (Scene, Camera) {
    let scene = Scene {
        objects: vec![Object::new(mesh)],
        lights: vec![],
    };
    let camera = orbit_camera(&scene, 30.0, grid);
    (scene, camera)
}

/// `scene` framed by `Camera::fit` from `azimuth_deg`, 20° up.
pub fn orbit_camera(scene: &Scene, azimuth_deg: f32, grid: PixelGrid) -> Camera {
    assert!(scene.bounding_sphere().is_some(), "one visible object");
    support::fit_scene(scene, azimuth_deg, 20.0, grid.aspect()).expect("a valid framing")
}

pub fn grid(width: u32, height: u32) -> PixelGrid {
    PixelGrid { width, height }
}

pub fn configured<'c>(c: &'c mut Criterion, name: &str) -> BenchmarkGroup<'c, WallTime> {
    let mut group = c.benchmark_group(name);
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    group
}
