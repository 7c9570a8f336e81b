//! The sweep: every (dimension, algorithm, k, radius, seed) point timed and measured, and the
//! integration study at matched sample counts.

pub use crate::config::{Config, INTEGRATION_ALGORITHMS, MAX_SWEEP_DIM, tradeoff_radius};
use crate::integrate::{Integrand, rmse};
pub use crate::rows::{
    Generation, IntegrationRow, QUICK_SET_S, Report, Row, Spectral, generate, generate_in,
};
use crate::rows::{Made, Tally, row_of};
use poisson_core::{Algorithm, Error};
use poisson_measure::reference::Reference;
use std::time::Instant;

/// Measures one set.
fn measure(
    study: &'static str,
    dim: usize,
    algorithm: Algorithm,
    k: usize,
    radius: f64,
    seed: u64,
    (probes, threads): (usize, usize),
) -> Result<Row, Error> {
    let generate = |dim, algorithm, k, radius, seed| {
        generate_in(dim, algorithm, k, radius, seed, false, threads)
    };
    let (coords, mut seconds, candidates) = generate(dim, algorithm, k, radius, seed)?;
    // A set made in a few milliseconds is timed while the caches and pages are still cold
    // from the metrics of the set before: those are timed again, same seed, the faster kept.
    if seconds < QUICK_SET_S {
        seconds = seconds.min(generate(dim, algorithm, k, radius, seed)?.1);
    }
    let set = Made {
        name: algorithm.name(),
        coords: &coords,
        seconds,
        candidates,
        iterations: 0,
    };
    Ok(row_of(study, dim, k, radius, seed, &set, probes))
}

/// Runs the sweep, calling `progress(done, total, what)` after each generation.
///
/// # Errors
/// An invalid configuration, or a sampler error.
pub fn run(cfg: &Config, progress: &mut dyn FnMut(usize, usize, &str)) -> Result<Report, Error> {
    cfg.validate()?;
    let start = Instant::now();
    let mut tally = Tally::new(cfg.total_steps(), progress);
    let mut report = Report {
        probes: cfg.probes,
        ..Report::default()
    };
    for &d in &cfg.dims {
        let r = tradeoff_radius(d, cfg.quick);
        for &a in &cfg.algorithms {
            if a == Algorithm::Maximal && d > poisson_core::limits::MAXIMAL_MAX_DIM {
                tally.skip(cfg.ks.len() * cfg.seeds);
                continue;
            }
            for &k in &cfg.ks {
                for s in 0..cfg.seeds as u64 {
                    let row = measure(
                        "tradeoff",
                        d,
                        a,
                        k,
                        r,
                        cfg.seed + s,
                        (cfg.probes, cfg.threads),
                    )?;
                    report.rows.push(row);
                    tally.tick(&format!("{d}D {a} k={k}"));
                }
            }
        }
    }
    for (&d, radii) in cfg.dims.iter().zip(&cfg.scaling) {
        for &r in radii {
            for s in 0..cfg.seeds as u64 {
                // Coverage is not what this part measures: a few probes keep it cheap.
                let row = measure(
                    "scaling",
                    d,
                    Algorithm::Bridson,
                    30,
                    r,
                    cfg.seed + s,
                    (1000, cfg.threads),
                )?;
                report.rows.push(row);
                tally.tick(&format!("scaling {d}D r={r:.4}"));
            }
        }
    }
    crate::relaxed::run(cfg, &mut report, &mut tally)?;
    integrate(cfg, &mut report, &mut tally)?;
    report.seconds = start.elapsed().as_secs_f64();
    Ok(report)
}

fn integrate(cfg: &Config, report: &mut Report, tally: &mut Tally<'_>) -> Result<(), Error> {
    for &n in &cfg.integration_ns {
        // Calibrate each algorithm's radius for about n samples: N r^2 is nearly constant.
        let mut counts: Vec<Vec<usize>> = Vec::new();
        let mut sets: Vec<(String, Vec<Vec<f64>>, f64)> = Vec::new();
        for (a, periodic) in INTEGRATION_ALGORITHMS {
            let probe_r = (0.6 / n as f64).sqrt();
            let (c, _, _) = generate_in(2, a, 30, probe_r, 999, periodic, cfg.threads)?;
            let got = (c.len() / 2).max(1) as f64;
            let r = probe_r * (got / n as f64).sqrt();
            let mut list = Vec::new();
            let mut secs = 0.0;
            let mut cs = Vec::new();
            for s in 0..cfg.integration_seeds as u64 {
                let (c, t, _) = generate_in(2, a, 30, r, cfg.seed + s, periodic, cfg.threads)?;
                secs += t;
                cs.push(c.len() / 2);
                list.push(c);
                tally.tick(&format!("integration {a} N={n}"));
            }
            counts.push(cs);
            let name = if periodic {
                format!("{a}-periodic")
            } else {
                a.name().to_string()
            };
            sets.push((name, list, secs));
        }
        // Bridson's sets relaxed, keeping each set's radius.
        let relaxed = crate::relaxed::integration_sets(cfg, &sets[0], n, tally)?;
        sets.push(relaxed);
        // References get the same counts as the Bridson sets, seed by seed.
        for reference in Reference::ALL {
            let mut list = Vec::new();
            let t = Instant::now();
            for s in 0..cfg.integration_seeds {
                let m = counts[0][s];
                list.push(reference.points(m, cfg.seed + s as u64 * 7919));
                tally.tick(&format!("integration {} N={n}", reference.name()));
            }
            let secs = t.elapsed().as_secs_f64();
            sets.push((reference.name().to_string(), list, secs));
        }
        for (name, list, secs) in &sets {
            let n_mean =
                list.iter().map(|c| (c.len() / 2) as f64).sum::<f64>() / list.len().max(1) as f64;
            for f in Integrand::ALL {
                let est: Vec<f64> = list.iter().map(|c| f.estimate(c)).collect();
                report.integration.push(IntegrationRow {
                    sampler: name.clone(),
                    integrand: f.name(),
                    n_target: n,
                    n_mean,
                    sets: list.len(),
                    rmse: rmse(&est, f.exact()),
                    bias: est.iter().sum::<f64>() / est.len().max(1) as f64 - f.exact(),
                    seconds_per_set: secs / list.len().max(1) as f64,
                });
            }
        }
    }
    Ok(())
}
