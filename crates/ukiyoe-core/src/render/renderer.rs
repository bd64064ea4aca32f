//! The renderer: one frame is important edges → reference pass → readback → analysis → paper
//! and colour pass → stroke pass → readback, with per-stage timings.

use std::sync::Arc;
use std::time::Instant;

use crate::camera::{Camera, PixelGrid};
use crate::error::{Error, Result};
use crate::frame::{ms_since, Frame, RenderOptions, Timings};
use crate::lines::{self, ObjectEdges};
use crate::link::Polyline;
use crate::memory::ChainMemory;
use crate::scan::IdImage;
use crate::scene::Scene;
use crate::strips::Strips;
use crate::style::{Brush, Fill, PatternSource};

use super::bindings::{Bindings, Layouts};
use super::colour::ColourPass;
use super::context::{AdapterSummary, RenderContext};
use super::debug_ids::DebugIdsPass;
use super::meshes::MeshCache;
use super::paper::{self, PaperPass};
use super::pipelines::{begin_pass, SceneDraw};
use super::plain::PlainPass;
use super::readback::{padded_bytes_per_row, Readback};
use super::reference::{colour_pass_draws_depth, ReferencePass, FAR};
use super::strokes::StrokePass;
use super::targets::{ground, Ground, OutputTargets, PaperSheet};
use super::uniforms::{draw_order, frame_uniforms, object_uniforms};

/// The format of the offscreen image: sRGB-encoded values stored as they are.
pub const OUTPUT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// What [`Renderer::render_to_texture`] draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DebugView {
    /// The finished print.
    #[default]
    Print,
    /// The reference image, one colour per edge id.
    ReferenceIds,
    /// Paper and strokes only, without the colour blocks.
    PolylinesOnly,
}

/// Where and how a print is drawn: a target's view in `format`, what it shows, and whether
/// it is copied for readback (the offscreen target only).
#[derive(Clone, Copy)]
struct DrawTarget<'a> {
    view: &'a wgpu::TextureView,
    format: wgpu::TextureFormat,
    debug: DebugView,
    readback: bool,
}

/// The finished print into the offscreen target `view`, copied for readback.
fn print(view: &wgpu::TextureView) -> DrawTarget<'_> {
    DrawTarget {
        view,
        format: OUTPUT_FORMAT,
        debug: DebugView::Print,
        readback: true,
    }
}

/// A frame whose important edges are found and whose colour and reference passes are
/// submitted: what its analysis waits for.
#[derive(Debug)]
struct Submitted {
    edges: Vec<ObjectEdges>,
    reference: wgpu::SubmissionIndex,
}

/// A frame submitted ahead of the one being finished, into the spare targets.
#[derive(Debug)]
struct Ahead {
    scene: Scene,
    camera: Camera,
    submitted: Submitted,
    timings: Timings,
}

/// Renders scenes as ukiyo-e prints. Long-lived: pipelines, textures and mesh buffers are made
/// once and reused by every frame.
#[derive(Debug)]
pub struct Renderer {
    context: Arc<RenderContext>,
    options: RenderOptions,
    layouts: Layouts,
    bindings: Bindings,
    meshes: MeshCache,
    reference: ReferencePass,
    paper: PaperPass,
    colour: ColourPass,
    strokes: StrokePass,
    plain: PlainPass,
    debug_ids: DebugIdsPass,
    output: Option<OutputTargets>,
    /// The offscreen targets of the frame submitted ahead (see [`Renderer::render_frame_ahead`]).
    spare_output: Option<OutputTargets>,
    /// The frame whose colour and reference passes were submitted ahead, if any.
    ahead: Option<Ahead>,
    sheet: PaperSheet,
    /// The last id image's storage, when no frame kept it: read into again rather than
    /// allocated anew (see [`super::readback::u32_rows_into`]).
    spare_ids: Vec<u32>,
    /// This frame's visible objects, nearest first.
    order: Vec<usize>,
    output_readback: Readback,
    /// Each object's chains in the last frame, when strokes are coherent.
    chains: ChainMemory,
    coherent: bool,
}

