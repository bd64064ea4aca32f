//! Procedural textures made on the CPU once per renderer (print noise, washi paper, the
//! built-in patterns and ink brush) and the upload of those and of user images.
//!
//! Every generator is a pure function of its constants (an integer hash, no RNG state), so
//! every run gives the same bytes. All textures are RGBA8 holding sRGB-encoded values.

use std::f32::consts::PI;

use crate::style::BuiltinPattern;

/// Side of the tiling noise texture (texels).
pub(crate) const NOISE_SIDE: u32 = 256;
/// Side of the tiling paper texture, drawn 1:1 in output pixels. A power of two: the shaders
/// wrap pixel coordinates with a mask.
pub(crate) const PAPER_SIDE: u32 = 512;
const _: () = assert!(PAPER_SIDE.is_power_of_two());
/// The built-in brush: texels along and across the stroke.
pub(crate) const BRUSH_SIZE: (u32, u32) = (512, 64);

/// An RGBA8 image, top row first.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Texels {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Texels {
    fn from_fn(width: u32, height: u32, f: impl Fn(u32, u32) -> [f32; 4]) -> Self {
        let mut rgba = Vec::with_capacity(width as usize * height as usize * 4);
        for y in 0..height {
            for x in 0..width {
                rgba.extend(f(x, y).map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8));
            }
        }
        Self {
            width,
            height,
            rgba,
        }
    }
}

/// A well-mixed hash of two integers and a seed to [0, 1).
fn hash(x: i32, y: i32, seed: u32) -> f32 {
    let mut h = (x as u32).wrapping_mul(0x8da6_b343)
        ^ (y as u32).wrapping_mul(0xd816_3841)
        ^ seed.wrapping_mul(0xcb1a_b31f);
    h ^= h >> 16;
    h = h.wrapping_mul(0x7feb_352d);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846c_a68b);
    h ^= h >> 16;
    (h >> 8) as f32 / (1u32 << 24) as f32
}

fn smooth(t: f32) -> f32 {
    t * t * (3.0 - 2.0 * t)
}

/// Value noise on a lattice of `cells` (x, y) cells per period, periodic over `period` texels.
fn periodic_value_noise(x: f32, y: f32, period: (f32, f32), cells: (i32, i32), seed: u32) -> f32 {
    let gx = x / period.0 * cells.0 as f32;
    let gy = y / period.1 * cells.1 as f32;
    let (ix, iy) = (gx.floor() as i32, gy.floor() as i32);
    let (fx, fy) = (smooth(gx - ix as f32), smooth(gy - iy as f32));
    let at = |i: i32, j: i32| hash(i.rem_euclid(cells.0), j.rem_euclid(cells.1), seed);
    let top = at(ix, iy) + (at(ix + 1, iy) - at(ix, iy)) * fx;
    let bottom = at(ix, iy + 1) + (at(ix + 1, iy + 1) - at(ix, iy + 1)) * fx;
    top + (bottom - top) * fy
}

/// Printing noise: blotches of uneven dye plus fine wood grain, mean 0.5, tiling.
pub(crate) fn noise() -> Texels {
    let side = NOISE_SIDE as f32;
    // (cells per side, weight): low frequencies for dye, high for grain.
    let octaves = [
        (4, 0.35),
        (8, 0.25),
        (16, 0.18),
        (32, 0.12),
        (64, 0.1),
        (128, 0.1),
    ];
    let raw: Vec<f32> = (0..NOISE_SIDE * NOISE_SIDE)
        .map(|i| {
            let (x, y) = ((i % NOISE_SIDE) as f32, (i / NOISE_SIDE) as f32);
            octaves
                .iter()
                .enumerate()
                .map(|(k, &(cells, w))| {
                    w * periodic_value_noise(x, y, (side, side), (cells, cells), 11 + k as u32)
                })
                .sum()
        })
        .collect();
    let n = raw.len() as f32;
    let mean = raw.iter().sum::<f32>() / n;
    let sd = (raw.iter().map(|v| (v - mean) * (v - mean)).sum::<f32>() / n).sqrt();
    Texels::from_fn(NOISE_SIDE, NOISE_SIDE, |x, y| {
        let v = 0.5 + (raw[(y * NOISE_SIDE + x) as usize] - mean) / (4.0 * sd.max(1e-6));
        [v, v, v, 1.0]
    })
}

