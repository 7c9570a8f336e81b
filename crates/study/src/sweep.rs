//! The sweep: every (dimension, algorithm, k, radius, seed) point timed and measured, and the
//! integration study at matched sample counts.

use crate::integrate::{Integrand, rmse};
use poisson_core::{Algorithm, Error, Params, Spacing};
use poisson_measure::reference::Reference;
use poisson_measure::{count_close_pairs, coverage, min_distance, rho};
use poisson_run::{Device, Run, RunError};
use std::time::Instant;

/// The largest dimension the sweep runs.
pub const MAX_SWEEP_DIM: usize = 6;

/// What to measure.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Dimensions of the trade-off study.
    pub dims: Vec<usize>,
    /// Algorithms of the trade-off study.
    pub algorithms: Vec<Algorithm>,
    /// Values of k.
    pub ks: Vec<usize>,
    /// Seeds per point (`seed`, `seed + 1`, ...).
    pub seeds: usize,
    /// The first seed: the whole sweep is reproducible from it.
    pub seed: u64,
    /// Coverage probes per set.
    pub probes: usize,
    /// Radii for the linear-scaling check (Bridson, k = 30), per dimension in `dims` order.
    pub scaling: Vec<Vec<f64>>,
    /// Target sample counts of the integration study.
    pub integration_ns: Vec<usize>,
    /// Sets per (sampler, N) in the integration study.
    pub integration_seeds: usize,
    /// Whether this is the quick configuration ([`Config::quick`]).
    pub quick: bool,
    /// Threads per generation (0: every core); the sets do not depend on it.
    pub threads: usize,
}

/// The trade-off radius in dimension `d`: a few thousand samples in the unit box.
#[must_use]
pub fn tradeoff_radius(d: usize, quick: bool) -> f64 {
    let full = [0.0, 0.0005, 0.005, 0.05, 0.12, 0.2, 0.28];
    let fast = [0.0, 0.005, 0.02, 0.1, 0.25, 0.35, 0.45];
    let t = if quick { &fast } else { &full };
    t.get(d).copied().unwrap_or(0.5)
}

/// Radii for the linear-scaling check: sample counts doubling from a few thousand, from
/// N r^d ~ c_d measured for Bridson k = 30 in the unit box.
fn scaling_radii(d: usize, quick: bool) -> Vec<f64> {
    let c = [1.0, 1.0, 0.62, 0.65, 0.78, 0.9, 1.0];
    let (first, steps) = match (quick, d) {
        (true, _) => (1000.0, 3),
        (false, 2) => (10_000.0, 7),
        (false, 3) => (10_000.0, 6),
        (false, _) => (5_000.0, 5),
    };
    let cd = c.get(d).copied().unwrap_or(1.0);
    (0..steps)
        .map(|i| (cd / (first * 2f64.powi(i))).powf(1.0 / d as f64))
        .collect()
}

impl Config {
    /// The full study: dimensions 2, 3, 4; every algorithm; k from 1 to 120; 3 seeds.
    #[must_use]
    pub fn full() -> Self {
        let dims = vec![2, 3, 4];
        Self {
            scaling: dims.iter().map(|&d| scaling_radii(d, false)).collect(),
            dims,
            algorithms: Algorithm::GROWTH.to_vec(),
            ks: vec![1, 2, 4, 8, 15, 30, 60, 120],
            seeds: 3,
            seed: 1,
            probes: 200_000,
            integration_ns: vec![64, 256, 1024, 4096, 16384],
            integration_seeds: 64,
            quick: false,
            threads: 0,
        }
    }

    /// About a minute in a release build: fewer k, seeds, probes and integration sets.
    #[must_use]
    pub fn quick() -> Self {
        let dims = vec![2, 3, 4];
        Self {
            scaling: dims.iter().map(|&d| scaling_radii(d, true)).collect(),
            dims,
            algorithms: Algorithm::GROWTH.to_vec(),
            ks: vec![1, 4, 30],
            seeds: 2,
            seed: 1,
            probes: 20_000,
            integration_ns: vec![64, 256, 1024],
            integration_seeds: 12,
            quick: true,
            threads: 0,
        }
    }

    /// Replaces the dimensions, recomputing the scaling radii.
    #[must_use]
    pub fn with_dims(mut self, dims: Vec<usize>) -> Self {
        self.scaling = dims.iter().map(|&d| scaling_radii(d, self.quick)).collect();
        self.dims = dims;
        self
    }

    /// Checks every parameter.
    ///
    /// # Errors
    /// A message naming the parameter, its value and what is allowed.
    pub fn validate(&self) -> Result<(), Error> {
        if self.dims.is_empty() {
            return Err(Error::parameter_error(
                "dims",
                "must name at least one dimension",
            ));
        }
        for &d in &self.dims {
            if !(1..=MAX_SWEEP_DIM).contains(&d) {
                return Err(Error::parameter_error(
                    "dims",
                    format!("must each be between 1 and {MAX_SWEEP_DIM}, got {d}"),
                ));
            }
        }
        if self.algorithms.is_empty() {
            return Err(Error::parameter_error(
                "algorithms",
                "must name at least one algorithm",
            ));
        }
        if let Some(&k) = self.ks.iter().find(|&&k| k == 0 || k > 100_000) {
            return Err(Error::parameter_error(
                "ks",
                format!("must each be between 1 and 100000, got {k}"),
            ));
        }
        if self.ks.is_empty() {
            return Err(Error::parameter_error("ks", "must name at least one k"));
        }
        if self.seeds == 0 || self.seeds > 10_000 {
            return Err(Error::parameter_error(
                "seeds",
                format!("must be between 1 and 10000, got {}", self.seeds),
            ));
        }
        Ok(())
    }

