//! The reference-ids debug view (`shaders/debug_ids.wgsl`): the id image, one colour per edge.

use crate::error::Result;

use super::bindings::Layouts;
use super::context::RenderContext;
use super::pipelines::{output_constants, target, FormatPipelines, PipelineKey};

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
    let constants = output_constants(key.format);
    let options = wgpu::PipelineCompilationOptions {
        constants: &constants,
        ..Default::default()
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("debug ids"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_ids"),
            compilation_options: options.clone(),
            buffers: &[],
        },
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_ids"),
            compilation_options: options,
            targets: &target(key.format, None),
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl DebugIdsPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let device = context.device();
        let module = context.shader("debug_ids")?;
        // Group 1 is unused; group 2 holds the id texture.
        let layout = layouts.pipeline_layout(
            device,
            "debug ids",
            &[&layouts.frame, &layouts.object, &layouts.id_texture],
        );
        Ok(Self {
            pipelines: FormatPipelines::new(module, layout, build),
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
        object: (&wgpu::BindGroup, u32),
        ids: &wgpu::BindGroup,
    ) {
        pass.set_pipeline(&self.pipelines.get(device, PipelineKey::plain(format)));
        pass.set_bind_group(0, frame, &[]);
        pass.set_bind_group(1, object.0, &[object.1]);
        pass.set_bind_group(2, ids, &[]);
        pass.draw(0..3, 0..1);
    }
}
