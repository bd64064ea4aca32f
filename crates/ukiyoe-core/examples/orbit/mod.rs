//! A shared model's orbit for the diagnostic examples, which take it on their command line.

use ukiyoe_core::camera::{Camera, PixelGrid};
use ukiyoe_core::frame::Timings;
use ukiyoe_core::lines::{analyse, ObjectEdges};
use ukiyoe_core::link::Polyline;
use ukiyoe_core::memory::ChainMemory;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::Scene;

use crate::models::{framed, grid, load, orbit_camera};

/// A shared model's orbit as the diagnostic examples take it: `[MODEL] [FRAMES] [STEP_DEG]`
/// from `args` (trumpet, 36 frames, 0.25°), the model framed at 720p; exits with a message
/// when the model is missing.
pub struct OrbitArgs {
    pub name: String,
    pub scene: Scene,
    pub frames: usize,
    pub step_deg: f32,
    pub output: PixelGrid,
}

impl OrbitArgs {
    pub fn parse(mut args: impl Iterator<Item = String>) -> Self {
        let name = args.next().unwrap_or_else(|| "trumpet".into());
        let frames = args
            .next()
            .map_or(36, |a| a.parse().expect("a frame count"));
        let step_deg = args
            .next()
            .map_or(0.25, |a| a.parse().expect("a step in degrees"));
        let output = grid(1280, 720);
        let Some(mesh) = load(&name) else {
            eprintln!("no shared model {name}");
            std::process::exit(1);
        };
        let (scene, _) = framed(mesh, output);
        Self {
            name,
            scene,
            frames,
            step_deg,
            output,
        }
    }

    /// The camera of frame `i`.
    pub fn camera(&self, i: usize) -> Camera {
        orbit_camera(&self.scene, 30.0 + i as f32 * self.step_deg, self.output)
    }

    /// The strokes of one frame, linked with `memory`.
    pub fn strokes(
        &self,
        camera: &Camera,
        edges: &[ObjectEdges],
        ids: &IdImage,
        memory: &mut ChainMemory,
    ) -> Vec<Polyline> {
        let mut timings = Timings::default();
        analyse(
            &self.scene,
            camera,
            edges,
            ids,
            self.output,
            Some(memory),
            &mut timings,
        )
        .expect("valid frame")
        .polylines
    }
}
