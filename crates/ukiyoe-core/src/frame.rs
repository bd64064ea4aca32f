//! What a render is asked for and what it gives back.

use crate::error::{check_range, Error, Result};
use crate::link::Polyline;
use crate::scan::IdImage;
use crate::style::Rgb;

/// Milliseconds of wall-clock time spent in each stage of one frame, as the CPU sees it.
///
/// `colour` is the colour pass's recording and submission; its drawing is paid where the frame
/// next waits for the GPU. At reference scale 1 the colour pass also draws the reference
/// pass's biased depth, so it is drawn before the edges, in `reference`; at other scales it is
/// submitted before the reference image is read back and analysed, draws while the CPU works,
/// and is paid in `strokes`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Timings {
    pub important_edges: f64,
    pub reference: f64,
    pub reference_readback: f64,
    pub scan: f64,
    pub trace: f64,
    pub link: f64,
    pub hidden: f64,
    pub strips: f64,
    pub colour: f64,
    pub strokes: f64,
    pub final_readback: f64,
    pub total: f64,
}

impl Timings {
    /// The stage names, in pipeline order (the one list: Python's `ukiyoe.STAGES` is this).
    pub const NAMES: [&'static str; 12] = [
        "important_edges",
        "reference",
        "reference_readback",
        "scan",
        "trace",
        "link",
        "hidden",
        "strips",
        "colour",
        "strokes",
        "final_readback",
        "total",
    ];

    /// Stage names and values in pipeline order.
    pub fn stages(&self) -> [(&'static str, f64); 12] {
        let values = [
            self.important_edges,
            self.reference,
            self.reference_readback,
            self.scan,
            self.trace,
            self.link,
            self.hidden,
            self.strips,
            self.colour,
            self.strokes,
            self.final_readback,
            self.total,
        ];
        std::array::from_fn(|i| (Self::NAMES[i], values[i]))
    }
}

/// Milliseconds since `start`, as the timings count them.
pub fn ms_since(start: std::time::Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1000.0
}

/// The washi paper's colour, and the background where there is no paper.
pub const PAPER_COLOUR: Rgb = [0.96, 0.93, 0.86];

/// Largest output side accepted before the device's own limit is consulted.
pub const MAX_IMAGE_SIDE: u32 = 16384;

/// Renderer settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    pub width: u32,
    pub height: u32,
    /// Reference (id) image size relative to the output, in [0.25, 2].
    pub reference_scale: f32,
    /// Draw the procedural washi paper under everything.
    pub paper: bool,
    /// Background colour where there is no paper.
    pub background: Rgb,
    /// Constant depth bias pushing meshes away in the reference pass (against z-fighting of
    /// edges with their own faces), in steps of the depth format at the face's depth; the
    /// faces' own depth, which decides what covers what in the colour blocks, is exact.
    pub depth_bias: i32,
    /// Slope-scaled part of that bias.
    pub depth_bias_slope: f32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 1280,
            height: 720,
            reference_scale: 1.0,
            paper: true,
            background: PAPER_COLOUR,
            depth_bias: 8,
            depth_bias_slope: 1.5,
        }
    }
}

impl RenderOptions {
    /// Checks sizes and numbers (the device's texture limit is checked by the renderer).
    pub fn validate(&self) -> Result<()> {
        for (name, v) in [("width", self.width), ("height", self.height)] {
            if v == 0 || v > MAX_IMAGE_SIDE {
                return Err(Error::param(
                    name,
                    v,
                    format!("1 to {MAX_IMAGE_SIDE} pixels"),
                ));
            }
        }
        check_range("reference_scale", self.reference_scale, 0.25, 2.0)?;
        check_range("depth_bias_slope", self.depth_bias_slope, 0.0, 100.0)?;
        for c in self.background {
            check_range("background", c, 0.0, 1.0)?;
        }
        Ok(())
    }

    /// The reference image's size: the output scaled by `reference_scale`, at least 1 pixel.
    pub fn reference_size(&self) -> (u32, u32) {
        let scale = |v: u32| ((v as f32 * self.reference_scale).round() as u32).max(1);
        (scale(self.width), scale(self.height))
    }
}

/// One rendered frame.
#[derive(Debug, Clone)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    /// RGBA8, row-major, top row first.
    pub image: Vec<u8>,
    /// The reference id image, when asked for.
    pub ids: Option<IdImage>,
    /// The drawn polylines in output pixels.
    pub polylines: Vec<Polyline>,
    pub timings: Timings,
}
