//! The paper pass (`shaders/paper.wgsl`): the washi sheet, or the plain background, under
//! everything: drawn once into the cached sheet, or straight into targets that cannot take a
//! copy of it.

use crate::error::Result;

use super::bindings::Layouts;
use super::context::RenderContext;
use super::pipelines::{output_constants, target, FormatPipelines, PipelineKey};
use super::reference::depth_stencil;

/// Variants: drawn alone, or inside the colour pass's render pass (with its depth attachment,
/// which it neither tests nor writes).
pub(crate) const ALONE: u32 = 0;
pub(crate) const WITH_DEPTH: u32 = 1;

#[derive(Debug)]
pub(crate) struct PaperPass {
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
        label: Some("paper"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_paper"),
            compilation_options: options.clone(),
            buffers: &[],
        },
        primitive: Default::default(),
        depth_stencil: (key.variant == WITH_DEPTH)
            .then(|| depth_stencil(Default::default(), false, wgpu::CompareFunction::Always)),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_paper"),
            compilation_options: options,
            targets: &target(key.format, None),
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl PaperPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let device = context.device();
        let module = context.shader("paper")?;
        let layout = layouts.pipeline_layout(device, "paper", &[&layouts.frame]);
        Ok(Self {
            pipelines: FormatPipelines::new(module, layout, build),
        })
    }

    /// Draws the sheet over the whole target; `variant` is [`ALONE`] or [`WITH_DEPTH`].
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        pass: &mut wgpu::RenderPass<'_>,
        format: wgpu::TextureFormat,
        variant: u32,
        frame: &wgpu::BindGroup,
    ) {
        let key = PipelineKey {
            variant,
            ..PipelineKey::plain(format)
        };
        pass.set_pipeline(&self.pipelines.get(device, key));
        pass.set_bind_group(0, frame, &[]);
        pass.draw(0..3, 0..1);
    }
}