/// Warm off-white washi: soft mottling, long pale and dark fibres, a few bark specks. Tiles.
pub(crate) fn paper() -> Texels {
    let side = PAPER_SIDE as f32;
    let base = [0.953, 0.918, 0.835];
    let mut shade: Vec<f32> = (0..PAPER_SIDE * PAPER_SIDE)
        .map(|i| {
            let (x, y) = ((i % PAPER_SIDE) as f32, (i / PAPER_SIDE) as f32);
            let mottle = periodic_value_noise(x, y, (side, side), (6, 6), 3) - 0.5;
            let cloud = periodic_value_noise(x, y, (side, side), (24, 24), 4) - 0.5;
            let tooth = hash(x as i32, y as i32, 5) - 0.5;
            0.03 * mottle + 0.02 * cloud + 0.012 * tooth
        })
        .collect();
    // Fibres: gently curving strokes, drawn with wrap-around so the sheet tiles.
    for f in 0..420 {
        let fs = 100 + f as u32 * 7;
        let (mut px, mut py) = (hash(f, 0, fs) * side, hash(f, 1, fs) * side);
        let mut angle = hash(f, 2, fs) * 2.0 * PI;
        let bend = (hash(f, 3, fs) - 0.5) * 0.012;
        let length = 40.0 + hash(f, 4, fs) * 140.0;
        let tone = if hash(f, 5, fs) < 0.75 { 0.028 } else { -0.03 };
        let mut walked = 0.0;
        while walked < length {
            let (ix, iy) = (px.floor() as i32, py.floor() as i32);
            let fade = (PI * walked / length).sin();
            let idx = (iy.rem_euclid(PAPER_SIDE as i32) * PAPER_SIDE as i32
                + ix.rem_euclid(PAPER_SIDE as i32)) as usize;
            shade[idx] += tone * fade;
            px += angle.cos() * 0.7;
            py += angle.sin() * 0.7;
            // A slow random wander on top of the constant bend.
            angle += bend + (hash(f, walked as i32, fs) - 0.5) * 0.05;
            walked += 0.7;
        }
    }
    for s in 0..40 {
        let (x, y) = (
            (hash(s, 0, 77) * side) as u32 % PAPER_SIDE,
            (hash(s, 1, 77) * side) as u32 % PAPER_SIDE,
        );
        shade[(y * PAPER_SIDE + x) as usize] -= 0.12;
    }
    Texels::from_fn(PAPER_SIDE, PAPER_SIDE, |x, y| {
        let s = shade[(y * PAPER_SIDE + x) as usize];
        // Darker fibres are browner (bark), lighter ones closer to white.
        [base[0] + s, base[1] + s, base[2] + s * 1.25, 1.0]
    })
}

/// Ink coverage of a motif in lattice units, supersampled into black-on-white texels.
fn motif(width: u32, height: u32, coverage: impl Fn(f32, f32) -> f32) -> Texels {
    const SUB: u32 = 4;
    Texels::from_fn(width, height, |x, y| {
        let mut ink = 0.0;
        for sy in 0..SUB {
            for sx in 0..SUB {
                let u = (x as f32 + (sx as f32 + 0.5) / SUB as f32) / width as f32;
                let v = (y as f32 + (sy as f32 + 0.5) / SUB as f32) / height as f32;
                ink += coverage(u, v);
            }
        }
        let paper = 1.0 - ink / (SUB * SUB) as f32;
        [paper, paper, paper, 1.0]
    })
}

/// Coverage of a line of half-width `half` at distance `d`.
fn line(d: f32, half: f32) -> f32 {
    if d <= half {
        1.0
    } else {
        0.0
    }
}

fn segment_distance(p: (f32, f32), a: (f32, f32), b: (f32, f32)) -> f32 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
}

/// Seigaiha: rows of overlapping wave circles, each lower row in front, with concentric rings.
/// u, v in [0, 1) cover 2 × 4 periods of circles of radius 1/4.
fn seigaiha(u: f32, v: f32) -> f32 {
    let r = 0.25;
    let (x, y) = (u, v);
    let row = (y / (r * 0.5)).floor() as i32;
    // The front-most circle holding the point: the lowest centre (largest y) within r.
    let mut best: Option<(f32, f32)> = None;
    for k in (row - 1..=row + 2).rev() {
        let cy = k as f32 * r * 0.5;
        let offset = if k.rem_euclid(2) == 1 { r } else { 0.0 };
        let i = ((x - offset) / (2.0 * r)).round() as i32;
        for j in [i - 1, i, i + 1] {
            let cx = offset + j as f32 * 2.0 * r;
            let d = ((x - cx).powi(2) + (y - cy).powi(2)).sqrt();
            if d < r && best.is_none_or(|(by, _)| cy > by) {
                best = Some((cy, d));
            }
        }
    }
    match best {
        Some((_, d)) => {
            let rings = d / r * 4.0;
            let to_ring = (rings - rings.round()).abs() / 4.0 * r;
            line(to_ring, 0.008).max(line(r - d, 0.01))
        }
        None => 0.0,
    }
}

