//! Snapshots: frames compared with the reference images in `tests/reference`.
//!
//! The references are made on lavapipe, and pixels are compared only on a software adapter
//! (lavapipe, llvmpipe, or any of device type CPU); elsewhere the frames are rendered and the
//! compare is skipped, as other drivers rasterise and filter differently. A missing reference
//! fails the test under `UKIYOE_REQUIRE_GPU=1` and skips it otherwise; references are written
//! only with `UKIYOE_REGENERATE=1`, and only on a software adapter. On a mismatch the actual
//! image and the difference go to `target/render-diffs`. This mirrors the Python snapshot test
//! (`tests/test_images.py`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ukiyoe_core::frame::Frame;
use ukiyoe_core::render::Renderer;
use ukiyoe_core::scene::Object;
use ukiyoe_core::style::{BuiltinPattern, ColourStyle, Fill, Noise, PatternSource, Shading};

use crate::common::{boxes, fit, gpu_required, model, renderer, scene_of};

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

/// Whether pixels are compared: the references are made on lavapipe, and a software
/// adapter (Mesa's lavapipe or llvmpipe, or any of device type CPU) renders the same bytes.
fn on_software(r: &Renderer) -> bool {
    let adapter = r.adapter();
    let name = adapter.name.to_lowercase();
    adapter.device_type.eq_ignore_ascii_case("cpu")
        || name.contains("llvmpipe")
        || name.contains("lavapipe")
}

/// Whether `UKIYOE_REGENERATE=1`: rewrite the references from this run (on lavapipe).
fn regenerate() -> bool {
    std::env::var("UKIYOE_REGENERATE").is_ok_and(|v| v == "1")
}

/// Compares a frame with its reference PNG, on a software adapter only. A missing reference
/// fails under `UKIYOE_REQUIRE_GPU=1` and is skipped otherwise; `UKIYOE_REGENERATE=1` writes
/// the reference instead of comparing.
fn check_snapshot(r: &Renderer, name: &str, frame: &Frame) {
    if !on_software(r) {
        eprintln!(
            "{name}: pixel compare only on lavapipe (this is {}), skipped",
            r.adapter().name
        );
        return;
    }
    let path = reference_dir().join(format!("{name}.png"));
    if regenerate() {
        save_png(&path, &frame.image, frame.width, frame.height);
        eprintln!("wrote reference {}", path.display());
        return;
    }
    if !path.is_file() {
        let message = format!(
            "{name}: no reference {}; run with UKIYOE_REGENERATE=1 on lavapipe",
            path.display()
        );
        assert!(!gpu_required(), "UKIYOE_REQUIRE_GPU=1 but {message}");
        eprintln!("skipping {message}");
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
    let dir = diff_dir();
    let (actual, difference) = (
        dir.join(format!("{name}-actual.png")),
        dir.join(format!("{name}-difference.png")),
    );
    if mean <= SNAPSHOT_MEAN && p99 <= SNAPSHOT_P99 {
        // Images of an earlier mismatch are stale now.
        let _ = std::fs::remove_file(&actual);
        let _ = std::fs::remove_file(&difference);
    } else {
        save_png(&actual, &frame.image, frame.width, frame.height);
        let visible: Vec<u8> = diffs
            .chunks(4)
            .flat_map(|d| {
                let m = d[..3].iter().copied().max().unwrap_or(0).saturating_mul(4);
                [m, m, m, 255]
            })
            .collect();
        save_png(&difference, &visible, frame.width, frame.height);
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