    /// Number of generation runs the sweep will make (for a progress bar).
    #[must_use]
    pub fn total_steps(&self) -> usize {
        let tradeoff = self.dims.len() * self.algorithms.len() * self.ks.len() * self.seeds;
        let scaling: usize = self.scaling.iter().map(|r| r.len() * self.seeds).sum();
        let integration = self.integration_ns.len()
            * (INTEGRATION_ALGORITHMS.len() + Reference::ALL.len())
            * self.integration_seeds;
        tradeoff + scaling + integration
    }
}

/// One measured point of the trade-off or scaling study: a row of `sweep.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// "tradeoff" or "scaling".
    pub study: &'static str,
    /// Dimension.
    pub dim: usize,
    /// Algorithm name.
    pub algorithm: &'static str,
    /// Candidates per active sample.
    pub k: usize,
    /// Radius.
    pub radius: f64,
    /// Seed.
    pub seed: u64,
    /// Samples generated.
    pub samples: usize,
    /// Generation time in seconds.
    pub seconds: f64,
    /// Candidates tested (including the first sample).
    pub candidates: u64,
    /// Normalised radius (Lagae & Dutre 2008).
    pub rho: f64,
    /// Uncovered fraction (probes farther than r from every sample).
    pub uncovered: f64,
    /// Its binomial standard error.
    pub uncovered_std_error: f64,
    /// Pairs closer than r: must be 0.
    pub violations: u64,
}

impl Row {
    /// The CSV header, naming every column.
    pub const HEADER: &'static str = "study,dim,algorithm,k,radius,seed,samples,seconds,\
samples_per_s,ns_per_sample,candidates_per_sample,rho,uncovered,uncovered_std_error,violations";

    /// Samples per second.
    #[must_use]
    pub fn samples_per_s(&self) -> f64 {
        self.samples as f64 / self.seconds.max(1e-12)
    }

    /// Nanoseconds per sample.
    #[must_use]
    pub fn ns_per_sample(&self) -> f64 {
        self.seconds * 1e9 / self.samples.max(1) as f64
    }

    /// Candidates tested per accepted sample.
    #[must_use]
    pub fn candidates_per_sample(&self) -> f64 {
        self.candidates as f64 / self.samples.max(1) as f64
    }

    /// The row as CSV.
    #[must_use]
    pub fn csv(&self) -> String {
        format!(
            "{},{},{},{},{},{},{},{:.6e},{:.1},{:.1},{:.3},{:.5},{:.6e},{:.3e},{}",
            self.study,
            self.dim,
            self.algorithm,
            self.k,
            self.radius,
            self.seed,
            self.samples,
            self.seconds,
            self.samples_per_s(),
            self.ns_per_sample(),
            self.candidates_per_sample(),
            self.rho,
            self.uncovered,
            self.uncovered_std_error,
            self.violations
        )
    }
}

/// One (sampler, integrand, N) point of the integration study: a row of `integration.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegrationRow {
    /// Sampler name (an algorithm or a reference).
    pub sampler: String,
    /// Integrand name.
    pub integrand: &'static str,
    /// Target sample count.
    pub n_target: usize,
    /// Mean sample count over the sets.
    pub n_mean: f64,
    /// Sets.
    pub sets: usize,
    /// Root mean square error of the estimates.
    pub rmse: f64,
    /// Mean error of the estimates (RMSE^2 = bias^2 + variance).
    pub bias: f64,
    /// Mean time to make one set, in seconds.
    pub seconds_per_set: f64,
}

impl IntegrationRow {
    /// The CSV header.
    pub const HEADER: &'static str =
        "sampler,integrand,n_target,n_mean,sets,rmse,seconds_per_set,bias";

    /// The row as CSV.
    #[must_use]
    pub fn csv(&self) -> String {
        format!(
            "{},{},{},{:.1},{},{:.6e},{:.6e},{:.6e}",
            self.sampler,
            self.integrand,
            self.n_target,
            self.n_mean,
            self.sets,
            self.rmse,
            self.seconds_per_set,
            self.bias
        )
    }
}

/// Everything the sweep measured.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Report {
    /// Trade-off and scaling rows.
    pub rows: Vec<Row>,
    /// Integration rows.
    pub integration: Vec<IntegrationRow>,
    /// Wall time of the whole sweep in seconds.
    pub seconds: f64,
    /// Coverage probes per trade-off set.
    pub probes: usize,
}

