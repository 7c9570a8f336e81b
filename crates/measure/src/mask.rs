//! Measures of a blue-noise mask (a rank per pixel on a 1D, 2D or 3D torus): the periodogram
//! of the binary pattern below a threshold, its low-band energy and radial profile, and the
//! temporal periodogram of each pixel's values along the last axis (spatiotemporal masks).
//!
//! The periodogram of a pattern b with m set pixels among N, density p = m / N, is
//! P(k) = |sum_x (b_x - p) exp(-2 pi i k.x / L)|^2 / (N p (1 - p)), so white noise (each pixel
//! set independently with probability p) has E P(k) = 1 at every k != 0. The low band is
//! 0 < |f| < 0.35 f0, f the frequency in cycles per pixel and f0 = (min(m, N - m) / N)^(1/D)
//! the principal frequency of a blue pattern of that density (about sqrt(m) cycles per tile
//! in 2D).

use poisson_core::{Error, Result};
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;

/// The share of the principal frequency below which the low band lies.
pub const LOW_BAND: f64 = 0.35;

/// The threshold levels 5%, 10%, ..., 95%: every level a mask is held to be blue at (the
/// levels the quality tests, the published-mask comparison and the peer benchmark measure).
#[must_use]
pub fn five_percent_steps() -> Vec<f64> {
    (1..20).map(|i| f64::from(i) * 0.05).collect()
}

/// The spectrum of one threshold level of a mask.
#[derive(Clone, Debug, PartialEq)]
pub struct LevelSpectrum {
    /// The threshold, a share of the pixels in (0, 1).
    pub level: f64,
    /// The pixels ranked below it.
    pub ones: usize,
    /// The mean periodogram over the low band (white noise: 1).
    pub low_band: f64,
    /// The mean periodogram in rings of unit width in cycles per tile (ring 0 is empty: the
    /// mean is removed), up to the highest frequency on every axis.
    pub radial: Vec<f64>,
}

fn check(dims: &[usize], n: usize) -> Result<()> {
    if dims.is_empty() || dims.len() > 3 || dims.contains(&0) || dims.iter().product::<usize>() != n
    {
        return Err(Error::parameter_error(
            "mask",
            format!("must have 1 to 3 axes whose product is its {n} values, got {dims:?}"),
        ));
    }
    Ok(())
}

/// The n-dimensional DFT of `data` (x fastest), in place.
fn fft(dims: &[usize], data: &mut [Complex<f64>]) {
    let mut planner = FftPlanner::new();
    let mut stride = 1;
    let n = data.len();
    let mut line = Vec::new();
    for &len in dims {
        let plan = planner.plan_fft_forward(len);
        for start in 0..n {
            // The first element of each line along this axis.
            if (start / stride) % len != 0 {
                continue;
            }
            line.clear();
            line.extend((0..len).map(|j| data[start + j * stride]));
            plan.process(&mut line);
            for (j, v) in line.iter().enumerate() {
                data[start + j * stride] = *v;
            }
        }
        stride *= len;
    }
}

/// Signed frequency of index `j` on an axis of `len`: in (-len/2, len/2].
fn signed(j: usize, len: usize) -> f64 {
    if 2 * j > len {
        j as f64 - len as f64
    } else {
        j as f64
    }
}

/// Ranks from any values: pixels ordered by value, ties in a fixed scrambled order (a hash
/// of the index), so a quantised mask's levels carry no raster order. Distinct values keep
/// their order exactly.
#[must_use]
pub fn ranks_of(values: &[u32]) -> Vec<u32> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    let scramble = |i: usize| {
        (i as u64)
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .rotate_left(29)
    };
    order.sort_by_key(|&i| (values[i], scramble(i)));
    let mut ranks = vec![0u32; order.len()];
    for (r, &i) in order.iter().enumerate() {
        ranks[i] = r as u32;
    }
    ranks
}

