//! The periodogram of a periodic 2D point set on the CPU ([`periodogram`], the twin of the
//! `periodogram` entry point of `shaders/spectrum.wgsl`, which `poisson-gpu` drives), with the
//! radial mean power and anisotropy of PSA (Heck, Schloemer and Deussen, "Blue noise sampling
//! with controlled aliasing", TOG 2013; Schloemer and Deussen's PSA tool).

use image::RgbaImage;
use poisson_core::{Error, Result};

/// A set's points as 32-bit fixed point in its periodic box: `x -> floor((x - lo) / L * 2^32)`.
/// The phase `k.x mod 1` is then exact integer arithmetic on both twins.
#[must_use]
pub fn to_fixed(points: &[[f64; 2]], bounds: [(f64, f64); 2]) -> Vec<[u32; 2]> {
    let scale = 4_294_967_296.0;
    points
        .iter()
        .map(|p| {
            core::array::from_fn(|a| {
                let (lo, hi) = bounds[a];
                let t = ((p[a] - lo) / (hi - lo)).rem_euclid(1.0);
                // t < 1, but t * 2^32 can round to 2^32: wrap it to 0, the same point.
                let v = (t * scale) as u64;
                (v & 0xFFFF_FFFF) as u32
            })
        })
        .collect()
}

/// The mean periodogram of M sets over `size x size` integer frequencies centred on 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    /// Frequencies per axis, K (even).
    pub size: usize,
    /// `P`, row-major: index `(ky + K/2) * K + (kx + K/2)`.
    pub power: Vec<f64>,
}

/// Checks the frequency count: even, 2..=4096.
///
/// # Errors
/// [`Error::Parameter`] naming `frequencies`.
pub fn check_size(size: usize) -> Result<()> {
    if size < 2 || !size.is_multiple_of(2) || size > 4096 {
        return Err(Error::parameter_error(
            "frequencies",
            format!("must be even and between 2 and 4096, got {size}"),
        ));
    }
    Ok(())
}

/// Points in fixed point (see [`to_fixed`]) with a weight each: the periodogram of a
/// windowed set is `|sum_j w_j exp(-2 pi i k.x_j)|^2 / sum_j w_j^2`, which is 1 on average for
/// white noise whatever the window. Unit weights give the plain periodogram.
#[derive(Debug, Clone, PartialEq)]
pub struct Weighted {
    /// The points.
    pub points: Vec<[u32; 2]>,
    /// One weight per point.
    pub weights: Vec<f32>,
}

impl Weighted {
    /// Every point with weight 1.
    #[must_use]
    pub fn unit(points: Vec<[u32; 2]>) -> Self {
        let weights = vec![1.0; points.len()];
        Self { points, weights }
    }

    /// `sum w^2`, the normalisation.
    fn norm(&self) -> f64 {
        self.weights
            .iter()
            .map(|&w| f64::from(w) * f64::from(w))
            .sum()
    }
}

/// Checks the size, that the weights match the points, and that some set has weight;
/// returns each set's `sum w^2`, computed once for every use (both twins call it).
///
/// # Errors
/// [`Error::Parameter`] naming `frequencies`, `weights` or `sets`.
pub fn check_inputs(sets: &[Weighted], size: usize) -> Result<Vec<f64>> {
    check_size(size)?;
    if sets.iter().any(|s| s.weights.len() != s.points.len()) {
        return Err(Error::parameter_error(
            "weights",
            "must number one per point of each set",
        ));
    }
    let norms: Vec<f64> = sets.iter().map(Weighted::norm).collect();
    if norms.iter().all(|&n| n <= 0.0) {
        return Err(Error::parameter_error(
            "sets",
            "must include at least one set with weight for a spectrum",
        ));
    }
    Ok(norms)
}

/// Where a periodogram is computed: [`Cpu`] here, a GPU in `poisson-gpu`. The PSA analysis
/// ([`crate::psa::analyse`]) takes any of them.
pub trait Periodogram {
    /// The backend's error; the input checks give the core's [`Error`].
    type Error: From<Error>;

    /// The mean periodogram of weighted sets, as [`periodogram_weighted`] computes it.
    ///
    /// # Errors
    /// As [`periodogram_weighted`], and the backend's own.
    fn periodogram_weighted(
        &self,
        sets: &[Weighted],
        size: usize,
    ) -> core::result::Result<Spectrum, Self::Error>;
}

/// The CPU backend: [`periodogram_weighted`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Cpu;

impl Periodogram for Cpu {
    type Error = Error;

    fn periodogram_weighted(&self, sets: &[Weighted], size: usize) -> Result<Spectrum> {
        periodogram_weighted(sets, size)
    }
}

/// The CPU twin of the `periodogram` shader: same fixed-point input, same output, in f64.
/// Per row of ky and per point, one sin/cos pair starts the row and the angle recurrence
/// `e <- e * exp(-2 pi i x)` steps along kx, so the work is one complex multiply per term;
/// rows are spread over threads.
///
/// # Errors
/// [`Error::Parameter`] for a bad size (`frequencies`) or no sets (`sets`).
pub fn periodogram(sets: &[Vec<[u32; 2]>], size: usize) -> Result<Spectrum> {
    let sets: Vec<Weighted> = sets.iter().map(|s| Weighted::unit(s.clone())).collect();
    periodogram_weighted(&sets, size)
}

