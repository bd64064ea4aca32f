//! The shared test models as benchmark scenes (from `../shared/models` beside the project;
//! each one missing is skipped with a message), framed as the benchmarks view them.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion};

use ukiyoe_core::camera::{Camera, PixelGrid, Projection};
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::scene::{Object, Scene};

fn models_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models")
}

/// All parts of a model merged into one mesh, or `None` (with a message) when unavailable.
pub fn load(name: &str) -> Option<Arc<Mesh>> {
    let path = models_dir().join(format!("{name}.obj"));
    if !path.exists() {
        eprintln!("skipping {name}: {} not found", path.display());
        return None;
    }
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..Default::default()
    };
    let (models, _) = match tobj::load_obj(&path, &options) {
        Ok(loaded) => loaded,
        Err(e) => {
            eprintln!("skipping {name}: {e}");
            return None;
        }
    };
    let mut positions: Vec<[f32; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    for model in models {
        let base = positions.len() as u32;
        positions.extend(
            model
                .mesh
                .positions
                .chunks_exact(3)
                .map(|p| [p[0], p[1], p[2]]),
        );
        triangles.extend(
            model
                .mesh
                .indices
                .chunks_exact(3)
                .map(|t| [base + t[0], base + t[1], base + t[2]]),
        );
    }
    match Mesh::new(&positions, &triangles) {
        Ok(mesh) => Some(Arc::new(mesh)),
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
    let (centre, radius) = scene.bounding_sphere().expect("one visible object");
    Camera::fit(
        centre,
        radius,
        azimuth_deg,
        20.0,
        Projection::default(),
        grid.aspect(),
    )
    .expect("a valid framing")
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
