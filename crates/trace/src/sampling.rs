//! Sample vectors for the renderer: `spp` vectors of the scene's dimension per pixel, from one
//! of five samplers.

use poisson_core::{Algorithm, Params, Rng, Spacing};
use poisson_measure::reference::{owen, sobol2};
use poisson_run::{Device, Run, RunError};

/// How sample vectors are made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SamplerKind {
    /// One N-dimensional Poisson-disk set on the torus [0, 1)^N, shared by every pixel and
    /// shifted by a random vector per pixel (Cranley-Patterson rotation).
    Poisson,
    /// Padded Poisson-disk sets: a 2D set per pair of dimensions (1D for time), each shifted
    /// and shuffled per pixel, so the pairs are randomly matched across dimensions.
    Padded,
    /// Independent uniform values.
    Random,
    /// Jittered strata per pair of dimensions (1D for time), shuffled per pixel.
    Stratified,
    /// The accuracy study's Owen-scrambled 2D Sobol per pair, scrambled and shuffled per pixel.
    Sobol,
}

impl SamplerKind {
    /// Every sampler, in a stable order.
    pub const ALL: [Self; 5] = [
        Self::Poisson,
        Self::Padded,
        Self::Random,
        Self::Stratified,
        Self::Sobol,
    ];

    /// The name used on the command line.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Poisson => "poisson",
            Self::Padded => "padded",
            Self::Random => "random",
            Self::Stratified => "stratified",
            Self::Sobol => "sobol",
        }
    }
}

impl core::str::FromStr for SamplerKind {
    type Err = poisson_core::Error;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                poisson_core::Error::parameter_error(
                    "sampler",
                    format!("must be one of poisson, padded, random, stratified, sobol, got {s:?}"),
                )
            })
    }
}

/// A periodic Poisson-disk set of exactly `n` points in [0, 1)^dim: the largest radius (by
/// bisection) whose set has at least `n` points, thinned at random to `n`.
///
/// # Errors
/// The sampler's errors (none for valid `n` and `dim` <= 12).
pub fn poisson_set(n: usize, dim: usize, seed: u64) -> Result<Vec<f64>, poisson_core::Error> {
    let gen_at = |r: f64| {
        let params = Params::new(dim, Spacing::Radius(r))
            .with_periodic(true)
            .with_seed(seed)
            .with_algorithm(Algorithm::Bridson);
        Run::new(&params, &Device::Cpu)
            .and_then(|run| run.generate(&mut |_| {}, None))
            .map(|made| made.set)
            .map_err(RunError::into_core)
    };
    // N r^d ~ c for a packing: start above the radius of n points and bisect down.
    let mut hi = (2.0 / n as f64).powf(1.0 / dim as f64).min(0.5);
    let mut lo = 0.0;
    let mut best = gen_at(hi)?;
    if best.len() < n {
        for _ in 0..40 {
            let mid = if lo == 0.0 { hi * 0.7 } else { 0.5 * (lo + hi) };
            let s = gen_at(mid)?;
            if s.len() >= n {
                lo = mid;
                best = s;
                if best.len() < n + n / 8 + 1 {
                    break;
                }
            } else {
                hi = mid;
            }
        }
    }
    // Thin at random to exactly n.
    let mut rng = Rng::new(seed ^ 0x7417);
    let mut idx: Vec<usize> = (0..best.len()).collect();
    rng.shuffle(&mut idx);
    idx.truncate(n);
    Ok(idx
        .into_iter()
        .flat_map(|i| best.coords[i * dim..(i + 1) * dim].to_vec())
        .collect())
}

/// The dimension groups of a sample vector: pairs, and a single for an odd dimension left.
fn groups(dim: usize) -> Vec<(usize, usize)> {
    let mut g = Vec::new();
    let mut d = 0;
    while d < dim {
        let w = if d + 1 < dim { 2 } else { 1 };
        g.push((d, w));
        d += w;
    }
    g
}

