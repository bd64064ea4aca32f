//! Renders an OBJ model as an ukiyo-e print with the default styles.
//!
//! `cargo run --release --example render -- MODEL.obj out.png [WIDTH HEIGHT]`

#[path = "../tests/support/mod.rs"]
mod support;

use std::path::Path;
use std::process::ExitCode;
use std::sync::Arc;

use glam::Vec3;
use ukiyoe_core::frame::RenderOptions;
use ukiyoe_core::render::Renderer;
use ukiyoe_core::scene::{Light, Object, Scene};

fn parse_size(args: &[String]) -> Result<(u32, u32), String> {
    match args {
        [] => Ok((1280, 720)),
        [w, h] => Ok((
            w.parse().map_err(|e| format!("width {w:?}: {e}"))?,
            h.parse().map_err(|e| format!("height {h:?}: {e}"))?,
        )),
        _ => Err("give both WIDTH and HEIGHT, or neither".into()),
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let [model, out, size @ ..] = args else {
        return Err("usage: render MODEL.obj out.png [WIDTH HEIGHT]".into());
    };
    let (width, height) = parse_size(size)?;
    let mesh = Arc::new(support::load_obj(Path::new(model))?);
    let (centre, radius) = (mesh.centre(), mesh.radius());
    let scene = Scene {
        objects: vec![Object::new(mesh)],
        lights: vec![Light {
            position: centre + Vec3::new(2.0, 3.0, 2.5) * radius,
            strength: 20.0 * radius * radius,
        }],
    };
    let camera = support::fit_scene(&scene, 30.0, 20.0, width as f32 / height as f32)
        .map_err(|e| e.to_string())?;
    let mut renderer = Renderer::new(RenderOptions {
        width,
        height,
        ..Default::default()
    })
    .map_err(|e| e.to_string())?;
    let frame = renderer
        .render_frame(&scene, &camera, false)
        .map_err(|e| e.to_string())?;
    image::save_buffer(out, &frame.image, width, height, image::ColorType::Rgba8)
        .map_err(|e| format!("{out}: {e}"))?;
    println!(
        "{out}: {width}x{height} on {}, {} strokes",
        renderer.adapter().name,
        frame.polylines.len()
    );
    for (stage, ms) in frame.timings.stages() {
        println!("  {stage:<18} {ms:8.2} ms");
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
