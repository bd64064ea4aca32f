//! The one place that copies textures back to the CPU: staging buffers, buffer mapping and the
//! 256-byte row padding of texture copies.
//!
//! Mapped slices have no alignment guarantee, so values are decoded byte by byte, never cast.

use std::sync::{mpsc, Mutex, PoisonError};
use std::time::Duration;

use crate::error::{Error, Result};

use super::context::RenderContext;

/// How long a mapping may take once the GPU is idle (only reached when another thread's poll
/// is delivering the callback).
const MAP_TIMEOUT: Duration = Duration::from_secs(30);

/// Row pitch of a texture copy: `width * bytes_per_pixel` rounded up to 256 bytes.
pub(crate) fn padded_bytes_per_row(width: u32, bytes_per_pixel: u32) -> u32 {
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    (width * bytes_per_pixel).div_ceil(align) * align
}

/// The first `rows` rows of `row_bytes` out of `data`, whose rows are `padded_row` bytes apart,
/// dropping the padding. Appended to spare capacity: zero-filling first costs as much as the copy.
pub(crate) fn remove_padding(
    data: &[u8],
    row_bytes: usize,
    padded_row: usize,
    rows: usize,
) -> Vec<u8> {
    let mut out = Vec::with_capacity(row_bytes * rows);
    for row in data.chunks_exact(padded_row).take(rows) {
        out.extend_from_slice(&row[..row_bytes]);
    }
    out
}

/// As [`remove_padding`], decoding native-order 32-bit texels byte-wise (the mapped slice may
/// be unaligned, so it is never cast), into `out` in place of what it held. Reusing `out`
/// matters: a fresh image-sized allocation is fresh pages, and faulting them in costs several
/// times the copy (Python's allocator pattern hands such buffers back to the system each
/// frame).
pub(crate) fn u32_rows_into(
    data: &[u8],
    row_bytes: usize,
    padded_row: usize,
    rows: usize,
    out: &mut Vec<u32>,
) {
    out.clear();
    out.reserve(row_bytes / 4 * rows);
    for row in data.chunks_exact(padded_row).take(rows) {
        out.extend(
            row[..row_bytes]
                .chunks_exact(4)
                .map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]])),
        );
    }
}

/// A reusable staging buffer for one texture at a time. The copy asks for the buffer to be
/// mapped as soon as its submission completes, so one poll covers the work and the mapping.
#[derive(Debug, Default)]
pub(crate) struct Readback {
    buffer: Option<wgpu::Buffer>,
    /// The copy waiting to be read: its size and the map callback's result.
    pending: Option<Pending>,
}

#[derive(Debug)]
struct Pending {
    width: u32,
    height: u32,
    bytes_per_pixel: u32,
    /// In a mutex only so that renderers are `Sync`; it is taken apart, never locked.
    mapped: Mutex<mpsc::Receiver<std::result::Result<(), wgpu::BufferAsyncError>>>,
}

impl Readback {
    /// Records a copy of the whole of `texture` (one mip, one layer) into the staging buffer,
    /// to be mapped when `encoder`'s submission completes.
    pub fn copy(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        texture: &wgpu::Texture,
        bytes_per_pixel: u32,
    ) {
        let (width, height) = (texture.width(), texture.height());
        let padded = padded_bytes_per_row(width, bytes_per_pixel);
        let size = padded as u64 * height as u64;
        // A copy that was never read (its frame failed) may have left the buffer mapped, or
        // waiting to be: start afresh rather than guess which.
        if self.pending.take().is_some() {
            self.buffer = None;
        }
        if self.buffer.as_ref().is_none_or(|b| b.size() < size) {
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("readback"),
                size,
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            }));
        }
        let Some(buffer) = &self.buffer else { return };
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        let (sender, mapped) = mpsc::channel();
        encoder.map_buffer_on_submit(buffer, wgpu::MapMode::Read, ..size, move |result| {
            // The receiver is dropped only when a newer copy replaces this one.
            let _ = sender.send(result);
        });
        self.pending = Some(Pending {
            width,
            height,
            bytes_per_pixel,
            mapped: Mutex::new(mapped),
        });
    }

    /// The copied RGBA8 pixels, tight rows top first (after the copy's submission).
    pub fn read_bytes(&mut self, context: &RenderContext) -> Result<Vec<u8>> {
        self.read_with(context, remove_padding)
    }

    /// The copied 32-bit texels (R32Uint ids), native byte order like the GPU's, tight rows,
    /// into `out` in place of what it held.
    pub fn read_u32s_into(&mut self, context: &RenderContext, out: &mut Vec<u32>) -> Result<()> {
        self.read_with(context, |data, row, padded, rows| {
            u32_rows_into(data, row, padded, rows, out)
        })
    }

    /// Waits for the mapping (polling only if the caller has not already waited for the
    /// submission) and hands `take` the mapped bytes, the tight and padded row lengths and the
    /// row count.
    fn read_with<T>(
        &mut self,
        context: &RenderContext,
        take: impl FnOnce(&[u8], usize, usize, usize) -> T,
    ) -> Result<T> {
        let (Some(buffer), Some(pending)) = (&self.buffer, self.pending.take()) else {
            return Err(Error::Readback("nothing was copied".into()));
        };
        let receiver = pending
            .mapped
            .into_inner()
            .unwrap_or_else(PoisonError::into_inner);
        let mapped = match receiver.try_recv() {
            Ok(result) => result,
            Err(mpsc::TryRecvError::Empty) => {
                context.wait()?;
                // Another thread polling the same device may be running the callback now.
                receiver
                    .recv_timeout(MAP_TIMEOUT)
                    .map_err(|_| Error::Readback("the buffer was not mapped in time".into()))?
            }
            Err(mpsc::TryRecvError::Disconnected) => {
                return Err(Error::Readback("the map callback was dropped".into()))
            }
        };
        mapped.map_err(|e| Error::Readback(e.to_string()))?;
        let row = (pending.width * pending.bytes_per_pixel) as usize;
        let padded = padded_bytes_per_row(pending.width, pending.bytes_per_pixel) as usize;
        let height = pending.height as usize;
        let taken = buffer
            .get_mapped_range(..(padded * height) as u64)
            .map(|view| take(&view, row, padded, height));
        // Unmapped whatever happened, so the next copy finds the buffer idle.
        buffer.unmap();
        taken.map_err(|e| Error::Readback(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_padded_to_256_bytes_and_unpadded_back() {
        assert_eq!(padded_bytes_per_row(1, 4), 256);
        assert_eq!(padded_bytes_per_row(64, 4), 256);
        assert_eq!(padded_bytes_per_row(65, 4), 512);
        let padded: Vec<u8> = (0..2)
            .flat_map(|r| (0..8).map(move |i| r * 10 + i))
            .collect();
        assert_eq!(remove_padding(&padded, 3, 8, 2), [0, 1, 2, 10, 11, 12]);
        assert_eq!(remove_padding(&padded, 8, 8, 2), padded);
        assert_eq!(remove_padding(&padded, 3, 8, 1), [0, 1, 2]);
        let word = |r: u8, i: u8| {
            u32::from_ne_bytes([r * 10 + i, r * 10 + i + 1, r * 10 + i + 2, r * 10 + i + 3])
        };
        let mut out = vec![7; 9];
        u32_rows_into(&padded, 4, 8, 2, &mut out);
        assert_eq!(out, [word(0, 0), word(1, 0)]);
        u32_rows_into(&padded, 8, 8, 2, &mut out);
        assert_eq!(out, [word(0, 0), word(0, 4), word(1, 0), word(1, 4)]);
    }
}
