//! A small CPU stand-in for the GPU reference pass, for benchmarks only: meshes are drawn to
//! a depth buffer pushed slightly away from the camera, then every important edge is drawn
//! over it with its id and a depth test, so hidden parts of edges are missing.

use glam::{Vec2, Vec3};

use ukiyoe_core::camera::{Camera, PixelGrid, Projector};
use ukiyoe_core::lines::ObjectEdges;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::Scene;

/// Constant and slope-scaled depth bias (NDC depth units), as the GPU pass's depth bias.
const BIAS: f32 = 2e-5;
const BIAS_SLOPE: f32 = 1.5;

/// The reference id image of `scene` seen by `camera` in `grid`.
pub fn reference_image(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    grid: PixelGrid,
) -> IdImage {
    let (w, h) = (grid.width as usize, grid.height as usize);
    let mut depth = vec![f32::INFINITY; w * h];
    let mut ids = vec![0u32; w * h];
    for object in scene.objects.iter().filter(|o| o.visible) {
        let projector = Projector::new(camera, object.transform, grid);
        let projected: Vec<Option<Vec3>> = object
            .mesh
            .positions()
            .iter()
            .map(|&p| projector.project_point(p))
            .collect();
        for t in object.mesh.triangles() {
            if let [Some(a), Some(b), Some(c)] = t.map(|v| projected[v as usize]) {
                fill_triangle(&mut depth, grid, a, b, c);
            }
        }
    }
    for e in edges {
        let object = &scene.objects[e.object as usize];
        let projector = Projector::new(camera, object.transform, grid);
        let positions = object.mesh.positions();
        for &local in &e.important.ids {
            let edge = object.mesh.edges().edges()[local as usize];
            let [a, b] = edge
                .v
                .map(|v| projector.project_point(positions[v as usize]));
            if let (Some(a), Some(b)) = (a, b) {
                draw_line(&mut ids, &depth, grid, a, b, e.id_offset + local + 1);
            }
        }
    }
    IdImage::new(grid.width, grid.height, ids).expect("the buffer matches the grid")
}

/// Depth-only triangle fill at pixel centres; NDC depth is affine in screen space.
fn fill_triangle(depth: &mut [f32], grid: PixelGrid, a: Vec3, b: Vec3, c: Vec3) {
    let area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if area.abs() < 1e-12 {
        return;
    }
    // Depth gradient, for the slope-scaled bias.
    let dzdx = ((b.z - a.z) * (c.y - a.y) - (c.z - a.z) * (b.y - a.y)) / area;
    let dzdy = ((c.z - a.z) * (b.x - a.x) - (b.z - a.z) * (c.x - a.x)) / area;
    let bias = BIAS + BIAS_SLOPE * dzdx.abs().max(dzdy.abs());
    let lo = a.min(b).min(c);
    let hi = a.max(b).max(c);
    let x0 = (lo.x - 0.5).ceil().max(0.0) as usize;
    let y0 = (lo.y - 0.5).ceil().max(0.0) as usize;
    let x1 = ((hi.x - 0.5).floor() as i64).min(grid.width as i64 - 1);
    let y1 = ((hi.y - 0.5).floor() as i64).min(grid.height as i64 - 1);
    if x1 < x0 as i64 || y1 < y0 as i64 {
        return;
    }
    for y in y0..=y1 as usize {
        for x in x0..=x1 as usize {
            let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let w0 = ((b.x - p.x) * (c.y - p.y) - (b.y - p.y) * (c.x - p.x)) / area;
            let w1 = ((c.x - p.x) * (a.y - p.y) - (c.y - p.y) * (a.x - p.x)) / area;
            let w2 = 1.0 - w0 - w1;
            if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                continue;
            }
            let z = w0 * a.z + w1 * b.z + w2 * c.z + bias;
            let slot = &mut depth[y * grid.width as usize + x];
            if z < *slot {
                *slot = z;
            }
        }
    }
}

/// A depth-tested line, one pixel per step along the dominant axis.
fn draw_line(ids: &mut [u32], depth: &[f32], grid: PixelGrid, a: Vec3, b: Vec3, id: u32) {
    let d = b - a;
    let steps = d.x.abs().max(d.y.abs()).ceil().max(1.0) as u32;
    for s in 0..=steps {
        let q = a + d * (s as f32 / steps as f32);
        if let Some((x, y)) = grid.pixel_of(q.truncate()) {
            let i = (y * grid.width + x) as usize;
            if q.z <= depth[i] {
                ids[i] = id;
            }
        }
    }
}
