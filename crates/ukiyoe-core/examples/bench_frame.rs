//! Frame benchmark: per-stage median milliseconds and fps of the full ukiyo-e frame, against the
//! plain shaded render of the same meshes, for the paper's scenes at 720p and 1080p with
//! reference scales 1.0 and 0.5 (and the empty scene from 576p to 1080p).
//!
//! `cargo run --release --example bench_frame -- [FILTER] [--frames N] [--png DIR]`
//!
//! FILTER keeps the scenes whose name contains it; `--png DIR` also saves each scene's first
//! frame. Models come from `../shared/models` and are skipped when absent.

#[path = "../tests/support/mod.rs"]
mod support;

use std::f32::consts::PI;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use glam::{Mat4, Vec3};
use ukiyoe_core::camera::Camera;
use ukiyoe_core::frame::{RenderOptions, Timings};
use ukiyoe_core::mesh::Mesh;
use ukiyoe_core::render::{RenderContext, Renderer};
use ukiyoe_core::scene::{Light, Object, Scene};
use ukiyoe_core::style::{BuiltinPattern, ColourStyle, Fill, Noise, PatternSource, Rgb, Shading};

use support::cuboid;

const WARM_UP: usize = 3;

const INDIGO: Rgb = [0.17, 0.30, 0.49];
const VERMILION: Rgb = [0.80, 0.30, 0.20];
const PINE: Rgb = [0.35, 0.58, 0.38];
const OCHRE: Rgb = [0.86, 0.66, 0.32];
const MAGNOLIA: Rgb = [0.95, 0.80, 0.82];
const NIGHT: Rgb = [0.10, 0.12, 0.28];

fn style(colour: Rgb, fill: Fill) -> ColourStyle {
    ColourStyle {
        colour,
        fill,
        noise: Noise::default(),
    }
}

/// The paper's Figure 13a: a sphere-shaded cube, a tall Bokashi 1 box and a patterned box.
fn boxes() -> Scene {
    let mut tall = Object::new(cuboid(Vec3::new(0.6, 1.5, 0.6)));
    tall.transform = Mat4::from_translation(Vec3::new(-1.0, 0.5, -1.3));
    tall.colour = style(VERMILION, Fill::bokashi1([0.30, 0.08, 0.10]));
    let mut cube = Object::new(cuboid(Vec3::splat(0.7)));
    cube.transform = Mat4::from_translation(Vec3::new(1.2, -0.3, 0.1)) * Mat4::from_rotation_y(0.5);
    cube.colour = style(
        PINE,
        Fill::Bokashi2 {
            shading: Shading::Phong,
            shade: [0.08, 0.22, 0.20],
        },
    );
    let mut patterned = Object::new(cuboid(Vec3::new(1.2, 0.35, 0.8)));
    patterned.transform = Mat4::from_translation(Vec3::new(-0.3, -0.65, 1.3));
    patterned.colour = style(
        OCHRE,
        Fill::Pattern {
            source: PatternSource::Builtin(BuiltinPattern::Seigaiha),
            ink: INDIGO,
            scale: 1.0,
        },
    );
    Scene {
        objects: vec![tall, cube, patterned],
        lights: vec![],
    }
}

/// Rings of `segments` vertices at the given (radius, height) profile points, joined into
/// quads; returns the triangles appended to `p` and `t`.
fn lathe(profile: &[(f32, f32)], segments: u32, p: &mut Vec<[f32; 3]>, t: &mut Vec<[u32; 3]>) {
    let base = p.len() as u32;
    for &(r, y) in profile {
        for j in 0..segments {
            let a = 2.0 * PI * (j as f32 + 0.5) / segments as f32;
            p.push([r * a.cos(), y, r * a.sin()]);
        }
    }
    for i in 0..profile.len() as u32 - 1 {
        for j in 0..segments {
            let at = |i: u32, j: u32| base + i * segments + j % segments;
            t.push([at(i, j), at(i + 1, j + 1), at(i + 1, j)]);
            t.push([at(i, j), at(i, j + 1), at(i + 1, j + 1)]);
        }
    }
}

