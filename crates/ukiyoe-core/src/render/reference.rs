//! The reference pass (`shaders/reference.wgsl`): the depth of every visible mesh pushed away
//! by the depth bias into a colour target (drawn here, or by the colour pass beside its own
//! depth), then every important edge as a line carrying its global id into an R32Uint image
//! where it is not behind that depth.

use crate::frame::RenderOptions;
use crate::lines::ObjectEdges;
use crate::scene::Scene;

use super::bindings::Layouts;
use super::context::RenderContext;
use super::gpu_data::EdgeVertex;
use super::meshes::POSITION_LAYOUT;
use super::pipelines::{
    begin_pass, build_pipeline, target, target_texture, triangles, Cull, PipelineParts, SceneDraw,
};
use super::readback::Readback;
use crate::error::Result;

pub(crate) const ID_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Uint;
pub(crate) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The biased depth the edges are tested against, a colour target: WebGPU has no depth bias
/// for lines, and biasing the faces' own depth would move where objects cut each other.
pub(crate) const BIASED_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Float;
/// The biased depth where no face is: the far plane.
pub(crate) const FAR: wgpu::Color = wgpu::Color {
    r: 1.0,
    g: 0.0,
    b: 0.0,
    a: 0.0,
};

/// Every culling a mesh can ask for; one depth pipeline each.
const CULLS: [Cull; 3] = [None, Some(wgpu::Face::Back), Some(wgpu::Face::Front)];

/// Two vertices an edge in a line list rather than one instance an edge: CPU drivers run
/// their vertex pipeline once per instance (1.6 ms a frame for the trumpet's edges).
const EDGE_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: size_of::<EdgeVertex>() as u64,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Uint32, 2 => Uint32],
};

/// The id, biased depth and (for the pass's own depth drawing) depth targets at the reference
/// size, and the biased depth bound for the edges.
#[derive(Debug)]
struct Targets {
    ids: wgpu::Texture,
    ids_view: wgpu::TextureView,
    biased_depth_view: wgpu::TextureView,
    biased_depth_group: wgpu::BindGroup,
    depth_view: wgpu::TextureView,
}

/// Whether the colour pass draws the reference pass's biased depth beside its own, so the
/// meshes are rasterised once a frame: where the two passes project identically, at the
/// output's size.
pub(crate) fn colour_pass_draws_depth(options: &RenderOptions) -> bool {
    options.reference_size() == (options.width, options.height)
}

/// An exact depth test (no bias: see [`BIASED_DEPTH_FORMAT`]).
pub(crate) fn depth_stencil(
    write: bool,
    compare: wgpu::CompareFunction,
) -> wgpu::DepthStencilState {
    wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(write),
        depth_compare: Some(compare),
        stencil: Default::default(),
        bias: Default::default(),
    }
}

/// The colour target of the biased depth, for a pass that writes it or (with no writes) one
/// that shares the render pass.
pub(crate) fn biased_depth_target(writes: wgpu::ColorWrites) -> Option<wgpu::ColorTargetState> {
    Some(wgpu::ColorTargetState {
        format: BIASED_DEPTH_FORMAT,
        blend: None,
        write_mask: writes,
    })
}

#[derive(Debug)]
pub(crate) struct ReferencePass {
    /// One per entry of [`CULLS`].
    depth_pipelines: Vec<wgpu::RenderPipeline>,
    edge_pipeline: wgpu::RenderPipeline,
    float_texture: wgpu::BindGroupLayout,
    targets: Option<Targets>,
    edges: Option<wgpu::Buffer>,
    /// Edge vertices of the current frame, all objects' in one draw.
    records: Vec<EdgeVertex>,
    readback: Readback,
}

