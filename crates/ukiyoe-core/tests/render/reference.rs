//! The reference pass: the id image of the important edges, checked against the CPU's answer,
//! and the pixel convention it shares with the camera and the tracer.

use std::collections::BTreeSet;

use glam::{Mat4, Vec2, Vec3};
use ukiyoe_core::camera::{Camera, PixelGrid, Projector};
use ukiyoe_core::frame::RenderOptions;
use ukiyoe_core::lines::scene_important_edges;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::{Object, Scene};
use ukiyoe_core::style::{ColourStyle, Fill, Noise};

use crate::common::{
    colour_only, fit, ids_present, model, no_paper, object_pixels, options, ortho_front, renderer,
    renderer_with, scene_of, H, W,
};
use crate::support::{cuboid, quad};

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
