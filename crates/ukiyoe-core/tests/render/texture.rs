//! The viewer's path: drawing into a caller's texture, in any format and debug view.

use std::sync::Arc;

use ukiyoe_core::render::{DebugView, RenderContext};

use crate::common::{boxes, fit, renderer, target_texture, H, W};

/// Reads an RGBA8 texture of W×H (rows are 1024 bytes, already 256-aligned).
fn read_texture(context: &RenderContext, texture: &wgpu::Texture) -> Vec<u8> {
    let device = context.device();
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: (W * H * 4) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(W * 4),
                rows_per_image: Some(H),
            },
        },
        texture.size(),
    );
    context.queue().submit([encoder.finish()]);
    buffer.map_async(wgpu::MapMode::Read, .., |r| r.expect("map"));
    device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
    buffer.get_mapped_range(..).unwrap().to_vec()
}

#[test]
fn render_to_texture_matches_the_frame_in_any_format_and_view() {
    let Some(mut r) = renderer() else { return };
    let context = Arc::clone(r.context());
    let scene = boxes();
    let camera = fit(&scene, 35.0, 25.0);
    let frame = r.render_frame(&scene, &camera, false).unwrap();
    let drawn = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
    // With COPY_DST the paper arrives as a copy of the cached sheet, without it as a draw.
    let copied = drawn | wgpu::TextureUsages::COPY_DST;
    let mut render = |format, usage, view| {
        let texture = target_texture(&context, format, usage);
        let target = texture.create_view(&Default::default());
        let (polylines, timings) = r
            .render_to_texture(&scene, &camera, &target, format, view)
            .unwrap();
        assert_eq!(polylines, frame.polylines);
        assert!(timings.total > 0.0);
        read_texture(&context, &texture)
    };
    use wgpu::TextureFormat::{Bgra8Unorm, Rgba8Unorm, Rgba8UnormSrgb};
    for usage in [drawn, copied] {
        let rgba = render(Rgba8Unorm, usage, DebugView::Print);
        assert!(
            rgba == frame.image,
            "an RGBA8 target holds the frame's bytes"
        );
        let mut bgra = render(Bgra8Unorm, usage, DebugView::Print);
        for p in bgra.chunks_mut(4) {
            p.swap(0, 2);
        }
        assert!(
            bgra == frame.image,
            "a BGRA8 target holds the frame's bytes, swizzled"
        );
        // sRGB targets decode what the shaders write, so they store nearly the same bytes;
        // blending happens in linear light there, so stroke edges may differ more.
        let srgb = render(Rgba8UnormSrgb, usage, DebugView::Print);
        let diffs: Vec<u8> = srgb
            .iter()
            .zip(&frame.image)
            .map(|(a, b)| a.abs_diff(*b))
            .collect();
        let close = diffs.iter().filter(|&&d| d <= 2).count();
        assert!(
            close as f32 >= 0.97 * diffs.len() as f32,
            "{close} of {}",
            diffs.len()
        );
        let mean = diffs.iter().map(|&d| d as f32).sum::<f32>() / diffs.len() as f32;
        assert!(mean < 1.0, "{mean}");
    }
    let differing =
        |a: &[u8], b: &[u8]| a.chunks(4).zip(b.chunks(4)).filter(|(x, y)| x != y).count();
    let ids = render(Rgba8Unorm, copied, DebugView::ReferenceIds);
    assert!(differing(&ids, &frame.image) > 1000);
    let lines_only = render(Rgba8Unorm, copied, DebugView::PolylinesOnly);
    assert!(differing(&lines_only, &frame.image) > 1000);
    // Without colour blocks every pixel is paper or ink: the boxes' green is gone.
    let green = |img: &[u8]| {
        img.chunks(4)
            .filter(|p| p[1] as i32 > p[0] as i32 + 25 && p[1] as i32 > p[2] as i32 + 25)
            .count()
    };
    assert!(green(&frame.image) > 300, "{}", green(&frame.image));
    assert_eq!(green(&lines_only), 0);
}