/// The spectrum of the pattern of pixels whose rank is below `level * n`, for each level.
///
/// # Errors
/// [`Error::Parameter`] (`mask`) when `dims` does not describe `ranks`, and (`level`) for a
/// level outside (0, 1) or one that leaves the pattern empty or full.
pub fn mask_levels(dims: &[usize], ranks: &[u32], levels: &[f64]) -> Result<Vec<LevelSpectrum>> {
    check(dims, ranks.len())?;
    let n = ranks.len();
    let d = dims.len() as f64;
    let geo = (n as f64).powf(1.0 / d);
    levels
        .iter()
        .map(|&level| {
            let ones = (level * n as f64).round() as usize;
            if !(level > 0.0 && level < 1.0) || ones == 0 || ones == n {
                return Err(Error::parameter_error(
                    "level",
                    format!("must be in (0, 1) and leave both sides of {n} pixels non-empty, got {level}"),
                ));
            }
            let p = ones as f64 / n as f64;
            let mut data: Vec<Complex<f64>> = ranks
                .iter()
                .map(|&r| Complex::new(f64::from(u8::from((r as usize) < ones)) - p, 0.0))
                .collect();
            fft(dims, &mut data);
            let norm = n as f64 * p * (1.0 - p);
            let minority = ones.min(n - ones) as f64 / n as f64;
            let cut = LOW_BAND * minority.powf(1.0 / d);
            // Rings up to half the geometric mean side (the highest frequency of a cube).
            let rings = (geo / 2.0).floor() as usize + 1;
            let (mut low, mut low_n) = (0.0, 0usize);
            let mut ring = vec![(0.0, 0usize); rings];
            for (i, v) in data.iter().enumerate() {
                if i == 0 {
                    continue;
                }
                let power = v.norm_sqr() / norm;
                let (mut f2, mut c2, mut rest) = (0.0, 0.0, i);
                for &len in dims {
                    let k = signed(rest % len, len);
                    rest /= len;
                    f2 += (k / len as f64).powi(2);
                    c2 += (k * geo / len as f64).powi(2);
                }
                if f2.sqrt() < cut {
                    low += power;
                    low_n += 1;
                }
                let r = c2.sqrt().round() as usize;
                if let Some(slot) = ring.get_mut(r) {
                    slot.0 += power;
                    slot.1 += 1;
                }
            }
            let radial = ring.iter().map(|&(s, c)| if c == 0 { 0.0 } else { s / c as f64 }).collect();
            Ok(LevelSpectrum { level, ones, low_band: if low_n == 0 { 0.0 } else { low / low_n as f64 }, radial })
        })
        .collect()
}

/// The temporal spectrum of a mask whose last axis is time: each pixel's values rank / n over
/// the slices, periodogram normalised by T / 12 (the variance of a uniform value, so white
/// noise is 1 at every k != 0).
#[derive(Clone, Debug, PartialEq)]
pub struct TemporalSpectrum {
    /// The mean over pixels of the power at each frequency 0..T (0 is empty).
    pub power: Vec<f64>,
    /// The mean power over 0 < |k| < 0.35 T / 2, every pixel.
    pub low_band: f64,
    /// The largest of the pixels' own low-band means.
    pub worst_pixel: f64,
}

/// The temporal spectrum of a mask of 2 or 3 axes (time last).
///
/// # Errors
/// [`Error::Parameter`] (`mask`) when `dims` does not describe `ranks` or has one axis or a
/// time axis of one slice.
pub fn temporal(dims: &[usize], ranks: &[u32]) -> Result<TemporalSpectrum> {
    check(dims, ranks.len())?;
    let t = *dims.last().unwrap_or(&0);
    if dims.len() < 2 || t < 2 {
        return Err(Error::parameter_error(
            "mask",
            format!("needs a time axis of 2 or more slices, got {dims:?}"),
        ));
    }
    let n = ranks.len();
    let pixels = n / t;
    let plan = FftPlanner::new().plan_fft_forward(t);
    let cut = LOW_BAND * t as f64 / 2.0;
    let norm = t as f64 / 12.0;
    let mut power = vec![0.0; t];
    let (mut low, mut worst) = (0.0, 0.0f64);
    let mut line = vec![Complex::new(0.0, 0.0); t];
    for px in 0..pixels {
        for (z, v) in line.iter_mut().enumerate() {
            *v = Complex::new(f64::from(ranks[px + z * pixels]) / n as f64, 0.0);
        }
        plan.process(&mut line);
        let (mut own, mut own_n) = (0.0, 0usize);
        for (k, v) in line.iter().enumerate().skip(1) {
            let p = v.norm_sqr() / norm;
            power[k] += p / pixels as f64;
            if signed(k, t).abs() < cut {
                own += p;
                own_n += 1;
            }
        }
        let own = if own_n == 0 { 0.0 } else { own / own_n as f64 };
        low += own / pixels as f64;
        worst = worst.max(own);
    }
    Ok(TemporalSpectrum {
        power,
        low_band: low,
        worst_pixel: worst,
    })
}

