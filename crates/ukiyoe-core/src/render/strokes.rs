//! The stroke pass (`shaders/strokes.wgsl`): the analysis's strips as ribbons in output pixels,
//! inked with each object's brush and colour, alpha-blended over the colour pass.

use crate::error::Result;
use crate::scene::Scene;
use crate::strips::{StripVertex, Strips};
use crate::style::Brush;

use super::bindings::{Bindings, Layouts};
use super::context::RenderContext;
use super::pipelines::{output_constants, target, FormatPipelines, PipelineKey};

/// Keep in sync with `strips::StripVertex` and `StrokeIn` in `shaders/strokes.wgsl`; the
/// `polyline` and `object` fields are not read by the shader.
const STRIP_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: size_of::<StripVertex>() as u64,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &wgpu::vertex_attr_array![
        0 => Float32x2, 1 => Float32, 2 => Float32, 3 => Float32, 4 => Float32
    ],
};

/// A range of the sorted index buffer drawn with one object's ink and brush.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct IndexRange {
    object: usize,
    indices: (u32, u32),
}

#[derive(Debug)]
pub(crate) struct StrokePass {
    pipelines: FormatPipelines,
    vertices: Option<wgpu::Buffer>,
    indices: Option<wgpu::Buffer>,
    /// The frame's triangles grouped by object (stable within an object).
    sorted: Vec<u32>,
    ranges: Vec<IndexRange>,
}

/// Pipeline variants, one per kind of brush.
const INK_BRUSH: u32 = 0;
const IMAGE_BRUSH: u32 = 1;

fn build(
    device: &wgpu::Device,
    module: &wgpu::ShaderModule,
    layout: &wgpu::PipelineLayout,
    key: PipelineKey,
) -> wgpu::RenderPipeline {
    let [linear] = output_constants(key.format);
    let ink = if key.variant == INK_BRUSH { 1.0 } else { 0.0 };
    let constants = [linear, ("INK_BRUSH", ink)];
    let options = wgpu::PipelineCompilationOptions {
        constants: &constants,
        ..Default::default()
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("strokes"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some("vs_stroke"),
            compilation_options: options.clone(),
            buffers: &[Some(STRIP_LAYOUT)],
        },
        primitive: Default::default(),
        depth_stencil: None,
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some("fs_stroke"),
            compilation_options: options,
            targets: &target(key.format, Some(wgpu::BlendState::ALPHA_BLENDING)),
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// Grows `buffer` to hold `bytes` and writes them.
fn upload(
    context: &RenderContext,
    buffer: &mut Option<wgpu::Buffer>,
    label: &str,
    usage: wgpu::BufferUsages,
    bytes: &[u8],
) {
    if buffer
        .as_ref()
        .is_none_or(|b| b.size() < bytes.len() as u64)
    {
        *buffer = Some(context.device().create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: (bytes.len() as u64).next_power_of_two().max(1024),
            usage: usage | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        }));
    }
    if let (Some(b), false) = (buffer, bytes.is_empty()) {
        context.queue().write_buffer(b, 0, bytes);
    }
}

impl StrokePass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let device = context.device();
        let module = context.shader("strokes")?;
        let layout = layouts.pipeline_layout(
            device,
            "strokes",
            &[&layouts.frame, &layouts.object, &layouts.texture],
        );
        Ok(Self {
            pipelines: FormatPipelines::new(module, layout, build),
            vertices: None,
            indices: None,
            sorted: Vec::new(),
            ranges: Vec::new(),
        })
    }

    /// Uploads the strips, their triangles grouped by object so each object is one draw.
    /// Triangles whose indices or object are out of range are skipped.
    pub fn prepare(&mut self, context: &RenderContext, scene: &Scene, strips: &Strips) {
        let objects = scene.objects.len();
        let object_of = |t: &[u32]| -> Option<usize> {
            if t.iter().any(|&i| i as usize >= strips.vertices.len()) {
                return None;
            }
            let o = strips.vertices[t[0] as usize].object as usize;
            (o < objects && scene.objects[o].lines.enabled).then_some(o)
        };
        let mut counts = vec![0u32; objects + 1];
        for t in strips.indices.chunks_exact(3) {
            if let Some(o) = object_of(t) {
                counts[o + 1] += 3;
            }
        }
        for o in 0..objects {
            counts[o + 1] += counts[o];
        }
        let mut fill = counts.clone();
        self.sorted.clear();
        self.sorted.resize(counts[objects] as usize, 0);
        for t in strips.indices.chunks_exact(3) {
            if let Some(o) = object_of(t) {
                let at = fill[o] as usize;
                self.sorted[at..at + 3].copy_from_slice(t);
                fill[o] += 3;
            }
        }
        self.ranges = (0..objects)
            .filter(|&o| counts[o + 1] > counts[o])
            .map(|o| IndexRange {
                object: o,
                indices: (counts[o], counts[o + 1]),
            })
            .collect();
        upload(
            context,
            &mut self.vertices,
            "strip vertices",
            wgpu::BufferUsages::VERTEX,
            bytemuck::cast_slice(&strips.vertices),
        );
        upload(
            context,
            &mut self.indices,
            "strip indices",
            wgpu::BufferUsages::INDEX,
            bytemuck::cast_slice(&self.sorted),
        );
    }

    /// Draws the prepared strips (user brushes must have been prepared in `bindings`).
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        pass: &mut wgpu::RenderPass<'_>,
        format: wgpu::TextureFormat,
        scene: &Scene,
        bindings: &Bindings,
    ) {
        let (Some(vertices), Some(indices)) = (&self.vertices, &self.indices) else {
            return;
        };
        if self.ranges.is_empty() {
            return;
        }
        pass.set_bind_group(0, &bindings.frame, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        for range in &self.ranges {
            let (brush, variant) = match &scene.objects[range.object].lines.brush {
                Brush::Image(image) => match bindings.user_image(image) {
                    Some(group) => (group, IMAGE_BRUSH),
                    None => (&bindings.brush, INK_BRUSH),
                },
                Brush::Ink => (&bindings.brush, INK_BRUSH),
            };
            let key = PipelineKey {
                variant,
                ..PipelineKey::plain(format)
            };
            pass.set_pipeline(&self.pipelines.get(device, key));
            pass.set_bind_group(1, &bindings.object, &[bindings.object_offset(range.object)]);
            pass.set_bind_group(2, brush, &[]);
            pass.draw_indexed(range.indices.0..range.indices.1, 0, 0..1);
        }
    }
}
