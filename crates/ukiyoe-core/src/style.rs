//! How an object looks: its colour block (fill) and its keyblock lines (ink and brush).

use std::sync::Arc;

use crate::error::{check_range, Error, Result};
use crate::params::LineParams;

/// An sRGB colour with components in `[0, 1]`.
pub type Rgb = [f32; 3];

fn check_rgb(name: &'static str, c: Rgb) -> Result<()> {
    for v in c {
        check_range(name, v, 0.0, 1.0)?;
    }
    Ok(())
}

/// An RGBA8 image supplied by the user (a pattern or a brush).
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// Row-major, top row first, 4 bytes a pixel.
    pub rgba: Arc<Vec<u8>>,
}

impl Image {
    /// Checks the size and that the data holds exactly width × height RGBA pixels.
    pub fn new(width: u32, height: u32, rgba: Vec<u8>) -> Result<Self> {
        if width == 0 || height == 0 || width > 8192 || height > 8192 {
            return Err(Error::param(
                "image size",
                format!("{width}x{height}"),
                "1 to 8192 pixels on each side",
            ));
        }
        let expected = width as usize * height as usize * 4;
        if rgba.len() != expected {
            return Err(Error::param(
                "image data",
                format!("{} bytes", rgba.len()),
                format!("{expected} bytes ({width}x{height} RGBA8)"),
            ));
        }
        Ok(Self {
            width,
            height,
            rgba: Arc::new(rgba),
        })
    }
}

/// Print-like noise over a fill, looked up in screen space (eq. 6, 7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Noise {
    /// 0 = none, 1 = strong.
    pub strength: f32,
    /// Size of the noise grain relative to the default.
    pub scale: f32,
}

impl Default for Noise {
    fn default() -> Self {
        Self {
            strength: 0.35,
            scale: 1.0,
        }
    }
}

/// Built-in procedural Japanese patterns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BuiltinPattern {
    /// Overlapping wave arcs.
    Seigaiha,
    /// Hemp-leaf star lattice.
    Asanoha,
    /// Chequerboard.
    Ichimatsu,
}

impl BuiltinPattern {
    pub const ALL: [BuiltinPattern; 3] = [Self::Seigaiha, Self::Asanoha, Self::Ichimatsu];

    /// The lower-case name used in Python and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Seigaiha => "seigaiha",
            Self::Asanoha => "asanoha",
            Self::Ichimatsu => "ichimatsu",
        }
    }

    /// Looks a pattern up by [`BuiltinPattern::name`].
    pub fn from_name(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| Error::param("pattern", name, "one of seigaiha, asanoha, ichimatsu"))
    }
}

/// Where a pattern fill's motif comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum PatternSource {
    Builtin(BuiltinPattern),
    Image(Image),
}

/// Interpolation of the coherent Bokashi 2 shading.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shading {
    /// Per vertex.
    Gouraud,
    /// Per fragment.
    Phong,
}

/// The colour block of an object.
#[derive(Debug, Clone, PartialEq)]
pub enum Fill {
    /// Pseudo-uniform colour: flat colour with screen-space noise.
    Flat,
    /// A motif in `ink` over the object colour, tiled in screen space like the noise.
    Pattern {
        source: PatternSource,
        ink: Rgb,
        /// Motif size relative to the default tile.
        scale: f32,
    },
    /// Bokashi 1: a linear screen-space gradation towards the light (eq. 8, 9), from the object
    /// colour on the lit side to `shade` on the far side.
    Bokashi1 {
        shade: Rgb,
        /// s_mod in eq. 8: how far the light strength moves the gradation point.
        strength_mod: f32,
        /// o in eq. 8: offset of the gradation point along the light direction (object radii).
        offset: f32,
        /// Width of the gradation in object radii (smaller = sharper).
        rate: f32,
        /// m_base in eq. 9: how much the view direction moves the gradation point.
        view_mod: f32,
    },
    /// Bokashi 2: coherent shading with sphere normals (eq. 10), from `shade` (unlit) to the
    /// object colour (lit).
    Bokashi2 { shading: Shading, shade: Rgb },
}

