//! The relaxation study: what the best samplers' accuracy costs in time. In 2D at one radius
//! ([`relax_radius`]), Bridson's sets at each k, the maximal and the phases sets, and Bridson's
//! k = 30 set relaxed to Gaussian blue noise ([`poisson_relax`]) for each iteration count,
//! keeping the radius (so every set is Poisson-disk and the sweep's violation count holds
//! them all): rho, coverage, the low band and the effective Nyquist frequency against time.
//! The integration study gets Bridson's sets relaxed as one more sampler.

use crate::config::Config;
use crate::rows::{Made, Report, Row, Spectral, Tally, generate_in, row_of};
use poisson_core::{Algorithm, Error};
use poisson_measure::psa::{Domain, Request, analyse};
use poisson_relax::{Bounds, Relax};
use std::time::Instant;

/// The study's name in `sweep.csv`.
pub const STUDY: &str = "relax";
/// The sampler name of relaxed sets (in `sweep.csv` and `integration.csv`).
pub const GBN: &str = "gbn";
/// Iterations of the integration study's relaxed sets.
pub const INTEGRATION_ITERATIONS: usize = poisson_relax::DEFAULT_ITERATIONS;
/// Frequencies per axis of the spectrum (enough for the effective Nyquist frequency of a
/// crop of about 4,096 points: 64 cycles a crop side of 64 mean spacings).
const FREQUENCIES: usize = 128;
/// The k of the set that is relaxed.
const START_K: usize = 30;

/// The study's radius: about 6,000 points in the unit square (1,500 quick).
#[must_use]
pub fn relax_radius(quick: bool) -> f64 {
    if quick { 0.02 } else { 0.01 }
}

/// `coords` relaxed in the unit square for `iterations`, keeping `keep`.
fn in_square(
    coords: &mut [f64],
    iterations: usize,
    keep: Option<f64>,
    threads: usize,
) -> Result<(), Error> {
    let options = Relax::new()
        .with_iterations(iterations)
        .with_keep_radius(keep)
        .with_threads(threads);
    poisson_relax::relax(coords, &Bounds::unit(2, false), &options, &mut |_, _| {})?;
    Ok(())
}

/// `coords`' low band and effective Nyquist frequency in units of sqrt(N): the PSA analysis
/// of the unit square (Hann-windowed crops, [`poisson_measure::psa`]) on the CPU.
///
/// # Errors
/// The analysis's (a set of fewer than two points).
pub fn spectral(coords: &[f64]) -> Result<Spectral, Error> {
    let pts: Vec<[f64; 2]> = coords.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
    let request = Request {
        domain: Domain {
            bounds: [(0.0, 1.0), (0.0, 1.0)],
            disk: false,
            periodic: false,
        },
        radius: None,
        frequencies: Some(FREQUENCIES),
    };
    let a = analyse(&[pts], &request, &poisson_measure::spectrum::Cpu)?;
    let unit = (coords.len() as f64 / 2.0).sqrt();
    Ok(Spectral {
        low_band: a.band_mean(0.0, 0.4 * unit),
        effective_nyquist: a.effective_nyquist / unit,
    })
}

/// Bridson's k = 30 set of `seed` relaxed for `iterations`, keeping `radius`: the points, the
/// seconds of both steps and the candidates Bridson tested.
fn relaxed(
    cfg: &Config,
    radius: f64,
    seed: u64,
    iterations: usize,
) -> Result<(Vec<f64>, f64, u64), Error> {
    let (mut coords, seconds, candidates) = generate_in(
        2,
        Algorithm::Bridson,
        START_K,
        radius,
        seed,
        false,
        cfg.threads,
    )?;
    let t = Instant::now();
    in_square(&mut coords, iterations, Some(radius), cfg.threads)?;
    Ok((coords, seconds + t.elapsed().as_secs_f64(), candidates))
}

/// Runs the study into `report.rows` (2D only; nothing without 2 among the dimensions).
///
/// # Errors
/// A sampler's or the relaxation's error.
pub(crate) fn run(cfg: &Config, report: &mut Report, tally: &mut Tally<'_>) -> Result<(), Error> {
    if !cfg.dims.contains(&2) {
        return Ok(());
    }
    let r = relax_radius(cfg.quick);
    let mut samplers: Vec<(Algorithm, usize)> =
        cfg.ks.iter().map(|&k| (Algorithm::Bridson, k)).collect();
    samplers.push((Algorithm::Maximal, START_K));
    samplers.push((Algorithm::Phases, START_K));
    for s in 0..cfg.seeds as u64 {
        let seed = cfg.seed + s;
        for &(a, k) in &samplers {
            let (coords, seconds, candidates) = generate_in(2, a, k, r, seed, false, cfg.threads)?;
            let set = Made {
                name: a.name(),
                coords: &coords,
                seconds,
                candidates,
                iterations: 0,
            };
            report.rows.push(measured(&set, k, r, seed, cfg.probes)?);
            tally.tick(&format!("relax study: {a} k={k}"));
        }
        for &it in &cfg.iterations {
            let (coords, seconds, candidates) = relaxed(cfg, r, seed, it)?;
            let set = Made {
                name: GBN,
                coords: &coords,
                seconds,
                candidates,
                iterations: it,
            };
            report
                .rows
                .push(measured(&set, START_K, r, seed, cfg.probes)?);
            tally.tick(&format!("relax study: gbn {it} iterations"));
        }
    }
    Ok(())
}

/// [`row_of`] with the spectrum.
fn measured(set: &Made<'_>, k: usize, r: f64, seed: u64, probes: usize) -> Result<Row, Error> {
    let mut row = row_of(STUDY, 2, k, r, seed, set, probes);
    row.spectral = spectral(set.coords)?;
    Ok(row)
}

/// The integration study's relaxed sets: each of `bridson`'s sets relaxed for
/// [`INTEGRATION_ITERATIONS`], keeping its own closest pair; named, with their seconds (the
/// Bridson set's time and the relaxation's).
///
/// # Errors
/// The relaxation's error.
pub(crate) fn integration_sets(
    cfg: &Config,
    bridson: &(String, Vec<Vec<f64>>, f64),
    n: usize,
    tally: &mut Tally<'_>,
) -> Result<(String, Vec<Vec<f64>>, f64), Error> {
    let (_, list, secs) = bridson;
    let t = Instant::now();
    let mut out = Vec::with_capacity(list.len());
    for set in list {
        let mut coords = set.clone();
        let keep = poisson_measure::min_distance(&coords, 2, None);
        in_square(&mut coords, INTEGRATION_ITERATIONS, keep, cfg.threads)?;
        out.push(coords);
        tally.tick(&format!("integration gbn N={n}"));
    }
    Ok((GBN.to_string(), out, secs + t.elapsed().as_secs_f64()))
}