/// Checks options against the device: both images must fit its largest texture, and their
/// readback (4 bytes a pixel, rows padded) its largest buffer.
fn validate_for_device(options: &RenderOptions, device: &AdapterSummary) -> Result<()> {
    options.validate()?;
    let max_side = device.max_texture_side;
    let (rw, rh) = options.reference_size();
    for (name, side) in [
        ("width", options.width),
        ("height", options.height),
        ("reference width", rw),
        ("reference height", rh),
    ] {
        if side > max_side {
            return Err(Error::param(
                name,
                side,
                format!("at most {max_side} pixels (this device's largest texture)"),
            ));
        }
    }
    let max_bytes = device.max_buffer_bytes;
    for (name, (w, h)) in [
        ("width × height", (options.width, options.height)),
        ("reference width × height", (rw, rh)),
    ] {
        let bytes = u64::from(padded_bytes_per_row(w, 4)) * u64::from(h);
        if bytes > max_bytes {
            // The largest square image that fits, as a hint.
            let side = ((max_bytes / 4) as f64).sqrt() as u64;
            return Err(Error::param(
                name,
                format!("{w} × {h} ({} MB to read back)", bytes.div_ceil(1_000_000)),
                format!(
                    "at most {} MB per image on this device (its largest buffer), e.g. {side} × {side}",
                    max_bytes / 1_000_000
                ),
            ));
        }
    }
    Ok(())
}

impl Renderer {
    /// A renderer on its own context (see [`RenderContext::new`] for the adapter choice).
    pub fn new(options: RenderOptions) -> Result<Self> {
        options.validate()?;
        Self::with_context(RenderContext::new()?, options)
    }

    /// A renderer on a shared context (the viewer's device).
    pub fn with_context(context: Arc<RenderContext>, options: RenderOptions) -> Result<Self> {
        validate_for_device(&options, context.summary())?;
        let ctx = Arc::clone(&context);
        ctx.capture(|| {
            let device = context.device();
            let layouts = Layouts::new(device);
            let bindings = Bindings::new(device, context.queue(), &layouts);
            Ok(Self {
                reference: ReferencePass::new(&context, &layouts)?,
                paper: PaperPass::new(&context, &layouts)?,
                colour: ColourPass::new(&context, &layouts)?,
                strokes: StrokePass::new(&context, &layouts)?,
                plain: PlainPass::new(&context, &layouts)?,
                debug_ids: DebugIdsPass::new(&context, &layouts)?,
                layouts,
                bindings,
                meshes: MeshCache::default(),
                output: None,
                spare_output: None,
                ahead: None,
                sheet: PaperSheet::default(),
                spare_ids: Vec::new(),
                order: Vec::new(),
                output_readback: Readback::default(),
                chains: ChainMemory::default(),
                coherent: true,
                options,
                context,
            })
        })
    }

    pub fn options(&self) -> &RenderOptions {
        &self.options
    }

    /// Changes size, reference scale, paper, background or depth bias; targets follow on the
    /// next frame.
    pub fn set_options(&mut self, options: RenderOptions) -> Result<()> {
        validate_for_device(&options, self.context.summary())?;
        // Remembered chains are in the old pixels.
        if (options.width, options.height, options.reference_size())
            != (
                self.options.width,
                self.options.height,
                self.options.reference_size(),
            )
        {
            self.chains.clear();
        }
        self.options = options;
        self.ahead = None;
        Ok(())
    }

    /// Whether each frame continues the strokes of the one before (on by default): chains are
    /// seeded from the last frame's, keep their stroke ids and carry their brush coordinates.
    /// Off, every frame depends on scene and camera alone, as in the paper.
    pub fn coherent(&self) -> bool {
        self.coherent
    }

    /// Turns coherent strokes on or off; off also forgets the remembered chains.
    pub fn set_coherent(&mut self, coherent: bool) {
        self.coherent = coherent;
        if !coherent {
            self.chains.clear();
        }
    }

    /// Forgets the remembered chains: the next frame is drawn as by a fresh renderer.
    pub fn reset(&mut self) {
        self.chains.clear();
    }

    /// The adapter this renderer draws with.
    pub fn adapter(&self) -> &AdapterSummary {
        self.context.summary()
    }

    pub fn context(&self) -> &Arc<RenderContext> {
        &self.context
    }

    /// How many meshes have GPU copies.
    pub fn cached_meshes(&self) -> usize {
        self.meshes.len()
    }

    fn output_grid(&self) -> PixelGrid {
        PixelGrid {
            width: self.options.width,
            height: self.options.height,
        }
    }