impl Fill {
    /// The default Bokashi 1 gradation.
    pub fn bokashi1(shade: Rgb) -> Self {
        Fill::Bokashi1 {
            shade,
            strength_mod: 0.02,
            offset: 0.0,
            rate: 1.0,
            view_mod: 0.3,
        }
    }
}

/// An object's colour block: its colour, fill and noise.
#[derive(Debug, Clone, PartialEq)]
pub struct ColourStyle {
    pub colour: Rgb,
    pub fill: Fill,
    pub noise: Noise,
}

impl Default for ColourStyle {
    fn default() -> Self {
        Self {
            colour: [0.17, 0.30, 0.49],
            fill: Fill::Flat,
            noise: Noise::default(),
        }
    }
}

impl ColourStyle {
    /// Checks colours and numbers.
    pub fn validate(&self) -> Result<()> {
        check_rgb("colour", self.colour)?;
        check_range("noise strength", self.noise.strength, 0.0, 1.0)?;
        check_range("noise scale", self.noise.scale, 0.01, 100.0)?;
        match &self.fill {
            Fill::Flat => Ok(()),
            Fill::Pattern { ink, scale, .. } => {
                check_rgb("pattern ink", *ink)?;
                check_range("pattern scale", *scale, 0.01, 100.0)
            }
            Fill::Bokashi1 {
                shade,
                strength_mod,
                offset,
                rate,
                view_mod,
            } => {
                check_rgb("bokashi shade", *shade)?;
                check_range("strength_mod", *strength_mod, -1e6, 1e6)?;
                check_range("offset", *offset, -1e6, 1e6)?;
                check_range("rate", *rate, 1e-3, 1e3)?;
                check_range("view_mod", *view_mod, -1e3, 1e3)
            }
            Fill::Bokashi2 { shade, .. } => check_rgb("bokashi shade", *shade),
        }
    }
}

/// The brush texture drawn along strokes.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Brush {
    /// Procedural ink brush: tapered ends and dry-brush streaks.
    #[default]
    Ink,
    /// A user image: u along the stroke, v across it; alpha is coverage.
    Image(Image),
}

/// Inks of strokes by their kind of line, each `None` for the style's own ink.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct KindInks {
    pub silhouette: Option<Rgb>,
    pub boundary: Option<Rgb>,
    pub crease: Option<Rgb>,
}

/// Hidden lines: the occluded parts of an object's important edges inside the frame, drawn
/// as strokes of their own, dashed, fainter and thinner than the visible ones.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HiddenLines {
    /// False (the default) finds and draws none.
    pub enabled: bool,
    /// `None` for the style's ink.
    pub ink: Option<Rgb>,
    /// How much of the ink covers the paper, in [0, 1].
    pub opacity: f32,
    /// Factor on the stroke width.
    pub width_scale: f32,
    /// Dash and gap lengths along the stroke, output pixels.
    pub dash_px: f32,
    pub gap_px: f32,
}

impl Default for HiddenLines {
    fn default() -> Self {
        Self {
            enabled: false,
            ink: None,
            opacity: 0.6,
            width_scale: 0.6,
            dash_px: 6.0,
            gap_px: 4.0,
        }
    }
}

/// How a stroke's width varies across the scene and along the stroke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrokeWeight {
    /// Factors on the width at the object's nearest and farthest view depth (its bounding
    /// sphere), linearly between and per point along each stroke: e.g. `[1.4, 0.6]` draws
    /// nearer lines thicker. `[1, 1]` (the default) is off.
    pub depth_factors: [f32; 2],
    /// Taper lengths at the stroke's start and end (output pixels); `None` for the brush's
    /// own: five stroke widths, at most 35 % of the stroke.
    pub taper_start_px: Option<f32>,
    pub taper_end_px: Option<f32>,
    /// The taper's pressure curve: the half-width grows from the tip as (distance / taper
    /// length) to this power (0.5, a square root, by default).
    pub taper_curve: f32,
    /// The narrowest the stroke gets, tips included (output pixels).
    pub min_width_px: f32,
}

