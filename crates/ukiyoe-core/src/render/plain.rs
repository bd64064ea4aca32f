//! The plain pass (`shaders/plain.wgsl`): the baseline renderer the benchmark compares against,
//! one Lambert-shaded draw per object into the same targets as the print.

use crate::error::Result;

use super::bindings::Layouts;
use super::context::RenderContext;
use super::meshes::POSITION_LAYOUT;
use super::pipelines::{
    build_pipeline, output_constants, target, triangles, BoundState, FormatPipelines, PipelineKey,
    PipelineParts, SceneDraw,
};
use super::reference::depth_stencil;

#[derive(Debug)]
pub(crate) struct PlainPass {
    pipelines: FormatPipelines,
}

fn build(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    key: PipelineKey,
) -> wgpu::RenderPipeline {
    build_pipeline(
        device,
        PipelineParts {
            label: "plain",
            layout,
            module,
            vertex_entry: "vs_plain",
            buffers: &[Some(POSITION_LAYOUT)],
            primitive: triangles(key.cull),
            depth_stencil: Some(depth_stencil(true, wgpu::CompareFunction::Less)),
            fragment: Some(("fs_plain", &target(key.format, None))),
            constants: &output_constants(key.format),
        },
    )
}

impl PlainPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let groups = [&layouts.frame, &layouts.object];
        Ok(Self {
            pipelines: FormatPipelines::new(context, layouts, "plain", &groups, build)?,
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
        let mut bound = BoundState::default();
        for (index, _, mesh) in draw.objects() {
            let key = PipelineKey {
                cull: mesh.cull,
                ..PipelineKey::plain(format)
            };
            bound.pipeline(pass, device, &mut self.pipelines, key);
            pass.set_bind_group(1, &bindings.object, &[bindings.object_offset(index)]);
            bound.draw(pass, mesh, 0..1);
        }
    }
}
