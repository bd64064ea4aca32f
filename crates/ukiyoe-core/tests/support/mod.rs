//! Meshes for the tests, benches and examples, in one place: a box, a UV sphere and a square
//! made in code, OBJ files merged into one mesh, the shared models (`../shared/models` beside
//! the project), and a camera framing a whole scene.
//!
//! Each user includes this file as a module (`#[path = ".../tests/support/mod.rs"] mod
//! support;`), so each uses only part of it.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::Vec3;
use ukiyoe_core::camera::{Camera, Projection};
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::scene::Scene;

// ---------------------------------------------------------------------------------------------
// Shapes

/// A mesh of shape made here, which is valid by construction.
fn built(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Arc<Mesh> {
    Arc::new(Mesh::new(positions, triangles).expect("a valid built-in shape"))
}

/// An axis-aligned box about the origin with outward-facing triangles.
pub fn cuboid(half: Vec3) -> Arc<Mesh> {
    let p: Vec<[f32; 3]> = (0..8)
        .map(|i| {
            let s = |bit: u32| if i & bit != 0 { 1.0 } else { -1.0 };
            (Vec3::new(s(1), s(2), s(4)) * half).to_array()
        })
        .collect();
    let t = [
        [0, 2, 3],
        [0, 3, 1], // -z
        [4, 5, 7],
        [4, 7, 6], // +z
        [0, 4, 6],
        [0, 6, 2], // -x
        [1, 3, 7],
        [1, 7, 5], // +x
        [0, 1, 5],
        [0, 5, 4], // -y
        [2, 6, 7],
        [2, 7, 3], // +y
    ];
    built(&p, &t)
}

/// A UV sphere of unit radius about the origin.
pub fn sphere(rings: u32, segments: u32) -> Arc<Mesh> {
    let mut p = vec![[0.0, 1.0, 0.0]];
    for i in 1..rings {
        let theta = std::f32::consts::PI * i as f32 / rings as f32;
        for j in 0..segments {
            let phi = 2.0 * std::f32::consts::PI * j as f32 / segments as f32;
            p.push([
                theta.sin() * phi.cos(),
                theta.cos(),
                -theta.sin() * phi.sin(),
            ]);
        }
    }
    p.push([0.0, -1.0, 0.0]);
    let bottom = p.len() as u32 - 1;
    let at = |i: u32, j: u32| 1 + (i - 1) * segments + j % segments;
    let mut t = Vec::new();
    for j in 0..segments {
        t.push([0, at(1, j), at(1, j + 1)]);
        t.push([bottom, at(rings - 1, j + 1), at(rings - 1, j)]);
        for i in 1..rings - 1 {
            t.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            t.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    built(&p, &t)
}

/// A square in the z = 0 plane, facing +z, from (x0, y0) to (x1, y1).
pub fn quad(x0: f32, y0: f32, x1: f32, y1: f32) -> Arc<Mesh> {
    built(
        &[[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]],
        &[[0, 1, 2], [0, 2, 3]],
    )
}

// ---------------------------------------------------------------------------------------------
// OBJ files

/// Every part of an OBJ file, triangulated, merged into one mesh; errors name the file.
pub fn load_obj(path: &Path) -> Result<Mesh, String> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..Default::default()
    };
    let (models, _) =
        tobj::load_obj(path, &options).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut positions: Vec<[f32; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    for model in &models {
        let base = positions.len() as u32;
        let m = &model.mesh;
        positions.extend(m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        triangles.extend(
            m.indices
                .chunks_exact(3)
                .map(|t| [base + t[0], base + t[1], base + t[2]]),
        );
    }
    Mesh::new(&positions, &triangles).map_err(|e| format!("{}: {e}", path.display()))
}

/// The shared test models' folder, `../shared/models` beside the project.
pub fn models_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models")
}

/// The file of shared model `name` (e.g. `"teapot"`), which may be absent.
pub fn model_path(name: &str) -> PathBuf {
    models_dir().join(format!("{name}.obj"))
}

/// Shared model `name` as one mesh; `Ok(None)` when its file is absent.
pub fn load_model(name: &str) -> Result<Option<Arc<Mesh>>, String> {
    let path = model_path(name);
    if !path.exists() {
        return Ok(None);
    }
    load_obj(&path).map(|mesh| Some(Arc::new(mesh)))
}

// ---------------------------------------------------------------------------------------------
// Framing

/// `Camera::fit` around the scene's bounding sphere (a unit sphere at the origin when nothing
/// is visible), from `azimuth_deg` and `elevation_deg`, for an image of `aspect`.
pub fn fit_scene(
    scene: &Scene,
    azimuth_deg: f32,
    elevation_deg: f32,
    aspect: f32,
) -> ukiyoe_core::Result<Camera> {
    let (centre, radius) = scene.bounding_sphere().unwrap_or((Vec3::ZERO, 1.0));
    Camera::fit(
        centre,
        radius,
        azimuth_deg,
        elevation_deg,
        Projection::default(),
        aspect,
    )
}
