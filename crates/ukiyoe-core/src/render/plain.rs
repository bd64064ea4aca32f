//! The plain pass (`shaders/plain.wgsl`): the baseline renderer the benchmark compares against,
//! one Lambert-shaded draw per object into the same targets as the print.

use crate::error::Result;
use crate::scene::Scene;

use super::bindings::{Bindings, Layouts};
use super::context::RenderContext;
use super::meshes::{MeshCache, POSITION_LAYOUT};
use super::pipelines::{output_constants, target, triangles, FormatPipelines, PipelineKey};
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
    let constants = output_constants(key.format);
    let options = wgpu::PipelineCompilationOptions {
        constants: &constants,
        ..Default::default()
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("plain"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_plain"),
            compilation_options: options.clone(),
            buffers: &[Some(POSITION_LAYOUT)],
        },
        primitive: triangles(key.cull),
        depth_stencil: Some(depth_stencil(
            Default::default(),
            true,
            wgpu::CompareFunction::Less,
        )),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_plain"),
            compilation_options: options,
            targets: &target(key.format, None),
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl PlainPass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let device = context.device();
        let module = context.shader("plain")?;
        let layout = layouts.pipeline_layout(device, "plain", &[&layouts.frame, &layouts.object]);
        Ok(Self {
            pipelines: FormatPipelines::new(module, layout, build),
        })
    }

    /// Draws the objects of `order`.
    #[allow(clippy::too_many_arguments)]
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        pass: &mut wgpu::RenderPass<'_>,
        format: wgpu::TextureFormat,
        scene: &Scene,
        order: &[usize],
        meshes: &MeshCache,
        bindings: &Bindings,
    ) {
        pass.set_bind_group(0, &bindings.frame, &[]);
        for &index in order {
            let Some(mesh) = meshes.get(&scene.objects[index].mesh) else {
                continue;
            };
            let key = PipelineKey {
                cull: mesh.cull,
                ..PipelineKey::plain(format)
            };
            pass.set_pipeline(&self.pipelines.get(device, key));
            pass.set_bind_group(1, &bindings.object, &[bindings.object_offset(index)]);
            pass.set_vertex_buffer(0, mesh.positions.slice(..));
            pass.set_index_buffer(mesh.triangles.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..mesh.index_count, 0, 0..1);
        }
    }
}