    fn reference_grid(&self) -> PixelGrid {
        let (width, height) = self.options.reference_size();
        PixelGrid { width, height }
    }

    /// Uploads what the frame needs: new meshes and user images, frame and object uniforms.
    fn upload_scene(&mut self, scene: &Scene, camera: &Camera) -> Result<()> {
        let device = self.context.device();
        let queue = self.context.queue();
        self.meshes.prepare(device, scene);
        self.bindings.forget_dropped_images();
        for object in scene.objects.iter().filter(|o| o.visible) {
            if let Fill::Pattern {
                source: PatternSource::Image(image),
                ..
            } = &object.colour.fill
            {
                self.bindings.prepare_user_image(
                    device,
                    queue,
                    &self.layouts,
                    "pattern image",
                    image,
                )?;
            }
            if let Brush::Image(image) = &object.lines.brush {
                self.bindings.prepare_user_image(
                    device,
                    queue,
                    &self.layouts,
                    "brush image",
                    image,
                )?;
            }
        }
        self.bindings
            .write_frame(queue, &frame_uniforms(camera, &self.options));
        let (output, reference) = (self.output_grid(), self.reference_grid());
        let objects: Vec<_> = scene
            .objects
            .iter()
            .map(|o| object_uniforms(o, &scene.lights, camera, output, reference))
            .collect();
        self.bindings
            .write_objects(device, queue, &self.layouts, &objects);
        self.order = draw_order(scene, camera);
        self.bindings.write_draw_order(&self.context, &self.order);
        Ok(())
    }

    /// Submits `before` (the colour pass, when it drew the biased depth), the reference pass
    /// and the copy of its id image, without waiting for them.
    fn submit_reference(
        &mut self,
        scene: &Scene,
        edges: &[ObjectEdges],
        before: Option<wgpu::CommandBuffer>,
    ) -> wgpu::SubmissionIndex {
        self.reference.prepare(&self.context, scene, edges);
        let device = self.context.device();
        let mut encoder = device.create_command_encoder(&Default::default());
        // Index order, so that runs of objects sharing a mesh are one instanced draw.
        let order: Vec<usize> = (0..scene.objects.len())
            .filter(|&i| scene.objects[i].visible)
            .collect();
        let draw = SceneDraw {
            scene,
            order: &order,
            meshes: &self.meshes,
            bindings: &self.bindings,
        };
        let size = self.options.reference_size();
        self.reference
            .encode(device, &mut encoder, &draw, size, before.is_some());
        self.context
            .queue()
            .submit(before.into_iter().chain([encoder.finish()]))
    }

    /// Reads back the id image of a finished reference submission.
    fn read_reference(&mut self, timings: &mut Timings) -> Result<IdImage> {
        let start = Instant::now();
        let (width, height) = self.options.reference_size();
        let mut ids = std::mem::take(&mut self.spare_ids);
        self.reference.read_ids_into(&self.context, &mut ids)?;
        let image = IdImage::new(width, height, ids)?;
        timings.reference_readback = ms_since(start);
        Ok(image)
    }

    /// The whole print into `target`: important edges, uploads, the paper and colour blocks
    /// with the reference pass, the analysis of its ids, the strokes.
    fn draw_print(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        target: DrawTarget<'_>,
        timings: &mut Timings,
    ) -> Result<(IdImage, lines::LineArt)> {
        let submitted = self.submit_frame(scene, camera, target, timings)?;
        let ids = self.wait_for_ids(&submitted, timings)?;
        self.finish_print(scene, camera, &submitted.edges, &ids, target, timings)
            .map(|art| (ids, art))
    }

