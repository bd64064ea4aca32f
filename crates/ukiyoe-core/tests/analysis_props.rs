//! Property tests of mesh building and the CPU analysis: random meshes (as broken as the
//! internet's), id images, parameters and chain memories never panic, and every output is
//! finite and inside the output image.
//!
//! Each property runs 96 cases; a fuzzing campaign sets `UKIYOE_FUZZ_CASES`, e.g.
//! `UKIYOE_FUZZ_CASES=200000 cargo test --release -p ukiyoe-core --test analysis_props`
//! (six properties: 1.2 million cases).

use std::sync::Arc;

use glam::{Mat4, Vec2, Vec3};
use proptest::prelude::*;

use ukiyoe_core::camera::{Camera, PixelGrid, ProjectedEdge, Projection, Projector};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::lines::{
    analyse, link_traced, max_edge_id, scene_important_edges, trace_visible, LineArt, ObjectEdges,
};
use ukiyoe_core::link::Polyline;
use ukiyoe_core::memory::ChainMemory;
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::params::LineParams;
use ukiyoe_core::scan::{scan, IdImage};
use ukiyoe_core::scene::{Object, Scene};
use ukiyoe_core::strips::{build_strips, StripParams};
use ukiyoe_core::trace::{trace, TraceParams};

/// A random mesh: up to 24 vertices in the unit cube and up to 40 triangles over them.
fn mesh() -> impl Strategy<Value = (Vec<[f32; 3]>, Vec<[u32; 3]>)> {
    (3usize..24).prop_flat_map(|n| {
        (
            prop::collection::vec(prop::array::uniform3(-1.0f32..1.0), n),
            prop::collection::vec(prop::array::uniform3(0..n as u32), 1..40),
        )
    })
}

fn line_params() -> impl Strategy<Value = LineParams> {
    (
        0.0f32..180.0,
        0u32..5,
        0u32..6,
        0u32..7,
        0.0f32..180.0,
        0.0f32..12.0,
        0.0f32..20.0,
        1.0f32..10.0,
    )
        .prop_map(
            |(crease, width, misses, depth, angle, stroke, min_length, limit)| LineParams {
                crease_angle_deg: crease,
                search_width_px: width,
                max_misses: misses,
                link_depth: depth,
                max_link_angle_deg: angle,
                stroke_width_px: stroke,
                min_length_px: min_length,
                scale_limit: limit,
                ..LineParams::default()
            },
        )
}

fn grid() -> impl Strategy<Value = PixelGrid> {
    (1u32..96, 1u32..72).prop_map(|(width, height)| PixelGrid { width, height })
}

/// A scene of 1–3 random objects, its camera and the reference grid.
fn scene_and_camera() -> impl Strategy<Value = (Scene, Camera, PixelGrid)> {
    (
        prop::collection::vec(
            (
                mesh(),
                line_params(),
                prop::array::uniform3(-2.0f32..2.0),
                any::<bool>(),
            ),
            1..4,
        ),
        -180.0f32..180.0,
        -80.0f32..80.0,
        any::<bool>(),
        grid(),
    )
        .prop_filter_map("no valid mesh", |(objects, az, el, ortho, grid)| {
            let objects: Vec<Object> = objects
                .into_iter()
                .filter_map(|((p, t), params, offset, hidden)| {
                    let mesh = Mesh::new(&p, &t).ok()?;
                    let mut object = Object::new(Arc::new(mesh));
                    object.transform = Mat4::from_translation(Vec3::from(offset));
                    object.lines.params = params;
                    object.visible = !hidden;
                    Some(object)
                })
                .collect();
            let scene = Scene {
                objects,
                lights: vec![],
            };
            let (centre, radius) = scene.bounding_sphere()?;
            let projection = if ortho {
                Projection::Orthographic { height: 1.0 }
            } else {
                Projection::default()
            };
            let camera = Camera::fit(centre, radius, az, el, projection, grid.aspect()).ok()?;
            Some((scene, camera, grid))
        })
}

