//! Seam detection: the periodogram of a set's marginal density along one axis.
//!
//! A set assembled from pieces that did not see each other carries lines of extra or missing
//! samples along the pieces' edges. Projected onto an axis across them, those lines are
//! spikes in the marginal density, whose periodogram is flat over every frequency, while a
//! well-spread set's marginal is smoother than white noise at periods above its radius.

/// The mean periodogram of the marginal density of `coords` along `axis`, over periods
/// from 2r to a quarter of the interior's length: counts in whole bins of r/2 from `lo + 2r`
/// to at most `hi - 2r` (the box's edges, which Bridson crowds, left out), normalised so that
/// white noise (independent uniform points) gives 1. `None` when the interior holds fewer
/// than 16 bins or no point.
///
/// On one grid, Bridson gives about 0.15 in 2D; a union of pieces made independently gives
/// about 1 (`cargo run --release -p poisson-measure --example seams`).
///
/// ```
/// use poisson_core::Sampler;
/// use poisson_measure::marginal_periodogram;
/// let pts = Sampler::<2>::new(0.01).with_seed(1).generate().unwrap();
/// let flat: Vec<f64> = pts.iter().flatten().copied().collect();
/// let p = marginal_periodogram(&flat, 2, 0, 0.01, (0.0, 1.0)).unwrap();
/// assert!(p < 0.5, "{p}");
/// ```
#[must_use]
pub fn marginal_periodogram(
    coords: &[f64],
    dim: usize,
    axis: usize,
    r: f64,
    (lo, hi): (f64, f64),
) -> Option<f64> {
    if dim == 0 || axis >= dim || !(r > 0.0) || !r.is_finite() {
        return None;
    }
    let (a, b) = (lo + 2.0 * r, hi - 2.0 * r);
    let width = 0.5 * r;
    let bins = libm::floor((b - a) / width);
    if !(bins >= 16.0) || bins > 1e8 {
        return None;
    }
    let bins = bins as usize;
    // Whole bins only: the remainder past the last would make it wider than the others.
    let b = a + bins as f64 * width;
    let mut counts = vec![0.0f64; bins];
    let mut total = 0.0;
    for p in coords.chunks_exact(dim) {
        let x = p[axis];
        if x >= a && x < b {
            let i = (((x - a) / width) as usize).min(bins - 1);
            counts[i] += 1.0;
            total += 1.0;
        }
    }
    if total == 0.0 {
        return None;
    }
    let mean = total / bins as f64;
    // Frequency f (cycles over the interior) has period len / f: 2r <= len / f <= len / 4.
    let len = bins as f64 * width;
    let f_lo = 4usize;
    let f_hi = libm::floor(len / (2.0 * r)) as usize;
    if f_hi < f_lo {
        return None;
    }
    let mut sum = 0.0;
    for f in f_lo..=f_hi {
        // A rotating phasor instead of a sine per bin.
        let (s, c) = libm::sincos(-core::f64::consts::TAU * f as f64 / bins as f64);
        let (mut wr, mut wi) = (1.0f64, 0.0f64);
        let (mut re, mut im) = (0.0, 0.0);
        for &n in &counts {
            let v = n - mean;
            re += v * wr;
            im += v * wi;
            (wr, wi) = (wr * c - wi * s, wr * s + wi * c);
        }
        sum += (re * re + im * im) / total;
    }
    Some(sum / (f_hi - f_lo + 1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use poisson_core::Rng;

    #[test]
    fn white_noise_gives_one() {
        let mut rng = Rng::new(5);
        let coords: Vec<f64> = (0..400_000).map(|_| rng.next_f64()).collect();
        let p = marginal_periodogram(&coords, 2, 1, 0.002, (0.0, 1.0)).unwrap();
        assert!((p - 1.0).abs() < 0.1, "{p}");
    }

    #[test]
    fn a_line_of_extra_points_shows() {
        // A regular lattice is flat; a planted line of points at x = 0.5 lifts every frequency.
        let n = 400;
        let mut coords = Vec::new();
        for i in 0..n {
            for j in 0..n {
                coords.extend([(i as f64 + 0.25) / n as f64, (j as f64 + 0.25) / n as f64]);
            }
        }
        let r = 1.0 / n as f64;
        let flat = marginal_periodogram(&coords, 2, 0, r, (0.0, 1.0)).unwrap();
        for j in 0..n / 2 {
            coords.extend([0.5 + 0.1 * r, (j as f64 + 0.25) * 2.0 / n as f64]);
        }
        let seam = marginal_periodogram(&coords, 2, 0, r, (0.0, 1.0)).unwrap();
        assert!(flat < 0.01 && seam > 0.2, "{flat} {seam}");
        assert_eq!(marginal_periodogram(&coords, 2, 2, r, (0.0, 1.0)), None);
        assert_eq!(marginal_periodogram(&coords, 2, 0, 0.2, (0.0, 1.0)), None);
    }
}
