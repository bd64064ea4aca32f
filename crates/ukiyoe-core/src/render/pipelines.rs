//! Render pipelines of one pass, built on first use and kept, for each target format (the
//! offscreen RGBA8 image, or the viewer's surface format), each face culling a mesh allows and
//! each variant of the pass (a fill or a brush, as WGSL `override` constants, so every object
//! runs only its own style's code; CPU drivers pay for every instruction).

use std::collections::HashMap;

/// Which faces a draw may skip: `Some` only for closed, consistently wound meshes.
pub(crate) type Cull = Option<wgpu::Face>;

/// One pipeline's specialisation: target format, culling and the pass's variant number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) struct PipelineKey {
    pub format: wgpu::TextureFormat,
    pub cull: Cull,
    pub variant: u32,
}

impl PipelineKey {
    /// The variant-less, unculled pipeline for `format`.
    pub fn plain(format: wgpu::TextureFormat) -> Self {
        Self {
            format,
            cull: None,
            variant: 0,
        }
    }
}

/// Builds the pass's pipeline for one key.
pub(crate) type BuildPipeline = fn(
    &wgpu::Device,
    &wgpu::ShaderModule,
    &wgpu::PipelineLayout,
    PipelineKey,
) -> wgpu::RenderPipeline;

#[derive(Debug)]
pub(crate) struct FormatPipelines {
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    build: BuildPipeline,
    pipelines: HashMap<PipelineKey, wgpu::RenderPipeline>,
}

impl FormatPipelines {
    pub fn new(
        module: wgpu::ShaderModule,
        layout: wgpu::PipelineLayout,
        build: BuildPipeline,
    ) -> Self {
        Self {
            module,
            layout,
            build,
            pipelines: HashMap::new(),
        }
    }

    /// The pipeline for `key`, built the first time it is asked for.
    pub fn get(&mut self, device: &wgpu::Device, key: PipelineKey) -> wgpu::RenderPipeline {
        let Self {
            module,
            layout,
            build,
            pipelines,
        } = self;
        pipelines
            .entry(key)
            .or_insert_with(|| build(device, module, layout, key))
            .clone()
    }
}

/// The `override` constant every pass reads from `common.wgsl`: whether the target stores
/// linear values (sRGB formats), so the shader decodes its sRGB colours first.
pub(crate) fn output_constants(format: wgpu::TextureFormat) -> [(&'static str, f64); 1] {
    [("LINEAR_OUTPUT", if format.is_srgb() { 1.0 } else { 0.0 })]
}

/// Triangles with the given culling (counter-clockwise faces are front faces).
pub(crate) fn triangles(cull: Cull) -> wgpu::PrimitiveState {
    wgpu::PrimitiveState {
        cull_mode: cull,
        ..Default::default()
    }
}

/// A colour target of `format` with optional blending.
pub(crate) fn target(
    format: wgpu::TextureFormat,
    blend: Option<wgpu::BlendState>,
) -> [Option<wgpu::ColorTargetState>; 1] {
    [Some(wgpu::ColorTargetState {
        format,
        blend,
        write_mask: wgpu::ColorWrites::ALL,
    })]
}
