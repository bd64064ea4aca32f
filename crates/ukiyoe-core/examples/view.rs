//! Opens the interactive viewer on an OBJ model.
//!
//! ```text
//! cargo run --release --features viewer --example view -- MODEL.obj \
//!     [--frames N --screenshot out.png] [--no-vsync] [--size WxH]
//! ```
//!
//! With `--frames N` it runs N frames of the scripted orbit, saves the last one to
//! `--screenshot` if given, prints the measured fps and median stage times, and exits.

#[path = "../tests/support/mod.rs"]
mod support;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use ukiyoe_core::scene::{Object, Scene};
use ukiyoe_core::viewer::{self, ViewerConfig};
use ukiyoe_core::{Error, Result};

const USAGE: &str = "usage: view MODEL.obj [--frames N] [--screenshot out.png] [--no-vsync] \
                     [--size WxH]";

struct Args {
    model: PathBuf,
    config: ViewerConfig,
}

fn parse_size(text: &str) -> Option<(u32, u32)> {
    let (w, h) = text.split_once(['x', 'X'])?;
    Some((w.parse().ok()?, h.parse().ok()?))
}

fn parse_args(mut args: impl Iterator<Item = String>) -> std::result::Result<Args, String> {
    let mut model = None;
    let mut config = ViewerConfig::default();
    while let Some(arg) = args.next() {
        let mut value = |name: &str| args.next().ok_or(format!("{name} needs a value"));
        match arg.as_str() {
            "--frames" => {
                let v = value("--frames")?;
                let n = v
                    .parse()
                    .map_err(|_| format!("--frames: not a count: {v}"))?;
                config.frames = Some(n);
            }
            "--screenshot" => config.screenshot = Some(PathBuf::from(value("--screenshot")?)),
            "--size" => {
                let v = value("--size")?;
                let (w, h) = parse_size(&v).ok_or(format!("--size: expected WxH, got {v}"))?;
                config.options.width = w;
                config.options.height = h;
            }
            "--no-vsync" => config.vsync = false,
            "-h" | "--help" => return Err(String::new()),
            other if other.starts_with("--") => return Err(format!("unknown option {other}")),
            other if model.is_none() => model = Some(PathBuf::from(other)),
            other => return Err(format!("unexpected argument {other}")),
        }
    }
    let model = model.ok_or("MODEL.obj is missing")?;
    config.title = format!(
        "ukiyoe — {}",
        model.file_name().unwrap_or_default().to_string_lossy()
    );
    Ok(Args { model, config })
}

/// Every part of the OBJ file as one object.
fn load_scene(path: &Path) -> Result<Scene> {
    let mesh = support::load_obj(path).map_err(|e| Error::mesh(format!("cannot read {e}")))?;
    Ok(Scene {
        objects: vec![Object::new(Arc::new(mesh))],
        lights: Vec::new(),
    })
}

fn main() -> ExitCode {
    let args = match parse_args(std::env::args().skip(1)) {
        Ok(args) => args,
        Err(message) => {
            if !message.is_empty() {
                eprintln!("error: {message}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    let result = load_scene(&args.model).and_then(|scene| viewer::run(scene, None, args.config));
    match result {
        Ok(report) => {
            println!("{}", report.line());
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}
