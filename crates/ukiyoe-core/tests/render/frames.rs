//! Whole frames: the same frame twice, the reference depth reused, meshes cached on the GPU,
//! objects sharing a mesh, and the plain shaded render.

use std::collections::BTreeSet;
use std::sync::Arc;

use glam::{Mat4, Vec3};
use ukiyoe_core::camera::Camera;
use ukiyoe_core::frame::RenderOptions;
use ukiyoe_core::render::Renderer;
use ukiyoe_core::scene::{Object, Scene};
use ukiyoe_core::style::{BuiltinPattern, Fill, PatternSource};

use crate::common::{
    boxes, context, fit, model, no_paper, options, renderer, renderer_with, scene_of, H, W,
};
use crate::support::{cuboid, sphere};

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

/// At reference scale 1 the colour pass draws the reference pass's biased depth beside its
/// own, so the meshes are rasterised once: the id image is the one the reference pass gets
/// drawing that depth itself, and, without lines, no pixel differs from a frame at another
/// reference scale whatever the depth bias (the faces keep their exact depth).
#[test]
fn one_rasterisation_gives_the_same_ids_and_pixels() {
    let Some(context) = context() else { return };
    let mut scene = boxes();
    scene.objects.push(Object::new(
        model("teapot").unwrap_or_else(|| sphere(16, 32)),
    ));
    scene.objects[3].transform =
        Mat4::from_translation(Vec3::new(0.3, 0.2, 0.4)) * Mat4::from_scale(Vec3::splat(0.5));
    let camera = fit(&scene, 35.0, 25.0);
    let renderer = |reference_scale: f32, depth_bias: i32, depth_bias_slope: f32| {
        let options = RenderOptions {
            reference_scale,
            depth_bias,
            depth_bias_slope,
            ..options(W, H)
        };
        Renderer::with_context(Arc::clone(&context), options).unwrap()
    };
    let mut one_pass = renderer(1.0, 8, 1.5);
    let frame = one_pass.render_frame(&scene, &camera, true).unwrap();
    let ids = frame.ids.expect("asked for");
    let lit = ids.ids.iter().filter(|&&id| id != 0).count();
    assert!(lit > 200, "{lit} edge pixels");
    let own_depth = renderer(1.0, 8, 1.5)
        .reference_image(&scene, &camera)
        .unwrap();
    assert!(ids == own_depth, "ids differ");

    for o in &mut scene.objects {
        o.lines.enabled = false;
    }
    let image = |reference_scale, depth_bias, depth_bias_slope| {
        let mut r = renderer(reference_scale, depth_bias, depth_bias_slope);
        r.render_frame(&scene, &camera, false).unwrap().image
    };
    let two_passes = image(0.5, 8, 1.5);
    assert!(image(1.0, 8, 1.5) == two_passes, "default bias");
    assert!(image(1.0, 0, 0.0) == two_passes, "no bias");
    assert!(image(1.0, -8, 0.0) == two_passes, "negative bias");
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

/// Objects sharing a mesh are drawn by one instanced draw a pass, each with its own transform,
/// colour, fill and ink: the print is exactly the one of the same objects with a mesh each
/// (a draw each), and objects styled alike next to others styled otherwise split the runs.
#[test]
fn objects_sharing_a_mesh_draw_as_objects_with_their_own_meshes() {
    let Some(mut r) = renderer() else { return };
    let shared = sphere(12, 24);
    let row = |mesh_of: &dyn Fn() -> Arc<ukiyoe_core::mesh::Mesh>| {
        let objects = (0..6)
            .map(|i| {
                let mut o = Object::new(mesh_of());
                o.transform = Mat4::from_translation(Vec3::new(i as f32 * 1.1 - 2.75, 0.0, 0.0))
                    * Mat4::from_scale(Vec3::splat(0.5));
                o.colour.colour = [0.1 + 0.15 * i as f32, 0.3, 0.5];
                o.lines.ink = [0.05 * i as f32, 0.0, 0.1];
                if i >= 4 {
                    o.colour.fill = Fill::Pattern {
                        source: PatternSource::Builtin(BuiltinPattern::ALL[0]),
                        ink: [0.6, 0.1, 0.1],
                        scale: 1.0,
                    };
                }
                o
            })
            .collect();
        scene_of(objects)
    };
    let instanced = row(&|| Arc::clone(&shared));
    let separate = row(&|| sphere(12, 24));
    let camera = fit(&instanced, 20.0, 15.0);
    let a = r.render_frame(&instanced, &camera, true).unwrap();
    let b = r.render_frame(&separate, &camera, true).unwrap();
    assert_eq!(a.polylines.len(), b.polylines.len());
    assert!(a.image == b.image, "instanced and separate draws differ");
    let plain_instanced = r.render_plain(&instanced, &camera).unwrap();
    assert!(plain_instanced == r.render_plain(&separate, &camera).unwrap());
}

/// Objects drawn one after another set only the pipeline, texture and mesh that differ from the
/// object before: each object of a row with alternating fills shows in the full frame exactly
/// as it does when drawn alone.
#[test]
fn each_object_draws_its_own_fill_whatever_was_drawn_before_it() {
    let Some(mut r) = renderer() else { return };
    let shared = sphere(12, 24);
    let pattern = |which: usize| Fill::Pattern {
        source: PatternSource::Builtin(BuiltinPattern::ALL[which]),
        ink: [0.6, 0.1, 0.1],
        scale: 1.0,
    };
    let fills = [pattern(0), Fill::Flat, pattern(1), pattern(0), Fill::Flat];
    let objects: Vec<Object> = fills
        .iter()
        .enumerate()
        .map(|(i, fill)| {
            let mut o = Object::new(Arc::clone(&shared));
            o.transform = Mat4::from_translation(Vec3::new(i as f32 * 1.5 - 3.0, 0.0, 0.0))
                * Mat4::from_scale(Vec3::splat(0.5));
            o.colour.fill = fill.clone();
            o.lines.enabled = false;
            o
        })
        .collect();
    let scene = scene_of(objects);
    let camera = fit(&scene, 0.0, 0.0);
    let all = r.render_frame(&scene, &camera, false).unwrap().image;
    let mut alone = |only: Option<usize>| {
        let mut s = scene.clone();
        for (i, o) in s.objects.iter_mut().enumerate() {
            o.visible = Some(i) == only;
        }
        r.render_frame(&s, &camera, false).unwrap().image
    };
    let empty = alone(None);
    let mut shown = 0;
    for i in 0..fills.len() {
        let image = alone(Some(i));
        for (px, ((a, e), f)) in image
            .chunks_exact(4)
            .zip(empty.chunks_exact(4))
            .zip(all.chunks_exact(4))
            .enumerate()
        {
            if a != e {
                shown += 1;
                assert_eq!(a, f, "object {i}, pixel {px}");
            }
        }
    }
    assert!(shown > 1000, "{shown} pixels of objects");
}

/// A sequence drawn ahead (each next frame's colour blocks and reference pass submitted before
/// this frame's analysis) gives the frames `render_frame` gives one after another, at reference
/// scale 1 (one rasterisation) and below; a frame drawn ahead is dropped when the next call asks
/// for another, or something else is drawn in between.
#[test]
fn frames_drawn_ahead_are_the_frames_drawn_one_by_one() {
    let Some(context) = context() else { return };
    let scene = boxes();
    let cameras: Vec<Camera> = (0..4)
        .map(|i| fit(&scene, 30.0 + 3.0 * i as f32, 25.0))
        .collect();
    // The ink changes from frame to frame too: each frame's strokes are drawn in its own.
    let scenes: Vec<Scene> = (0..cameras.len())
        .map(|i| {
            let mut s = scene.clone();
            for o in &mut s.objects {
                o.lines.ink = [0.1 * i as f32, 0.05, 0.3 - 0.05 * i as f32];
            }
            s
        })
        .collect();
    for reference_scale in [1.0, 0.5] {
        let options = RenderOptions {
            reference_scale,
            ..options(W, H)
        };
        let renderer = || Renderer::with_context(Arc::clone(&context), options).unwrap();
        let (mut one_by_one, mut ahead) = (renderer(), renderer());
        for (i, (scene, camera)) in scenes.iter().zip(&cameras).enumerate() {
            let want = one_by_one.render_frame(scene, camera, true).unwrap();
            let next = scenes.get(i + 1).zip(cameras.get(i + 1));
            let got = ahead.render_frame_ahead(scene, camera, next, true).unwrap();
            assert!(
                got.image == want.image,
                "frame {i}, reference scale {reference_scale}"
            );
            assert_eq!(got.polylines, want.polylines);
            assert_eq!(got.ids, want.ids);
        }
        let scene = &scenes[0];
        let one_by_one = |later: &Camera| {
            let mut r = renderer();
            r.render_frame(scene, &cameras[0], false).unwrap();
            r.render_frame(scene, later, false).unwrap().image
        };
        // Promised camera 1, asked for camera 2.
        let mut r = renderer();
        r.render_frame_ahead(scene, &cameras[0], Some((scene, &cameras[1])), false)
            .unwrap();
        assert!(
            r.render_frame(scene, &cameras[2], false).unwrap().image == one_by_one(&cameras[2])
        );
        // The reference pass alone between the promise and the frame (it draws over the id
        // image the frame drawn ahead left).
        let mut r = renderer();
        r.render_frame_ahead(scene, &cameras[0], Some((scene, &cameras[1])), false)
            .unwrap();
        r.reference_image(scene, &cameras[3]).unwrap();
        assert!(
            r.render_frame(scene, &cameras[1], false).unwrap().image == one_by_one(&cameras[1])
        );
    }
}
