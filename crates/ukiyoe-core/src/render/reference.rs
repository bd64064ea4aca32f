//! The reference pass (`shaders/reference.wgsl`): depth of every visible mesh, pushed away by the
//! depth bias, then every important edge as a line carrying its global id into an R32Uint image.

use crate::frame::RenderOptions;
use crate::lines::ObjectEdges;
use crate::scene::Scene;

use super::bindings::{Bindings, Layouts};
use super::context::RenderContext;
use super::gpu_data::EdgeVertex;
use super::meshes::{MeshCache, POSITION_LAYOUT};
use super::pipelines::{
    begin_pass, build_pipeline, target, target_texture, triangles, Cull, PipelineParts, SceneDraw,
};
use super::readback::Readback;
use crate::error::Result;

pub(crate) const ID_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Uint;
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Every culling a mesh can ask for; one depth pipeline each.
const CULLS: [Cull; 3] = [None, Some(wgpu::Face::Back), Some(wgpu::Face::Front)];

/// Two vertices an edge in a line list rather than one instance an edge: CPU drivers run
/// their vertex pipeline once per instance (1.6 ms a frame for the trumpet's edges).
const EDGE_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: size_of::<EdgeVertex>() as u64,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Uint32, 2 => Uint32],
};

/// The id and depth targets at the reference size.
#[derive(Debug)]
struct Targets {
    ids: wgpu::Texture,
    ids_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
}

#[derive(Debug)]
pub(crate) struct ReferencePass {
    /// One per entry of [`CULLS`].
    depth_pipelines: Vec<wgpu::RenderPipeline>,
    edge_pipeline: wgpu::RenderPipeline,
    targets: Option<Targets>,
    edges: Option<wgpu::Buffer>,
    /// Edge vertices of the current frame, all objects' in one draw.
    records: Vec<EdgeVertex>,
    readback: Readback,
}

/// Whether the colour pass can start from the reference pass's depth: at the output's size
/// the two passes project identically, and the reference depth, pushed away by a non-negative
/// bias, is never nearer than the true front surface. Testing against it (`LessEqual`, with
/// writes) rejects hidden fragments before they are shaded and leaves the image as it was.
pub(crate) fn depth_is_reusable(options: &RenderOptions) -> bool {
    options.reference_size() == (options.width, options.height) && options.depth_bias >= 0
}

pub(crate) fn depth_stencil(
    bias: wgpu::DepthBiasState,
    write: bool,
    compare: wgpu::CompareFunction,
) -> wgpu::DepthStencilState {
    wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(write),
        depth_compare: Some(compare),
        stencil: Default::default(),
        bias,
    }
}

