//! GPU tests of the renderer, on whatever adapter opens (lavapipe in CI).
//!
//! With no adapter every test prints why and returns, unless `UKIYOE_REQUIRE_GPU=1`, when it
//! fails instead. Snapshot tests compare with `tests/reference/*.png` (written when missing or
//! with `UKIYOE_REGENERATE=1`) and write actual and difference images to `target/render-diffs`
//! on a mismatch. Images are small (256×160) because lavapipe on two cores is slow.

#![cfg(feature = "render")]

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use glam::{Mat4, Vec2, Vec3};
use ukiyoe_core::camera::{Camera, PixelGrid, Projection, Projector};
use ukiyoe_core::frame::{Frame, RenderOptions};
use ukiyoe_core::lines::scene_important_edges;
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::render::{DebugView, RenderContext, Renderer};
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::{Light, Object, Scene, MAX_LIGHTS};
use ukiyoe_core::style::{BuiltinPattern, ColourStyle, Fill, Image, Noise, PatternSource, Shading};
use ukiyoe_core::Error;

const W: u32 = 256;
const H: u32 = 160;

// ---------------------------------------------------------------------------------------------
// Opening the GPU

/// One context for the whole test binary; `None` (with the reason) when no adapter opens.
fn shared_context() -> Result<Arc<RenderContext>, String> {
    static CONTEXT: OnceLock<Result<Arc<RenderContext>, String>> = OnceLock::new();
    CONTEXT
        .get_or_init(|| RenderContext::new().map_err(|e| e.to_string()))
        .clone()
}

fn gpu_required() -> bool {
    std::env::var("UKIYOE_REQUIRE_GPU").is_ok_and(|v| v == "1")
}

/// The shared context, or `None` after printing why the test is skipped. With
/// `UKIYOE_REQUIRE_GPU=1`, a missing adapter fails the test.
fn context() -> Option<Arc<RenderContext>> {
    match shared_context() {
        Ok(c) => Some(c),
        Err(e) if gpu_required() => panic!("UKIYOE_REQUIRE_GPU=1 but no adapter: {e}"),
        Err(e) => {
            eprintln!("skipping GPU test: {e}");
            None
        }
    }
}

fn options(width: u32, height: u32) -> RenderOptions {
    RenderOptions {
        width,
        height,
        ..Default::default()
    }
}

fn renderer_with(options: RenderOptions) -> Option<Renderer> {
    let context = context()?;
    Some(Renderer::with_context(context, options).expect("renderer"))
}

fn renderer() -> Option<Renderer> {
    renderer_with(options(W, H))
}

fn on_lavapipe(r: &Renderer) -> bool {
    r.adapter().name.to_lowercase().contains("llvmpipe")
}

// ---------------------------------------------------------------------------------------------
// Scenes

fn mesh(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Arc<Mesh> {
    Arc::new(Mesh::new(positions, triangles).expect("valid mesh"))
}

/// An axis-aligned box with outward-facing triangles.
fn cuboid(half: Vec3) -> Arc<Mesh> {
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
    mesh(&p, &t)
}

/// A UV sphere of unit radius.
fn sphere(rings: u32, segments: u32) -> Arc<Mesh> {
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
    mesh(&p, &t)
}

/// A square in the z = 0 plane, facing +z, from (x0, y0) to (x1, y1).
fn quad(x0: f32, y0: f32, x1: f32, y1: f32) -> Arc<Mesh> {
    mesh(
        &[[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]],
        &[[0, 1, 2], [0, 2, 3]],
    )
}

fn models_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/models")
}