/// Draws every important edge with its id (no occlusion), then scatters `noise` pixels.
fn reference(
    scene: &Scene,
    camera: &Camera,
    edges: &[ObjectEdges],
    grid: PixelGrid,
    noise: &[(u32, u32, u32)],
) -> IdImage {
    let mut ids = vec![0u32; (grid.width * grid.height) as usize];
    for e in edges {
        let object = &scene.objects[e.object as usize];
        let projector = Projector::new(camera, object.transform, grid);
        for &local in &e.important.ids {
            let edge = object.mesh.edges().edges()[local as usize];
            let [a, b] = edge.v.map(|v| object.mesh.positions()[v as usize]);
            if let Some(p) = projector.project_edge(a, b) {
                draw(&mut ids, grid, p.p[0], p.p[1], e.id_offset + local + 1);
            }
        }
    }
    for &(x, y, id) in noise {
        ids[((y % grid.height) * grid.width + x % grid.width) as usize] = id;
    }
    IdImage::new(grid.width, grid.height, ids).unwrap()
}

fn draw(ids: &mut [u32], grid: PixelGrid, a: Vec2, b: Vec2, id: u32) {
    let steps = (b - a).abs().max_element().ceil().max(1.0) as u32;
    for s in 0..=steps {
        let q = a + (b - a) * (s as f32 / steps as f32);
        if let Some((x, y)) = grid.pixel_of(q) {
            ids[(y * grid.width + x) as usize] = id;
        }
    }
}

fn check_inside(art: &LineArt, output: PixelGrid, scene: &Scene) -> Result<(), TestCaseError> {
    let (w, h) = (output.width as f32, output.height as f32);
    for line in &art.polylines {
        prop_assert!(line.points.len() >= 2, "{line:?}");
        for p in &line.points {
            prop_assert!(
                p.is_finite() && p.x >= 0.0 && p.y >= 0.0 && p.x <= w && p.y <= h,
                "{p} outside {w} × {h}"
            );
        }
    }
    // Ribbons reach past the polyline by at most half the width times the scale limit.
    let margin = scene
        .objects
        .iter()
        .map(|o| 0.5 * o.lines.params.stroke_width_px * o.lines.params.scale_limit)
        .fold(0.0f32, f32::max)
        + 1e-3;
    for v in &art.strips.vertices {
        let [x, y] = v.position;
        prop_assert!(x.is_finite() && y.is_finite());
        prop_assert!(x >= -margin && y >= -margin && x <= w + margin && y <= h + margin);
        prop_assert!(v.along_px.is_finite() && v.along_px >= 0.0 && v.along_px <= v.length_px);
        prop_assert!((v.polyline as usize) < art.polylines.len());
    }
    prop_assert_eq!(art.strips.indices.len() % 3, 0);
    prop_assert!(art
        .strips
        .indices
        .iter()
        .all(|&i| (i as usize) < art.strips.vertices.len()));
    Ok(())
}

/// Cases per property: `UKIYOE_FUZZ_CASES`, else 96.
fn cases() -> u32 {
    std::env::var("UKIYOE_FUZZ_CASES")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(96)
}

/// Any f32 a file may hold, with the special values and huge and tiny magnitudes common.
fn coordinate() -> impl Strategy<Value = f32> {
    prop_oneof![
        4 => -1.0f32..1.0,
        1 => prop::num::f32::ANY,
        1 => Just(f32::NAN),
        1 => prop_oneof![Just(1e-30f32), Just(-1e20), Just(3e38), Just(0.0), Just(-0.0)],
    ]
}

/// A mesh as broken as they come: any coordinates, any indices (often out of range), faces
/// repeated, reversed and rotated.
fn broken_mesh() -> impl Strategy<Value = (Vec<[f32; 3]>, Vec<[u32; 3]>)> {
    (0usize..16).prop_flat_map(|n| {
        let index = prop_oneof![8 => 0..(n as u32).max(1), 1 => any::<u32>()];
        (
            prop::collection::vec(prop::array::uniform3(coordinate()), n),
            prop::collection::vec(prop::array::uniform3(index), 0..30),
            prop::collection::vec((any::<prop::sample::Index>(), 0u8..3), 0..10),
        )
            .prop_map(|(p, mut t, copies)| {
                for (i, how) in copies {
                    if t.is_empty() {
                        break;
                    }
                    let [a, b, c] = t[i.index(t.len())];
                    t.push(match how {
                        0 => [a, b, c],
                        1 => [a, c, b],
                        _ => [b, c, a],
                    });
                }
                (p, t)
            })
    })
}

