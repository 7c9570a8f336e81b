//! Variable-density Poisson-disk masks on a pixel grid, the sampling pattern of compressed
//! sensing MRI: the discrete Bridson variant of sigpy 0.1.27's `sigpy.mri.poisson`
//! (`sigpy/mri/samp.py`), so that a drop-in for it samples the same densities.
//!
//! The rule, as sigpy's: every sample sits on a pixel (its integer coordinates); each pixel
//! has its own radii along x and y; a candidate is drawn around an active sample at a
//! distance `sqrt(3u + 1)` times the active sample's radii (uniform in area over the
//! annulus r..2r) in a uniform direction, and is kept when no sampled pixel `p` within the
//! window of the candidate's radii has `((qx - px) / rx(p))^2 + ((qy - py) / ry(p))^2 < 1`;
//! it then marks the pixel it falls in (a candidate in a pixel already sampled fails). A
//! sample retires after `k` failed candidates. The random numbers are this crate's [`Rng`], so a seed gives the same mask everywhere.

use poisson_geom::error::{Error, Result};
use poisson_geom::rng::Rng;

/// The grid and its radii, in pixels: `width * height` values each, x fastest.
#[derive(Debug, Clone, Copy)]
pub struct PixelRadii<'a> {
    /// Pixels a row (x).
    pub width: usize,
    /// Rows (y).
    pub height: usize,
    /// Each pixel's radius along x.
    pub x: &'a [f64],
    /// Each pixel's radius along y.
    pub y: &'a [f64],
}

impl PixelRadii<'_> {
    fn check(&self) -> Result<()> {
        let n = self.width.saturating_mul(self.height);
        if self.width == 0 || self.height == 0 || n == usize::MAX {
            return Err(Error::parameter_error(
                "shape",
                format!(
                    "must be at least 1x1 pixels, got {}x{}",
                    self.height, self.width
                ),
            ));
        }
        for (name, r) in [("radius_x", self.x), ("radius_y", self.y)] {
            if r.len() != n {
                return Err(Error::parameter_error(
                    name,
                    format!("must hold {n} values (one a pixel), got {}", r.len()),
                ));
            }
            if let Some(bad) = r.iter().find(|v| !(v.is_finite() && **v >= 1.0)) {
                return Err(Error::parameter_error(
                    name,
                    format!("must be finite numbers >= 1 (pixels), got {bad}"),
                ));
            }
        }
        Ok(())
    }
}

/// A variable-density Poisson-disk mask: `true` for each sampled pixel (x fastest), made by
/// the rule of the module's documentation with `k` candidates a sample and `seed`.
///
/// # Errors
/// [`Error::Parameter`] naming `shape`, `radius_x`, `radius_y` or `k`.
pub fn pixel_mask(radii: PixelRadii<'_>, k: usize, seed: u64) -> Result<Vec<bool>> {
    radii.check()?;
    if k == 0 {
        return Err(Error::InvalidK(0));
    }
    let (w, h) = (radii.width, radii.height);
    let mut grid = Sampled::new(radii);
    let mut rng = Rng::new(seed);
    let pick = |rng: &mut Rng, n: usize| ((rng.next_f64() * n as f64) as usize).min(n - 1);
    let mut active = vec![(pick(&mut rng, w), pick(&mut rng, h))];
    // sigpy marks no pixel for its first active sample; neither does this. A candidate that
    // keeps its distance from every sampled pixel's corner may still fall in a sampled pixel;
    // sigpy then makes that pixel active again (its run ends when the active list holds as
    // many entries as pixels), where this counts it a failed candidate: the same masks'
    // densities in a fraction of the time where the radius is near a pixel.
    while let Some(i) = (!active.is_empty()).then(|| pick(&mut rng, active.len())) {
        let (px, py) = active[i];
        let (rx, ry) = (radii.x[py * w + px], radii.y[py * w + px]);
        let mut placed = None;
        for _ in 0..k {
            let v = (rng.next_f64() * 3.0 + 1.0).sqrt();
            let t = core::f64::consts::TAU * rng.next_f64();
            let (sin, cos) = libm::sincos(t);
            let qx = px as f64 + v * rx * cos;
            let qy = py as f64 + v * ry * sin;
            if !(qx >= 0.0 && qx < w as f64 && qy >= 0.0 && qy < h as f64) {
                continue;
            }
            let (x, y) = (qx as usize, qy as usize);
            if !grid.mask[y * w + x] && grid.free((qx, qy), (rx, ry)) {
                placed = Some((x, y));
                break;
            }
        }
        match placed {
            Some((x, y)) => {
                grid.mark(x, y);
                active.push((x, y));
            }
            None => {
                active.swap_remove(i);
            }
        }
    }
    Ok(grid.mask)
}

/// Side of a bucket of the sampled pixels' index, in pixels.
const BUCKET: usize = 8;
/// Windows of at most this many pixels are scanned pixel by pixel, larger ones bucket by
/// bucket (the same answer: only sampled pixels count).
const SCAN: usize = 4 * BUCKET * BUCKET;

/// The sampled pixels: a mask, and their coordinates by bucket of `BUCKET` x `BUCKET`
/// pixels; each pixel's inverse radii, so the ellipse test multiplies.
struct Sampled {
    mask: Vec<bool>,
    width: usize,
    height: usize,
    cols: usize,
    buckets: Vec<Vec<(u32, u32)>>,
    inverse: Vec<(f64, f64)>,
}

