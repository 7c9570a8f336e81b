//! The sets the sweep makes and the rows it writes: one generation in the unit box, its
//! measures ([`Row`], [`Spectral`]), the integration study's [`IntegrationRow`] and the
//! [`Report`] that holds them.

use crate::config::MAX_SWEEP_DIM;
use poisson_core::{Algorithm, Error, Params, Spacing};
use poisson_measure::{count_close_pairs, coverage, min_distance, rho};
use poisson_run::{Device, Run, RunError};
use std::time::Instant;

/// One measured point of the trade-off or scaling study: a row of `sweep.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// "tradeoff", "scaling" or "relax".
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
    /// Gaussian blue noise's iterations (0: the sampler's set as it is).
    pub iterations: usize,
    /// The spectrum's measures (the relaxation study's 2D sets; NaN elsewhere).
    pub spectral: Spectral,
}

/// A set's spectrum in two numbers, frequencies in units of sqrt(N) (cycles per unit length
/// over the square root of the points per unit area).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spectral {
    /// The mean radial power over frequencies 0 < f < 0.4 (white noise: 1).
    pub low_band: f64,
    /// Where the radial power first reaches 0.1 ([`poisson_measure::psa::NYQUIST_LEVEL`]).
    pub effective_nyquist: f64,
}

impl Spectral {
    /// Not measured.
    pub const NONE: Self = Self {
        low_band: f64::NAN,
        effective_nyquist: f64::NAN,
    };
}

impl Row {
    /// The CSV header, naming every column.
    pub const HEADER: &'static str = "study,dim,algorithm,k,radius,seed,samples,seconds,\
samples_per_s,ns_per_sample,candidates_per_sample,rho,uncovered,uncovered_std_error,violations,\
iterations,low_band,effective_nyquist";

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
            "{},{},{},{},{},{},{},{:.6e},{:.1},{:.1},{:.3},{:.5},{:.6e},{:.3e},{},{},{:.4e},{:.4}",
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
            self.violations,
            self.iterations,
            self.spectral.low_band,
            self.spectral.effective_nyquist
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

/// A set made for a row: its sampler's name, points, seconds, candidates and iterations.
pub(crate) struct Made<'a> {
    pub(crate) name: &'static str,
    pub(crate) coords: &'a [f64],
    pub(crate) seconds: f64,
    pub(crate) candidates: u64,
    pub(crate) iterations: usize,
}

/// The row of a set made in the unit box: coverage by `probes` probes, the pairs nearer than
/// `radius`, rho (no spectrum: [`crate::relaxed`] adds it).
pub(crate) fn row_of(
    study: &'static str,
    dim: usize,
    k: usize,
    radius: f64,
    seed: u64,
    set: &Made<'_>,
    probes: usize,
) -> Row {
    let coords = set.coords;
    let samples = coords.len() / dim;
    let bounds = vec![(0.0, 1.0); dim];
    let cov = coverage(coords, dim, radius, &bounds, false, &|_| true, probes, seed);
    let violations = count_close_pairs(coords, dim, radius, None);
    // rho of the set as it is: its own minimum distance (>= r), as Lagae & Dutre measure it.
    let md = min_distance(coords, dim, None).unwrap_or(radius);
    Row {
        study,
        dim,
        algorithm: set.name,
        k,
        radius,
        seed,
        samples,
        seconds: set.seconds,
        candidates: set.candidates,
        rho: rho(md, samples, 1.0, dim).unwrap_or(f64::NAN),
        uncovered: cov.uncovered,
        uncovered_std_error: cov.std_error,
        violations,
        iterations: set.iterations,
        spectral: Spectral::NONE,
    }
}

/// The sweep's progress: generations done of the total, told after each.
pub(crate) struct Tally<'a> {
    done: usize,
    total: usize,
    tell: &'a mut dyn FnMut(usize, usize, &str),
}

impl<'a> Tally<'a> {
    /// None done of `total`, each told to `tell(done, total, what)`.
    pub(crate) fn new(total: usize, tell: &'a mut dyn FnMut(usize, usize, &str)) -> Self {
        Self {
            done: 0,
            total,
            tell,
        }
    }

    /// One more done: `what`.
    pub(crate) fn tick(&mut self, what: &str) {
        self.done += 1;
        (self.tell)(self.done, self.total, what);
    }

    /// `n` skipped (counted done, not told).
    pub(crate) fn skip(&mut self, n: usize) {
        self.done += n;
    }
}