impl Default for StrokeWeight {
    fn default() -> Self {
        Self {
            depth_factors: [1.0, 1.0],
            taper_start_px: None,
            taper_end_px: None,
            taper_curve: 0.5,
            min_width_px: 0.0,
        }
    }
}

impl StrokeWeight {
    /// Whether the width varies with depth.
    pub fn by_depth(&self) -> bool {
        self.depth_factors != [1.0, 1.0]
    }

    fn validate(&self) -> Result<()> {
        for f in self.depth_factors {
            check_range("depth_width_factors", f, 0.0, 16.0)?;
        }
        for (name, taper) in [
            ("taper_start_px", self.taper_start_px),
            ("taper_end_px", self.taper_end_px),
        ] {
            if let Some(px) = taper {
                check_range(name, px, 0.0, 4096.0)?;
            }
        }
        check_range("taper_curve", self.taper_curve, 0.05, 8.0)?;
        check_range("min_width_px", self.min_width_px, 0.0, 1024.0)
    }
}

/// An object's keyblock: line parameters, ink colour and brush.
#[derive(Debug, Clone, PartialEq)]
pub struct LineStyle {
    pub params: LineParams,
    pub ink: Rgb,
    /// Other inks for strokes of some kinds (by [`crate::important::dominant_kind`]).
    pub kind_inks: KindInks,
    pub brush: Brush,
    /// False draws no lines for this object.
    pub enabled: bool,
    pub hidden: HiddenLines,
    pub weight: StrokeWeight,
}

impl Default for LineStyle {
    fn default() -> Self {
        Self {
            params: LineParams::default(),
            ink: [0.08, 0.07, 0.07],
            kind_inks: KindInks::default(),
            brush: Brush::Ink,
            enabled: true,
            hidden: HiddenLines::default(),
            weight: StrokeWeight::default(),
        }
    }
}

impl LineStyle {
    /// Checks parameters and colours.
    pub fn validate(&self) -> Result<()> {
        self.params.validate()?;
        check_rgb("ink", self.ink)?;
        let inks = &self.kind_inks;
        for (name, ink) in [
            ("silhouette_ink", inks.silhouette),
            ("boundary_ink", inks.boundary),
            ("crease_ink", inks.crease),
        ] {
            if let Some(ink) = ink {
                check_rgb(name, ink)?;
            }
        }
        let hidden = &self.hidden;
        if let Some(ink) = hidden.ink {
            check_rgb("hidden_ink", ink)?;
        }
        check_range("hidden_opacity", hidden.opacity, 0.0, 1.0)?;
        check_range("hidden_width_scale", hidden.width_scale, 0.0, 16.0)?;
        check_range("hidden_dash_px", hidden.dash_px, 0.0, 1024.0)?;
        check_range("hidden_gap_px", hidden.gap_px, 0.0, 1024.0)?;
        self.weight.validate()
    }

    /// The ink of a stroke of kind `kind` (a [`crate::important::kind`] bit; the style's ink
    /// for none).
    pub fn ink_of(&self, kind: u8) -> Rgb {
        use crate::important::kind::{BOUNDARY, CREASE, SILHOUETTE};
        let inks = &self.kind_inks;
        match kind {
            SILHOUETTE => inks.silhouette,
            BOUNDARY => inks.boundary,
            CREASE => inks.crease,
            _ => None,
        }
        .unwrap_or(self.ink)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::important::kind;

    #[test]
    fn a_kind_without_its_own_ink_takes_the_style_ink() {
        let mut style = LineStyle {
            ink: [0.1, 0.1, 0.1],
            ..LineStyle::default()
        };
        style.kind_inks.crease = Some([0.0, 0.0, 1.0]);
        assert_eq!(style.ink_of(kind::CREASE), [0.0, 0.0, 1.0]);
        assert_eq!(style.ink_of(kind::SILHOUETTE), style.ink);
        assert_eq!(style.ink_of(0), style.ink);
        style.kind_inks.silhouette = Some([1.5, 0.0, 0.0]);
        let error = style.validate().unwrap_err().to_string();
        assert!(error.contains("silhouette_ink"), "{error}");
    }
}