impl Sampled {
    fn new(radii: PixelRadii<'_>) -> Self {
        let (width, height) = (radii.width, radii.height);
        let cols = width.div_ceil(BUCKET);
        Self {
            mask: vec![false; width * height],
            width,
            height,
            cols,
            buckets: vec![Vec::new(); cols * height.div_ceil(BUCKET)],
            inverse: radii
                .x
                .iter()
                .zip(radii.y)
                .map(|(x, y)| (1.0 / x, 1.0 / y))
                .collect(),
        }
    }

    fn mark(&mut self, x: usize, y: usize) {
        self.mask[y * self.width + x] = true;
        self.buckets[(y / BUCKET) * self.cols + x / BUCKET].push((x as u32, y as u32));
    }

    /// Whether the sampled pixel `(x, y)` holds `q` inside its ellipse.
    fn holds(&self, x: usize, y: usize, q: (f64, f64)) -> bool {
        let (ix, iy) = self.inverse[y * self.width + x];
        let dx = (q.0 - x as f64) * ix;
        let dy = (q.1 - y as f64) * iy;
        dx * dx + dy * dy < 1.0
    }

    /// Whether no sampled pixel in the window of `r` around `q` holds `q` inside its own
    /// ellipse.
    fn free(&self, q: (f64, f64), r: (f64, f64)) -> bool {
        let w = self.width;
        let x0 = (q.0 - r.0).max(0.0) as usize;
        let x1 = ((q.0 + r.0 + 1.0) as usize).min(w);
        let y0 = (q.1 - r.1).max(0.0) as usize;
        let y1 = ((q.1 + r.1 + 1.0) as usize).min(self.height);
        if (x1 - x0) * (y1 - y0) <= SCAN {
            for y in y0..y1 {
                let row = &self.mask[y * w + x0..y * w + x1];
                for (x, _) in (x0..).zip(row).filter(|(_, m)| **m) {
                    if self.holds(x, y, q) {
                        return false;
                    }
                }
            }
            return true;
        }
        for by in y0 / BUCKET..=(y1 - 1) / BUCKET {
            for bx in x0 / BUCKET..=(x1 - 1) / BUCKET {
                for &(x, y) in &self.buckets[by * self.cols + bx] {
                    let (x, y) = (x as usize, y as usize);
                    if (x0..x1).contains(&x) && (y0..y1).contains(&y) && self.holds(x, y, q) {
                        return false;
                    }
                }
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn uniform(w: usize, h: usize, r: f64) -> Vec<f64> {
        vec![r; w * h]
    }

    #[test]
    fn samples_keep_their_ellipses_and_fill_the_grid() {
        let (w, h) = (64, 48);
        let (rx, ry) = (uniform(w, h, 3.0), uniform(w, h, 2.0));
        let radii = PixelRadii {
            width: w,
            height: h,
            x: &rx,
            y: &ry,
        };
        let mask = pixel_mask(radii, 30, 7).unwrap();
        let pts: Vec<(f64, f64)> = (0..w * h)
            .filter(|&i| mask[i])
            .map(|i| ((i % w) as f64, (i / w) as f64))
            .collect();
        // A candidate lands less than a pixel on each axis nearer than its radii once floored.
        let slack = (1.0f64 / 9.0 + 0.25).sqrt();
        for (a, p) in pts.iter().enumerate() {
            for q in &pts[a + 1..] {
                let (dx, dy) = ((p.0 - q.0) / 3.0, (p.1 - q.1) / 2.0);
                let d = (dx * dx + dy * dy).sqrt();
                assert!(d > 1.0 - slack, "{p:?} {q:?}: {d}");
            }
        }
        // Ellipses of 3x2 pixels: about a pixel in ten to a pixel in four is sampled.
        let share = pts.len() as f64 / (w * h) as f64;
        assert!((0.08..0.25).contains(&share), "{share}");
        assert_eq!(
            pixel_mask(radii, 30, 7).unwrap(),
            mask,
            "the same seed, the same mask"
        );
        assert_ne!(pixel_mask(radii, 30, 8).unwrap(), mask);
    }

    #[test]
    fn a_radius_of_one_pixel_ends_and_samples_most_pixels() {
        // At one pixel most candidates fall on sampled pixels: they fail, and the run ends.
        let r = uniform(64, 48, 1.0);
        let radii = PixelRadii {
            width: 64,
            height: 48,
            x: &r,
            y: &r,
        };
        let mask = pixel_mask(radii, 30, 1).unwrap();
        let share = mask.iter().filter(|&&m| m).count() as f64 / mask.len() as f64;
        assert!(share > 0.6, "{share}");
    }

    #[test]
    fn bad_radii_are_named() {
        let r = uniform(4, 4, 1.0);
        let short = [1.0; 3];
        let e = pixel_mask(
            PixelRadii {
                width: 4,
                height: 4,
                x: &r,
                y: &short,
            },
            30,
            0,
        )
        .unwrap_err();
        assert_eq!(e.parameter(), Some("radius_y"));
        let half = uniform(4, 4, 0.5);
        let e = pixel_mask(
            PixelRadii {
                width: 4,
                height: 4,
                x: &half,
                y: &r,
            },
            30,
            0,
        )
        .unwrap_err();
        assert_eq!(e.parameter(), Some("radius_x"), "{e}");
        let e = pixel_mask(
            PixelRadii {
                width: 0,
                height: 4,
                x: &[],
                y: &[],
            },
            30,
            0,
        )
        .unwrap_err();
        assert_eq!(e.parameter(), Some("shape"));
    }
}
