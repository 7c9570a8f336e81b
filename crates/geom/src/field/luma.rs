//! A picture's luminance, the value a picture field maps to a radius.

use crate::error::{Error, Result};

/// A picture's luminance, `v` in `[0, 1]` per pixel, row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Luma {
    width: usize,
    height: usize,
    values: Vec<f64>,
}

impl Luma {
    /// From `width * height` values in `[0, 1]`, row by row from the top.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`image`) for an empty picture, a length that is not
    /// `width * height`, or a value outside `[0, 1]` (NaN included).
    pub fn new(width: usize, height: usize, values: Vec<f64>) -> Result<Self> {
        if width == 0 || height == 0 {
            return Err(Error::parameter_error(
                "image",
                format!("must have at least one pixel, got {width}x{height}"),
            ));
        }
        if width.checked_mul(height) != Some(values.len()) {
            return Err(Error::parameter_error(
                "image",
                format!(
                    "of {width}x{height} pixels needs {} values, got {}",
                    width.saturating_mul(height),
                    values.len()
                ),
            ));
        }
        if let Some(i) = values.iter().position(|v| !(0.0..=1.0).contains(v)) {
            return Err(Error::parameter_error(
                "image",
                format!(
                    "values must be in [0, 1], got {} at pixel ({}, {})",
                    values[i],
                    i % width,
                    i / width
                ),
            ));
        }
        Ok(Self {
            width,
            height,
            values,
        })
    }

    /// From 8-bit grey pixels: `v = g / 255`.
    ///
    /// # Errors
    /// As [`Luma::new`].
    pub fn from_grey8(width: usize, height: usize, pixels: &[u8]) -> Result<Self> {
        Self::new(
            width,
            height,
            pixels.iter().map(|&g| f64::from(g) / 255.0).collect(),
        )
    }

    /// From 8-bit RGB pixels (3 bytes each) through the Rec. 709 weights:
    /// `v = (0.2126 R + 0.7152 G + 0.0722 B) / 255`, on the stored values as they are (no
    /// transfer function is undone).
    ///
    /// # Errors
    /// As [`Luma::new`]; the length must be `3 * width * height`.
    pub fn from_rgb8(width: usize, height: usize, pixels: &[u8]) -> Result<Self> {
        if !pixels.len().is_multiple_of(3) {
            return Err(Error::parameter_error(
                "image",
                format!("RGB data must have 3 bytes a pixel, got {}", pixels.len()),
            ));
        }
        Self::new(width, height, pixels.chunks_exact(3).map(rec709).collect())
    }

    /// Width in pixels.
    #[must_use]
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in pixels.
    #[must_use]
    pub fn height(&self) -> usize {
        self.height
    }

    /// The value of pixel `(x, y)`, `y = 0` the top row.
    #[must_use]
    pub fn pixel(&self, x: usize, y: usize) -> f64 {
        self.values[y * self.width + x]
    }

    /// The value at `(u, v)` in `[0, 1]^2` over the picture, `v = 1` the top edge: bilinear
    /// between pixel centres (pixel `i` is centred at `(i + 0.5) / width`), clamped to the edge
    /// pixels beyond the outer centres.
    #[must_use]
    pub fn sample(&self, u: f64, v: f64) -> f64 {
        let (x0, x1, tx) = lerp_axis(u, self.width);
        let (y0, y1, ty) = lerp_axis(1.0 - v, self.height);
        let row = |y: usize| {
            let a = self.values[y * self.width + x0];
            let b = self.values[y * self.width + x1];
            a + (b - a) * tx
        };
        let (a, b) = (row(y0), row(y1));
        a + (b - a) * ty
    }
}

/// The Rec. 709 luma weights of red, green and blue (ITU-R BT.709, item 3.2): the one place
/// they are written ([`Luma::from_rgb8`], the viewer's masks and Python's RGB pictures use
/// them).
pub const REC709: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// Rec. 709 luma of one RGB pixel, in [0, 1]; a grey one's value exactly.
fn rec709(p: &[u8]) -> f64 {
    // A grey pixel is its value exactly, as the same picture stored as grey gives it.
    if p[0] == p[1] && p[1] == p[2] {
        return f64::from(p[0]) / 255.0;
    }
    let [r, g, b] = REC709;
    let v = (r * f64::from(p[0]) + g * f64::from(p[1]) + b * f64::from(p[2])) / 255.0;
    v.clamp(0.0, 1.0)
}

/// The two pixels and the weight of the second for position `t` in [0, 1] over `n` pixels.
fn lerp_axis(t: f64, n: usize) -> (usize, usize, f64) {
    let x = t * n as f64 - 0.5;
    let max = (n - 1) as f64;
    let x = if x.is_nan() { 0.0 } else { x.clamp(0.0, max) };
    let i = (x.floor() as usize).min(n - 1);
    (i, (i + 1).min(n - 1), x - i as f64)
}