/// Asanoha: a triangle lattice whose triangles are split into kites by lines from the centroid
/// to each corner, giving six-pointed hemp-leaf stars. u, v in [0, 1) cover 2 × 1 periods.
fn asanoha(u: f32, v: f32) -> f32 {
    let a = 0.5; // triangle side in u units
    let h = a * 3f32.sqrt() / 2.0; // row height in lattice units
    let (x, y) = (u, v * 2.0 * h);
    let row = (y / h).floor();
    let shift = if (row as i32).rem_euclid(2) == 1 {
        a * 0.5
    } else {
        0.0
    };
    let col = ((x - shift) / a).floor();
    let mut d = f32::MAX;
    // Triangles of this row and the neighbouring cells, both orientations.
    for dr in -1..=1 {
        let r = row + dr as f32;
        let s = if (r as i32).rem_euclid(2) == 1 {
            a * 0.5
        } else {
            0.0
        };
        for dc in -1..=1 {
            let c = col + dc as f32;
            let x0 = s + c * a;
            let (y0, y1) = (r * h, (r + 1.0) * h);
            let up = [(x0, y1), (x0 + a, y1), (x0 + a * 0.5, y0)];
            let down = [(x0 + a * 0.5, y0), (x0 + a * 1.5, y0), (x0 + a, y1)];
            for tri in [up, down] {
                let centroid = (
                    (tri[0].0 + tri[1].0 + tri[2].0) / 3.0,
                    (tri[0].1 + tri[1].1 + tri[2].1) / 3.0,
                );
                for k in 0..3 {
                    d = d
                        .min(segment_distance((x, y), tri[k], tri[(k + 1) % 3]))
                        .min(segment_distance((x, y), centroid, tri[k]));
                }
            }
        }
    }
    line(d, 0.007)
}

/// Ichimatsu: a chequerboard of 2 × 2 squares, the dark squares slightly open so grain shows.
fn ichimatsu(u: f32, v: f32) -> f32 {
    let (i, j) = ((u * 2.0).floor() as i32, (v * 2.0).floor() as i32);
    if (i + j).rem_euclid(2) == 0 {
        0.85
    } else {
        0.0
    }
}

/// A built-in pattern's tile.
pub(crate) fn pattern(p: BuiltinPattern) -> Texels {
    match p {
        BuiltinPattern::Seigaiha => motif(256, 256, seigaiha),
        // Two triangle sides across, one period of two rows (√3 of a side) down.
        BuiltinPattern::Asanoha => motif(256, 222, asanoha),
        BuiltinPattern::Ichimatsu => motif(256, 256, ichimatsu),
    }
}

/// The procedural ink brush: alpha = ink density, bristle streaks across (v) slowly varying
/// along (u); red = brush pressure, varying along u only. The stroke shader turns density into
/// coverage with a dryness that grows towards the end of each stroke, and narrows the stroke
/// where the pressure is low. Tiles in both directions.
pub(crate) fn ink_brush() -> Texels {
    let (w, h) = BRUSH_SIZE;
    let (wf, hf) = (w as f32, h as f32);
    Texels::from_fn(w, h, |x, y| {
        let (x, y) = (x as f32, y as f32);
        let bristles = periodic_value_noise(0.0, y, (wf, hf), (1, 24), 21);
        let clumps = periodic_value_noise(x, y, (wf, hf), (6, 12), 22);
        let grain = periodic_value_noise(x, y, (wf, hf), (32, 32), 23);
        let across = (2.0 * (y + 0.5) / hf - 1.0).abs();
        let ragged = 1.0 - 0.35 * across.powi(6);
        let density = (0.25 + 0.45 * bristles + 0.25 * clumps + 0.15 * grain) * ragged;
        let pressure = periodic_value_noise(x, 0.0, (wf, hf), (5, 1), 24);
        [pressure, 1.0, 1.0, density]
    })
}