/// A model from the shared folder merged into one mesh, or `None` (printing why).
fn model(name: &str) -> Option<Arc<Mesh>> {
    let path = models_dir().join(format!("{name}.obj"));
    if !path.exists() {
        eprintln!("skipping: {} not found", path.display());
        return None;
    }
    let load = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..Default::default()
    };
    let (models, _) = tobj::load_obj(&path, &load).expect("readable OBJ");
    let mut positions: Vec<[f32; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    for m in models {
        let base = positions.len() as u32;
        positions.extend(m.mesh.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        triangles.extend(
            m.mesh
                .indices
                .chunks_exact(3)
                .map(|t| [base + t[0], base + t[1], base + t[2]]),
        );
    }
    Some(mesh(&positions, &triangles))
}

fn scene_of(objects: Vec<Object>) -> Scene {
    Scene {
        objects,
        lights: vec![Light {
            position: Vec3::new(6.0, 4.0, 5.0),
            strength: 60.0,
        }],
    }
}

fn fit(scene: &Scene, azimuth: f32, elevation: f32) -> Camera {
    let (centre, radius) = scene.bounding_sphere().expect("a visible object");
    Camera::fit(
        centre,
        radius,
        azimuth,
        elevation,
        Projection::default(),
        W as f32 / H as f32,
    )
    .unwrap()
}

/// An orthographic camera on +z showing `height` world units, so world x, y map linearly to
/// pixels: `H / height` pixels per unit.
fn ortho_front(height: f32) -> Camera {
    Camera::look_at(
        Vec3::new(0.0, 0.0, 10.0),
        Vec3::ZERO,
        Vec3::Y,
        Projection::Orthographic { height },
        0.5,
        20.0,
    )
    .unwrap()
}

/// Colour blocks only: no lines, no paper, so pixels show the fill alone.
fn colour_only(object: &mut Object, colour: ColourStyle) {
    object.colour = colour;
    object.lines.enabled = false;
}

fn no_paper(width: u32, height: u32) -> RenderOptions {
    RenderOptions {
        paper: false,
        background: [1.0, 1.0, 1.0],
        ..options(width, height)
    }
}

// ---------------------------------------------------------------------------------------------
// Image helpers

fn pixel(frame: &Frame, x: u32, y: u32) -> [u8; 4] {
    let i = ((y * frame.width + x) * 4) as usize;
    [
        frame.image[i],
        frame.image[i + 1],
        frame.image[i + 2],
        frame.image[i + 3],
    ]
}

fn luma(p: [u8; 4]) -> f32 {
    (0.299 * p[0] as f32 + 0.587 * p[1] as f32 + 0.114 * p[2] as f32) / 255.0
}

/// Pixels that are not the white background of [`no_paper`].
fn object_pixels(frame: &Frame) -> Vec<(u32, u32)> {
    (0..frame.height)
        .flat_map(|y| (0..frame.width).map(move |x| (x, y)))
        .filter(|&(x, y)| pixel(frame, x, y) != [255, 255, 255, 255])
        .collect()
}

fn ids_present(image: &IdImage) -> BTreeSet<u32> {
    image.ids.iter().copied().filter(|&id| id != 0).collect()
}

// ---------------------------------------------------------------------------------------------
// Adapter

/// The Python binding keeps a renderer in a `Mutex` and renders without the GIL.
#[test]
fn renderers_and_contexts_can_move_between_threads() {
    fn send_and_sync<T: Send + Sync>() {}
    send_and_sync::<Renderer>();
    send_and_sync::<RenderContext>();
}

#[test]
fn adapter_is_reported() {
    let Some(r) = renderer() else { return };
    let a = r.adapter();
    eprintln!("adapter: {a:?}");
    assert!(!a.name.is_empty());
    assert!(a.max_texture_side >= 2048, "{a:?}");
    assert!(!ukiyoe_core::render::list_adapters().is_empty());
}

// ---------------------------------------------------------------------------------------------
// Reference pass

/// Global ids of the edges of `object_index` that touch a front-facing face: for a convex mesh
/// exactly the visible ones.
fn front_facing_edges(
    scene: &Scene,
    camera: &Camera,
    object_index: usize,
    id_offset: u32,
) -> BTreeSet<u32> {
    let object = &scene.objects[object_index];
    let m = &object.mesh;
    let eye = object.transform.inverse().transform_point3(camera.eye);
    let front: Vec<bool> = m
        .triangles()
        .iter()
        .zip(m.face_normals())
        .map(|(t, n)| (eye - m.positions()[t[0] as usize]).dot(*n) > 1e-6)
        .collect();
    m.edges()
        .edges()
        .iter()
        .enumerate()
        .filter(|(_, e)| {
            e.faces
                .iter()
                .any(|&f| front.get(f as usize).copied().unwrap_or(false))
        })
        .map(|(local, _)| id_offset + local as u32 + 1)
        .collect()
}

/// Checks an id image of convex objects against the CPU's answer: every important edge with a
/// front-facing face is present, and any other id appears only within a pixel and a half of
/// one of its end points, the single pixel a hidden edge may leave where it meets the
/// silhouette (the tracer drops such one-pixel segments).
fn assert_convex_ids(ids: &IdImage, scene: &Scene, camera: &Camera, expected_per_object: usize) {
    let edges = scene_important_edges(scene, camera).unwrap();
    let mut expected = BTreeSet::new();
    let mut ends = std::collections::BTreeMap::new();
    for e in &edges {
        let object = &scene.objects[e.object as usize];
        let visible = front_facing_edges(scene, camera, e.object as usize, e.id_offset);
        let important: BTreeSet<u32> = e
            .important
            .ids
            .iter()
            .map(|&l| e.id_offset + l + 1)
            .collect();
        let front: BTreeSet<u32> = visible.intersection(&important).copied().collect();
        assert_eq!(front.len(), expected_per_object);
        expected.extend(front);
        let projector = Projector::new(camera, object.transform, ids.grid());
        for &local in &e.important.ids {
            let edge = object.mesh.edges().edges()[local as usize];
            let p = edge.v.map(|v| {
                projector
                    .project_point(object.mesh.positions()[v as usize])
                    .unwrap()
                    .truncate()
            });
            ends.insert(e.id_offset + local + 1, p);
        }
    }
    let present = ids_present(ids);
    assert!(
        expected.is_subset(&present),
        "missing {:?}",
        expected.difference(&present).collect::<Vec<_>>()
    );
    for &id in present.difference(&expected) {
        let p = ends
            .get(&id)
            .unwrap_or_else(|| panic!("id {id} is not an important edge"));
        for (i, _) in ids.ids.iter().enumerate().filter(|(_, &v)| v == id) {
            let centre = Vec2::new(
                (i as u32 % ids.width) as f32 + 0.5,
                (i as u32 / ids.width) as f32 + 0.5,
            );
            let near_end = p.iter().any(|q| q.distance(centre) <= 1.5);
            assert!(
                near_end,
                "hidden edge {id} drawn at {centre}, away from its ends {p:?}"
            );
        }
    }
}

#[test]
fn cube_reference_ids_are_exactly_the_visible_edges() {
    let Some(mut r) = renderer() else { return };
    let mut left = Object::new(cuboid(Vec3::ONE));
    left.transform = Mat4::from_translation(Vec3::new(-1.8, 0.0, 0.0));
    let mut right = Object::new(cuboid(Vec3::new(0.8, 1.2, 0.8)));
    right.transform = Mat4::from_translation(Vec3::new(1.8, 0.0, 0.0)) * Mat4::from_rotation_y(0.3);
    let scene = scene_of(vec![left, right]);
    let camera = fit(&scene, 40.0, 30.0);
    let ids = r.reference_image(&scene, &camera).unwrap();
    assert_eq!((ids.width, ids.height), (W, H));
    // Every cube edge is a crease; the 9 of 12 with a front-facing face are visible.
    assert_convex_ids(&ids, &scene, &camera, 9);
}

#[test]
fn reference_scale_sets_the_id_image_size() {
    let Some(mut r) = renderer_with(RenderOptions {
        reference_scale: 0.5,
        ..options(W, H)
    }) else {
        return;
    };
    let scene = scene_of(vec![Object::new(cuboid(Vec3::ONE))]);
    let camera = fit(&scene, 40.0, 30.0);
    let ids = r.reference_image(&scene, &camera).unwrap();
    assert_eq!((ids.width, ids.height), (W / 2, H / 2));
    assert_convex_ids(&ids, &scene, &camera, 9);
}

/// Möller–Trumbore: the ray parameter of the hit of `origin + t·dir` with a triangle.
fn ray_hit(origin: Vec3, dir: Vec3, [a, b, c]: [Vec3; 3]) -> Option<f32> {
    let (e1, e2) = (b - a, c - a);
    let p = dir.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-12 {
        return None;
    }
    let s = origin - a;
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let v = dir.dot(q) / det;
    if u < 0.0 || v < 0.0 || u + v > 1.0 {
        return None;
    }
    Some(e2.dot(q) / det)
}

#[test]
fn teapot_reference_ids_are_important_and_hold_the_unoccluded_silhouettes() {
    let Some(mut r) = renderer() else { return };
    let Some(teapot) = model("teapot") else {
        return;
    };
    let scene = scene_of(vec![Object::new(teapot)]);
    let camera = fit(&scene, 30.0, 20.0);
    let ids = r.reference_image(&scene, &camera).unwrap();
    let edges = scene_important_edges(&scene, &camera).unwrap();
    let important: BTreeSet<u32> = edges[0].important.ids.iter().map(|&l| l + 1).collect();
    let present = ids_present(&ids);
    assert!(
        present.is_subset(&important),
        "ids outside the important edges"
    );

    // The CPU's answer for silhouettes: an edge whose midpoint no other face hides, and which
    // is at least 3 pixels long on screen, must appear.
    let m = &scene.objects[0].mesh;
    let pos = m.positions();
    let projector = Projector::new(&camera, Mat4::IDENTITY, ids.grid());
    let triangles: Vec<[Vec3; 3]> = m
        .triangles()
        .iter()
        .map(|t| t.map(|v| pos[v as usize]))
        .collect();
    let mut expected = Vec::new();
    for (k, &local) in edges[0].important.ids.iter().enumerate() {
        if edges[0].important.kinds[k] & ukiyoe_core::important::kind::SILHOUETTE == 0 {
            continue;
        }
        let e = m.edges().edges()[local as usize];
        let [a, b] = e.v.map(|v| pos[v as usize]);
        let (Some(pa), Some(pb)) = (projector.project_point(a), projector.project_point(b)) else {
            continue;
        };
        if pa.truncate().distance(pb.truncate()) < 3.0 {
            continue;
        }
        let mid = (a + b) * 0.5;
        let dir = mid - camera.eye;
        let hidden = triangles.iter().enumerate().any(|(f, tri)| {
            !e.faces.contains(&(f as u32))
                && ray_hit(camera.eye, dir, *tri).is_some_and(|t| t > 1e-4 && t < 1.0 - 1e-3)
        });
        if !hidden {
            expected.push(local + 1);
        }
    }
    assert!(
        expected.len() > 50,
        "too few unoccluded silhouettes: {}",
        expected.len()
    );
    let found = expected.iter().filter(|id| present.contains(id)).count();
    let share = found as f32 / expected.len() as f32;
    assert!(
        share >= 0.9,
        "{found} of {} unoccluded silhouettes present",
        expected.len()
    );
}

/// The pixel convention shared with the tracer: a horizontal edge at pixel row y + f lands in
/// row y (centres at +0.5, y down) for f = 0.25 and 0.75.
#[test]
fn reference_lines_land_in_the_rows_the_camera_predicts() {
    let Some(mut r) = renderer() else { return };
    // 4 world units over 160 px: 40 px a unit, image centre at (128, 80).
    let camera = ortho_front(4.0);
    let grid = PixelGrid {
        width: W,
        height: H,
    };
    let (top, bottom) = (40.25f32, 110.75f32);
    let world_y = |py: f32| (80.0 - py) / 40.0;
    let scene = scene_of(vec![Object::new(quad(
        -1.5,
        world_y(bottom),
        1.5,
        world_y(top),
    ))]);
    let projector = Projector::new(&camera, Mat4::IDENTITY, grid);
    let corner = projector
        .project_point(Vec3::new(-1.5, world_y(top), 0.0))
        .unwrap();
    assert!(
        (corner.truncate() - Vec2::new(68.0, top)).length() < 1e-3,
        "{corner}"
    );

    let ids = r.reference_image(&scene, &camera).unwrap();
    let edges = &scene.objects[0].mesh.edges().edges();
    let id_of = |v: [u32; 2]| edges.iter().position(|e| e.v == v).unwrap() as u32 + 1;
    let (top_id, bottom_id) = (id_of([2, 3]), id_of([0, 1]));
    let at = |x: u32, y: u32| ids.ids[(y * W + x) as usize];
    for x in [90, 128, 170] {
        assert_eq!(at(x, top as u32), top_id, "top edge at x = {x}");
        assert_ne!(at(x, top as u32 - 1), top_id);
        assert_ne!(at(x, top as u32 + 1), top_id);
        assert_eq!(at(x, bottom as u32), bottom_id, "bottom edge at x = {x}");
        assert_ne!(at(x, bottom as u32 + 1), bottom_id);
    }
}

/// A pixel-sized square around a point covers exactly the pixel `PixelGrid::pixel_of` gives.
#[test]
fn projected_points_light_exactly_their_pixel() {
    let Some(mut r) = renderer_with(no_paper(W, H)) else {
        return;
    };
    let camera = ortho_front(4.0);
    let grid = PixelGrid {
        width: W,
        height: H,
    };
    let projector = Projector::new(&camera, Mat4::IDENTITY, grid);
    let half = 0.5 / 40.0;
    for (x, y) in [
        (0.31f32, 0.27f32),
        (-1.113, 0.612),
        (2.0 + 0.2 / 40.0, -1.3 - 0.3 / 40.0),
    ] {
        let mut o = Object::new(quad(x - half, y - half, x + half, y + half));
        colour_only(
            &mut o,
            ColourStyle {
                colour: [0.0, 0.0, 0.0],
                fill: Fill::Flat,
                noise: Noise {
                    strength: 0.0,
                    scale: 1.0,
                },
            },
        );
        let scene = scene_of(vec![o]);
        let expected = grid
            .pixel_of(
                projector
                    .project_point(Vec3::new(x, y, 0.0))
                    .unwrap()
                    .truncate(),
            )
            .unwrap();
        let plain = r.render_plain(&scene, &camera).unwrap();
        let frame = r.render_frame(&scene, &camera, false).unwrap();
        assert_eq!(
            object_pixels(&frame),
            vec![expected],
            "colour pass, point ({x}, {y})"
        );
        let lit: Vec<usize> = plain
            .chunks(4)
            .enumerate()
            .filter(|(_, p)| p[0] < 250)
            .map(|(i, _)| i)
            .collect();
        assert_eq!(
            lit,
            vec![(expected.1 * W + expected.0) as usize],
            "plain pass"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Colour styles

fn flat(colour: [f32; 3], noise: f32) -> ColourStyle {
    ColourStyle {
        colour,
        fill: Fill::Flat,
        noise: Noise {
            strength: noise,
            scale: 1.0,
        },
    }
}

/// Mean luma of the object's pixels left and right of the image centre.
fn left_right_luma(frame: &Frame) -> (f32, f32) {
    let (mut l, mut r) = ((0.0, 0), (0.0, 0));
    for (x, y) in object_pixels(frame) {
        let side = if x < frame.width / 2 { &mut l } else { &mut r };
        side.0 += luma(pixel(frame, x, y));
        side.1 += 1;
    }
    assert!(l.1 > 500 && r.1 > 500, "object too small: {l:?} {r:?}");
    (l.0 / l.1 as f32, r.0 / r.1 as f32)
}

fn lit_sphere(fill: Fill, light_x: f32) -> Scene {
    let mut o = Object::new(sphere(24, 48));
    colour_only(
        &mut o,
        ColourStyle {
            colour: [0.95, 0.85, 0.5],
            fill,
            noise: Noise {
                strength: 0.2,
                scale: 1.0,
            },
        },
    );
    Scene {
        objects: vec![o],
        lights: vec![Light {
            position: Vec3::new(light_x, 0.0, 0.0),
            strength: 100.0,
        }],
    }
}

#[test]
fn bokashi_is_brighter_on_the_side_of_the_light() {
    let Some(mut r) = renderer_with(no_paper(W, H)) else {
        return;
    };
    let camera = ortho_front(3.0);
    let shade = [0.15, 0.12, 0.3];
    for fill in [
        Fill::bokashi1(shade),
        Fill::Bokashi2 {
            shading: Shading::Gouraud,
            shade,
        },
        Fill::Bokashi2 {
            shading: Shading::Phong,
            shade,
        },
    ] {
        let (l, rr) = left_right_luma(
            &r.render_frame(&lit_sphere(fill.clone(), 10.0), &camera, false)
                .unwrap(),
        );
        assert!(
            rr > l + 0.15,
            "{fill:?}: light on the right, left {l} right {rr}"
        );
        let (l, rr) = left_right_luma(
            &r.render_frame(&lit_sphere(fill.clone(), -10.0), &camera, false)
                .unwrap(),
        );
        assert!(
            l > rr + 0.15,
            "{fill:?}: light on the left, left {l} right {rr}"
        );
    }
}

#[test]
fn bokashi2_with_no_light_is_all_shade() {
    let Some(mut r) = renderer_with(no_paper(W, H)) else {
        return;
    };
    let mut scene = lit_sphere(
        Fill::Bokashi2 {
            shading: Shading::Phong,
            shade: [0.2, 0.2, 0.2],
        },
        10.0,
    );
    scene.lights.clear();
    scene.objects[0].colour.noise.strength = 0.0;
    let frame = r.render_frame(&scene, &ortho_front(3.0), false).unwrap();
    let px = object_pixels(&frame);
    assert!(px
        .iter()
        .all(|&(x, y)| pixel(&frame, x, y) == [51, 51, 51, 255]));
}

#[test]
fn flat_fill_without_noise_is_the_colour() {
    let Some(mut r) = renderer_with(no_paper(W, H)) else {
        return;
    };
    let mut o = Object::new(sphere(12, 24));
    colour_only(&mut o, flat([0.2, 0.4, 0.6], 0.0));
    let frame = r
        .render_frame(&scene_of(vec![o]), &ortho_front(3.0), false)
        .unwrap();
    let px = object_pixels(&frame);
    assert!(px.len() > 5000);
    assert!(px
        .iter()
        .all(|&(x, y)| pixel(&frame, x, y) == [51, 102, 153, 255]));
}

/// The noise is looked up relative to the projected centre (eq. 6, 7): moving the object moves
/// its grain with it.
#[test]
fn noise_moves_with_the_object() {
    let Some(mut r) = renderer_with(no_paper(W, H)) else {
        return;
    };
    let camera = ortho_front(4.0); // 40 px a world unit
    let render_at = |r: &mut Renderer, x: f32| {
        let mut o = Object::new(sphere(16, 32));
        colour_only(&mut o, flat([0.5, 0.5, 0.5], 1.0));
        o.transform = Mat4::from_translation(Vec3::new(x, 0.0, 0.0));
        r.render_frame(&scene_of(vec![o]), &camera, false).unwrap()
    };
    let (a, b) = (render_at(&mut r, -0.5), render_at(&mut r, 0.5));
    let interior = |f: &Frame, x: u32, y: u32| {
        (x >= 2 && y >= 2 && x + 2 < W && y + 2 < H)
            && [(0i32, 0i32), (-2, 0), (2, 0), (0, -2), (0, 2)]
                .iter()
                .all(|(dx, dy)| {
                    pixel(f, (x as i32 + dx) as u32, (y as i32 + dy) as u32) != [255; 4]
                })
    };
    let (mut followed, mut fixed, mut n_followed, mut n_fixed) = (0.0, 0.0, 0, 0);
    for y in 0..H {
        for x in 0..W - 40 {
            if interior(&a, x, y) && interior(&b, x + 40, y) {
                followed += (luma(pixel(&a, x, y)) - luma(pixel(&b, x + 40, y))).abs();
                n_followed += 1;
            }
            if interior(&a, x, y) && interior(&b, x, y) {
                fixed += (luma(pixel(&a, x, y)) - luma(pixel(&b, x, y))).abs();
                n_fixed += 1;
            }
        }
    }
    assert!(
        n_followed > 3000 && n_fixed > 1000,
        "{n_followed} {n_fixed}"
    );
    let (followed, fixed) = (followed / n_followed as f32, fixed / n_fixed as f32);
    assert!(
        followed < 0.004,
        "grain moved against the object: {followed}"
    );
    assert!(fixed > 0.02, "grain too weak to tell: {fixed}");
}

/// Variance of luma over the object's pixels.
fn luma_variance(frame: &Frame) -> f32 {
    let v: Vec<f32> = object_pixels(frame)
        .into_iter()
        .map(|(x, y)| luma(pixel(frame, x, y)))
        .collect();
    let mean = v.iter().sum::<f32>() / v.len() as f32;
    v.iter().map(|l| (l - mean).powi(2)).sum::<f32>() / v.len() as f32
}

#[test]
fn patterns_show_as_variance_that_flat_fills_lack() {
    let Some(mut r) = renderer_with(no_paper(W, H)) else {
        return;
    };
    let camera = ortho_front(4.0);
    let mut render = |fill: Fill| {
        let mut o = Object::new(quad(-2.5, -1.5, 2.5, 1.5));
        colour_only(
            &mut o,
            ColourStyle {
                colour: [0.9, 0.75, 0.5],
                fill,
                noise: Noise {
                    strength: 0.3,
                    scale: 1.0,
                },
            },
        );
        luma_variance(&r.render_frame(&scene_of(vec![o]), &camera, false).unwrap())
    };
    let flat_variance = render(Fill::Flat);
    let stripes: Vec<u8> = (0..16 * 16)
        .flat_map(|i| if i % 16 < 8 { [0, 0, 0, 255] } else { [255; 4] })
        .collect();
    let mut sources: Vec<PatternSource> = BuiltinPattern::ALL
        .into_iter()
        .map(PatternSource::Builtin)
        .collect();
    sources.push(PatternSource::Image(Image::new(16, 16, stripes).unwrap()));
    for source in sources {
        let v = render(Fill::Pattern {
            source: source.clone(),
            ink: [0.1, 0.1, 0.3],
            scale: 1.0,
        });
        assert!(
            v > flat_variance * 4.0 && v > 0.005,
            "{source:?}: {v} vs flat {flat_variance}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Strokes and the whole frame

fn boxes() -> Scene {
    let mut tall = Object::new(cuboid(Vec3::new(0.6, 1.4, 0.6)));
    tall.transform = Mat4::from_translation(Vec3::new(-1.0, 0.4, -1.2));
    tall.colour = ColourStyle {
        colour: [0.80, 0.30, 0.20],
        fill: Fill::bokashi1([0.35, 0.10, 0.12]),
        noise: Noise::default(),
    };
    let mut cube = Object::new(cuboid(Vec3::splat(0.7)));
    cube.transform = Mat4::from_translation(Vec3::new(1.1, -0.3, 0.2)) * Mat4::from_rotation_y(0.5);
    cube.colour = ColourStyle {
        colour: [0.35, 0.62, 0.35],
        fill: Fill::Bokashi2 {
            shading: Shading::Phong,
            shade: [0.10, 0.25, 0.20],
        },
        noise: Noise::default(),
    };
    let mut flat_box = Object::new(cuboid(Vec3::new(1.2, 0.35, 0.8)));
    flat_box.transform = Mat4::from_translation(Vec3::new(-0.3, -0.65, 1.3));
    flat_box.colour = ColourStyle {
        colour: [0.93, 0.85, 0.62],
        fill: Fill::Pattern {
            source: PatternSource::Builtin(BuiltinPattern::Seigaiha),
            ink: [0.15, 0.25, 0.5],
            scale: 1.0,
        },
        noise: Noise::default(),
    };
    scene_of(vec![tall, cube, flat_box])
}

#[test]
fn strokes_are_drawn_in_ink_along_the_polylines() {
    let Some(mut r) = renderer() else { return };
    // Light colour blocks, so every dark pixel is ink.
    let mut scene = boxes();
    for o in &mut scene.objects {
        o.colour.fill = Fill::Flat;
    }
    let camera = fit(&scene, 35.0, 25.0);
    let frame = r.render_frame(&scene, &camera, true).unwrap();
    assert!(
        frame.polylines.len() >= 6,
        "{} polylines",
        frame.polylines.len()
    );
    let dark = |x: i32, y: i32| {
        (0..W as i32).contains(&x)
            && (0..H as i32).contains(&y)
            && luma(pixel(&frame, x as u32, y as u32)) < 0.3
    };
    let (mut near_ink, mut samples) = (0, 0);
    for line in &frame.polylines {
        for pair in line.points.windows(2) {
            for k in 0..8 {
                let p = pair[0].lerp(pair[1], (k as f32 + 0.5) / 8.0);
                assert!(
                    p.x >= 0.0 && p.y >= 0.0 && p.x <= W as f32 && p.y <= H as f32,
                    "{p}"
                );
                samples += 1;
                let (x, y) = (p.x as i32, p.y as i32);
                if (-1..=1).any(|dy| (-1..=1).any(|dx| dark(x + dx, y + dy))) {
                    near_ink += 1;
                }
            }
        }
    }
    assert!(
        near_ink as f32 >= 0.85 * samples as f32,
        "{near_ink} of {samples} samples near ink"
    );

    // Without lines the same view has no ink at all: the dark pixels were strokes.
    let mut unlined = scene.clone();
    for o in &mut unlined.objects {
        o.lines.enabled = false;
    }
    let bare = r.render_frame(&unlined, &camera, false).unwrap();
    assert!(bare.polylines.is_empty());
    let ink = |f: &Frame| {
        f.image
            .chunks(4)
            .filter(|p| luma([p[0], p[1], p[2], p[3]]) < 0.2)
            .count()
    };
    assert!(
        ink(&frame) > 300 && ink(&bare) == 0,
        "{} vs {}",
        ink(&frame),
        ink(&bare)
    );
}

#[test]
fn the_same_frame_twice_is_byte_identical() {
    let Some(mut r) = renderer() else { return };
    let scene = boxes();
    let camera = fit(&scene, 35.0, 25.0);
    let a = r.render_frame(&scene, &camera, true).unwrap();
    let b = r.render_frame(&scene, &camera, true).unwrap();
    assert_eq!(a.image.len(), (W * H * 4) as usize);
    assert!(a.image == b.image, "images differ");
    assert_eq!(a.polylines, b.polylines);
    assert_eq!(a.ids, b.ids);
    // A second renderer on the same device gives the same bytes too.
    let mut other = renderer().unwrap();
    assert!(other.render_frame(&scene, &camera, false).unwrap().image == a.image);
    let t = a.timings;
    for (stage, ms) in t.stages() {
        assert!(ms >= 0.0 && ms.is_finite(), "{stage}: {ms}");
    }
    assert!(t.total >= t.reference + t.colour + t.strokes);
}

/// At reference scale 1 the colour pass starts from the reference depth (a free depth
/// pre-pass); without lines, which are all the reference image changes, no pixel may differ
/// from a frame that starts from a cleared depth buffer, whatever the depth bias.
#[test]
fn reusing_the_reference_depth_changes_no_pixel() {
    let Some(context) = context() else { return };
    let mut scene = boxes();
    scene.objects.push(Object::new(
        model("teapot").unwrap_or_else(|| sphere(16, 32)),
    ));
    scene.objects[3].transform =
        Mat4::from_translation(Vec3::new(0.3, 0.2, 0.4)) * Mat4::from_scale(Vec3::splat(0.5));
    for o in &mut scene.objects {
        o.lines.enabled = false;
    }
    let camera = fit(&scene, 35.0, 25.0);
    let render = |reference_scale: f32, depth_bias: i32, depth_bias_slope: f32| {
        let options = RenderOptions {
            reference_scale,
            depth_bias,
            depth_bias_slope,
            ..options(W, H)
        };
        let mut r = Renderer::with_context(Arc::clone(&context), options).unwrap();
        r.render_frame(&scene, &camera, false).unwrap().image
    };
    let fresh = render(0.5, 8, 1.5);
    assert!(render(1.0, 8, 1.5) == fresh, "reused depth, default bias");
    // Without any bias the reference depth equals the colour pass's own.
    assert!(render(1.0, 0, 0.0) == fresh, "reused depth, no bias");
    assert!(
        render(1.0, -8, 0.0) == fresh,
        "a negative bias is not reused"
    );
}

#[test]
fn meshes_are_uploaded_once_and_dropped_with_their_mesh() {
    let Some(mut r) = renderer() else { return };
    let shared = cuboid(Vec3::ONE);
    let mut a = Object::new(Arc::clone(&shared));
    a.transform = Mat4::from_translation(Vec3::X * -2.0);
    let mut b = Object::new(Arc::clone(&shared));
    b.transform = Mat4::from_translation(Vec3::X * 2.0);
    let scene = scene_of(vec![a, b]);
    let camera = fit(&scene, 30.0, 20.0);
    r.render_frame(&scene, &camera, false).unwrap();
    r.render_frame(&scene, &camera, false).unwrap();
    assert_eq!(r.cached_meshes(), 1);
    drop(scene);
    drop(shared);
    let other = scene_of(vec![Object::new(sphere(8, 16))]);
    r.render_frame(&other, &camera, false).unwrap();
    assert_eq!(r.cached_meshes(), 1);
}

#[test]
fn plain_render_shades_the_mesh_over_the_background() {
    let Some(mut r) = renderer_with(no_paper(W, H)) else {
        return;
    };
    let scene = boxes();
    let image = r.render_plain(&scene, &fit(&scene, 35.0, 25.0)).unwrap();
    assert_eq!(image.len(), (W * H * 4) as usize);
    let lumas: BTreeSet<u8> = image
        .chunks(4)
        .filter(|p| p[..3] != [255, 255, 255])
        .map(|p| p[1])
        .collect();
    // Several faces at several angles give several shades.
    assert!(lumas.len() >= 6, "{lumas:?}");
}

// ---------------------------------------------------------------------------------------------
// The viewer's path: drawing into a caller's texture

fn target_texture(
    context: &RenderContext,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    context.device().create_texture(&wgpu::TextureDescriptor {
        label: Some("test target"),
        size: wgpu::Extent3d {
            width: W,
            height: H,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

/// Reads an RGBA8 texture of W×H (rows are 1024 bytes, already 256-aligned).
fn read_texture(context: &RenderContext, texture: &wgpu::Texture) -> Vec<u8> {
    let device = context.device();
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: (W * H * 4) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(W * 4),
                rows_per_image: Some(H),
            },
        },
        texture.size(),
    );
    context.queue().submit([encoder.finish()]);
    buffer.map_async(wgpu::MapMode::Read, .., |r| r.expect("map"));
    device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
    buffer.get_mapped_range(..).unwrap().to_vec()
}

#[test]
fn render_to_texture_matches_the_frame_in_any_format_and_view() {
    let Some(mut r) = renderer() else { return };
    let context = Arc::clone(r.context());
    let scene = boxes();
    let camera = fit(&scene, 35.0, 25.0);
    let frame = r.render_frame(&scene, &camera, false).unwrap();
    let drawn = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
    // With COPY_DST the paper arrives as a copy of the cached sheet, without it as a draw.
    let copied = drawn | wgpu::TextureUsages::COPY_DST;
    let mut render = |format, usage, view| {
        let texture = target_texture(&context, format, usage);
        let target = texture.create_view(&Default::default());
        let (polylines, timings) = r
            .render_to_texture(&scene, &camera, &target, format, view)
            .unwrap();
        assert_eq!(polylines, frame.polylines);
        assert!(timings.total > 0.0);
        read_texture(&context, &texture)
    };
    use wgpu::TextureFormat::{Bgra8Unorm, Rgba8Unorm, Rgba8UnormSrgb};
    for usage in [drawn, copied] {
        let rgba = render(Rgba8Unorm, usage, DebugView::Print);
        assert!(
            rgba == frame.image,
            "an RGBA8 target holds the frame's bytes"
        );
        let mut bgra = render(Bgra8Unorm, usage, DebugView::Print);
        for p in bgra.chunks_mut(4) {
            p.swap(0, 2);
        }
        assert!(
            bgra == frame.image,
            "a BGRA8 target holds the frame's bytes, swizzled"
        );
        // sRGB targets decode what the shaders write, so they store nearly the same bytes;
        // blending happens in linear light there, so stroke edges may differ more.
        let srgb = render(Rgba8UnormSrgb, usage, DebugView::Print);
        let diffs: Vec<u8> = srgb
            .iter()
            .zip(&frame.image)
            .map(|(a, b)| a.abs_diff(*b))
            .collect();
        let close = diffs.iter().filter(|&&d| d <= 2).count();
        assert!(
            close as f32 >= 0.97 * diffs.len() as f32,
            "{close} of {}",
            diffs.len()
        );
        let mean = diffs.iter().map(|&d| d as f32).sum::<f32>() / diffs.len() as f32;
        assert!(mean < 1.0, "{mean}");
    }
    let differing =
        |a: &[u8], b: &[u8]| a.chunks(4).zip(b.chunks(4)).filter(|(x, y)| x != y).count();
    let ids = render(Rgba8Unorm, copied, DebugView::ReferenceIds);
    assert!(differing(&ids, &frame.image) > 1000);
    let lines_only = render(Rgba8Unorm, copied, DebugView::PolylinesOnly);
    assert!(differing(&lines_only, &frame.image) > 1000);
    // Without colour blocks every pixel is paper or ink: the boxes' green is gone.
    let green = |img: &[u8]| {
        img.chunks(4)
            .filter(|p| p[1] as i32 > p[0] as i32 + 25 && p[1] as i32 > p[2] as i32 + 25)
            .count()
    };
    assert!(green(&frame.image) > 300, "{}", green(&frame.image));
    assert_eq!(green(&lines_only), 0);
}

// ---------------------------------------------------------------------------------------------
// Bad input

fn assert_bad_param(result: Result<impl std::fmt::Debug, Error>, name: &str) {
    match result {
        Err(Error::InvalidParam { name: got, .. }) => assert_eq!(got, name),
        other => panic!("expected InvalidParam {{ name: {name} }}, got {other:?}"),
    }
}

#[test]
fn bad_options_are_refused_with_typed_errors() {
    let Some(context) = context() else { return };
    let with = |o: RenderOptions| Renderer::with_context(Arc::clone(&context), o);
    assert_bad_param(with(options(0, H)), "width");
    assert_bad_param(with(options(W, 0)), "height");
    assert_bad_param(
        with(RenderOptions {
            reference_scale: 3.0,
            ..options(W, H)
        }),
        "reference_scale",
    );
    let max = context.summary().max_texture_side;
    let wide = RenderOptions {
        reference_scale: 2.0,
        ..options(max, 16)
    };
    assert!(matches!(with(wide), Err(Error::InvalidParam { .. })));

    let mut r = with(options(W, H)).unwrap();
    assert_bad_param(r.set_options(options(W, 0)), "height");
    assert_eq!(
        r.options().height,
        H,
        "a refused change leaves the options as they were"
    );
    r.set_options(RenderOptions {
        depth_bias: 2,
        ..options(128, 80)
    })
    .unwrap();
    assert_eq!(
        r.render_frame(&boxes(), &fit(&boxes(), 30.0, 20.0), false)
            .unwrap()
            .image
            .len(),
        128 * 80 * 4
    );
}

#[test]
fn bad_scenes_and_cameras_are_refused() {
    let Some(mut r) = renderer() else { return };
    let good = boxes();
    let camera = fit(&good, 30.0, 20.0);
    let mut lights = good.clone();
    lights.lights = vec![
        Light {
            position: Vec3::ONE,
            strength: 1.0
        };
        MAX_LIGHTS + 1
    ];
    assert_bad_param(r.render_frame(&lights, &camera, false), "lights");
    assert_bad_param(r.render_plain(&lights, &camera), "lights");
    let mut singular = good.clone();
    singular.objects[0].transform = Mat4::ZERO;
    assert_bad_param(r.reference_image(&singular, &camera), "transform");
    let mut colour = good.clone();
    colour.objects[1].colour.colour = [2.0, 0.0, 0.0];
    assert_bad_param(r.render_frame(&colour, &camera, false), "colour");
    let mut bad_camera = camera;
    bad_camera.near = -1.0;
    assert_bad_param(r.render_frame(&good, &bad_camera, false), "near");
    // The renderer is still usable afterwards.
    assert!(r.render_frame(&good, &camera, false).is_ok());
}

/// A device of its own with `limits` (given what the adapter supports), on a fresh adapter of
/// the shared one's name (an adapter opens one device) and only its backend, so no other API
/// is started.
fn device_with_limits(
    shared: &RenderContext,
    limits: impl FnOnce(wgpu::Limits) -> wgpu::Limits,
) -> Arc<RenderContext> {
    let info = shared.adapter().get_info();
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: info.backend.into(),
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    let adapter = pollster::block_on(instance.enumerate_adapters(info.backend.into()))
        .into_iter()
        .find(|a| a.get_info().name == info.name && a.get_info().backend == info.backend)
        .expect("the shared adapter enumerates again");
    let required_limits = limits(adapter.limits());
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_limits,
        ..Default::default()
    }))
    .unwrap();
    RenderContext::from_wgpu(instance, adapter, device, queue)
}

#[test]
fn a_pattern_larger_than_the_device_allows_is_refused() {
    let Some(shared) = context() else { return };
    // A device with the downlevel 2048-texel limit.
    let small = device_with_limits(&shared, |_| wgpu::Limits::downlevel_defaults());
    assert_eq!(small.summary().max_texture_side, 2048);
    let mut r = Renderer::with_context(small, options(W, H)).unwrap();
    assert_bad_param(
        Renderer::with_context(Arc::clone(r.context()), options(4096, 16)),
        "width",
    );
    let mut scene = boxes();
    scene.objects[0].colour.fill = Fill::Pattern {
        source: PatternSource::Image(Image::new(4096, 1, vec![0; 4096 * 4]).unwrap()),
        ink: [0.0; 3],
        scale: 1.0,
    };
    let camera = fit(&scene, 30.0, 20.0);
    assert_bad_param(r.render_frame(&scene, &camera, false), "pattern image");
    scene.objects[0].colour.fill = Fill::Flat;
    scene.objects[1].lines.brush =
        ukiyoe_core::style::Brush::Image(Image::new(1, 3000, vec![0; 3000 * 4]).unwrap());
    assert_bad_param(r.render_frame(&scene, &camera, false), "brush image");
}

#[test]
fn an_image_whose_readback_exceeds_the_largest_buffer_is_refused_up_front() {
    let Some(shared) = context() else { return };
    // A device whose largest buffer (16 MiB) is below a 4096 × 2048 image's 32 MiB.
    let small = device_with_limits(&shared, |supported| wgpu::Limits {
        max_buffer_size: 1 << 24,
        ..wgpu::Limits::downlevel_defaults().using_resolution(supported)
    });
    assert_eq!(small.summary().max_buffer_bytes, 1 << 24);
    let refused = Renderer::with_context(Arc::clone(&small), options(4096, 2048));
    assert_bad_param(refused, "width × height");
    let fits = RenderOptions {
        reference_scale: 1.0,
        ..options(2048, 1024)
    };
    assert!(Renderer::with_context(small, fits).is_ok());
}

#[test]
fn a_lost_device_is_a_device_error_and_a_new_renderer_works_afterwards() {
    let Some(shared) = context() else { return };
    let own = device_with_limits(&shared, |supported| {
        wgpu::Limits::downlevel_defaults().using_resolution(supported)
    });
    let mut r = Renderer::with_context(Arc::clone(&own), options(W, H)).unwrap();
    let scene = boxes();
    let camera = fit(&scene, 30.0, 20.0);
    assert!(r.render_frame(&scene, &camera, false).is_ok());
    own.device().destroy();
    for _ in 0..2 {
        let result = r.render_frame(&scene, &camera, false);
        assert!(matches!(result, Err(Error::Device(_))), "{result:?}");
    }
    let mut fresh = Renderer::with_context(shared, options(W, H)).unwrap();
    assert!(fresh.render_frame(&scene, &camera, false).is_ok());
}

#[test]
fn device_validation_errors_become_device_errors() {
    let Some(mut r) = renderer() else { return };
    let context = Arc::clone(r.context());
    // A target that cannot be rendered to: wgpu validation fails inside the frame.
    let texture = target_texture(
        &context,
        wgpu::TextureFormat::Rgba8Unorm,
        wgpu::TextureUsages::COPY_SRC,
    );
    let target = texture.create_view(&Default::default());
    let scene = boxes();
    let camera = fit(&scene, 30.0, 20.0);
    let result = r.render_to_texture(
        &scene,
        &camera,
        &target,
        wgpu::TextureFormat::Rgba8Unorm,
        DebugView::Print,
    );
    assert!(matches!(result, Err(Error::Device(_))), "{result:?}");
    // A target of the wrong size is bad input, caught before any GPU work.
    let small = context.device().create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d {
            width: 8,
            height: 8,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    let view = small.create_view(&Default::default());
    assert_bad_param(
        r.render_to_texture(
            &scene,
            &camera,
            &view,
            wgpu::TextureFormat::Rgba8Unorm,
            DebugView::Print,
        ),
        "target",
    );
    // Frames after a device error are fine again.
    assert!(r.render_frame(&scene, &camera, false).is_ok());
}

// ---------------------------------------------------------------------------------------------
// Snapshots

/// Tolerances in 8-bit levels over all channels. The references are made on lavapipe, where
/// frames are deterministic and differences are 0; the bounds leave room for another LLVM
/// or Mesa version rounding filtered texels differently (mean) and moving a stroke edge by a
/// pixel (the 99th percentile, as strokes cover a few percent of the image).
const SNAPSHOT_MEAN: f64 = 1.5;
const SNAPSHOT_P99: u8 = 24;

fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference")
}

fn diff_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/render-diffs")
}

fn save_png(path: &Path, rgba: &[u8], width: u32, height: u32) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    image::save_buffer(path, rgba, width, height, image::ColorType::Rgba8).unwrap();
}

/// Compares a frame with its reference PNG (writing the reference when missing or asked to).
fn check_snapshot(r: &Renderer, name: &str, frame: &Frame) {
    let path = reference_dir().join(format!("{name}.png"));
    let regenerate = std::env::var("UKIYOE_REGENERATE").is_ok_and(|v| v == "1");
    if regenerate || !path.exists() {
        save_png(&path, &frame.image, frame.width, frame.height);
        eprintln!("wrote reference {}", path.display());
        return;
    }
    if !on_lavapipe(r) {
        eprintln!(
            "{name}: not on lavapipe ({}), pixel comparison skipped",
            r.adapter().name
        );
        return;
    }
    let reference = image::open(&path).unwrap().to_rgba8();
    assert_eq!(
        (reference.width(), reference.height()),
        (frame.width, frame.height),
        "{name}: size"
    );
    let diffs: Vec<u8> = reference
        .as_raw()
        .iter()
        .zip(&frame.image)
        .map(|(a, b)| a.abs_diff(*b))
        .collect();
    let mean = diffs.iter().map(|&d| d as f64).sum::<f64>() / diffs.len() as f64;
    let mut sorted = diffs.clone();
    sorted.sort_unstable();
    let p99 = sorted[(sorted.len() - 1) * 99 / 100];
    if mean > SNAPSHOT_MEAN || p99 > SNAPSHOT_P99 {
        let dir = diff_dir();
        save_png(
            &dir.join(format!("{name}-actual.png")),
            &frame.image,
            frame.width,
            frame.height,
        );
        let visible: Vec<u8> = diffs
            .chunks(4)
            .flat_map(|d| {
                let m = d[..3].iter().copied().max().unwrap_or(0).saturating_mul(4);
                [m, m, m, 255]
            })
            .collect();
        save_png(
            &dir.join(format!("{name}-difference.png")),
            &visible,
            frame.width,
            frame.height,
        );
        panic!(
            "{name}: mean difference {mean:.3} (at most {SNAPSHOT_MEAN}), 99th percentile {p99} (at most \
             {SNAPSHOT_P99}); see {}",
            dir.display()
        );
    }
}

fn styles() -> [(&'static str, Fill); 4] {
    [
        ("flat", Fill::Flat),
        (
            "pattern",
            Fill::Pattern {
                source: PatternSource::Builtin(BuiltinPattern::Asanoha),
                ink: [0.55, 0.15, 0.15],
                scale: 1.0,
            },
        ),
        ("bokashi1", Fill::bokashi1([0.10, 0.12, 0.30])),
        (
            "bokashi2",
            Fill::Bokashi2 {
                shading: Shading::Phong,
                shade: [0.10, 0.12, 0.30],
            },
        ),
    ]
}

#[test]
fn snapshots_of_boxes_per_style() {
    let Some(mut r) = renderer() else { return };
    for (name, fill) in styles() {
        let mut scene = boxes();
        for o in &mut scene.objects {
            o.colour.fill = fill.clone();
        }
        let frame = r
            .render_frame(&scene, &fit(&scene, 35.0, 25.0), false)
            .unwrap();
        check_snapshot(&r, &format!("boxes-{name}"), &frame);
    }
}

#[test]
fn snapshots_of_the_teapot_per_style() {
    let Some(mut r) = renderer() else { return };
    let Some(teapot) = model("teapot") else {
        return;
    };
    for (name, fill) in styles() {
        let mut o = Object::new(Arc::clone(&teapot));
        o.colour = ColourStyle {
            colour: [0.25, 0.45, 0.75],
            fill,
            noise: Noise::default(),
        };
        let scene = scene_of(vec![o]);
        let frame = r
            .render_frame(&scene, &fit(&scene, 30.0, 20.0), false)
            .unwrap();
        check_snapshot(&r, &format!("teapot-{name}"), &frame);
    }
}
