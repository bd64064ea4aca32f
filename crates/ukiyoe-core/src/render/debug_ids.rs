//! The reference-ids debug view (`shaders/debug_ids.wgsl`): the id image, one colour per edge.

use crate::error::Result;

use super::bindings::Layouts;
use super::context::RenderContext;
use super::pipelines::{
    build_pipeline, output_constants, target, FormatPipelines, PipelineKey, PipelineParts,
};

#[derive(Debug)]
pub(crate) struct DebugIdsPass {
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
            label: "debug ids",
            layout,
            module,
            vertex_entry: "vs_ids",
            buffers: &[],
            primitive: Default::default(),
            depth_stencil: None,
            fragment: Some(("fs_ids", &target(key.format, None))),
            constants: &output_constants(key.format),
        },
    )
}

impl DebugIdsPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        // Group 1 is unused; group 2 holds the id texture.
        let groups = [&layouts.frame, &layouts.objects, &layouts.id_texture];
        Ok(Self {
            pipelines: FormatPipelines::new(context, layouts, "debug_ids", &groups, build)?,
        })
    }

    /// The group-2 bind group of an id texture.
    pub fn bind_ids(
        device: &wgpu::Device,
        layouts: &Layouts,
        ids: &wgpu::TextureView,
    ) -> wgpu::BindGroup {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("debug ids"),
            layout: &layouts.id_texture,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(ids),
            }],
        })
    }

    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        pass: &mut wgpu::RenderPass<'_>,
        format: wgpu::TextureFormat,
        frame: &wgpu::BindGroup,
        objects: &wgpu::BindGroup,
        ids: &wgpu::BindGroup,
    ) {
        pass.set_pipeline(&self.pipelines.get(device, PipelineKey::plain(format)));
        pass.set_bind_group(0, frame, &[]);
        pass.set_bind_group(1, objects, &[]);
        pass.set_bind_group(2, ids, &[]);
        pass.draw(0..3, 0..1);
    }
}