/// `spp` sample vectors of `dim` values for each of `pixels` pixels, flat: pixel-major, then
/// sample, then dimension. Values in [0, 1).
///
/// # Errors
/// The core's error when a Poisson-disk set cannot be made.
pub fn samples(
    kind: SamplerKind,
    pixels: usize,
    spp: usize,
    dim: usize,
    seed: u64,
) -> Result<Vec<f32>, poisson_core::Error> {
    let mut out = vec![0.0f32; pixels * spp * dim];
    let mut rng = Rng::new(seed);
    let unit = |x: f64| {
        let v = x as f32;
        if v >= 1.0 {
            1.0 - f32::EPSILON
        } else {
            v.max(0.0)
        }
    };
    let wrap = |x: f64| x - x.floor();
    let gs = groups(dim);
    match kind {
        SamplerKind::Random => {
            for v in &mut out {
                *v = unit(rng.next_f64());
            }
        }
        SamplerKind::Poisson => {
            let set = poisson_set(spp, dim, seed)?;
            for p in 0..pixels {
                let shift: Vec<f64> = (0..dim).map(|_| rng.next_f64()).collect();
                for k in 0..spp {
                    for d in 0..dim {
                        out[(p * spp + k) * dim + d] = unit(wrap(set[k * dim + d] + shift[d]));
                    }
                }
            }
        }
        SamplerKind::Padded | SamplerKind::Stratified | SamplerKind::Sobol => {
            // One base pattern per group width, shared (Padded) or made per pixel.
            let base2 = if kind == SamplerKind::Padded {
                Some((poisson_set(spp, 2, seed)?, poisson_set(spp, 1, seed ^ 1)?))
            } else {
                None
            };
            let mut order: Vec<usize> = (0..spp).collect();
            let mut pattern = vec![0.0f64; spp * 2];
            for p in 0..pixels {
                for &(d0, w) in &gs {
                    match kind {
                        SamplerKind::Padded => {
                            let (two, one) = base2.as_ref().expect("made above");
                            let src = if w == 2 { two } else { one };
                            let shift = [rng.next_f64(), rng.next_f64()];
                            for k in 0..spp {
                                for j in 0..w {
                                    pattern[k * 2 + j] = wrap(src[k * w + j] + shift[j]);
                                }
                            }
                        }
                        SamplerKind::Stratified => {
                            if w == 2 {
                                let mx = ((spp as f64).sqrt().floor() as usize).max(1);
                                let my = spp.div_ceil(mx);
                                // mx * my >= spp strata; a random subset of spp of them.
                                let mut cells: Vec<usize> = (0..mx * my).collect();
                                rng.shuffle(&mut cells);
                                for k in 0..spp {
                                    let c = cells[k];
                                    pattern[k * 2] = ((c % mx) as f64 + rng.next_f64()) / mx as f64;
                                    pattern[k * 2 + 1] =
                                        ((c / mx) as f64 + rng.next_f64()) / my as f64;
                                }
                            } else {
                                for k in 0..spp {
                                    pattern[k * 2] = (k as f64 + rng.next_f64()) / spp as f64;
                                }
                            }
                        }
                        _ => {
                            let (sx, sy) = (rng.next_u64() as u32, rng.next_u64() as u32);
                            for k in 0..spp {
                                let [x, y] = sobol2(k as u32);
                                let f = |v: u32| (f64::from(v) + 0.5) / 4_294_967_296.0;
                                pattern[k * 2] = f(owen(x, sx));
                                pattern[k * 2 + 1] = f(owen(y, sy));
                            }
                        }
                    }
                    rng.shuffle(&mut order[..spp]);
                    for k in 0..spp {
                        for j in 0..w {
                            out[(p * spp + k) * dim + d0 + j] = unit(pattern[order[k] * 2 + j]);
                        }
                    }
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_sampler_fills_the_unit_cube() {
        for kind in SamplerKind::ALL {
            for dim in [2usize, 3, 7] {
                let s = samples(kind, 6, 16, dim, 9).unwrap();
                assert_eq!(s.len(), 6 * 16 * dim);
                assert!(s.iter().all(|v| (0.0..1.0).contains(v)), "{}", kind.name());
                // Each dimension is used: its mean is near 1/2 over all samples.
                for d in 0..dim {
                    let m: f32 = s.iter().skip(d).step_by(dim).sum::<f32>() / 96.0;
                    assert!((m - 0.5).abs() < 0.12, "{} dim {d}: mean {m}", kind.name());
                }
            }
        }
    }

    #[test]
    fn poisson_set_has_exactly_n_points_spread_on_the_torus() {
        for dim in [1usize, 2, 4, 7] {
            let set = poisson_set(32, dim, 5).unwrap();
            assert_eq!(set.len(), 32 * dim);
            let bounds = vec![(0.0, 1.0); dim];
            let md = poisson_measure::min_distance(&set, dim, Some(&bounds)).unwrap();
            // Far from white noise: the nearest pair is a sizeable part of the mean spacing.
            assert!(
                md > 0.4 * (1.0 / 32f64).powf(1.0 / dim as f64),
                "{dim}D: {md}"
            );
        }
    }
}