/// [`periodogram`] of weighted sets (windowed crops), averaged over the sets that have
/// weight.
///
/// # Errors
/// As [`periodogram`], and weights that do not match the points.
pub fn periodogram_weighted(sets: &[Weighted], size: usize) -> Result<Spectrum> {
    let norms = check_inputs(sets, size)?;
    let norms = &norms;
    let m = norms.iter().filter(|&&n| n > 0.0).count();
    let k = size;
    let half = (k / 2) as i64;
    let turn = core::f64::consts::TAU / 4_294_967_296.0;
    let mut power = vec![0.0f64; k * k];
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .min(k);
    let rows_per = k.div_ceil(threads);
    std::thread::scope(|s| {
        for (chunk_idx, chunk) in power.chunks_mut(rows_per * k).enumerate() {
            s.spawn(move || {
                let mut re = vec![0.0f64; k];
                let mut im = vec![0.0f64; k];
                for (r, row) in chunk.chunks_mut(k).enumerate() {
                    let ky = (chunk_idx * rows_per + r) as i64 - half;
                    for (set, &norm) in sets.iter().zip(norms) {
                        if norm <= 0.0 {
                            continue;
                        }
                        re.fill(0.0);
                        im.fill(0.0);
                        for (p, &w) in set.points.iter().zip(&set.weights) {
                            let w = f64::from(w);
                            // Exact start phase (kx0 = -K/2) in wrapping fixed point.
                            let t0 = ((-half) as u32)
                                .wrapping_mul(p[0])
                                .wrapping_add((ky as u32).wrapping_mul(p[1]));
                            let (s0, c0) = (f64::from(t0) * turn).sin_cos();
                            let (ss, cs) = (f64::from(p[0]) * turn).sin_cos();
                            // e = w exp(-i angle): (w cos, -w sin).
                            let (mut er, mut ei) = (w * c0, -w * s0);
                            let (sr, si) = (cs, -ss);
                            for x in 0..k {
                                re[x] += er;
                                im[x] += ei;
                                (er, ei) = (er * sr - ei * si, er * si + ei * sr);
                            }
                        }
                        let scale = 1.0 / (norm * m as f64);
                        for x in 0..k {
                            row[x] += (re[x] * re[x] + im[x] * im[x]) * scale;
                        }
                    }
                }
            });
        }
    });
    Ok(Spectrum { size, power })
}

impl Spectrum {
    /// `P(kx, ky)` for `-K/2 <= kx, ky < K/2`.
    #[must_use]
    pub fn at(&self, kx: i64, ky: i64) -> f64 {
        let h = (self.size / 2) as i64;
        self.power[((ky + h) as usize) * self.size + (kx + h) as usize]
    }

    /// Mean power in annuli of integer radius `|k|` (rounded), for radii `0..K/2`; bin 0 is
    /// the DC term alone.
    #[must_use]
    pub fn radial_mean(&self) -> Vec<f64> {
        self.radial().0
    }

    /// Anisotropy per annulus in dB, PSA's definition: `10 log10(var / mean^2)` of the power
    /// in the annulus. White noise averaged over M sets gives about `-10 log10(M)`.
    #[must_use]
    pub fn anisotropy_db(&self) -> Vec<f64> {
        self.radial().1
    }

    fn radial(&self) -> (Vec<f64>, Vec<f64>) {
        let h = (self.size / 2) as i64;
        let bins = self.size / 2;
        let mut sum = vec![0.0; bins];
        let mut sum2 = vec![0.0; bins];
        let mut n = vec![0usize; bins];
        for ky in -h..h {
            for kx in -h..h {
                let b = ((kx * kx + ky * ky) as f64).sqrt().round() as usize;
                if b < bins {
                    let p = self.at(kx, ky);
                    sum[b] += p;
                    sum2[b] += p * p;
                    n[b] += 1;
                }
            }
        }
        let mean: Vec<f64> = (0..bins).map(|b| sum[b] / n[b].max(1) as f64).collect();
        let aniso = (0..bins)
            .map(|b| {
                let m = mean[b];
                let var = (sum2[b] / n[b].max(1) as f64 - m * m).max(0.0);
                if m > 0.0 && var > 0.0 {
                    10.0 * (var / (m * m)).log10()
                } else {
                    f64::NEG_INFINITY
                }
            })
            .collect();
        (mean, aniso)
    }

    /// The spectrum as a log-scaled grey image (one pixel per frequency, DC at the centre):
    /// black at P <= 0.01, white at P >= 10.
    #[must_use]
    pub fn image(&self) -> RgbaImage {
        let k = self.size as u32;
        RgbaImage::from_fn(k, k, |x, y| {
            // Row 0 of the image is the highest ky.
            let p = self.power[((k - 1 - y) * k + x) as usize];
            let v = ((p.max(1e-12).log10() + 2.0) / 3.0).clamp(0.0, 1.0);
            let g = (v * 255.0).round() as u8;
            image::Rgba([g, g, g, 255])
        })
    }
}
