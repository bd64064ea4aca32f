//! Render pipelines of one pass, built on first use and kept, for each target format (the
//! offscreen RGBA8 image, or the viewer's surface format), each face culling a mesh allows and
//! each variant of the pass (a fill or a brush, as WGSL `override` constants, so every object
//! runs only its own style's code; CPU drivers pay for every instruction).
//!
//! Also the descriptor boilerplate the passes share: the pipeline descriptor, render passes and
//! their target textures; each pass's file fills in only what makes it different.

use std::collections::HashMap;
use std::ops::Range;

use crate::error::Result;
use crate::scene::{Object, Scene};

use super::bindings::{Bindings, Layouts};
use super::context::RenderContext;
use super::meshes::{GpuMesh, MeshCache};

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
    /// Set in `variant` for the pipelines that draw runs of objects ([`RunPipelines`]).
    pub const INSTANCED: u32 = 1 << 31;

    /// Whether this is the key of a pipeline that draws runs of objects.
    pub fn instanced(self) -> bool {
        self.variant & Self::INSTANCED != 0
    }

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
    /// The pipelines of `pass` (its shader's stem), laid out with bind `groups` in order.
    pub fn new(
        context: &RenderContext,
        layouts: &Layouts,
        pass: &'static str,
        groups: &[&wgpu::BindGroupLayout],
        build: BuildPipeline,
    ) -> Result<Self> {
        Ok(Self {
            module: context.shader(pass)?,
            layout: layouts.pipeline_layout(context.device(), pass, groups),
            build,
            pipelines: HashMap::new(),
        })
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

/// What sets one pass's pipeline apart; [`build_pipeline`] fills in the rest (no multisampling,
/// no multiview, no cache, the same constants for both stages).
pub(crate) struct PipelineParts<'a> {
    pub label: &'a str,
    pub layout: &'a wgpu::PipelineLayout,
    pub module: &'a wgpu::ShaderModule,
    pub vertex_entry: &'a str,
    pub buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    pub primitive: wgpu::PrimitiveState,
    pub depth_stencil: Option<wgpu::DepthStencilState>,
    /// The fragment entry point and its colour targets; `None` for depth-only pipelines.
    pub fragment: Option<(&'a str, &'a [Option<wgpu::ColorTargetState>])>,
    /// Values of the shader's `override` constants.
    pub constants: &'a [(&'a str, f64)],
}

