//! GIF encoding with one fixed global palette: a 6 x 6 x 6 colour cube and
//! 39 greys, index 255 transparent. Each pixel maps to its palette entry by
//! arithmetic (no per-frame quantizer: fast, and the same bytes for the same
//! frames); each frame after the first is the rectangle that changed, its
//! unchanged pixels transparent, so the file stays small.

use std::io::Write;

use gif::{DisposalMethod, Encoder, Frame, Repeat};

/// The transparent index: "as in the previous frame".
const TRANSPARENT: u8 = 255;
/// Index of the first grey.
const GREYS: u8 = 216;
const N_GREYS: u32 = 39;

/// The global palette, RGB.
pub fn palette() -> Vec<u8> {
    let mut p = Vec::with_capacity(3 * 256);
    for r in 0..6u32 {
        for g in 0..6u32 {
            for b in 0..6u32 {
                p.extend([r, g, b].map(|c| (c * 51) as u8));
            }
        }
    }
    for k in 0..N_GREYS {
        let l = (k * 255 / (N_GREYS - 1)) as u8;
        p.extend([l, l, l]);
    }
    p.extend([255, 0, 255]);
    p
}

/// The palette index of an RGB colour: a grey for near-greys (text's
/// anti-aliased edges), else the nearest cube colour. Exact for the cube's
/// colours (components multiples of 51), which the drawing uses.
pub fn index_of(r: u8, g: u8, b: u8) -> u8 {
    let (lo, hi) = (r.min(g).min(b), r.max(g).max(b));
    let cube = |c: u8| (c as u32 * 5 + 127) / 255;
    let exact = [r, g, b].iter().all(|&c| c % 51 == 0);
    if hi - lo <= 12 && !exact {
        let l = (r as u32 + g as u32 + b as u32) / 3;
        return GREYS + ((l * (N_GREYS - 1) + 127) / 255) as u8;
    }
    (36 * cube(r) + 6 * cube(g) + cube(b)) as u8
}

/// Writes frames of one size into a GIF, `delay` hundredths of a second
/// each, looping.
pub struct GifWriter<W: Write> {
    encoder: Encoder<W>,
    size: (u16, u16),
    delay: u16,
    previous: Option<Vec<u8>>,
}

impl<W: Write> GifWriter<W> {
    pub fn new(w: W, size: (u32, u32), delay: u16) -> Result<GifWriter<W>, String> {
        let size = (
            u16::try_from(size.0).map_err(|_| "too wide".to_string())?,
            u16::try_from(size.1).map_err(|_| "too high".to_string())?,
        );
        let mut encoder = Encoder::new(w, size.0, size.1, &palette()).map_err(gif_err)?;
        encoder.set_repeat(Repeat::Infinite).map_err(gif_err)?;
        Ok(GifWriter {
            encoder,
            size,
            delay,
            previous: None,
        })
    }

    /// Adds a frame of RGB pixels (`size` of [`GifWriter::new`]).
    pub fn frame(&mut self, rgb: &[u8]) -> Result<(), String> {
        let (w, h) = (self.size.0 as usize, self.size.1 as usize);
        assert_eq!(rgb.len(), 3 * w * h, "one RGB frame");
        let indices: Vec<u8> = rgb
            .chunks_exact(3)
            .map(|c| index_of(c[0], c[1], c[2]))
            .collect();
        let frame = match &self.previous {
            None => Frame {
                width: self.size.0,
                height: self.size.1,
                buffer: indices.as_slice().into(),
                ..Frame::default()
            },
            Some(prev) => changed_rectangle(prev, &indices, w, h),
        };
        let frame = Frame {
            delay: self.delay,
            dispose: DisposalMethod::Keep,
            ..frame
        };
        self.encoder.write_frame(&frame).map_err(gif_err)?;
        self.previous = Some(indices);
        Ok(())
    }

    pub fn finish(self) -> Result<W, String> {
        self.encoder.into_inner().map_err(gif_err)
    }
}

/// The smallest rectangle holding every changed pixel (one pixel if none
/// changed), its unchanged pixels transparent.
fn changed_rectangle(prev: &[u8], now: &[u8], w: usize, h: usize) -> Frame<'static> {
    let (mut x0, mut y0, mut x1, mut y1) = (w, h, 0, 0);
    for y in 0..h {
        let (a, b) = (&prev[y * w..(y + 1) * w], &now[y * w..(y + 1) * w]);
        if a == b {
            continue;
        }
        let first = a.iter().zip(b).position(|(p, q)| p != q).unwrap_or(0);
        let last = w - 1 - a.iter().zip(b).rev().position(|(p, q)| p != q).unwrap_or(0);
        (x0, x1, y0, y1) = (x0.min(first), x1.max(last), y0.min(y), y1.max(y));
    }
    if x0 > x1 {
        (x0, y0, x1, y1) = (0, 0, 0, 0);
    }
    let mut buffer = Vec::with_capacity((x1 - x0 + 1) * (y1 - y0 + 1));
    for y in y0..=y1 {
        for x in x0..=x1 {
            let i = y * w + x;
            buffer.push(if prev[i] == now[i] {
                TRANSPARENT
            } else {
                now[i]
            });
        }
    }
    Frame {
        left: x0 as u16,
        top: y0 as u16,
        width: (x1 - x0 + 1) as u16,
        height: (y1 - y0 + 1) as u16,
        transparent: Some(TRANSPARENT),
        buffer: buffer.into(),
        ..Frame::default()
    }
}

fn gif_err(e: gif::EncodingError) -> String {
    format!("encoding the GIF: {e}")
}

#[cfg(test)]
mod tests {
    use super::{index_of, palette};

    /// The drawing's colours (cube colours) map to themselves; a grey to a grey.
    #[test]
    fn cube_colours_are_exact() {
        let p = palette();
        assert_eq!(p.len(), 768);
        for c in [(0, 0, 0), (255, 255, 255), (204, 51, 0), (0, 102, 204)] {
            let i = index_of(c.0, c.1, c.2) as usize;
            assert_eq!((p[3 * i], p[3 * i + 1], p[3 * i + 2]), c);
        }
        assert!(index_of(120, 121, 119) >= 216);
    }
}
