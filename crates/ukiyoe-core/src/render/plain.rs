//! The plain pass (`shaders/plain.wgsl`): the baseline renderer the benchmark compares against,
//! every object Lambert-shaded into the same targets as the print, drawn as the colour pass
//! draws (nearest first, runs of objects sharing a mesh one instanced draw).

use crate::error::Result;

use super::bindings::Layouts;
use super::context::RenderContext;
use super::meshes::POSITION_LAYOUT;
use super::pipelines::{
    build_pipeline, output_constants, target, triangles, BoundState, PipelineKey, PipelineParts,
    RunPipelines, SceneDraw, DRAW_ORDER_LAYOUT,
};
use super::reference::depth_stencil;

#[derive(Debug)]
pub(crate) struct PlainPass {
    pipelines: RunPipelines,
}

fn build(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    key: PipelineKey,
) -> wgpu::RenderPipeline {
    let instanced = key.instanced();
    let (vertex_entry, fragment_entry) = match instanced {
        true => ("vs_plain_instanced", "fs_plain_instanced"),
        false => ("vs_plain", "fs_plain"),
    };
    build_pipeline(
        device,
        PipelineParts {
            label: "plain",
            layout,
            module,
            vertex_entry,
            buffers: match instanced {
                true => &[Some(POSITION_LAYOUT), Some(DRAW_ORDER_LAYOUT)],
                false => &[Some(POSITION_LAYOUT)],
            },
            primitive: triangles(key.cull),
            depth_stencil: Some(depth_stencil(true, wgpu::CompareFunction::Less)),
            fragment: Some((fragment_entry, &target(key.format, None))),
            constants: &output_constants(key.format),
        },
    )
}

impl PlainPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        Ok(Self {
            pipelines: RunPipelines::new(context, layouts, "plain", &[], build)?,
        })
    }

    /// Draws the objects of `order`.
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        pass: &mut wgpu::RenderPass<'_>,
        format: wgpu::TextureFormat,
        draw: &SceneDraw<'_>,
    ) {
        let bindings = draw.bindings;
        pass.set_bind_group(0, &bindings.frame, &[]);
        let runs = draw.runs_in_order(|_, mesh| PipelineKey {
            cull: mesh.cull,
            ..PipelineKey::plain(format)
        });
        let mut bound = BoundState::default();
        for run in runs {
            bound.draw_run(pass, device, &mut self.pipelines, draw, run);
        }
    }
}