    /// A print's first half: its important edges, uploads, and the paper and colour blocks
    /// with the reference pass submitted (not waited for).
    ///
    /// Where the colour pass can draw the reference pass's biased depth (reference scale 1,
    /// the print itself), it goes first and the edges are tested against that: the meshes
    /// are rasterised once. Otherwise the reference pass draws its own depth first and the
    /// colour pass follows it, so that the driver draws the colour blocks while the CPU
    /// analyses the ids.
    fn submit_frame(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        target: DrawTarget<'_>,
        timings: &mut Timings,
    ) -> Result<Submitted> {
        let start = Instant::now();
        let edges = lines::scene_important_edges(scene, camera)?;
        timings.important_edges = ms_since(start);
        self.upload_scene(scene, camera)?;
        let one_rasterisation =
            target.debug == DebugView::Print && colour_pass_draws_depth(&self.options);
        let start = Instant::now();
        let reference = if one_rasterisation {
            let colour = self.encode_colour(scene, target, true)?;
            timings.colour = ms_since(start);
            // The colour blocks are drawn in the reference stage's wait.
            let start = Instant::now();
            let reference = self.submit_reference(scene, &edges, Some(colour));
            timings.reference = ms_since(start);
            reference
        } else {
            let reference = self.submit_reference(scene, &edges, None);
            timings.reference = ms_since(start);
            let start = Instant::now();
            let colour = self.encode_colour(scene, target, false)?;
            self.context.queue().submit([colour]);
            timings.colour = ms_since(start);
            reference
        };
        Ok(Submitted { edges, reference })
    }

    /// Waits for a submitted frame's reference pass and reads its id image back.
    fn wait_for_ids(&mut self, submitted: &Submitted, timings: &mut Timings) -> Result<IdImage> {
        let start = Instant::now();
        // Only the reference: the colour pass after it (two rasterisations) may still run.
        self.context.wait_for(submitted.reference.clone())?;
        timings.reference += ms_since(start);
        self.read_reference(timings)
    }

    /// A print's second half: the analysis of its ids and the strokes over its colour blocks.
    fn finish_print(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        edges: &[ObjectEdges],
        ids: &IdImage,
        target: DrawTarget<'_>,
        timings: &mut Timings,
    ) -> Result<lines::LineArt> {
        let output = self.output_grid();
        let memory = self.coherent.then_some(&mut self.chains);
        // `edges` came from `lines::scene_important_edges`, which validated this scene and camera.
        let art = lines::analyse_validated(scene, camera, edges, ids, output, memory, timings)?;
        self.draw_strokes(scene, &art.strips, target, timings)?;
        Ok(art)
    }

    /// Records the paper and colour blocks (or the debug view) into `target`, and with them
    /// the reference pass's biased depth when `biased_depth`.
    fn encode_colour(
        &mut self,
        scene: &Scene,
        target: DrawTarget<'_>,
        biased_depth: bool,
    ) -> Result<wgpu::CommandBuffer> {
        let context = Arc::clone(&self.context);
        let device = context.device();
        let DrawTarget {
            view,
            format,
            debug,
            ..
        } = target;
        let depth_view = OutputTargets::ensure(&mut self.output, device, &self.options)
            .depth_view
            .clone();
        let biased_depth_view = biased_depth.then(|| {
            let size = self.options.reference_size();
            self.reference.biased_depth_view(device, size).clone()
        });

        let mut encoder = device.create_command_encoder(&Default::default());
        let ground = ground(&self.options, format, view, debug);
        if ground == Ground::Sheet {
            let size = (self.options.width, self.options.height);
            let paper = (&mut self.paper, &self.bindings.frame);
            let sheet = self.sheet.get(device, &mut encoder, format, size, paper);
            encoder.copy_texture_to_texture(
                sheet.as_image_copy(),
                view.texture().as_image_copy(),
                sheet.size(),
            );
        }
        {
            let depth = (debug == DebugView::Print).then_some((
                &depth_view,
                wgpu::LoadOp::Clear(1.0),
                wgpu::StoreOp::Discard,
            ));
            let load = match ground {
                Ground::Clear(colour) => wgpu::LoadOp::Clear(colour),
                Ground::Sheet => wgpu::LoadOp::Load,
                Ground::Draw => wgpu::LoadOp::Clear(wgpu::Color::BLACK),
            };
            let mut colour = vec![(view, load)];
            colour.extend(
                biased_depth_view
                    .as_ref()
                    .map(|v| (v, wgpu::LoadOp::Clear(FAR))),
            );
            let mut pass = begin_pass(&mut encoder, "paper and colour", &colour, depth);
            if ground == Ground::Draw {
                let variant = match (debug, biased_depth) {
                    (DebugView::Print, true) => paper::WITH_BIASED_DEPTH,
                    (DebugView::Print, false) => paper::WITH_DEPTH,
                    _ => paper::ALONE,
                };
                self.paper
                    .draw(device, &mut pass, format, variant, &self.bindings.frame);
            }
            match debug {
                DebugView::Print => {
                    let draw = SceneDraw {
                        scene,
                        order: &self.order,
                        meshes: &self.meshes,
                        bindings: &self.bindings,
                    };
                    self.colour
                        .draw(device, &mut pass, format, &draw, biased_depth);
                }
                DebugView::PolylinesOnly => {}
                DebugView::ReferenceIds => {
                    let ids = self
                        .reference
                        .ids_view()
                        .ok_or_else(|| Error::Device("no reference image".into()))?;
                    let group = DebugIdsPass::bind_ids(device, &self.layouts, ids);
                    self.debug_ids.draw(
                        device,
                        &mut pass,
                        format,
                        &self.bindings.frame,
                        &self.bindings.objects,
                        &group,
                    );
                }
            }
        }
        Ok(encoder.finish())
    }