proptest! {
    // A random scene has no valid mesh about a third of the time: allow rejects in proportion.
    #![proptest_config(ProptestConfig {
        cases: cases(),
        max_local_rejects: cases().saturating_mul(2).max(65_536),
        ..ProptestConfig::default()
    })]

    #[test]
    fn any_mesh_builds_or_is_refused_and_a_built_one_is_repaired_and_consistent(
        (positions, triangles) in broken_mesh(),
    ) {
        let Ok(mesh) = Mesh::new(&positions, &triangles) else {
            return Ok(());
        };
        let graph = mesh.edges();
        let tris = mesh.triangles();
        prop_assert!(!tris.is_empty());
        prop_assert!(mesh.radius().is_finite() && mesh.centre().is_finite());
        prop_assert!(mesh.face_normals().iter().all(|n| (n.length() - 1.0).abs() < 1e-3));
        let mut keys: Vec<[u32; 3]> = tris.iter().map(|t| { let mut k = *t; k.sort_unstable(); k }).collect();
        keys.sort_unstable();
        prop_assert!(keys.windows(2).all(|w| w[0] != w[1]), "a repeated face survived");
        let repairs = mesh.repairs();
        prop_assert_eq!(
            tris.len() + mesh.dropped_degenerate() + repairs.duplicate_faces,
            triangles.len()
        );
        for e in graph.edges() {
            prop_assert!(e.v[0] < e.v[1] && (e.v[1] as usize) < mesh.positions().len());
            // Without a non-orientable part, every manifold edge is wound alike.
            if repairs.non_orientable_parts == 0 && e.face_count == 2 {
                prop_assert!(e.wound_alike, "{e:?}");
            }
        }
        for t in tris {
            for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
                prop_assert!(graph.vertex_edges(a).iter().any(|&e| graph.edges()[e as usize].other(a) == Some(b)));
            }
        }
    }

    #[test]
    fn coherent_frames_of_a_moving_camera_stay_inside_the_output(
        (scene, camera, reference_grid) in scene_and_camera(),
        turns in prop::collection::vec(-30.0f32..30.0, 1..5),
        noise in prop::collection::vec((0u32..96, 0u32..72, 0u32..400), 0..30),
    ) {
        let mut memory = ChainMemory::default();
        let (centre, radius) = scene.bounding_sphere().unwrap();
        for (k, turn) in std::iter::once(0.0).chain(turns).enumerate() {
            let view = Camera::fit(centre, radius, 10.0 + turn, 20.0 - turn, camera.projection, reference_grid.aspect())
                .unwrap_or(camera);
            let edges = scene_important_edges(&scene, &view).unwrap();
            let ids = reference(&scene, &view, &edges, reference_grid, &noise[..noise.len().min(k * 7)]);
            let art = analyse(&scene, &view, &edges, &ids, reference_grid, Some(&mut memory), &mut Timings::default())
                .unwrap();
            check_inside(&art, reference_grid, &scene)?;
            let mut ids: Vec<u64> = art.polylines.iter().map(|p| p.id).collect();
            ids.sort_unstable();
            prop_assert!(ids.windows(2).all(|w| w[0] < w[1]) && ids.first().is_none_or(|&i| i >= 1));
            for p in &art.polylines {
                prop_assert_eq!(p.edge_arc_px.len(), p.edges.len());
                prop_assert!(p.arc_origin_px.is_finite() && p.edge_arc_px.iter().all(|a| a.is_finite()));
            }
        }
    }

    #[test]
    fn analysis_of_drawn_edges_stays_inside_the_output(
        (scene, camera, reference_grid) in scene_and_camera(),
        output in (1u32..300, 1u32..200).prop_map(|(width, height)| PixelGrid { width, height }),
        noise in prop::collection::vec((0u32..96, 0u32..72, 0u32..400), 0..30),
    ) {
        let edges = scene_important_edges(&scene, &camera).unwrap();
        let ids = reference(&scene, &camera, &edges, reference_grid, &noise);
        let mut timings = Timings::default();
        let art = analyse(&scene, &camera, &edges, &ids, output, None, &mut timings).unwrap();
        check_inside(&art, output, &scene)?;
        prop_assert!(timings.scan >= 0.0 && timings.trace >= 0.0 && timings.link >= 0.0);

        // Every traced segment lands in exactly one polyline; every polyline is one object's.
        let visible = scan(&ids, max_edge_id(&scene));
        let traced = trace_visible(&scene, &camera, &edges, &ids, &visible);
        let lines = link_traced(&scene, &camera, &edges, &traced, &visible, ids.grid(), None);
        for t in traced.iter() {
            let uses = lines.iter().flat_map(|l| &l.edges).filter(|&&e| e == t.id).count();
            prop_assert_eq!(uses, t.segments.len());
        }
        for line in &lines {
            let e = &edges[line.object as usize];
            let count = scene.objects[line.object as usize].mesh.edges().len() as u32;
            prop_assert!(line.edges.iter().all(|&id| id > e.id_offset && id <= e.id_offset + count));
        }
        // Deterministic.
        let again = analyse(&scene, &camera, &edges, &ids, output, None, &mut Timings::default()).unwrap();
        prop_assert_eq!(art, again);
    }

    #[test]
    fn analysis_of_a_noise_image_stays_inside_the_output(
        (scene, camera, reference_grid) in scene_and_camera(),
        seed in any::<u32>(),
        density in 0u32..4,
    ) {
        let edges = scene_important_edges(&scene, &camera).unwrap();
        let max_id = max_edge_id(&scene);
        let mut state = seed | 1;
        let ids: Vec<u32> = (0..reference_grid.width * reference_grid.height)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 17;
                state ^= state << 5;
                if state % 4 < density { state % (max_id + 3) } else { 0 }
            })
            .collect();
        let ids = IdImage::new(reference_grid.width, reference_grid.height, ids).unwrap();
        let art = analyse(&scene, &camera, &edges, &ids, reference_grid, None, &mut Timings::default())
            .unwrap();
        check_inside(&art, reference_grid, &scene)?;
    }

    #[test]
    fn trace_of_any_edge_stays_inside_the_image(
        grid in grid(),
        a in prop::array::uniform2(prop_oneof![-1e9f32..1e9, -200.0f32..200.0, Just(f32::NAN)]),
        b in prop::array::uniform2(prop_oneof![-1e9f32..1e9, -200.0f32..200.0, Just(f32::INFINITY)]),
        exact in any::<[bool; 2]>(),
        search_width_px in 0u32..20,
        max_misses in 0u32..300,
        fill in 0u32..3,
    ) {
        let ids: Vec<u32> = (0..grid.width * grid.height).map(|i| (i % 3 < fill) as u32).collect();
        let image = IdImage::new(grid.width, grid.height, ids).unwrap();
        let edge = ProjectedEdge { p: [Vec2::from(a), Vec2::from(b)], exact };
        let segments = trace(&image, 1, &edge, TraceParams { search_width_px, max_misses });
        for s in &segments {
            for p in s.p {
                prop_assert!(p.is_finite() && p.x >= 0.0 && p.y >= 0.0);
                prop_assert!(p.x < grid.width as f32 && p.y < grid.height as f32);
            }
            for (touches, exact) in s.touches.into_iter().zip(exact) {
                prop_assert!(!touches || exact);
            }
        }
    }

    #[test]
    fn ribbons_keep_the_ends_and_no_segment_shorter_than_the_width(
        points in prop::collection::vec(prop::array::uniform2(0.0f32..60.0), 2..24),
        width_px in 0.0f32..8.0,
        scale_limit in 1.0f32..5.0,
    ) {
        let grid = PixelGrid { width: 64, height: 64 };
        let points = points.iter().map(|&p| Vec2::from(p)).collect();
        let line = Polyline { object: 0, points, ..Polyline::default() };
        let params = StripParams { width_px, min_length_px: 0.0, scale_limit, ..StripParams::from(&LineParams::default()) };
        let strips = build_strips(std::slice::from_ref(&line), grid, grid, &[params]);
        let centres: Vec<Vec2> = strips
            .vertices
            .chunks(2)
            .map(|c| (Vec2::from(c[0].position) + Vec2::from(c[1].position)) * 0.5)
            .collect();
        let (first, last) = (line.points[0], line.points[line.points.len() - 1]);
        // Any two distinct points make a ribbon, however short.
        if line.points.windows(2).any(|w| w[0].distance(w[1]) > 1e-2) {
            prop_assert!(centres.len() >= 2, "{strips:?}");
        }
        if centres.len() >= 2 {
            // Within the distance under which repeated points merge.
            prop_assert!(centres[0].distance(first) < 2e-3);
            prop_assert!(centres[centres.len() - 1].distance(last) < 2e-3);
        }
        if centres.len() > 2 {
            for w in centres.windows(2) {
                prop_assert!(w[0].distance(w[1]) >= width_px - 1e-3, "{centres:?}");
            }
        }
    }
}