/// A five-tier pagoda of about 3.7k triangles: walls, curved eaves and a spire.
fn tower() -> Result<Scene, String> {
    let (mut p, mut t) = (Vec::new(), Vec::new());
    let segments = 13;
    let mut y = 0.0;
    for tier in 0..5 {
        let width = 1.0 - tier as f32 * 0.13;
        let height = 0.55 - tier as f32 * 0.04;
        let walls: Vec<(f32, f32)> = (0..=6)
            .map(|k| (width, y + height * k as f32 / 6.0))
            .collect();
        lathe(&walls, segments, &mut p, &mut t);
        y += height;
        // Eaves: out and down from the wall top, curling up at the tips, then back in on top.
        let eave: Vec<(f32, f32)> = (0..=10)
            .map(|k| {
                let s = k as f32 / 10.0;
                let r = width + s * 0.7;
                (r, y + 0.05 - 0.25 * s + 0.18 * s.powi(4))
            })
            .chain((0..=10).rev().map(|k| {
                let s = k as f32 / 10.0;
                (
                    width * 0.8 + s * 0.9,
                    y + 0.12 - 0.22 * s + 0.18 * s.powi(4),
                )
            }))
            .collect();
        lathe(&eave, segments, &mut p, &mut t);
        y += 0.12;
    }
    let spire: Vec<(f32, f32)> = (0..=4)
        .map(|k| (0.12 - k as f32 * 0.028, y + k as f32 * 0.25))
        .collect();
    lathe(&spire, segments, &mut p, &mut t);
    let mut pagoda = Object::new(Arc::new(Mesh::new(&p, &t).map_err(|e| e.to_string())?));
    pagoda.colour = style(
        VERMILION,
        Fill::Bokashi2 {
            shading: Shading::Gouraud,
            shade: [0.32, 0.08, 0.12],
        },
    );
    pagoda.lines.params.crease_angle_deg = 50.0;
    Ok(Scene {
        objects: vec![pagoda],
        lights: vec![],
    })
}

fn model_scene(name: &str, colour: ColourStyle) -> Result<Option<Scene>, String> {
    Ok(support::load_model(name)?.map(|m| {
        let mut object = Object::new(m);
        object.colour = colour;
        Scene {
            objects: vec![object],
            lights: vec![],
        }
    }))
}

/// A light above, right of and in front of the scene, as strong as Bokashi needs at its centre.
fn light_scene(mut scene: Scene) -> Scene {
    if let Some((centre, radius)) = scene.bounding_sphere() {
        let offset = Vec3::new(2.0, 3.0, 2.5) * radius;
        scene.lights = vec![Light {
            position: centre + offset,
            strength: 1.2 * offset.length_squared(),
        }];
    }
    scene
}

struct Case {
    name: &'static str,
    scene: Scene,
    sizes: &'static [(&'static str, u32, u32)],
    reference_scales: &'static [f32],
}

const EMPTY_SIZES: &[(&str, u32, u32)] = &[
    ("576p", 1024, 576),
    ("720p", 1280, 720),
    ("1080p", 1920, 1080),
];
const SIZES: &[(&str, u32, u32)] = &[("720p", 1280, 720), ("1080p", 1920, 1080)];

fn cases(filter: &str) -> Result<Vec<Case>, String> {
    let sphere_shading = |colour, shade| {
        style(
            colour,
            Fill::Bokashi2 {
                shading: Shading::Phong,
                shade,
            },
        )
    };
    let mut scenes: Vec<(&'static str, Option<Scene>)> = vec![
        ("empty", Some(Scene::default())),
        ("boxes", Some(boxes())),
        (
            "magnolia",
            model_scene("magnolia", sphere_shading(MAGNOLIA, [0.62, 0.36, 0.50]))?,
        ),
        ("tower", Some(tower()?)),
        (
            "teapot",
            model_scene("teapot", sphere_shading(INDIGO, NIGHT))?,
        ),
        ("trumpet", model_scene("trumpet", style(OCHRE, Fill::Flat))?),
        (
            "stanford-bunny",
            model_scene(
                "stanford-bunny",
                style(PINE, Fill::bokashi1([0.10, 0.22, 0.18])),
            )?,
        ),
    ];
    scenes.retain(|(name, _)| name.contains(filter));
    let mut out = Vec::new();
    for (name, scene) in scenes {
        let Some(scene) = scene else {
            eprintln!(
                "skipping {name}: not in {}",
                support::models_dir().display()
            );
            continue;
        };
        let empty = scene.objects.is_empty();
        out.push(Case {
            name,
            scene: light_scene(scene),
            sizes: if empty { EMPTY_SIZES } else { SIZES },
            reference_scales: if empty { &[1.0] } else { &[1.0, 0.5] },
        });
    }
    Ok(out)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn camera_for(scene: &Scene, width: u32, height: u32) -> Result<Camera, String> {
    support::fit_scene(scene, 30.0, 20.0, width as f32 / height as f32).map_err(|e| e.to_string())
}

struct Args {
    filter: String,
    frames: usize,
    png: Option<PathBuf>,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        filter: String::new(),
        frames: 15,
        png: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--frames" => {
                let n = it.next().ok_or("--frames needs a number")?;
                args.frames = n.parse().map_err(|e| format!("--frames {n:?}: {e}"))?;
                if args.frames == 0 {
                    return Err("--frames must be at least 1".into());
                }
            }
            "--png" => args.png = Some(PathBuf::from(it.next().ok_or("--png needs a folder")?)),
            _ if a.starts_with("--") => return Err(format!("unknown option {a}")),
            _ => args.filter = a,
        }
    }
    Ok(args)
}