pub(crate) fn build_pipeline(
    device: &wgpu::Device,
    parts: PipelineParts<'_>,
) -> wgpu::RenderPipeline {
    let options = wgpu::PipelineCompilationOptions {
        constants: parts.constants,
        ..Default::default()
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(parts.label),
        layout: Some(parts.layout),
        vertex: wgpu::VertexState {
            module: parts.module,
            entry_point: Some(parts.vertex_entry),
            compilation_options: options.clone(),
            buffers: parts.buffers,
        },
        primitive: parts.primitive,
        depth_stencil: parts.depth_stencil,
        multisample: Default::default(),
        fragment: parts.fragment.map(|(entry, targets)| wgpu::FragmentState {
            module: parts.module,
            entry_point: Some(entry),
            compilation_options: options,
            targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A render pass with colour attachments (`view`, loaded by `load`, stored), in location order,
/// and an optional depth attachment (`view`, loaded and stored as given).
pub(crate) fn begin_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    colour: &[(&wgpu::TextureView, wgpu::LoadOp<wgpu::Color>)],
    depth: Option<(&wgpu::TextureView, wgpu::LoadOp<f32>, wgpu::StoreOp)>,
) -> wgpu::RenderPass<'e> {
    let colour_attachments: Vec<_> = colour
        .iter()
        .map(|&(view, load)| {
            Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load,
                    store: wgpu::StoreOp::Store,
                },
            })
        })
        .collect();
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &colour_attachments,
        depth_stencil_attachment: depth.map(|(view, load, store)| {
            wgpu::RenderPassDepthStencilAttachment {
                view,
                depth_ops: Some(wgpu::Operations { load, store }),
                stencil_ops: None,
            }
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// A single-sampled 2D texture without mips, to render into or copy.
pub(crate) fn target_texture(
    device: &wgpu::Device,
    label: &str,
    (width, height): (u32, u32),
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

/// What a pass draws a scene with: its visible objects in draw order, their GPU meshes and
/// the frame's bindings.
pub(crate) struct SceneDraw<'a> {
    pub scene: &'a Scene,
    pub order: &'a [usize],
    pub meshes: &'a MeshCache,
    pub bindings: &'a Bindings,
}

impl<'a> SceneDraw<'a> {
    /// Each object to draw, in order, with its index and GPU mesh (objects whose mesh is not
    /// uploaded are skipped).
    pub fn objects(&self) -> impl Iterator<Item = (usize, &'a Object, &'a GpuMesh)> + use<'a> {
        let (scene, meshes) = (self.scene, self.meshes);
        self.order.iter().filter_map(move |&index| {
            let object = scene.objects.get(index)?;
            Some((index, object, meshes.get(&object.mesh)?))
        })
    }

    /// The objects in order, in runs of consecutive indices that share a GPU mesh and the key
    /// `key` gives (what else the pass binds per object): each run is one instanced draw.
    pub fn runs<K: PartialEq>(
        &self,
        key: impl Fn(&'a Object, &'a GpuMesh) -> K,
    ) -> Vec<(K, &'a GpuMesh, Range<u32>)> {
        runs_of(
            self.objects()
                .map(|(index, object, mesh)| (index as u32, key(object, mesh), mesh)),
        )
    }

    /// The objects in draw order, in runs of neighbours in that order that share a GPU mesh
    /// and the key `key` gives: each run as its positions in [`SceneDraw::order`].
    pub fn runs_in_order<K: PartialEq>(
        &self,
        key: impl Fn(&'a Object, &'a GpuMesh) -> K,
    ) -> Vec<(K, &'a GpuMesh, Range<u32>)> {
        let (scene, meshes) = (self.scene, self.meshes);
        runs_of(
            self.order
                .iter()
                .enumerate()
                .filter_map(|(position, &index)| {
                    let object = scene.objects.get(index)?;
                    let mesh = meshes.get(&object.mesh)?;
                    Some((position as u32, key(object, mesh), mesh))
                }),
        )
    }
}

/// Numbered items in runs of consecutive numbers that share a GPU mesh and key.
fn runs_of<'a, K: PartialEq>(
    items: impl Iterator<Item = (u32, K, &'a GpuMesh)>,
) -> Vec<(K, &'a GpuMesh, Range<u32>)> {
    let mut runs: Vec<(K, &'a GpuMesh, Range<u32>)> = Vec::new();
    for (n, k, mesh) in items {
        match runs.last_mut() {
            Some((last, m, range)) if range.end == n && std::ptr::eq(*m, mesh) && *last == k => {
                range.end += 1;
            }
            _ => runs.push((k, mesh, n..n + 1)),
        }
    }
    runs
}

/// The draw order as a per-instance attribute at location 1: an instanced draw over positions
/// `a..b` of [`Bindings::draw_order`] draws the objects at those positions, in that order.
pub(crate) const DRAW_ORDER_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: size_of::<u32>() as u64,
    step_mode: wgpu::VertexStepMode::Instance,
    attributes: &wgpu::vertex_attr_array![1 => Uint32],
};

/// A pass's pipelines for objects drawn alone, reading their uniform slot (cheaper per
/// fragment on CPU drivers), and for runs of objects alike, one instanced draw a run reading
/// the storage array: a draw can cost more than a small object's fragments, and wgpu records
/// and checks every call.
#[derive(Debug)]
pub(crate) struct RunPipelines {
    pub single: FormatPipelines,
    pub instanced: FormatPipelines,
}

impl RunPipelines {
    /// The pipelines of `pass`, both built by `build` (keys with [`PipelineKey::INSTANCED`]
    /// for `instanced`): `single` laid out with bind groups `frame, object, rest`,
    /// `instanced` with `frame, objects, rest`.
    pub fn new(
        context: &RenderContext,
        layouts: &Layouts,
        pass: &'static str,
        rest: &[&wgpu::BindGroupLayout],
        build: BuildPipeline,
    ) -> Result<Self> {
        let groups = |object| {
            let mut groups = vec![&layouts.frame, object];
            groups.extend_from_slice(rest);
            groups
        };
        Ok(Self {
            single: FormatPipelines::new(context, layouts, pass, &groups(&layouts.object), build)?,
            instanced: FormatPipelines::new(
                context,
                layouts,
                pass,
                &groups(&layouts.objects),
                build,
            )?,
        })
    }
}

/// What a pass drawing one object at a time has bound, so that each draw sets only what
/// differs from the draw before: wgpu records and checks every call (about a microsecond each
/// on a CPU), and thousands of objects can share one mesh, pipeline and texture.
#[derive(Default)]
pub(crate) struct BoundState<'a> {
    pipeline: Option<PipelineKey>,
    texture: Option<&'a wgpu::BindGroup>,
    mesh: Option<&'a GpuMesh>,
}

