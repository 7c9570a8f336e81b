//! Ordered dithering with a mask: each pixel's grey is rounded up to the next of `levels`
//! evenly spaced levels where its remainder exceeds the mask's threshold there, the mask
//! tiled over the picture.

use crate::error::{NoiseError, Result};

/// A grey plane: `values` row by row, each in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct Plane {
    /// Pixels a row.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `width * height` values, x fastest.
    pub values: Vec<f32>,
}

/// The picture `image` dithered to `levels` grey levels (2 to 256) with the thresholds of
/// `mask`, tiled; the result is one byte a pixel, the levels spread over 0..=255.
///
/// # Errors
/// [`NoiseError::Levels`] outside 2..=256; [`NoiseError::Mismatch`] for a mask wider or
/// taller than the picture (a mask is a tile of it) or planes whose values do not match their
/// size.
pub fn dither(image: &Plane, mask: &Plane, levels: u32) -> Result<Vec<u8>> {
    if !(2..=256).contains(&levels) {
        return Err(NoiseError::Levels(levels));
    }
    for (what, p) in [("picture", image), ("mask", mask)] {
        if p.width == 0 || p.height == 0 || p.values.len() != p.width * p.height {
            return Err(NoiseError::Mismatch {
                what,
                detail: format!(
                    "{} values for {}x{} pixels",
                    p.values.len(),
                    p.width,
                    p.height
                ),
            });
        }
    }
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
    let top = f64::from(levels - 1);
    let mut out = Vec::with_capacity(image.values.len());
    for y in 0..image.height {
        let mrow = (y % mask.height) * mask.width;
        for x in 0..image.width {
            let g = f64::from(image.values[y * image.width + x].clamp(0.0, 1.0));
            let q = g * top;
            let base = q.floor().min(top - 1.0);
            let level = base
                + f64::from(u8::from(
                    q - base > f64::from(mask.values[mrow + x % mask.width]),
                ));
            out.push((level * 255.0 / top).round() as u8);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flat(w: usize, h: usize, v: f32) -> Plane {
        Plane {
            width: w,
            height: h,
            values: vec![v; w * h],
        }
    }

    #[test]
    fn a_grey_dithers_to_its_share_of_white() {
        let mask = crate::generate(
            &crate::Settings::new(&[16, 16], crate::Kind::VoidCluster).unwrap(),
            1,
        )
        .unwrap()
        .plane()
        .unwrap();
        for (g, want) in [(0.0f32, 0usize), (0.25, 64), (0.5, 128), (1.0, 256)] {
            let out = dither(&flat(16, 16, g), &mask, 2).unwrap();
            assert_eq!(out.iter().filter(|&&v| v == 255).count(), want, "grey {g}");
        }
    }

    #[test]
    fn bad_levels_and_sizes_are_named() {
        let m = flat(4, 4, 0.5);
        assert_eq!(dither(&flat(8, 8, 0.5), &m, 1), Err(NoiseError::Levels(1)));
        let e = dither(&flat(3, 8, 0.5), &m, 2).unwrap_err().to_string();
        assert!(
            e.contains("mask") && e.contains("4x4") && e.contains("3x8"),
            "{e}"
        );
    }
}
