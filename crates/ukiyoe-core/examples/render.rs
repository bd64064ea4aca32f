//! Renders an OBJ model as an ukiyo-e print with the default styles.
//!
//! `cargo run --release --example render -- MODEL.obj out.png [WIDTH HEIGHT]`

use std::process::ExitCode;
use std::sync::Arc;

use glam::Vec3;
use ukiyoe_core::camera::{Camera, Projection};
use ukiyoe_core::frame::RenderOptions;
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::render::Renderer;
use ukiyoe_core::scene::{Light, Object, Scene};

/// Every part of an OBJ file merged into one mesh.
fn load_obj(path: &str) -> Result<Mesh, String> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..Default::default()
    };
    let (models, _) = tobj::load_obj(path, &options).map_err(|e| format!("{path}: {e}"))?;
    let mut positions: Vec<[f32; 3]> = Vec::new();
    let mut triangles: Vec<[u32; 3]> = Vec::new();
    for model in models {
        let base = positions.len() as u32;
        positions.extend(
            model
                .mesh
                .positions
                .chunks_exact(3)
                .map(|p| [p[0], p[1], p[2]]),
        );
        triangles.extend(
            model
                .mesh
                .indices
                .chunks_exact(3)
                .map(|t| [base + t[0], base + t[1], base + t[2]]),
        );
    }
    Mesh::new(&positions, &triangles).map_err(|e| format!("{path}: {e}"))
}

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
    let mesh = Arc::new(load_obj(model)?);
    let (centre, radius) = (mesh.centre(), mesh.radius());
    let scene = Scene {
        objects: vec![Object::new(mesh)],
        lights: vec![Light {
            position: centre + Vec3::new(2.0, 3.0, 2.5) * radius,
            strength: 20.0 * radius * radius,
        }],
    };
    let camera = Camera::fit(
        centre,
        radius,
        30.0,
        20.0,
        Projection::default(),
        width as f32 / height as f32,
    )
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
