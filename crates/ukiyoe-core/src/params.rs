//! Line parameters of one object, with the paper's defaults (Brown & Arandjelović 2020, §3).

use crate::error::{check_range, Error, Result};

/// Which kinds of important edge an object draws (Algorithm 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EdgeKindSwitches {
    pub boundaries: bool,
    pub creases: bool,
    pub silhouettes: bool,
}

impl Default for EdgeKindSwitches {
    fn default() -> Self {
        Self {
            boundaries: true,
            creases: true,
            silhouettes: true,
        }
    }
}

/// Stroke width factors by the kind of line a stroke is ([`crate::important::dominant_kind`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KindWidths {
    pub silhouette: f32,
    pub boundary: f32,
    pub crease: f32,
}

impl Default for KindWidths {
    fn default() -> Self {
        Self {
            silhouette: 1.0,
            boundary: 1.0,
            crease: 1.0,
        }
    }
}

impl KindWidths {
    /// The factor for a stroke of kind `kind` (a [`crate::important::kind`] bit; 1 for none).
    pub fn of(&self, kind: u8) -> f32 {
        use crate::important::kind::{BOUNDARY, CREASE, SILHOUETTE};
        match kind {
            SILHOUETTE => self.silhouette,
            BOUNDARY => self.boundary,
            CREASE => self.crease,
            _ => 1.0,
        }
    }
}

/// Everything that shapes an object's lines, from important edges to stroke ribbons.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineParams {
    pub kinds: EdgeKindSwitches,
    /// An edge is a crease when the angle between its face normals is at least this.
    pub crease_angle_deg: f32,
    /// Pixels searched on each side of the traced line, across its dominant axis.
    pub search_width_px: u32,
    /// Successive misses that end a segment.
    pub max_misses: u32,
    /// Breadth-first depth of the link search in the edge graph.
    pub link_depth: u32,
    /// Largest direction change between two linked edges.
    pub max_link_angle_deg: f32,
    /// Stroke width in output pixels.
    pub stroke_width_px: f32,
    /// Factors on the stroke width by the kind of line (silhouette, boundary, crease).
    pub kind_widths: KindWidths,
    /// Polylines shorter than this (output pixels) are dropped.
    pub min_length_px: f32,
    /// Cap on the mitre scale of corner ribs.
    pub scale_limit: f32,
}

impl Default for LineParams {
    fn default() -> Self {
        Self {
            kinds: EdgeKindSwitches::default(),
            crease_angle_deg: 40.0,
            search_width_px: 2,
            max_misses: 2,
            link_depth: 3,
            max_link_angle_deg: 60.0,
            stroke_width_px: 3.0,
            kind_widths: KindWidths::default(),
            min_length_px: 4.0,
            scale_limit: 3.0,
        }
    }
}

/// Upper bounds that keep a single frame's work bounded.
pub const MAX_SEARCH_WIDTH_PX: u32 = 16;
pub const MAX_MISSES: u32 = 256;
pub const MAX_LINK_DEPTH: u32 = 64;

impl LineParams {
    /// Checks every field, naming the first one out of range.
    pub fn validate(&self) -> Result<()> {
        check_range("crease_angle_deg", self.crease_angle_deg, 0.0, 180.0)?;
        check_range("max_link_angle_deg", self.max_link_angle_deg, 0.0, 180.0)?;
        check_range("stroke_width_px", self.stroke_width_px, 0.0, 1024.0)?;
        let k = self.kind_widths;
        check_range("silhouette_width_scale", k.silhouette, 0.0, 16.0)?;
        check_range("boundary_width_scale", k.boundary, 0.0, 16.0)?;
        check_range("crease_width_scale", k.crease, 0.0, 16.0)?;
        check_range("min_length_px", self.min_length_px, 0.0, f32::MAX)?;
        check_range("scale_limit", self.scale_limit, 1.0, 1000.0)?;
        if self.search_width_px > MAX_SEARCH_WIDTH_PX {
            return Err(Error::param(
                "search_width_px",
                self.search_width_px,
                format!("at most {MAX_SEARCH_WIDTH_PX}"),
            ));
        }
        if self.max_misses > MAX_MISSES {
            return Err(Error::param(
                "max_misses",
                self.max_misses,
                format!("at most {MAX_MISSES}"),
            ));
        }
        if self.link_depth > MAX_LINK_DEPTH {
            return Err(Error::param(
                "link_depth",
                self.link_depth,
                format!("at most {MAX_LINK_DEPTH}"),
            ));
        }
        Ok(())
    }

    /// Cosine of the crease threshold: a crease has dot(n0, n1) at or below it.
    pub fn crease_cos(&self) -> f32 {
        self.crease_angle_deg.to_radians().cos()
    }

    /// The maximum link angle in radians.
    pub fn max_link_angle_rad(&self) -> f32 {
        self.max_link_angle_deg.to_radians()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers_and_valid() {
        let p = LineParams::default();
        assert_eq!((p.search_width_px, p.max_misses, p.link_depth), (2, 2, 3));
        p.validate().unwrap();
    }

    #[test]
    fn out_of_range_fields_are_named() {
        let cases: [(LineParams, &str); 6] = [
            (
                LineParams {
                    crease_angle_deg: 181.0,
                    ..Default::default()
                },
                "crease_angle_deg",
            ),
            (
                LineParams {
                    max_link_angle_deg: -1.0,
                    ..Default::default()
                },
                "max_link_angle_deg",
            ),
            (
                LineParams {
                    stroke_width_px: -2.0,
                    ..Default::default()
                },
                "stroke_width_px",
            ),
            (
                LineParams {
                    min_length_px: f32::NAN,
                    ..Default::default()
                },
                "min_length_px",
            ),
            (
                LineParams {
                    scale_limit: 0.5,
                    ..Default::default()
                },
                "scale_limit",
            ),
            (
                LineParams {
                    link_depth: 1000,
                    ..Default::default()
                },
                "link_depth",
            ),
        ];
        for (params, name) in cases {
            match params.validate() {
                Err(Error::InvalidParam { name: got, .. }) => assert_eq!(got, name),
                other => panic!("{name}: expected InvalidParam, got {other:?}"),
            }
        }
    }
}
