//! Scan: the set of edge ids present in the reference image.
//! (Contract written by the lead; the implementation is the analysis owner's.)

use crate::camera::PixelGrid;
use crate::error::Result;

/// An R32 id image read back from the reference pass: 0 = background, else global edge id.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IdImage {
    pub width: u32,
    pub height: u32,
    /// Row-major, top row first.
    pub ids: Vec<u32>,
}

impl IdImage {
    /// Checks that `ids` holds width × height values.
    pub fn new(width: u32, height: u32, ids: Vec<u32>) -> Result<Self> {
        todo!("{width}{height}{}", ids.len())
    }

    /// The image's pixel grid.
    pub fn grid(&self) -> PixelGrid {
        PixelGrid {
            width: self.width,
            height: self.height,
        }
    }
}