/// The low band of a real-valued mask (each pixel a value, such as one component of a
/// unit-vector mask): the periodogram of each 2D slice (the first two axes) with the mean
/// removed, normalised by n times the variance of all values (white noise 1), averaged over
/// 0 < |f| < 0.35 sqrt(1/2) cycles per pixel (the band of a scalar mask's 50% level) and over
/// the slices.
///
/// # Errors
/// [`Error::Parameter`] (`mask`) when `dims` does not describe `values`, has one axis, or the
/// values are constant.
pub fn field_low_band(dims: &[usize], values: &[f64]) -> Result<f64> {
    check(dims, values.len())?;
    if dims.len() < 2 {
        return Err(Error::parameter_error(
            "mask",
            format!("needs 2 or 3 axes, got {dims:?}"),
        ));
    }
    let (w, h) = (dims[0], dims[1]);
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / values.len() as f64;
    if var <= 0.0 {
        return Err(Error::parameter_error(
            "mask",
            "has constant values".to_string(),
        ));
    }
    let cut = LOW_BAND * 0.5f64.sqrt();
    let (mut low, mut count) = (0.0, 0usize);
    for slice in values.chunks_exact(w * h) {
        let m = slice.iter().sum::<f64>() / slice.len() as f64;
        let mut data: Vec<Complex<f64>> = slice.iter().map(|&v| Complex::new(v - m, 0.0)).collect();
        fft(&[w, h], &mut data);
        for (i, v) in data.iter().enumerate().skip(1) {
            let (fx, fy) = (signed(i % w, w) / w as f64, signed(i / w, h) / h as f64);
            if (fx * fx + fy * fy).sqrt() < cut {
                low += v.norm_sqr() / ((w * h) as f64 * var);
                count += 1;
            }
        }
    }
    Ok(if count == 0 { 0.0 } else { low / count as f64 })
}

/// The temporal low band of a real-valued mask whose last axis is time: each pixel's series
/// with its mean removed, periodogram normalised by T times the variance of all values (white
/// noise 1), averaged over 0 < |k| < 0.35 T / 2 and the pixels.
///
/// # Errors
/// As [`temporal`].
pub fn field_temporal(dims: &[usize], values: &[f64]) -> Result<f64> {
    check(dims, values.len())?;
    let t = *dims.last().unwrap_or(&0);
    if dims.len() < 2 || t < 2 {
        return Err(Error::parameter_error(
            "mask",
            format!("needs a time axis of 2 or more slices, got {dims:?}"),
        ));
    }
    let n = values.len();
    let mean = values.iter().sum::<f64>() / n as f64;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
    let pixels = n / t;
    let plan = FftPlanner::new().plan_fft_forward(t);
    let mut line = vec![Complex::new(0.0, 0.0); t];
    let (mut low, mut count) = (0.0, 0usize);
    for px in 0..pixels {
        for (z, v) in line.iter_mut().enumerate() {
            *v = Complex::new(values[px + z * pixels], 0.0);
        }
        plan.process(&mut line);
        for (k, v) in line.iter().enumerate().skip(1) {
            if signed(k, t).abs() < LOW_BAND * t as f64 / 2.0 {
                low += v.norm_sqr() / (t as f64 * var);
                count += 1;
            }
        }
    }
    Ok(if count == 0 { 0.0 } else { low / count as f64 })
}
