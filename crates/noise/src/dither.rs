//! Ordered dithering with a mask, in exact integer arithmetic so the GPU's `dither` shader
//! (`shaders/dither.wgsl`) gives the same bytes: each pixel's grey g (0..=255) is rounded up
//! to the next of `levels` evenly spaced levels where its remainder exceeds the mask's
//! threshold there, the mask tiled over the picture.
//!
//! With q = g (L - 1), base = q / 255 (at most L - 2) and rem = q - 255 base, the pixel takes
//! level base + 1 when rem / 255 > (t + 1/2) / 65536, t the mask's 16-bit threshold; that is
//! rem * 131072 > (2 t + 1) * 255, both sides below 2^26, so 32-bit integers hold it.

use crate::error::{NoiseError, Result};

/// An 8-bit grey picture, row by row.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grey {
    /// Pixels a row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `width * height` values, x fastest.
    pub values: Vec<u8>,
}

/// A mask's thresholds, 16 bits each: a pixel of threshold t is set at grey levels above
/// (t + 1/2) / 65536.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Thresholds {
    /// Pixels a row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `width * height` thresholds, x fastest.
    pub values: Vec<u16>,
}

fn check_size(what: &'static str, w: usize, h: usize, len: usize) -> Result<()> {
    if w == 0 || h == 0 || len != w * h {
        return Err(NoiseError::Mismatch {
            what,
            detail: format!("{len} values for {w}x{h} pixels"),
        });
    }
    Ok(())
}

/// Checks a dither's inputs: the level count, the sizes, a mask no larger than the picture.
///
/// # Errors
/// [`NoiseError::Levels`] outside 2..=256; [`NoiseError::Mismatch`] for a mask wider or taller
/// than the picture (a mask is a tile of it) or values that do not fill their size.
pub fn check_dither(image: &Grey, mask: &Thresholds, levels: u32) -> Result<()> {
    if !(2..=256).contains(&levels) {
        return Err(NoiseError::Levels(levels));
    }
    check_size("picture", image.width, image.height, image.values.len())?;
    check_size("mask", mask.width, mask.height, mask.values.len())?;
    if mask.width > image.width || mask.height > image.height {
        return Err(NoiseError::Mismatch {
            what: "mask",
            detail: format!(
                "is {}x{}, larger than the picture's {}x{}: a mask must be no larger than the \
                 picture it tiles",
                mask.width, mask.height, image.width, image.height
            ),
        });
    }
    Ok(())
}

/// One pixel: grey `g`, threshold `t`, `levels` levels; the output byte (the levels spread
/// over 0..=255). The CPU twin of the shader's per-pixel rule.
#[must_use]
pub fn dither_pixel(g: u8, t: u16, levels: u32) -> u8 {
    let top = levels - 1;
    let q = u32::from(g) * top;
    let base = (q / 255).min(top - 1);
    let rem = q - 255 * base;
    let level = base + u32::from(rem * 131_072 > (2 * u32::from(t) + 1) * 255);
    ((level * 255 + top / 2) / top) as u8
}

/// The picture `image` dithered to `levels` grey levels (2 to 256) with `mask` tiled over it;
/// one byte a pixel. The CPU twin of `poisson_gpu::dither`.
///
/// # Errors
/// As [`check_dither`].
pub fn dither(image: &Grey, mask: &Thresholds, levels: u32) -> Result<Vec<u8>> {
    check_dither(image, mask, levels)?;
    let mut out = Vec::with_capacity(image.values.len());
    for y in 0..image.height {
        let mrow = (y % mask.height) * mask.width;
        for x in 0..image.width {
            let t = mask.values[mrow + x % mask.width];
            out.push(dither_pixel(image.values[y * image.width + x], t, levels));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(w: usize, h: usize, v: u8) -> Grey {
        Grey {
            width: w,
            height: h,
            values: vec![v; w * h],
        }
    }

    #[test]
    fn a_grey_dithers_to_its_share_of_white() {
        let settings = crate::Settings::new(&[16, 16], crate::Kind::VoidCluster).unwrap();
        let mask = crate::generate(&settings, 1).unwrap().thresholds().unwrap();
        for (g, want) in [(0u8, 0usize), (64, 64), (128, 128), (255, 256)] {
            let out = dither(&flat(16, 16, g), &mask, 2).unwrap();
            let white = out.iter().filter(|&&v| v == 255).count();
            assert!(
                white.abs_diff(want) <= 1,
                "grey {g}: {white} white, want {want}"
            );
        }
    }

    #[test]
    fn levels_are_spread_and_exact_at_the_ends() {
        for levels in [2u32, 3, 4, 17, 256] {
            for t in [0u16, 1, 32767, 65535] {
                assert_eq!(dither_pixel(0, t, levels), 0);
                assert_eq!(dither_pixel(255, t, levels), 255);
            }
        }
        // 256 levels: every grey is a level of its own, whatever the threshold.
        for g in 0..=255u8 {
            assert_eq!(dither_pixel(g, 40000, 256), g);
        }
    }

    #[test]
    fn bad_levels_and_sizes_are_named() {
        let m = Thresholds {
            width: 4,
            height: 4,
            values: vec![0; 16],
        };
        assert_eq!(dither(&flat(8, 8, 9), &m, 1), Err(NoiseError::Levels(1)));
        let e = dither(&flat(3, 8, 9), &m, 2).unwrap_err().to_string();
        assert!(
            e.contains("mask") && e.contains("4x4") && e.contains("3x8"),
            "{e}"
        );
    }
}