impl ReferencePass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let device = context.device();
        let module = context.shader("reference")?;
        let layout =
            layouts.pipeline_layout(device, "reference", &[&layouts.frame, &layouts.objects]);
        let edge_groups = [&layouts.frame, &layouts.objects, &layouts.float_texture];
        let edge_layout = layouts.pipeline_layout(device, "reference edges", &edge_groups);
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
                    depth_stencil: Some(depth_stencil(true, wgpu::CompareFunction::Less)),
                    fragment: Some(("fs_depth", &[biased_depth_target(wgpu::ColorWrites::ALL)])),
                    constants: &[],
                },
            )
        };
        let edge_pipeline = build_pipeline(
            device,
            PipelineParts {
                label: "reference edges",
                layout: &edge_layout,
                module: &module,
                vertex_entry: "vs_edge",
                buffers: &[Some(EDGE_LAYOUT)],
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::LineList,
                    ..Default::default()
                },
                depth_stencil: None,
                fragment: Some(("fs_edge", &target(ID_FORMAT, None))),
                constants: &[],
            },
        );
        Ok(Self {
            depth_pipelines: CULLS.iter().map(|&c| depth_pipeline(c)).collect(),
            edge_pipeline,
            float_texture: layouts.float_texture.clone(),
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
            let biased_depth = texture(
                "reference biased depth",
                BIASED_DEPTH_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            );
            let biased_depth_view = biased_depth.create_view(&Default::default());
            let biased_depth_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("reference biased depth"),
                layout: &self.float_texture,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&biased_depth_view),
                }],
            });
            self.targets = Some(Targets {
                ids_view: ids.create_view(&Default::default()),
                depth_view: depth.create_view(&Default::default()),
                biased_depth_view,
                biased_depth_group,
                ids,
            });
        }
    }

    /// The id texture of the last frame, for the debug view.
    pub fn ids_view(&self) -> Option<&wgpu::TextureView> {
        self.targets.as_ref().map(|t| &t.ids_view)
    }

    /// The biased depth target at `size`, for the colour pass to draw (made if need be).
    pub fn biased_depth_view(
        &mut self,
        device: &wgpu::Device,
        size: (u32, u32),
    ) -> &wgpu::TextureView {
        self.ensure_targets(device, size);
        let targets = self.targets.as_ref().expect("targets were just made");
        &targets.biased_depth_view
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

    /// Records the depth pass (unless `depth_drawn`: the colour pass drew the biased depth
    /// already), the edge pass at the options' reference size, and the copy of the ids for
    /// readback.
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        draw: &SceneDraw<'_>,
        size: (u32, u32),
        depth_drawn: bool,
    ) {
        self.ensure_targets(device, size);
        let Some(targets) = &self.targets else { return };
        if !depth_drawn {
            let mut pass = begin_pass(
                encoder,
                "reference depth",
                &[(&targets.biased_depth_view, wgpu::LoadOp::Clear(FAR))],
                Some((
                    &targets.depth_view,
                    wgpu::LoadOp::Clear(1.0),
                    wgpu::StoreOp::Discard,
                )),
            );
            pass.set_bind_group(0, &draw.bindings.frame, &[]);
            pass.set_bind_group(1, &draw.bindings.objects, &[]);
            for (cull, mesh, objects) in draw.runs(|_, mesh| mesh.cull) {
                let cull = CULLS.iter().position(|&c| c == cull).unwrap_or(0);
                pass.set_pipeline(&self.depth_pipelines[cull]);
                mesh.draw(&mut pass, objects);
            }
        }
        {
            let mut pass = begin_pass(
                encoder,
                "reference edges",
                &[(
                    &targets.ids_view,
                    wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                )],
                None,
            );
            if let Some(edges) = &self.edges {
                pass.set_pipeline(&self.edge_pipeline);
                pass.set_bind_group(0, &draw.bindings.frame, &[]);
                pass.set_bind_group(1, &draw.bindings.objects, &[]);
                pass.set_bind_group(2, &targets.biased_depth_group, &[]);
                pass.set_vertex_buffer(0, edges.slice(..));
                pass.draw(0..self.records.len() as u32, 0..1);
            }
        }
        self.readback.copy(device, encoder, &targets.ids, 4);
    }

    /// Reads the ids copied by the last [`ReferencePass::encode`], after its submission, into
    /// `ids` in place of what it held.
    pub fn read_ids_into(&mut self, context: &RenderContext, ids: &mut Vec<u32>) -> Result<()> {
        self.readback.read_u32s_into(context, ids)
    }
}
