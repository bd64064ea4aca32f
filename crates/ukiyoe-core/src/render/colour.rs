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
    build_pipeline, output_constants, target, triangles, BoundState, FormatPipelines, PipelineKey,
    PipelineParts, SceneDraw,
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
    /// Added to a fill's number: one draw for a run of objects, reading the storage array.
    pub const INSTANCED: u32 = 16;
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
    /// One object a draw, its values a uniform at a dynamic offset.
    pipelines: FormatPipelines,
    /// A run of objects a draw, their values the storage array ([`variant::INSTANCED`]).
    instanced: FormatPipelines,
    /// The frame's draw order, one object index an instance.
    order: Option<wgpu::Buffer>,
}

/// The draw order as a per-instance attribute: an instanced draw over positions `a..b` of the
/// order draws the objects at those positions, nearest first.
const ORDER_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: size_of::<u32>() as u64,
    step_mode: wgpu::VertexStepMode::Instance,
    attributes: &wgpu::vertex_attr_array![1 => Uint32],
};

fn build(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    key: PipelineKey,
) -> wgpu::RenderPipeline {
    let biased_depth = key.variant & variant::WITH_BIASED_DEPTH != 0;
    let instanced = key.variant & variant::INSTANCED != 0;
    let fill_variant = key.variant & !(variant::WITH_BIASED_DEPTH | variant::INSTANCED);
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
                true => &[Some(POSITION_LAYOUT), Some(ORDER_LAYOUT)],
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
        let groups = [&layouts.frame, &layouts.object, &layouts.texture];
        let instanced = [&layouts.frame, &layouts.objects, &layouts.texture];
        Ok(Self {
            pipelines: FormatPipelines::new(context, layouts, "colour", &groups, build)?,
            instanced: FormatPipelines::new(context, layouts, "colour", &instanced, build)?,
            order: None,
        })
    }

    /// Uploads the frame's draw order (visible objects' indices) for [`ColourPass::draw`].
    pub fn prepare(&mut self, context: &RenderContext, order: &[usize]) {
        let order: Vec<u32> = order.iter().map(|&i| i as u32).collect();
        context.upload(
            &mut self.order,
            "draw order",
            wgpu::BufferUsages::VERTEX,
            bytemuck::cast_slice(&order),
        );
    }

    /// Draws the objects of `draw.order`, which must be the order last given to
    /// [`ColourPass::prepare`], with their fills and patterns (user images must have been
    /// prepared in `bindings`), and their biased depth into the pass's second target when
    /// `biased_depth`. An object alone reads its uniform slot; a run, the storage array.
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
            match &self.order {
                Some(order) if positions.len() > 1 => {
                    let key = PipelineKey {
                        variant: key.variant + variant::INSTANCED,
                        ..key
                    };
                    bound.pipeline(pass, device, &mut self.instanced, key);
                    pass.set_bind_group(1, &bindings.objects, &[]);
                    pass.set_vertex_buffer(1, order.slice(..));
                    bound.draw(pass, mesh, positions);
                }
                _ => {
                    bound.pipeline(pass, device, &mut self.pipelines, key);
                    for position in positions {
                        let offset = bindings.object_offset(draw.order[position as usize]);
                        pass.set_bind_group(1, &bindings.object, &[offset]);
                        bound.draw(pass, mesh, 0..1);
                    }
                }
            }
        }
    }
}
