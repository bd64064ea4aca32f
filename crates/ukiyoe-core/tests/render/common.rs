//! What the render tests share: the one GPU context, renderers and options, scenes and
//! cameras, and pixel helpers. The meshes themselves are in `tests/support`, shared with the
//! benches and examples.

use std::collections::BTreeSet;
use std::sync::{Arc, OnceLock};

use glam::{Mat4, Vec3};
use ukiyoe_core::camera::{Camera, Projection};
use ukiyoe_core::frame::{Frame, RenderOptions};
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::render::{RenderContext, Renderer};
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::{Light, Object, Scene};
use ukiyoe_core::style::{BuiltinPattern, ColourStyle, Fill, Noise, PatternSource, Shading};
use ukiyoe_core::Error;

use crate::support::{self, cuboid};

/// The image size of most tests: small, because lavapipe on two cores is slow.
pub const W: u32 = 256;
pub const H: u32 = 160;

// ---------------------------------------------------------------------------------------------
// Opening the GPU

/// One context for the whole test binary; `None` (with the reason) when no adapter opens.
fn shared_context() -> Result<Arc<RenderContext>, String> {
    static CONTEXT: OnceLock<Result<Arc<RenderContext>, String>> = OnceLock::new();
    CONTEXT
        .get_or_init(|| RenderContext::new().map_err(|e| e.to_string()))
        .clone()
}

/// Whether `UKIYOE_REQUIRE_GPU=1`: GPU tests fail, rather than skip, when they cannot run.
pub fn gpu_required() -> bool {
    std::env::var("UKIYOE_REQUIRE_GPU").is_ok_and(|v| v == "1")
}

/// The shared context, or `None` after printing why the test is skipped. With
/// `UKIYOE_REQUIRE_GPU=1`, a missing adapter fails the test.
pub fn context() -> Option<Arc<RenderContext>> {
    match shared_context() {
        Ok(c) => Some(c),
        Err(e) if gpu_required() => panic!("UKIYOE_REQUIRE_GPU=1 but no adapter: {e}"),
        Err(e) => {
            eprintln!("skipping GPU test: {e}");
            None
        }
    }
}

pub fn options(width: u32, height: u32) -> RenderOptions {
    RenderOptions {
        width,
        height,
        ..Default::default()
    }
}

pub fn renderer_with(options: RenderOptions) -> Option<Renderer> {
    let context = context()?;
    Some(Renderer::with_context(context, options).expect("renderer"))
}

pub fn renderer() -> Option<Renderer> {
    renderer_with(options(W, H))
}

// ---------------------------------------------------------------------------------------------
// Scenes and cameras

/// Shared model `name` (e.g. `"teapot"`), or `None` (printing why) when its file is absent.
pub fn model(name: &str) -> Option<Arc<Mesh>> {
    let loaded = support::load_model(name).expect("a readable model");
    if loaded.is_none() {
        eprintln!(
            "skipping: {} not found",
            support::model_path(name).display()
        );
    }
    loaded
}

/// `objects` under one light.
pub fn scene_of(objects: Vec<Object>) -> Scene {
    Scene {
        objects,
        lights: vec![Light {
            position: Vec3::new(6.0, 4.0, 5.0),
            strength: 60.0,
        }],
    }
}

/// `scene` framed from `azimuth` and `elevation` (degrees) for a W×H image.
pub fn fit(scene: &Scene, azimuth: f32, elevation: f32) -> Camera {
    assert!(scene.bounding_sphere().is_some(), "a visible object");
    support::fit_scene(scene, azimuth, elevation, W as f32 / H as f32).unwrap()
}

/// An orthographic camera on +z showing `height` world units, so world x, y map linearly to
/// pixels: `H / height` pixels per unit.
pub fn ortho_front(height: f32) -> Camera {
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
pub fn colour_only(object: &mut Object, colour: ColourStyle) {
    object.colour = colour;
    object.lines.enabled = false;
}

pub fn no_paper(width: u32, height: u32) -> RenderOptions {
    RenderOptions {
        paper: false,
        background: [1.0, 1.0, 1.0],
        ..options(width, height)
    }
}

// ---------------------------------------------------------------------------------------------
// Image helpers

pub fn pixel(frame: &Frame, x: u32, y: u32) -> [u8; 4] {
    let i = ((y * frame.width + x) * 4) as usize;
    [
        frame.image[i],
        frame.image[i + 1],
        frame.image[i + 2],
        frame.image[i + 3],
    ]
}

pub fn luma(p: [u8; 4]) -> f32 {
    (0.299 * p[0] as f32 + 0.587 * p[1] as f32 + 0.114 * p[2] as f32) / 255.0
}

/// Pixels that are not the white background of [`no_paper`].
pub fn object_pixels(frame: &Frame) -> Vec<(u32, u32)> {
    (0..frame.height)
        .flat_map(|y| (0..frame.width).map(move |x| (x, y)))
        .filter(|&(x, y)| pixel(frame, x, y) != [255, 255, 255, 255])
        .collect()
}

pub fn ids_present(image: &IdImage) -> BTreeSet<u32> {
    image.ids.iter().copied().filter(|&id| id != 0).collect()
}

// ---------------------------------------------------------------------------------------------
// Shared by several topics

/// Three styled boxes: a tall Bokashi 1 one, a Phong-shaded Bokashi 2 cube and a flat one
/// with a pattern.
pub fn boxes() -> Scene {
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

/// Asserts `result` is `Error::InvalidParam` naming `name`.
pub fn assert_bad_param(result: Result<impl std::fmt::Debug, Error>, name: &str) {
    match result {
        Err(Error::InvalidParam { name: got, .. }) => assert_eq!(got, name),
        other => panic!("expected InvalidParam {{ name: {name} }}, got {other:?}"),
    }
}

/// A W×H texture to render into.
pub fn target_texture(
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
