//! The stroke pass (`shaders/strokes.wgsl`): the analysis's strips as ribbons in output pixels,
//! inked with each object's brush and colour, alpha-blended over the colour pass.

use std::mem::offset_of;

use wgpu::VertexFormat::{Float32, Float32x2, Uint32};

use crate::error::Result;
use crate::scene::Scene;
use crate::strips::{StripVertex, Strips};
use crate::style::Brush;

use super::bindings::{Bindings, Layouts};
use super::context::RenderContext;
use super::pipelines::{
    build_pipeline, output_constants, target, FormatPipelines, PipelineKey, PipelineParts,
};

/// Keep in sync with `strips::StripVertex` and `StrokeIn` in `shaders/strokes.wgsl`; the
/// `polyline` field is not read by the shader.
const STRIP_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: size_of::<StripVertex>() as u64,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &[
        attribute(0, Float32x2, offset_of!(StripVertex, position)),
        attribute(1, Float32, offset_of!(StripVertex, along_px)),
        attribute(2, Float32, offset_of!(StripVertex, across)),
        attribute(3, Float32, offset_of!(StripVertex, length_px)),
        attribute(4, Float32, offset_of!(StripVertex, width_px)),
        attribute(5, Float32, offset_of!(StripVertex, arc_origin_px)),
        attribute(6, Uint32, offset_of!(StripVertex, object)),
        attribute(7, Uint32, offset_of!(StripVertex, kind)),
    ],
};

const fn attribute(
    shader_location: u32,
    format: wgpu::VertexFormat,
    offset: usize,
) -> wgpu::VertexAttribute {
    wgpu::VertexAttribute {
        format,
        offset: offset as u64,
        shader_location,
    }
}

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
    build_pipeline(
        device,
        PipelineParts {
            label: "strokes",
            layout,
            module,
            vertex_entry: "vs_stroke",
            buffers: &[Some(STRIP_LAYOUT)],
            primitive: Default::default(),
            depth_stencil: None,
            fragment: Some((
                "fs_stroke",
                &target(key.format, Some(wgpu::BlendState::ALPHA_BLENDING)),
            )),
            constants: &[linear, ("INK_BRUSH", ink)],
        },
    )
}

impl StrokePass {
    pub fn new(context: &RenderContext, layouts: &Layouts) -> Result<Self> {
        let groups = [&layouts.frame, &layouts.objects, &layouts.texture];
        Ok(Self {
            pipelines: FormatPipelines::new(context, layouts, "strokes", &groups, build)?,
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
        context.upload(
            &mut self.vertices,
            "strip vertices",
            wgpu::BufferUsages::VERTEX,
            bytemuck::cast_slice(&strips.vertices),
        );
        context.upload(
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
        pass.set_bind_group(1, &bindings.objects, &[]);
        // Objects' ranges follow each other in the index buffer: those with the same brush are
        // one draw (each vertex carries its object's index for the ink).
        let mut runs: Vec<(&wgpu::BindGroup, u32, (u32, u32))> = Vec::new();
        for range in &self.ranges {
            let (brush, variant) = match &scene.objects[range.object].lines.brush {
                Brush::Image(image) => match bindings.user_image(image) {
                    Some(group) => (group, IMAGE_BRUSH),
                    None => (&bindings.brush, INK_BRUSH),
                },
                Brush::Ink => (&bindings.brush, INK_BRUSH),
            };
            match runs.last_mut() {
                Some((b, v, indices))
                    if *b == brush && *v == variant && indices.1 == range.indices.0 =>
                {
                    indices.1 = range.indices.1;
                }
                _ => runs.push((brush, variant, range.indices)),
            }
        }
        for (brush, variant, indices) in runs {
            let key = PipelineKey {
                variant,
                ..PipelineKey::plain(format)
            };
            pass.set_pipeline(&self.pipelines.get(device, key));
            pass.set_bind_group(2, brush, &[]);
            pass.draw_indexed(indices.0..indices.1, 0, 0..1);
        }
    }
}
