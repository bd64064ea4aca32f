//! The device: its limits refusing work up front, a lost device and validation errors, each
//! a typed error.

use std::sync::Arc;

use ukiyoe_core::frame::RenderOptions;
use ukiyoe_core::render::{DebugView, RenderContext, Renderer};
use ukiyoe_core::style::{Fill, Image, PatternSource};
use ukiyoe_core::Error;

use crate::common::{
    assert_bad_param, boxes, context, fit, options, renderer, target_texture, H, W,
};

/// A device of its own with `limits` (given what the adapter supports), on a fresh adapter of
/// the shared one's name (an adapter opens one device) and only its backend, so no other API
/// is started.
fn device_with_limits(
    shared: &RenderContext,
    limits: impl FnOnce(wgpu::Limits) -> wgpu::Limits,
) -> Arc<RenderContext> {
    let info = shared.adapter().get_info();
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: info.backend.into(),
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    let adapter = pollster::block_on(instance.enumerate_adapters(info.backend.into()))
        .into_iter()
        .find(|a| a.get_info().name == info.name && a.get_info().backend == info.backend)
        .expect("the shared adapter enumerates again");
    let required_limits = limits(adapter.limits());
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_limits,
        ..Default::default()
    }))
    .unwrap();
    RenderContext::from_wgpu(instance, adapter, device, queue)
}

#[test]
fn a_pattern_larger_than_the_device_allows_is_refused() {
    let Some(shared) = context() else { return };
    // A device with the downlevel 2048-texel limit.
    let small = device_with_limits(&shared, |_| wgpu::Limits::downlevel_defaults());
    assert_eq!(small.summary().max_texture_side, 2048);
    let mut r = Renderer::with_context(small, options(W, H)).unwrap();
    assert_bad_param(
        Renderer::with_context(Arc::clone(r.context()), options(4096, 16)),
        "width",
    );
    let mut scene = boxes();
    scene.objects[0].colour.fill = Fill::Pattern {
        source: PatternSource::Image(Image::new(4096, 1, vec![0; 4096 * 4]).unwrap()),
        ink: [0.0; 3],
        scale: 1.0,
    };
    let camera = fit(&scene, 30.0, 20.0);
    assert_bad_param(r.render_frame(&scene, &camera, false), "pattern image");
    scene.objects[0].colour.fill = Fill::Flat;
    scene.objects[1].lines.brush =
        ukiyoe_core::style::Brush::Image(Image::new(1, 3000, vec![0; 3000 * 4]).unwrap());
    assert_bad_param(r.render_frame(&scene, &camera, false), "brush image");
}

#[test]
fn an_image_whose_readback_exceeds_the_largest_buffer_is_refused_up_front() {
    let Some(shared) = context() else { return };
    // A device whose largest buffer (16 MiB) is below a 4096 × 2048 image's 32 MiB.
    let small = device_with_limits(&shared, |supported| wgpu::Limits {
        max_buffer_size: 1 << 24,
        ..wgpu::Limits::downlevel_defaults().using_resolution(supported)
    });
    assert_eq!(small.summary().max_buffer_bytes, 1 << 24);
    let refused = Renderer::with_context(Arc::clone(&small), options(4096, 2048));
    assert_bad_param(refused, "width × height");
    let fits = RenderOptions {
        reference_scale: 1.0,
        ..options(2048, 1024)
    };
    assert!(Renderer::with_context(small, fits).is_ok());
}

#[test]
fn a_lost_device_is_a_device_error_and_a_new_renderer_works_afterwards() {
    let Some(shared) = context() else { return };
    let own = device_with_limits(&shared, |supported| {
        wgpu::Limits::downlevel_defaults().using_resolution(supported)
    });
    let mut r = Renderer::with_context(Arc::clone(&own), options(W, H)).unwrap();
    let scene = boxes();
    let camera = fit(&scene, 30.0, 20.0);
    assert!(r.render_frame(&scene, &camera, false).is_ok());
    own.device().destroy();
    for _ in 0..2 {
        let result = r.render_frame(&scene, &camera, false);
        assert!(matches!(result, Err(Error::Device(_))), "{result:?}");
    }
    let mut fresh = Renderer::with_context(shared, options(W, H)).unwrap();
    assert!(fresh.render_frame(&scene, &camera, false).is_ok());
}

#[test]
fn device_validation_errors_become_device_errors() {
    let Some(mut r) = renderer() else { return };
    let context = Arc::clone(r.context());
    // A target that cannot be rendered to: wgpu validation fails inside the frame.
    let texture = target_texture(
        &context,
        wgpu::TextureFormat::Rgba8Unorm,
        wgpu::TextureUsages::COPY_SRC,
    );
    let target = texture.create_view(&Default::default());
    let scene = boxes();
    let camera = fit(&scene, 30.0, 20.0);
    let result = r.render_to_texture(
        &scene,
        &camera,
        &target,
        wgpu::TextureFormat::Rgba8Unorm,
        DebugView::Print,
    );
    assert!(matches!(result, Err(Error::Device(_))), "{result:?}");
    // A target of the wrong size is bad input, caught before any GPU work.
    let small = context.device().create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d {
            width: 8,
            height: 8,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    let view = small.create_view(&Default::default());
    assert_bad_param(
        r.render_to_texture(
            &scene,
            &camera,
            &view,
            wgpu::TextureFormat::Rgba8Unorm,
            DebugView::Print,
        ),
        "target",
    );
    // Frames after a device error are fine again.
    assert!(r.render_frame(&scene, &camera, false).is_ok());
}
