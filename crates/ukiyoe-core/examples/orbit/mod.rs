//! A shared model's orbit for the diagnostic examples, which take it on their command line.

use ukiyoe_core::camera::{Camera, PixelGrid};
use ukiyoe_core::frame::{RenderOptions, Timings};
use ukiyoe_core::lines::{analyse, scene_important_edges, ObjectEdges};
use ukiyoe_core::link::Polyline;
use ukiyoe_core::memory::ChainMemory;
use ukiyoe_core::render::Renderer;
use ukiyoe_core::scan::IdImage;
use ukiyoe_core::scene::Scene;

use crate::models::{framed, grid, load, orbit_camera};
use crate::raster;

/// A shared model's orbit as the diagnostic examples take it:
/// `[MODEL] [FRAMES] [STEP_DEG] [--gpu]` from `args` (trumpet, 36 frames, 0.25°), the model
/// framed at 720p; exits with a message when the model is missing. Reference images come from
/// the benches' CPU rasteriser, or with `--gpu` from the renderer's own reference pass
/// (lavapipe where there is no GPU), as `ukiyoe bench --coherence` makes them.
pub struct OrbitArgs {
    pub name: String,
    pub scene: Scene,
    pub frames: usize,
    pub step_deg: f32,
    pub output: PixelGrid,
    renderer: Option<Renderer>,
}

impl OrbitArgs {
    pub fn parse(args: impl Iterator<Item = String>) -> Self {
        let (gpu, rest): (Vec<String>, Vec<String>) = args.partition(|a| a == "--gpu");
        let mut args = rest.into_iter();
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
            renderer: (!gpu.is_empty())
                .then(|| Renderer::new(RenderOptions::default()).expect("a GPU adapter")),
        }
    }

    /// Frame `i`: its camera, important edges and reference image.
    pub fn frame(&mut self, i: usize) -> (Camera, Vec<ObjectEdges>, IdImage) {
        let camera = orbit_camera(&self.scene, 30.0 + i as f32 * self.step_deg, self.output);
        let edges = scene_important_edges(&self.scene, &camera).expect("valid scene");
        let ids = match &mut self.renderer {
            Some(r) => r
                .reference_image(&self.scene, &camera)
                .expect("a reference image"),
            None => raster::reference_image(&self.scene, &camera, &edges, self.output),
        };
        (camera, edges, ids)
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