    /// Draws the strokes over `target` and waits for them and the colour pass before them;
    /// copies the result for readback when the target asks for it.
    fn draw_strokes(
        &mut self,
        scene: &Scene,
        strips: &Strips,
        target: DrawTarget<'_>,
        timings: &mut Timings,
    ) -> Result<()> {
        let context = Arc::clone(&self.context);
        let device = context.device();
        let start = Instant::now();
        self.strokes.prepare(&context, scene, strips);
        let mut encoder = device.create_command_encoder(&Default::default());
        if target.debug != DebugView::ReferenceIds {
            let mut pass = begin_pass(
                &mut encoder,
                "strokes",
                &[(target.view, wgpu::LoadOp::Load)],
                None,
            );
            self.strokes
                .draw(device, &mut pass, target.format, scene, &self.bindings);
        }
        if target.readback {
            let output = OutputTargets::ensure(&mut self.output, device, &self.options);
            self.output_readback
                .copy(device, &mut encoder, &output.colour, 4);
        }
        context.queue().submit([encoder.finish()]);
        context.wait()?;
        timings.strokes = ms_since(start);
        Ok(())
    }

    /// Renders one frame and reads it back. `keep_ids` also returns the reference image.
    pub fn render_frame(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        keep_ids: bool,
    ) -> Result<Frame> {
        self.render_frame_ahead(scene, camera, None, keep_ids)
    }

    /// [`Renderer::render_frame`] for one frame of a sequence whose next frame is known
    /// (`next`, a scene and camera): the next frame's paper, colour blocks and reference pass
    /// are submitted before this frame's analysis, so that the GPU draws them while the CPU
    /// analyses this one, and the next call, if it asks for that frame, finds them drawn. The
    /// frames and strokes are exactly those of `render_frame` one after another; a call for any
    /// other frame, or any other drawing in between, drops the frame submitted ahead.
    ///
    /// The stage timings of a frame drawn ahead count from its submission; its `total` is the
    /// time of the call that finished it.
    pub fn render_frame_ahead(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        next: Option<(&Scene, &Camera)>,
        keep_ids: bool,
    ) -> Result<Frame> {
        let context = Arc::clone(&self.context);
        context.capture(|| {
            let total = Instant::now();
            let ahead = self
                .ahead
                .take()
                .filter(|a| a.camera == *camera && a.scene.same_as(scene));
            // The uniforms last uploaded are another frame's where this one was drawn ahead or
            // the next one is submitted now; the strokes read this frame's.
            let reupload = ahead.is_some() || next.is_some();
            let (submitted, mut timings) = match ahead {
                Some(a) => {
                    // Its colour blocks are in the spare targets.
                    std::mem::swap(&mut self.output, &mut self.spare_output);
                    (a.submitted, a.timings)
                }
                None => {
                    let mut timings = Timings::default();
                    let view = self.output_view();
                    let submitted = self.submit_frame(scene, camera, print(&view), &mut timings)?;
                    (submitted, timings)
                }
            };
            let ids = self.wait_for_ids(&submitted, &mut timings)?;
            if let Some((next_scene, next_camera)) = next {
                std::mem::swap(&mut self.output, &mut self.spare_output);
                let view = self.output_view();
                let mut next_timings = Timings::default();
                let next_submitted =
                    self.submit_frame(next_scene, next_camera, print(&view), &mut next_timings);
                std::mem::swap(&mut self.output, &mut self.spare_output);
                self.ahead = Some(Ahead {
                    scene: next_scene.clone(),
                    camera: *next_camera,
                    submitted: next_submitted?,
                    timings: next_timings,
                });
            }
            if reupload {
                self.upload_scene(scene, camera)?;
            }
            let view = self.output_view();
            let art = self.finish_print(
                scene,
                camera,
                &submitted.edges,
                &ids,
                print(&view),
                &mut timings,
            )?;
            let start = Instant::now();
            let image = self.output_readback.read_bytes(&self.context)?;
            timings.final_readback = ms_since(start);
            let ids = if keep_ids {
                Some(ids)
            } else {
                self.spare_ids = ids.ids;
                None
            };
            timings.total = ms_since(total);
            Ok(Frame {
                width: self.options.width,
                height: self.options.height,
                image,
                ids,
                polylines: art.polylines,
                timings,
            })
        })
    }

