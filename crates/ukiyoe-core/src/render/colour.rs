//! The colour pass (`shaders/colour.wgsl`): each visible object's colour block with its own
//! fill (flat, pattern, Bokashi 1 or 2) and screen-space noise, depth-tested, over the paper.

use crate::error::Result;
use crate::style::{Fill, PatternSource, Shading};

use super::bindings::Layouts;
use super::context::RenderContext;
use super::meshes::POSITION_LAYOUT;
use super::pipelines::{
    build_pipeline, output_constants, target, triangles, FormatPipelines, PipelineKey,
    PipelineParts, SceneDraw,
};
use super::reference::depth_stencil;

/// Pipeline variants, one per fill (Bokashi 2 twice, per vertex and per fragment).
mod variant {
    pub const FLAT: u32 = 0;
    pub const PATTERN: u32 = 1;
    pub const BOKASHI1: u32 = 2;
    pub const BOKASHI2_GOURAUD: u32 = 3;
    pub const BOKASHI2_PHONG: u32 = 4;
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
    pipelines: FormatPipelines,
}

fn build(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    key: PipelineKey,
) -> wgpu::RenderPipeline {
    // `FILL` in colour.wgsl numbers the fills as the variants do, Bokashi 2 being 3 for both.
    let fill = key.variant.min(variant::BOKASHI2_GOURAUD);
    let phong = key.variant == variant::BOKASHI2_PHONG;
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
            vertex_entry: "vs_colour",
            buffers: &[Some(POSITION_LAYOUT)],
            primitive: triangles(key.cull),
            // LessEqual: the front surface must pass against the reference depth it may start
            // from, which equals its own depth when the bias is 0.
            depth_stencil: Some(depth_stencil(
                Default::default(),
                true,
                wgpu::CompareFunction::LessEqual,
            )),
            fragment: Some(("fs_colour", &target(key.format, None))),
            constants: &constants,
        },
    )
}

impl ColourPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let groups = [&layouts.frame, &layouts.object, &layouts.texture];
        Ok(Self {
            pipelines: FormatPipelines::new(context, layouts, "colour", &groups, build)?,
        })
    }

    /// Draws the objects of `order` with their uniform slots, fills and patterns (user images
    /// must have been prepared in `bindings`).
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        pass: &mut wgpu::RenderPass<'_>,
        format: wgpu::TextureFormat,
        draw: &SceneDraw<'_>,
    ) {
        let bindings = draw.bindings;
        pass.set_bind_group(0, &bindings.frame, &[]);
        for (index, object, mesh) in draw.objects() {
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
                variant: variant_of(&object.colour.fill),
            };
            pass.set_pipeline(&self.pipelines.get(device, key));
            pass.set_bind_group(1, &bindings.object, &[bindings.object_offset(index)]);
            pass.set_bind_group(2, pattern, &[]);
            mesh.draw(pass, 0..1);
        }
    }
}
