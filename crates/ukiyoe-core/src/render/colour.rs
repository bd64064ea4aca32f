//! The colour pass (`shaders/colour.wgsl`): each visible object's colour block with its own
//! fill (flat, pattern, Bokashi 1 or 2) and screen-space noise, depth-tested, over the paper.
//! Objects are drawn nearest first; neighbours in that order that share a mesh, fill and
//! pattern are one instanced draw, since on a CPU driver a draw can cost more than all the
//! fragments of a small object, and wgpu records and checks every call (BENCHMARKS.md).

use crate::error::Result;
use crate::style::{Fill, PatternSource, Shading};

use super::bindings::Layouts;
use super::context::RenderContext;
use super::meshes::POSITION_LAYOUT;
use super::pipelines::{
    build_pipeline, output_constants, target, triangles, BoundState, PipelineKey, PipelineParts,
    RunPipelines, SceneDraw, DRAW_ORDER_LAYOUT,
};
use super::reference::{biased_depth_target, depth_stencil};

/// Pipeline variants, one per fill (Bokashi 2 twice, per vertex and per fragment).
mod variant {
    pub const FLAT: u32 = 0;
    pub const PATTERN: u32 = 1;
    pub const BOKASHI1: u32 = 2;
    pub const BOKASHI2_GOURAUD: u32 = 3;
    pub const BOKASHI2_PHONG: u32 = 4;
    /// Added to a fill's number: the pipeline also writes the reference pass's biased depth.
    pub const WITH_BIASED_DEPTH: u32 = 8;
}

fn variant_of(fill: &Fill) -> u32 {
    match fill {
        Fill::Flat => variant::FLAT,
        Fill::Pattern { .. } => variant::PATTERN,
        Fill::Bokashi1 { .. } => variant::BOKASHI1,
        Fill::Bokashi2 {
            shading: Shading::Gouraud,
            ..
        } => variant::BOKASHI2_GOURAUD,
        Fill::Bokashi2 {
            shading: Shading::Phong,
            ..
        } => variant::BOKASHI2_PHONG,
    }
}

#[derive(Debug)]
pub(crate) struct ColourPass {
    pipelines: RunPipelines,
}

fn build(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    key: PipelineKey,
) -> wgpu::RenderPipeline {
    let instanced = key.instanced();
    let biased_depth = key.variant & variant::WITH_BIASED_DEPTH != 0;
    let fill_variant = key.variant & !(variant::WITH_BIASED_DEPTH | PipelineKey::INSTANCED);
    // `FILL` in colour.wgsl numbers the fills as the variants do, Bokashi 2 being 3 for both.
    let fill = fill_variant.min(variant::BOKASHI2_GOURAUD);
    let phong = fill_variant == variant::BOKASHI2_PHONG;
    let [colour] = target(key.format, None);
    let targets = [colour, biased_depth_target(wgpu::ColorWrites::ALL)];
    let fragment: (&str, &[_]) = match (biased_depth, instanced) {
        (true, false) => ("fs_colour_and_depth", &targets),
        (true, true) => ("fs_colour_and_depth_instanced", &targets),
        (false, false) => ("fs_colour", &targets[..1]),
        (false, true) => ("fs_colour_instanced", &targets[..1]),
    };
    let [linear] = output_constants(key.format);
    let constants = [
        linear,
        ("FILL", fill as f64),
        ("PHONG", if phong { 1.0 } else { 0.0 }),
    ];
    build_pipeline(
        device,
        PipelineParts {
            label: "colour",
            layout,
            module,
            vertex_entry: match instanced {
                true => "vs_colour_instanced",
                false => "vs_colour",
            },
            buffers: match instanced {
                true => &[Some(POSITION_LAYOUT), Some(DRAW_ORDER_LAYOUT)],
                false => &[Some(POSITION_LAYOUT)],
            },
            primitive: triangles(key.cull),
            // LessEqual: of faces at equal depth, the last drawn shows.
            depth_stencil: Some(depth_stencil(true, wgpu::CompareFunction::LessEqual)),
            fragment: Some(fragment),
            constants: &constants,
        },
    )
}

impl ColourPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        Ok(Self {
            pipelines: RunPipelines::new(context, layouts, "colour", &[&layouts.texture], build)?,
        })
    }

    /// Draws the objects of `draw.order` with their fills and patterns (user images must have
    /// been prepared in `bindings`), and their biased depth into the pass's second target when
    /// `biased_depth`.
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        pass: &mut wgpu::RenderPass<'_>,
        format: wgpu::TextureFormat,
        draw: &SceneDraw<'_>,
        biased_depth: bool,
    ) {
        let with_depth = match biased_depth {
            true => variant::WITH_BIASED_DEPTH,
            false => 0,
        };
        let bindings = draw.bindings;
        pass.set_bind_group(0, &bindings.frame, &[]);
        let runs = draw.runs_in_order(|object, mesh| {
            let pattern = match &object.colour.fill {
                Fill::Pattern {
                    source: PatternSource::Builtin(p),
                    ..
                } => bindings.pattern(*p),
                Fill::Pattern {
                    source: PatternSource::Image(image),
                    ..
                } => bindings.user_image(image).unwrap_or(&bindings.no_pattern),
                _ => &bindings.no_pattern,
            };
            let key = PipelineKey {
                format,
                cull: mesh.cull,
                variant: variant_of(&object.colour.fill) + with_depth,
            };
            (key, pattern)
        });
        let mut bound = BoundState::default();
        for ((key, pattern), mesh, positions) in runs {
            bound.texture(pass, 2, pattern);
            let run = (key, mesh, positions);
            bound.draw_run(pass, device, &mut self.pipelines, draw, run);
        }
    }
}