    /// The offscreen colour target's view, made at the options' size if need be.
    fn output_view(&mut self) -> wgpu::TextureView {
        OutputTargets::ensure(&mut self.output, self.context.device(), &self.options)
            .colour_view
            .clone()
    }

    /// The reference stage alone: the id image of the scene's visible important edges.
    pub fn reference_image(&mut self, scene: &Scene, camera: &Camera) -> Result<IdImage> {
        self.ahead = None;
        let context = Arc::clone(&self.context);
        context.capture(|| {
            let mut timings = Timings::default();
            let edges = lines::scene_important_edges(scene, camera)?;
            self.upload_scene(scene, camera)?;
            let submission = self.submit_reference(scene, &edges, None);
            self.context.wait_for(submission)?;
            self.read_reference(&mut timings)
        })
    }

    /// The baseline: every visible object Lambert-shaded in its colour over the background,
    /// read back as RGBA8 rows.
    pub fn render_plain(&mut self, scene: &Scene, camera: &Camera) -> Result<Vec<u8>> {
        self.ahead = None;
        let context = Arc::clone(&self.context);
        context.capture(|| {
            scene.validate()?;
            camera.validate()?;
            self.upload_scene(scene, camera)?;
            let device = context.device();
            let output = OutputTargets::ensure(&mut self.output, device, &self.options);
            let [r, g, b] = self.options.background.map(f64::from);
            let mut encoder = device.create_command_encoder(&Default::default());
            {
                let mut pass = begin_pass(
                    &mut encoder,
                    "plain",
                    &[(
                        &output.colour_view,
                        wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
                    )],
                    Some((
                        &output.depth_view,
                        wgpu::LoadOp::Clear(1.0),
                        wgpu::StoreOp::Discard,
                    )),
                );
                let draw = SceneDraw {
                    scene,
                    order: &self.order,
                    meshes: &self.meshes,
                    bindings: &self.bindings,
                };
                self.plain.draw(device, &mut pass, OUTPUT_FORMAT, &draw);
            }
            self.output_readback
                .copy(device, &mut encoder, &output.colour, 4);
            context.queue().submit([encoder.finish()]);
            self.output_readback.read_bytes(&context)
        })
    }

    /// The same frame drawn into the viewer's `target` (of `format`, the options' size), with
    /// no final readback. Returns the polylines and timings.
    pub fn render_to_texture(
        &mut self,
        scene: &Scene,
        camera: &Camera,
        target: &wgpu::TextureView,
        format: wgpu::TextureFormat,
        debug: DebugView,
    ) -> Result<(Vec<Polyline>, Timings)> {
        let size = target.texture().size();
        if (size.width, size.height) != (self.options.width, self.options.height) {
            return Err(Error::param(
                "target",
                format!("{}x{}", size.width, size.height),
                format!(
                    "the renderer's size {}x{} (call set_options after a resize)",
                    self.options.width, self.options.height
                ),
            ));
        }
        self.ahead = None;
        let context = Arc::clone(&self.context);
        context.capture(|| {
            let total = Instant::now();
            let mut timings = Timings::default();
            let target = DrawTarget {
                view: target,
                format,
                debug,
                readback: false,
            };
            let (ids, art) = self.draw_print(scene, camera, target, &mut timings)?;
            self.spare_ids = ids.ids;
            timings.total = ms_since(total);
            Ok((art.polylines, timings))
        })
    }
}