fn save(dir: &Path, name: &str, image: &[u8], width: u32, height: u32) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{name}.png"));
    image::save_buffer(&path, image, width, height, image::ColorType::Rgba8)
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// Every stage but the total, which is printed by itself.
const STAGES: &[&str] = Timings::NAMES.split_last().unwrap().1;

fn run() -> Result<(), String> {
    let args = parse_args()?;
    let context = RenderContext::new().map_err(|e| e.to_string())?;
    let adapter = context.summary().clone();
    println!(
        "adapter: {} ({}, {}, {}), {} frames after {WARM_UP} warm-up frames, medians in ms",
        adapter.name, adapter.backend, adapter.device_type, adapter.driver_info, args.frames
    );
    let short = [
        "edges", "ref", "ref_rb", "scan", "trace", "link", "strips", "colour", "strokes", "rb",
    ];
    print!("{:<15} {:>6} {:>6} {:>4}", "scene", "tris", "size", "ref");
    for s in short {
        print!(" {s:>7}");
    }
    println!(" {:>7} {:>6} {:>7} {:>6}", "total", "fps", "plain", "ratio");
    for case in cases(&args.filter)? {
        let triangles: usize = case
            .scene
            .objects
            .iter()
            .map(|o| o.mesh.triangles().len())
            .sum();
        for &(size_name, width, height) in case.sizes {
            for &reference_scale in case.reference_scales {
                let options = RenderOptions {
                    width,
                    height,
                    reference_scale,
                    ..Default::default()
                };
                let mut renderer = Renderer::with_context(Arc::clone(&context), options)
                    .map_err(|e| e.to_string())?;
                let camera = camera_for(&case.scene, width, height)?;
                let mut timings: Vec<Timings> = Vec::new();
                for i in 0..WARM_UP + args.frames {
                    let frame = renderer
                        .render_frame(&case.scene, &camera, false)
                        .map_err(|e| e.to_string())?;
                    if i == 0 && reference_scale == 1.0 {
                        if let Some(dir) = &args.png {
                            save(
                                dir,
                                &format!("{}-{size_name}", case.name),
                                &frame.image,
                                width,
                                height,
                            )?;
                        }
                    }
                    if i >= WARM_UP {
                        timings.push(frame.timings);
                    }
                }
                let mut plain = Vec::new();
                for i in 0..WARM_UP + args.frames {
                    let start = std::time::Instant::now();
                    renderer
                        .render_plain(&case.scene, &camera)
                        .map_err(|e| e.to_string())?;
                    if i >= WARM_UP {
                        plain.push(start.elapsed().as_secs_f64() * 1000.0);
                    }
                }
                let stage = |name: &str| {
                    median(
                        timings
                            .iter()
                            .map(|t| {
                                t.stages()
                                    .iter()
                                    .find(|(n, _)| *n == name)
                                    .map_or(0.0, |(_, v)| *v)
                            })
                            .collect(),
                    )
                };
                print!(
                    "{:<15} {triangles:>6} {size_name:>6} {reference_scale:>4.2}",
                    case.name
                );
                for s in STAGES {
                    print!(" {:>7.2}", stage(s));
                }
                let total = stage("total");
                let plain = median(plain);
                println!(
                    " {total:>7.2} {:>6.1} {plain:>7.2} {:>6.2}",
                    1000.0 / total,
                    total / plain
                );
            }
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
