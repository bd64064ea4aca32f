//! Scan (paper §2.1.3): the set of edge ids present in the reference image.

use crate::camera::PixelGrid;
use crate::error::{Error, Result};

/// An R32 id image read back from the reference pass: 0 = background, else global edge id.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IdImage {
    pub width: u32,
    pub height: u32,
    /// Row-major, top row first.
    pub ids: Vec<u32>,
}

impl IdImage {
    /// Checks that `ids` holds width × height values and that the image is not empty.
    pub fn new(width: u32, height: u32, ids: Vec<u32>) -> Result<Self> {
        // Sides must fit i32 for `get`'s signed coordinates.
        for (name, side) in [("width", width), ("height", height)] {
            if side == 0 || side > i32::MAX as u32 {
                return Err(Error::param(name, side, "1 to 2^31 - 1 pixels"));
            }
        }
        let expected = (width as usize).checked_mul(height as usize);
        if expected != Some(ids.len()) {
            return Err(Error::param(
                "ids",
                format!("{} values", ids.len()),
                format!("width × height = {width} × {height} values"),
            ));
        }
        Ok(Self { width, height, ids })
    }

    /// The image's pixel grid.
    pub fn grid(&self) -> PixelGrid {
        PixelGrid {
            width: self.width,
            height: self.height,
        }
    }

    /// The id at pixel `(x, y)`, 0 outside the image.
    #[inline]
    pub fn get(&self, x: i32, y: i32) -> u32 {
        if x < 0 || y < 0 || x as u32 >= self.width || y as u32 >= self.height {
            return 0;
        }
        let i = y as usize * self.width as usize + x as usize;
        self.ids.get(i).copied().unwrap_or(0)
    }
}

/// The edge ids present in an id image: a dense bitset for O(1) membership plus the ids in
/// ascending order (the order polylines are started in).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct VisibleEdges {
    bits: Vec<u64>,
    ids: Vec<u32>,
}

impl VisibleEdges {
    /// The set of `ids` that are non-zero and at most `max_id` (duplicates allowed).
    pub fn from_ids(ids: &[u32], max_id: u32) -> Self {
        let mut bits = Vec::new();
        for &id in ids {
            insert(&mut bits, id, max_id);
        }
        Self::from_bits(bits)
    }

    fn from_bits(bits: Vec<u64>) -> Self {
        let mut ids = Vec::new();
        for (w, &word) in bits.iter().enumerate() {
            let mut rest = word;
            while rest != 0 {
                ids.push(w as u32 * 64 + rest.trailing_zeros());
                rest &= rest - 1;
            }
        }
        Self { bits, ids }
    }

    /// Whether `id` is present.
    #[inline]
    pub fn contains(&self, id: u32) -> bool {
        self.bits
            .get((id >> 6) as usize)
            .is_some_and(|w| (w >> (id & 63)) & 1 != 0)
    }

    /// The ids present, ascending.
    pub fn ids(&self) -> &[u32] {
        &self.ids
    }

    /// How many ids are present.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// True when no edge is present.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }
}

/// Sets `id`'s bit, growing the set on demand so memory follows the largest id present
/// rather than `max_id`. Background (0) and ids above `max_id` are ignored.
#[inline]
fn insert(bits: &mut Vec<u64>, id: u32, max_id: u32) {
    if id == 0 || id > max_id {
        return;
    }
    let word = (id >> 6) as usize;
    if word >= bits.len() {
        bits.resize(word + 1, 0);
    }
    bits[word] |= 1 << (id & 63);
}

/// Pixels compared at once against the current run; 16 × u32 is one 64-byte cache line.
const CHUNK: usize = 16;