impl<'a> BoundState<'a> {
    /// Sets the pipeline of `key`, unless it is set already.
    fn pipeline(
        &mut self,
        pass: &mut wgpu::RenderPass<'_>,
        device: &wgpu::Device,
        pipelines: &mut RunPipelines,
        key: PipelineKey,
    ) {
        if self.pipeline != Some(key) {
            let set = match key.instanced() {
                true => &mut pipelines.instanced,
                false => &mut pipelines.single,
            };
            pass.set_pipeline(&set.get(device, key));
            self.pipeline = Some(key);
        }
    }

    /// Draws a run of [`SceneDraw::runs_in_order`] (its pipeline key, mesh and positions in
    /// the draw order): one object with its uniform slot, more as one instanced draw.
    pub fn draw_run(
        &mut self,
        pass: &mut wgpu::RenderPass<'_>,
        device: &wgpu::Device,
        pipelines: &mut RunPipelines,
        draw: &SceneDraw<'a>,
        (key, mesh, positions): (PipelineKey, &'a GpuMesh, Range<u32>),
    ) {
        let bindings = draw.bindings;
        match &bindings.draw_order {
            Some(order) if positions.len() > 1 => {
                let key = PipelineKey {
                    variant: key.variant | PipelineKey::INSTANCED,
                    ..key
                };
                self.pipeline(pass, device, pipelines, key);
                pass.set_bind_group(1, &bindings.objects, &[]);
                pass.set_vertex_buffer(1, order.slice(..));
                self.draw(pass, mesh, positions);
            }
            _ => {
                self.pipeline(pass, device, pipelines, key);
                for position in positions {
                    let offset = bindings.object_offset(draw.order[position as usize]);
                    pass.set_bind_group(1, &bindings.object, &[offset]);
                    self.draw(pass, mesh, 0..1);
                }
            }
        }
    }

    /// Binds `group` at `index`, unless it is bound there already (one group index a pass).
    pub fn texture(
        &mut self,
        pass: &mut wgpu::RenderPass<'_>,
        index: u32,
        group: &'a wgpu::BindGroup,
    ) {
        if self.texture != Some(group) {
            pass.set_bind_group(index, group, &[]);
            self.texture = Some(group);
        }
    }

    /// Draws `mesh` for `instances`, binding its buffers unless they are bound already.
    fn draw(&mut self, pass: &mut wgpu::RenderPass<'_>, mesh: &'a GpuMesh, instances: Range<u32>) {
        if !self.mesh.is_some_and(|m| std::ptr::eq(m, mesh)) {
            mesh.bind(pass);
            self.mesh = Some(mesh);
        }
        mesh.draw_bound(pass, instances);
    }
}