/// Box-filtered mip levels of `level0`, down to one texel.
pub(crate) fn mip_chain(level0: &Texels) -> Vec<Texels> {
    let mut levels = vec![level0.clone()];
    while let Some(prev) = levels.last() {
        if prev.width == 1 && prev.height == 1 {
            break;
        }
        let (w, h) = ((prev.width / 2).max(1), (prev.height / 2).max(1));
        let at = |x: u32, y: u32, c: usize| -> u32 {
            let (x, y) = (x.min(prev.width - 1), y.min(prev.height - 1));
            prev.rgba[((y * prev.width + x) * 4) as usize + c] as u32
        };
        let mut rgba = Vec::with_capacity((w * h * 4) as usize);
        for y in 0..h {
            for x in 0..w {
                for c in 0..4 {
                    let sum = at(2 * x, 2 * y, c)
                        + at(2 * x + 1, 2 * y, c)
                        + at(2 * x, 2 * y + 1, c)
                        + at(2 * x + 1, 2 * y + 1, c);
                    rgba.push(((sum + 2) / 4) as u8);
                }
            }
        }
        levels.push(Texels {
            width: w,
            height: h,
            rgba,
        });
    }
    levels
}

/// Uploads an RGBA8 image as a sampled texture, with box-filtered mips when `mipmapped`.
pub(crate) fn upload(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    label: &str,
    texels: &Texels,
    mipmapped: bool,
) -> wgpu::Texture {
    let levels = if mipmapped {
        mip_chain(texels)
    } else {
        vec![texels.clone()]
    };
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: texels.width,
            height: texels.height,
            depth_or_array_layers: 1,
        },
        mip_level_count: levels.len() as u32,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for (level, t) in levels.iter().enumerate() {
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: level as u32,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &t.rgba,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(t.width * 4),
                rows_per_image: Some(t.height),
            },
            wgpu::Extent3d {
                width: t.width,
                height: t.height,
                depth_or_array_layers: 1,
            },
        );
    }
    texture
}

#[cfg(test)]
mod tests {
    use super::*;

    fn alpha_or_luma(t: &Texels, channel: usize) -> Vec<f32> {
        t.rgba
            .chunks(4)
            .map(|p| p[channel] as f32 / 255.0)
            .collect()
    }

    fn mean(v: &[f32]) -> f32 {
        v.iter().sum::<f32>() / v.len() as f32
    }

    #[test]
    fn generators_are_deterministic_and_sized() {
        assert_eq!(noise(), noise());
        let p = paper();
        assert_eq!((p.width, p.height, p.rgba.len()), (512, 512, 512 * 512 * 4));
        assert_eq!(pattern(BuiltinPattern::Asanoha).height, 222);
    }

    #[test]
    fn noise_is_centred_and_varied() {
        let v = alpha_or_luma(&noise(), 0);
        assert!((mean(&v) - 0.5).abs() < 0.03, "{}", mean(&v));
        let sd = (v.iter().map(|x| (x - 0.5).powi(2)).sum::<f32>() / v.len() as f32).sqrt();
        assert!(sd > 0.15 && sd < 0.35, "{sd}");
    }

    #[test]
    fn noise_tiles_without_a_seam() {
        let t = noise();
        let v = alpha_or_luma(&t, 0);
        let side = t.width as usize;
        // Wrapping across the edge changes a value no more than a step inside the tile does.
        let step = |a: usize, b: usize| (v[a] - v[b]).abs();
        let across_edge: f32 = (0..side).map(|y| step(y * side + side - 1, y * side)).sum();
        let inside: f32 = (0..side).map(|y| step(y * side + 10, y * side + 11)).sum();
        assert!(across_edge < inside * 2.0, "{across_edge} vs {inside}");
    }

    #[test]
    fn patterns_have_ink_and_paper() {
        for p in BuiltinPattern::ALL {
            let luma = alpha_or_luma(&pattern(p), 0);
            let ink = luma.iter().filter(|&&l| l < 0.5).count() as f32 / luma.len() as f32;
            assert!(ink > 0.05 && ink < 0.6, "{}: {ink}", p.name());
        }
    }

    #[test]
    fn paper_is_warm_off_white() {
        let p = paper();
        let (r, b) = (mean(&alpha_or_luma(&p, 0)), mean(&alpha_or_luma(&p, 2)));
        assert!(r > 0.9 && r < 0.99 && b < r - 0.05, "r {r} b {b}");
    }

    #[test]
    fn mips_halve_down_to_one_texel() {
        let levels = mip_chain(&pattern(BuiltinPattern::Asanoha));
        let sizes: Vec<(u32, u32)> = levels.iter().map(|t| (t.width, t.height)).collect();
        assert_eq!(sizes[1], (128, 111));
        assert_eq!(*sizes.last().unwrap(), (1, 1));
    }
}