/// Poisson-disk samplers of the integration study: (algorithm, periodic). The periodic
/// Bridson set has no boundary, so it shows how much of the others' error is the denser strip
/// of samples along the square's edges.
pub const INTEGRATION_ALGORITHMS: [(Algorithm, bool); 4] = [
    (Algorithm::Bridson, false),
    (Algorithm::Surface, false),
    (Algorithm::Maximal, false),
    (Algorithm::Bridson, true),
];

/// A generation's result: flat coordinates, seconds, candidates tested.
pub type Generation = Result<(Vec<f64>, f64, u64), Error>;

/// One generation in the unit box with every core: flat coordinates, seconds, candidates.
///
/// # Errors
/// The sampler's errors, and [`Error::InvalidDimension`] past [`MAX_SWEEP_DIM`].
pub fn generate(dim: usize, algorithm: Algorithm, k: usize, radius: f64, seed: u64) -> Generation {
    generate_in(dim, algorithm, k, radius, seed, false, 0)
}

/// [`generate`], optionally on the torus, with `threads` threads (0: every core).
///
/// # Errors
/// As [`generate`].
pub fn generate_in(
    dim: usize,
    algorithm: Algorithm,
    k: usize,
    radius: f64,
    seed: u64,
    periodic: bool,
    threads: usize,
) -> Generation {
    if !(1..=MAX_SWEEP_DIM).contains(&dim) {
        return Err(Error::InvalidDimension {
            got: dim,
            max: MAX_SWEEP_DIM,
        });
    }
    let mut params = Params::new(dim, Spacing::Radius(radius));
    params = params.with_k(k);
    params = params.with_seed(seed);
    params = params.with_periodic(periodic);
    params = params.with_algorithm(algorithm);
    params = params.with_threads(threads);
    // The run is planned before the clock starts: generation alone is timed.
    let run = Run::new(&params, &Device::Cpu).map_err(RunError::into_core)?;
    let t = Instant::now();
    let mut candidates = 0;
    let made = run
        .generate(&mut |p| candidates = p.candidates, None)
        .map_err(RunError::into_core)?;
    Ok((made.set.coords, t.elapsed().as_secs_f64(), candidates))
}

/// Sets generated faster than this (seconds) are timed twice, the faster time kept.
pub const QUICK_SET_S: f64 = 0.05;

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
    let samples = coords.len() / dim;
    let bounds = vec![(0.0, 1.0); dim];
    let cov = coverage(
        &coords,
        dim,
        radius,
        &bounds,
        false,
        &|_| true,
        probes,
        seed,
    );
    let violations = count_close_pairs(&coords, dim, radius, None);
    // rho of the set as it is: its own minimum distance (>= r), as Lagae & Dutre measure it.
    let md = min_distance(&coords, dim, None).unwrap_or(radius);
    Ok(Row {
        study,
        dim,
        algorithm: algorithm.name(),
        k,
        radius,
        seed,
        samples,
        seconds,
        candidates,
        rho: rho(md, samples, 1.0, dim).unwrap_or(f64::NAN),
        uncovered: cov.uncovered,
        uncovered_std_error: cov.std_error,
        violations,
    })
}

/// Runs the sweep, calling `progress(done, total, what)` after each generation.
///
/// # Errors
/// An invalid configuration, or a sampler error.
pub fn run(cfg: &Config, progress: &mut dyn FnMut(usize, usize, &str)) -> Result<Report, Error> {
    cfg.validate()?;
    let start = Instant::now();
    let total = cfg.total_steps();
    let mut done = 0usize;
    let mut report = Report {
        probes: cfg.probes,
        ..Report::default()
    };
    for &d in &cfg.dims {
        let r = tradeoff_radius(d, cfg.quick);
        for &a in &cfg.algorithms {
            if a == Algorithm::Maximal && d > poisson_core::limits::MAXIMAL_MAX_DIM {
                done += cfg.ks.len() * cfg.seeds;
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
                    done += 1;
                    progress(done, total, &format!("{d}D {a} k={k}"));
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
                done += 1;
                progress(done, total, &format!("scaling {d}D r={r:.4}"));
            }
        }
    }
    integrate(cfg, &mut report, &mut done, total, progress)?;
    report.seconds = start.elapsed().as_secs_f64();
    Ok(report)
}

fn integrate(
    cfg: &Config,
    report: &mut Report,
    done: &mut usize,
    total: usize,
    progress: &mut dyn FnMut(usize, usize, &str),
) -> Result<(), Error> {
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
                *done += 1;
                progress(*done, total, &format!("integration {a} N={n}"));
            }
            counts.push(cs);
            let name = if periodic {
                format!("{a}-periodic")
            } else {
                a.name().to_string()
            };
            sets.push((name, list, secs));
        }
        // References get the same counts as the Bridson sets, seed by seed.
        for reference in Reference::ALL {
            let mut list = Vec::new();
            let t = Instant::now();
            for s in 0..cfg.integration_seeds {
                let m = counts[0][s];
                list.push(reference.points(m, cfg.seed + s as u64 * 7919));
                *done += 1;
                progress(
                    *done,
                    total,
                    &format!("integration {} N={n}", reference.name()),
                );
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