impl ReferencePass {
    /// Builds the pipelines; the depth bias is part of the depth pipeline, so it is rebuilt by
    /// [`ReferencePass::new`] when the options change it.
    pub fn new(
        context: &RenderContext,
        layouts: &Layouts,
        options: &RenderOptions,
    ) -> Result<Self> {
        let device = context.device();
        let module = context.shader("reference")?;
        let layout =
            layouts.pipeline_layout(device, "reference", &[&layouts.frame, &layouts.objects]);
        let depth_pipeline = |cull: Cull| {
            build_pipeline(
                device,
                PipelineParts {
                    label: "reference depth",
                    layout: &layout,
                    module: &module,
                    vertex_entry: "vs_depth",
                    buffers: &[Some(POSITION_LAYOUT)],
                    primitive: triangles(cull),
                    depth_stencil: Some(depth_stencil(
                        wgpu::DepthBiasState {
                            constant: options.depth_bias,
                            slope_scale: options.depth_bias_slope,
                            clamp: 0.0,
                        },
                        true,
                        wgpu::CompareFunction::Less,
                    )),
                    fragment: None,
                    constants: &[],
                },
            )
        };
        let edge_pipeline = build_pipeline(
            device,
            PipelineParts {
                label: "reference edges",
                layout: &layout,
                module: &module,
                vertex_entry: "vs_edge",
                buffers: &[Some(EDGE_LAYOUT)],
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::LineList,
                    ..Default::default()
                },
                depth_stencil: Some(depth_stencil(
                    Default::default(),
                    false,
                    wgpu::CompareFunction::LessEqual,
                )),
                fragment: Some(("fs_edge", &target(ID_FORMAT, None))),
                constants: &[],
            },
        );
        Ok(Self {
            depth_pipelines: CULLS.iter().map(|&c| depth_pipeline(c)).collect(),
            edge_pipeline,
            targets: None,
            edges: None,
            records: Vec::new(),
            readback: Readback::default(),
        })
    }

    fn ensure_targets(&mut self, device: &wgpu::Device, (width, height): (u32, u32)) {
        let stale = self
            .targets
            .as_ref()
            .is_none_or(|t| (t.ids.width(), t.ids.height()) != (width, height));
        if stale {
            let texture = |label, format, usage| {
                target_texture(device, label, (width, height), format, usage)
            };
            let ids = texture(
                "reference ids",
                ID_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::TEXTURE_BINDING,
            );
            let depth = texture(
                "reference depth",
                DEPTH_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            );
            self.targets = Some(Targets {
                ids_view: ids.create_view(&Default::default()),
                depth_view: depth.create_view(&Default::default()),
                ids,
            });
        }
    }

    /// The id texture of the last frame, for the debug view.
    pub fn ids_view(&self) -> Option<&wgpu::TextureView> {
        self.targets.as_ref().map(|t| &t.ids_view)
    }

    /// The biased depth of the last frame, kept when [`ReferencePass::encode`] was asked to.
    pub fn depth_view(&self) -> Option<&wgpu::TextureView> {
        self.targets.as_ref().map(|t| &t.depth_view)
    }

    /// Fills the per-frame edge vertices: two per important edge of each object in `edges`,
    /// in object space, with id = id_offset + local edge + 1.
    pub fn prepare(&mut self, context: &RenderContext, scene: &Scene, edges: &[ObjectEdges]) {
        self.records.clear();
        for e in edges {
            let Some(object) = scene.objects.get(e.object as usize) else {
                continue;
            };
            if !object.visible {
                continue;
            }
            let positions = object.mesh.positions();
            for (id, edge) in e.with_ids(&object.mesh) {
                self.records.extend(edge.v.map(|v| EdgeVertex {
                    position: positions[v as usize].to_array(),
                    id,
                    object: e.object,
                }));
            }
        }
        context.upload(
            &mut self.edges,
            "important edges",
            wgpu::BufferUsages::VERTEX,
            bytemuck::cast_slice(&self.records),
        );
    }

    /// Records the depth and edge passes at the options' reference size and the copy of the
    /// ids for readback, keeping the depth when the colour pass can start from it.
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        scene: &Scene,
        meshes: &MeshCache,
        bindings: &Bindings,
        options: &RenderOptions,
    ) {
        let keep_depth = depth_is_reusable(options);
        self.ensure_targets(device, options.reference_size());
        let Some(targets) = &self.targets else { return };
        {
            let mut pass = begin_pass(
                encoder,
                "reference depth",
                None,
                Some((
                    &targets.depth_view,
                    wgpu::LoadOp::Clear(1.0),
                    wgpu::StoreOp::Store,
                )),
            );
            pass.set_bind_group(0, &bindings.frame, &[]);
            pass.set_bind_group(1, &bindings.objects, &[]);
            let order: Vec<usize> = (0..scene.objects.len())
                .filter(|&i| scene.objects[i].visible)
                .collect();
            let draw = SceneDraw {
                scene,
                order: &order,
                meshes,
                bindings,
            };
            for (cull, mesh, objects) in draw.runs(|_, mesh| mesh.cull) {
                let cull = CULLS.iter().position(|&c| c == cull).unwrap_or(0);
                pass.set_pipeline(&self.depth_pipelines[cull]);
                mesh.draw(&mut pass, objects);
            }
        }
        {
            let store_depth = if keep_depth {
                wgpu::StoreOp::Store
            } else {
                wgpu::StoreOp::Discard
            };
            let mut pass = begin_pass(
                encoder,
                "reference edges",
                Some((
                    &targets.ids_view,
                    wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                )),
                Some((&targets.depth_view, wgpu::LoadOp::Load, store_depth)),
            );
            if let Some(edges) = &self.edges {
                pass.set_pipeline(&self.edge_pipeline);
                pass.set_bind_group(0, &bindings.frame, &[]);
                pass.set_bind_group(1, &bindings.objects, &[]);
                pass.set_vertex_buffer(0, edges.slice(..));
                pass.draw(0..self.records.len() as u32, 0..1);
            }
        }
        self.readback.copy(device, encoder, &targets.ids, 4);
    }

    /// Reads the ids copied by the last [`ReferencePass::encode`], after its submission.
    pub fn read_ids(&mut self, context: &RenderContext) -> Result<Vec<u32>> {
        self.readback.read_u32s(context)
    }
}
