//! The window's GPU side: a wgpu surface on the winit window, an adapter that can present to
//! it, the shared [`RenderContext`] built on that adapter, and one [`Renderer`] drawing each
//! frame straight into the surface texture (no CPU copy). A screenshot copies the presented
//! texture back before it is shown.

use std::sync::Arc;
use std::time::Instant;

use winit::event_loop::OwnedDisplayHandle;
use winit::window::Window;

use crate::camera::Camera;
use crate::error::{Error, Result};
use crate::frame::{ms_since, RenderOptions};
use crate::render::context::{new_instance, open_device};
use crate::render::readback::Readback;
use crate::render::{DebugView, RenderContext, Renderer};
use crate::scene::Scene;

use super::stats::FrameTimes;

/// One presented frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Presented {
    pub times: FrameTimes,
    /// The frame's RGBA8 pixels (top row first), when a capture was asked for.
    pub capture: Option<Vec<u8>>,
}

/// Owns the surface and the renderer for one window. Dropping it releases the GPU.
pub struct Presenter {
    // Dropped before the window it draws on (fields drop in order, and the window is
    // dropped by the caller after this).
    renderer: Renderer,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    context: Arc<RenderContext>,
    /// The surface can be copied from (screenshots of the presented pixels).
    copyable: bool,
    screenshot: Readback,
}

impl std::fmt::Debug for Presenter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Presenter")
            .field("context", &self.context)
            .field("format", &self.config.format)
            .field("present_mode", &self.config.present_mode)
            .finish_non_exhaustive()
    }
}

/// Fifo waits for the display; without vsync, Immediate (else Mailbox) does not. Fifo is
/// the fallback every surface supports.
fn present_mode(vsync: bool, offered: &[wgpu::PresentMode]) -> wgpu::PresentMode {
    use wgpu::PresentMode as M;
    let wanted: &[M] = if vsync {
        &[M::Fifo]
    } else {
        &[M::Immediate, M::Mailbox]
    };
    wanted
        .iter()
        .copied()
        .find(|m| offered.contains(m))
        .unwrap_or(M::Fifo)
}

/// Non-sRGB 8-bit formats first: the renderer writes sRGB-encoded values, so these show the
/// same bytes as an off-screen render; sRGB formats are decoded by the renderer and encoded
/// again by the hardware, which may round differently.
fn choose_format(formats: &[wgpu::TextureFormat]) -> Option<wgpu::TextureFormat> {
    use wgpu::TextureFormat as F;
    [
        F::Bgra8Unorm,
        F::Rgba8Unorm,
        F::Bgra8UnormSrgb,
        F::Rgba8UnormSrgb,
    ]
    .into_iter()
    .find(|f| formats.contains(f))
}

impl Presenter {
    /// Opens the GPU for `window`: instance, surface, a presentable adapter, device, renderer.
    pub fn new(
        window: Arc<Window>,
        display: OwnedDisplayHandle,
        options: RenderOptions,
        vsync: bool,
    ) -> Result<Self> {
        let mut made_surface = false;
        let mut surface_errors = Vec::new();
        let opened = open_device(
            |backends| {
                let instance = new_instance(backends, Some(Box::new(display.clone())));
                // A backend set that cannot make a surface on this window has no adapter for it.
                let surface = match instance.create_surface(Arc::clone(&window)) {
                    Ok(surface) => Some(surface),
                    Err(e) => {
                        surface_errors.push(e.to_string());
                        None
                    }
                };
                made_surface |= surface.is_some();
                (instance, surface)
            },
            |adapter, surface| {
                surface
                    .as_ref()
                    .is_some_and(|s| adapter.is_surface_supported(s))
            },
            " can present to the window",
        );
        let no_surface = || {
            Error::Display(format!(
                "cannot create a GPU surface on the window: {}",
                surface_errors.join("; ")
            ))
        };
        let opened = opened.map_err(|e| if made_surface { e } else { no_surface() })?;
        let Some(surface) = opened.state else {
            return Err(no_surface());
        };
        let context =
            RenderContext::from_wgpu(opened.instance, opened.adapter, opened.device, opened.queue);
        Self::with_context(context, surface, options, vsync)
    }

    fn with_context(
        context: Arc<RenderContext>,
        surface: wgpu::Surface<'static>,
        options: RenderOptions,
        vsync: bool,
    ) -> Result<Self> {
        let caps = surface.get_capabilities(context.adapter());
        let format = choose_format(&caps.formats).ok_or_else(|| {
            Error::Display(format!(
                "the window offers no 8-bit RGBA/BGRA format (it offers {:?})",
                caps.formats
            ))
        })?;
        let copyable = caps.usages.contains(wgpu::TextureUsages::COPY_SRC);
        let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        if copyable {
            usage |= wgpu::TextureUsages::COPY_SRC;
        }
        let config = wgpu::SurfaceConfiguration {
            usage,
            format,
            width: options.width,
            height: options.height,
            present_mode: present_mode(vsync, &caps.present_modes),
            desired_maximum_frame_latency: 2,
            alpha_mode: caps
                .alpha_modes
                .first()
                .copied()
                .unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: Vec::new(),
            color_space: wgpu::SurfaceColorSpace::Auto,
        };
        let renderer = Renderer::with_context(Arc::clone(&context), options)?;
        context.capture(|| {
            surface.configure(context.device(), &config);
            Ok(())
        })?;
        Ok(Self {
            renderer,
            surface,
            config,
            context,
            copyable,
            screenshot: Readback::default(),
        })
    }

