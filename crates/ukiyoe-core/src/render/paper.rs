//! The paper pass (`shaders/paper.wgsl`): the washi sheet, or the plain background, under
//! everything: drawn once into the cached sheet, or straight into targets that cannot take a
//! copy of it.

use crate::error::Result;

use super::bindings::Layouts;
use super::context::RenderContext;
use super::pipelines::{
    build_pipeline, output_constants, target, FormatPipelines, PipelineKey, PipelineParts,
};
use super::reference::{biased_depth_target, depth_stencil};

/// Variants: drawn alone, or inside the colour pass's render pass (with its depth attachment,
/// which it neither tests nor writes, and maybe the reference pass's biased depth, which it
/// leaves as cleared).
pub(crate) const ALONE: u32 = 0;
pub(crate) const WITH_DEPTH: u32 = 1;
pub(crate) const WITH_BIASED_DEPTH: u32 = 2;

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
    let [colour] = target(key.format, None);
    let targets = [colour, biased_depth_target(wgpu::ColorWrites::empty())];
    let targets = match key.variant {
        WITH_BIASED_DEPTH => &targets[..],
        _ => &targets[..1],
    };
    build_pipeline(
        device,
        PipelineParts {
            label: "paper",
            layout,
            module,
            vertex_entry: "vs_paper",
            buffers: &[],
            primitive: Default::default(),
            depth_stencil: (key.variant != ALONE)
                .then(|| depth_stencil(false, wgpu::CompareFunction::Always)),
            fragment: Some(("fs_paper", targets)),
            constants: &output_constants(key.format),
        },
    )
}

impl PaperPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        Ok(Self {
            pipelines: FormatPipelines::new(context, layouts, "paper", &[&layouts.frame], build)?,
        })
    }

    /// Draws the sheet over the whole target; `variant` is one of the constants above.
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
