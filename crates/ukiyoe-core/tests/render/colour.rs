//! Colour blocks: flat fills, Bokashi shading towards the light, noise that moves with its
//! object, and patterns.

use glam::{Mat4, Vec3};
use ukiyoe_core::frame::Frame;
use ukiyoe_core::render::Renderer;
use ukiyoe_core::scene::{Light, Object, Scene};
use ukiyoe_core::style::{BuiltinPattern, ColourStyle, Fill, Image, Noise, PatternSource, Shading};

use crate::common::{
    colour_only, luma, no_paper, object_pixels, ortho_front, pixel, renderer_with, scene_of, H, W,
};
use crate::support::{quad, sphere};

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
