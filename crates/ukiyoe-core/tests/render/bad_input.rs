//! Bad input: options, scenes and cameras refused with typed errors, leaving the renderer
//! usable.

use std::sync::Arc;

use glam::{Mat4, Vec3};
use ukiyoe_core::frame::RenderOptions;
use ukiyoe_core::render::Renderer;
use ukiyoe_core::scene::{Light, MAX_LIGHTS};
use ukiyoe_core::Error;

use crate::common::{assert_bad_param, boxes, context, fit, options, renderer, H, W};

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
