//! What the sweep measures: its [`Config`] (dimensions, algorithms, k, seeds, iterations)
//! and the radii of each study.

use poisson_core::{Algorithm, Error};
use poisson_measure::reference::Reference;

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
    /// Iteration counts of Gaussian blue noise in the relaxation study
    /// ([`crate::relaxed`]).
    pub iterations: Vec<usize>,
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
            iterations: vec![10, 30, 100, 300],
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
            iterations: vec![10, 30, 100],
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
        if self.iterations.is_empty() {
            return Err(Error::parameter_error(
                "iterations",
                "must name at least one iteration count",
            ));
        }
        let most = poisson_relax::MAX_ITERATIONS;
        if let Some(&i) = self.iterations.iter().find(|&&i| i == 0 || i > most) {
            return Err(Error::parameter_error(
                "iterations",
                format!("must each be between 1 and {most}, got {i}"),
            ));
        }
        if self.seeds == 0 || self.seeds > 10_000 {
            return Err(Error::parameter_error(
                "seeds",
                format!("must be between 1 and 10000, got {}", self.seeds),
            ));
        }
        Ok(())
    }

    /// The relaxation study's generations ([`crate::relaxed`]; none without 2 among the
    /// dimensions): each k, maximal, phases and each iteration count, per seed.
    #[must_use]
    pub fn relax_steps(&self) -> usize {
        if self.dims.contains(&2) {
            self.seeds * (self.ks.len() + 2 + self.iterations.len())
        } else {
            0
        }
    }

    /// Number of generation runs the sweep will make (for a progress bar).
    #[must_use]
    pub fn total_steps(&self) -> usize {
        let tradeoff = self.dims.len() * self.algorithms.len() * self.ks.len() * self.seeds;
        let scaling: usize = self.scaling.iter().map(|r| r.len() * self.seeds).sum();
        // The relaxed sets of the integration study are one more sampler.
        let integration = self.integration_ns.len()
            * (INTEGRATION_ALGORITHMS.len() + Reference::ALL.len() + 1)
            * self.integration_seeds;
        tradeoff + scaling + integration + self.relax_steps()
    }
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