/// The set of ids in `image` (0 and ids above `max_id` ignored).
///
/// Reference images are mostly background and long runs of one id, so the scan compares a
/// whole chunk against the current run (a branch-free OR of XORs, which vectorises) and only
/// looks at single pixels where the chunk holds a change. That keeps it at memory speed.
pub fn scan(image: &IdImage, max_id: u32) -> VisibleEdges {
    let mut bits: Vec<u64> = Vec::new();
    let mut run = 0u32;
    let mut chunks = image.ids.chunks_exact(CHUNK);
    for chunk in &mut chunks {
        if chunk.iter().fold(0, |acc, &v| acc | (v ^ run)) == 0 {
            continue;
        }
        for &id in chunk {
            if id != run {
                run = id;
                insert(&mut bits, id, max_id);
            }
        }
    }
    for &id in chunks.remainder() {
        if id != run {
            run = id;
            insert(&mut bits, id, max_id);
        }
    }
    VisibleEdges::from_bits(bits)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn new_checks_size() {
        assert!(IdImage::new(3, 2, vec![0; 6]).is_ok());
        assert!(matches!(
            IdImage::new(3, 2, vec![0; 5]),
            Err(Error::InvalidParam { name: "ids", .. })
        ));
        assert!(matches!(
            IdImage::new(0, 2, vec![]),
            Err(Error::InvalidParam { name: "width", .. })
        ));
        assert!(matches!(
            IdImage::new(2, 0, vec![]),
            Err(Error::InvalidParam { name: "height", .. })
        ));
    }

    #[test]
    fn get_is_row_major_and_zero_outside() {
        let image = IdImage::new(3, 2, vec![1, 2, 3, 4, 5, 6]).unwrap();
        assert_eq!(image.get(0, 0), 1);
        assert_eq!(image.get(2, 0), 3);
        assert_eq!(image.get(0, 1), 4);
        assert_eq!(image.get(2, 1), 6);
        for (x, y) in [(-1, 0), (0, -1), (3, 0), (0, 2), (i32::MIN, i32::MAX)] {
            assert_eq!(image.get(x, y), 0, "({x}, {y})");
        }
    }

    #[test]
    fn scan_finds_exactly_the_ids_present() {
        // 37 × 3 pixels: runs, isolated pixels, ids repeated after a change, and a
        // remainder after the last full chunk.
        let (w, h) = (37u32, 3u32);
        let mut ids = vec![0u32; (w * h) as usize];
        ids[0] = 5;
        ids[1] = 5;
        ids[17] = 200;
        ids[18] = 5;
        ids[40..60].fill(64);
        ids[63] = 1;
        ids[110] = 63;
        let image = IdImage::new(w, h, ids).unwrap();
        let visible = scan(&image, 1000);
        assert_eq!(visible.ids(), &[1, 5, 63, 64, 200]);
        assert_eq!(visible.len(), 5);
        for id in [1, 5, 63, 64, 200] {
            assert!(visible.contains(id));
        }
        for id in [0, 2, 62, 65, 199, 201, 100_000] {
            assert!(!visible.contains(id), "{id}");
        }
    }

    #[test]
    fn scan_ignores_ids_above_max_and_background() {
        let image = IdImage::new(4, 1, vec![0, 7, 8, u32::MAX]).unwrap();
        let visible = scan(&image, 7);
        assert_eq!(visible.ids(), &[7]);
        assert!(!visible.contains(8) && !visible.contains(u32::MAX) && !visible.contains(0));
        assert!(scan(&IdImage::new(2, 2, vec![0; 4]).unwrap(), 10).is_empty());
    }

    #[test]
    fn scan_matches_a_naive_set_on_a_busy_image() {
        let (w, h) = (53u32, 29u32);
        let mut state = 12345u32;
        let ids: Vec<u32> = (0..w * h)
            .map(|_| {
                state = state.wrapping_mul(1_103_515_245).wrapping_add(12345);
                if (state >> 16) % 3 == 0 {
                    (state >> 8) % 300
                } else {
                    0
                }
            })
            .collect();
        let mut naive: Vec<u32> = ids
            .iter()
            .copied()
            .filter(|&v| v != 0 && v <= 250)
            .collect();
        naive.sort_unstable();
        naive.dedup();
        let image = IdImage::new(w, h, ids).unwrap();
        assert_eq!(scan(&image, 250).ids(), naive.as_slice());
        assert_eq!(
            VisibleEdges::from_ids(&image.ids, 250).ids(),
            naive.as_slice()
        );
    }
}
