//! The renderer's own targets: the offscreen colour and depth images, the cached paper sheet,
//! and how the paper (or background) gets under a print.

use super::paper::{self, PaperPass};
use super::pipelines::{begin_pass, target_texture};
use super::reference::DEPTH_FORMAT;
use super::renderer::{DebugView, OUTPUT_FORMAT};
use crate::frame::RenderOptions;

/// How the paper (or background) gets under the print.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Ground {
    /// A plain background: the render pass's clear.
    Clear(wgpu::Color),
    /// A copy of the cached paper sheet (a fullscreen draw costs as much as a frame on CPU
    /// drivers; a copy is a memcpy).
    Sheet,
    /// The paper pass, for targets that cannot take the copy.
    Draw,
}

fn srgb_to_linear(c: f32) -> f64 {
    let c = c as f64;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The output colour and depth targets.
#[derive(Debug)]
pub(crate) struct OutputTargets {
    pub colour: wgpu::Texture,
    pub colour_view: wgpu::TextureView,
    pub depth_view: wgpu::TextureView,
}

impl OutputTargets {
    fn new(device: &wgpu::Device, (width, height): (u32, u32)) -> Self {
        let texture =
            |label, format, usage| target_texture(device, label, (width, height), format, usage);
        let colour = texture(
            "output",
            OUTPUT_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::COPY_DST,
        );
        let depth = texture(
            "output depth",
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        Self {
            colour_view: colour.create_view(&Default::default()),
            depth_view: depth.create_view(&Default::default()),
            colour,
        }
    }

    /// `targets`, made anew when missing or of another size than `options`.
    pub fn ensure<'a>(
        targets: &'a mut Option<Self>,
        device: &wgpu::Device,
        options: &RenderOptions,
    ) -> &'a Self {
        let size = (options.width, options.height);
        if targets
            .as_ref()
            .is_none_or(|t| (t.colour.width(), t.colour.height()) != size)
        {
            *targets = None;
        }
        targets.get_or_insert_with(|| Self::new(device, size))
    }
}

/// How the ground of a print in `format` drawn into `target` is laid, for `options`.
pub(crate) fn ground(
    options: &RenderOptions,
    format: wgpu::TextureFormat,
    target: &wgpu::TextureView,
    debug: DebugView,
) -> Ground {
    if debug == DebugView::ReferenceIds {
        return Ground::Clear(wgpu::Color::BLACK);
    }
    if !options.paper {
        let [r, g, b] = options.background;
        // Clear values are linear on sRGB targets.
        let encode = |c: f32| {
            if format.is_srgb() {
                srgb_to_linear(c)
            } else {
                c as f64
            }
        };
        return Ground::Clear(wgpu::Color {
            r: encode(r),
            g: encode(g),
            b: encode(b),
            a: 1.0,
        });
    }
    // The sheet is drawn in the target's own format, so a copy moves the same bytes.
    let texture = target.texture();
    if texture.format() == format && texture.usage().contains(wgpu::TextureUsages::COPY_DST) {
        Ground::Sheet
    } else {
        Ground::Draw
    }
}

/// The paper drawn once at the output size, copied under every frame.
#[derive(Debug, Default)]
pub(crate) struct PaperSheet {
    texture: Option<wgpu::Texture>,
}

impl PaperSheet {
    /// The sheet of `size` in `format`, drawn into `encoder` by `paper` when new.
    pub fn get(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        format: wgpu::TextureFormat,
        (width, height): (u32, u32),
        (paper, frame): (&mut PaperPass, &wgpu::BindGroup),
    ) -> wgpu::Texture {
        if let Some(sheet) = self
            .texture
            .as_ref()
            .filter(|s| (s.width(), s.height(), s.format()) == (width, height, format))
        {
            return sheet.clone();
        }
        let sheet = target_texture(
            device,
            "paper sheet",
            (width, height),
            format,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        {
            let view = sheet.create_view(&Default::default());
            let mut pass = begin_pass(
                encoder,
                "paper sheet",
                &[(&view, wgpu::LoadOp::Clear(wgpu::Color::BLACK))],
                None,
            );
            paper.draw(device, &mut pass, format, paper::ALONE, frame);
        }
        self.texture = Some(sheet.clone());
        sheet
    }
}