    /// Name, backend and driver of the adapter in use.
    pub fn adapter_name(&self) -> String {
        let s = self.context.summary();
        format!("{} ({}, {})", s.name, s.backend, s.driver)
    }

    /// The present mode wgpu resolved the vsync choice to.
    pub fn present_mode(&self) -> wgpu::PresentMode {
        self.config.present_mode
    }

    /// Forgets the strokes of earlier frames (the renderer's chain memory).
    pub fn reset_strokes(&mut self) {
        self.renderer.reset();
    }

    /// Changes the render options; a new size also resizes the surface.
    pub fn set_options(&mut self, options: RenderOptions) -> Result<()> {
        let resized = (options.width, options.height) != (self.config.width, self.config.height);
        self.renderer.set_options(options)?;
        if resized {
            self.config.width = options.width;
            self.config.height = options.height;
            self.configure()?;
        }
        Ok(())
    }

    fn configure(&self) -> Result<()> {
        self.context.capture(|| {
            self.surface.configure(self.context.device(), &self.config);
            Ok(())
        })
    }

    /// Renders one frame into the surface and presents it, copying it back first when
    /// `capture` is set. `None` when the surface had no texture to give this time (occluded,
    /// timed out, or outdated and now reconfigured); the caller simply tries the next frame.
    pub fn present(
        &mut self,
        window: &Window,
        scene: &Scene,
        camera: &Camera,
        debug: DebugView,
        capture: bool,
    ) -> Result<Option<Presented>> {
        let acquire = Instant::now();
        let (texture, suboptimal) = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) => (t, false),
            wgpu::CurrentSurfaceTexture::Suboptimal(t) => (t, true),
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(None)
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.configure()?;
                return Ok(None);
            }
            wgpu::CurrentSurfaceTexture::Validation => {
                return Err(Error::Device(
                    "the window surface refused to give a texture".into(),
                ))
            }
        };
        let acquire_ms = ms_since(acquire);
        let view = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let (_, timings) =
            self.renderer
                .render_to_texture(scene, camera, &view, self.config.format, debug)?;
        let capture = if capture {
            Some(self.capture(&texture.texture, scene, camera)?)
        } else {
            None
        };
        let present = Instant::now();
        window.pre_present_notify();
        self.context.queue().present(texture);
        let present_ms = ms_since(present);
        if suboptimal {
            self.configure()?;
        }
        Ok(Some(Presented {
            times: FrameTimes {
                render: timings,
                acquire: acquire_ms,
                present: present_ms,
            },
            capture,
        }))
    }

    /// The pixels of the frame just drawn into `texture`, as RGBA8. Surfaces that cannot be
    /// copied from get an off-screen render of the same view instead.
    fn capture(
        &mut self,
        texture: &wgpu::Texture,
        scene: &Scene,
        camera: &Camera,
    ) -> Result<Vec<u8>> {
        if !self.copyable {
            return Ok(self.renderer.render_frame(scene, camera, false)?.image);
        }
        let context = Arc::clone(&self.context);
        let mut pixels = context.capture(|| {
            let device = context.device();
            let mut encoder = device.create_command_encoder(&Default::default());
            self.screenshot.copy(device, &mut encoder, texture, 4);
            context.queue().submit([encoder.finish()]);
            self.screenshot.read_bytes(&context)
        })?;
        if matches!(
            self.config.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            for px in pixels.chunks_exact_mut(4) {
                px.swap(0, 2);
            }
        }
        Ok(pixels)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wgpu::PresentMode as M;
    use wgpu::TextureFormat as F;

    #[test]
    fn vsync_off_prefers_immediate_then_mailbox() {
        assert_eq!(
            present_mode(false, &[M::Fifo, M::Mailbox, M::Immediate]),
            M::Immediate
        );
        assert_eq!(present_mode(false, &[M::Fifo, M::Mailbox]), M::Mailbox);
        assert_eq!(present_mode(false, &[M::Fifo]), M::Fifo);
        assert_eq!(present_mode(true, &[M::Immediate, M::Fifo]), M::Fifo);
    }

    #[test]
    fn unorm_formats_come_before_srgb_ones() {
        assert_eq!(
            choose_format(&[F::Bgra8UnormSrgb, F::Rgba8Unorm]),
            Some(F::Rgba8Unorm)
        );
        assert_eq!(choose_format(&[F::Bgra8UnormSrgb]), Some(F::Bgra8UnormSrgb));
        assert_eq!(choose_format(&[F::Rgba16Float]), None);
    }
}
