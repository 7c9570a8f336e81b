//! # poisson-relax: blue noise past Poisson disk, by relaxing a set on the cell grid
//!
//! Gaussian blue noise (Ahmed, Ren and Wonka, ACM TOG 41(6), 2022) with the kernel cut at
//! 4.5 sigmas, so an iteration reads each point's neighbouring cells only and costs O(N);
//! periodic and walled axes (a wall is a mirror, so a box neither piles up nor empties along
//! its walls); any dimension; the same bytes on any thread count; and a **spacing
//! guarantee**: with a radius to keep, pairs nearer than it are pushed apart after the run
//! until none is, by the exact f64 test every other set passes. Its one step is
//! [`step`]'s `step`, named as the compute shader's entry point will be.
//!
//! ```
//! use poisson_relax::{Bounds, Relax, relax};
//! // A jittered 16x16 grid on the unit torus, relaxed.
//! let mut pts: Vec<f64> = (0..256)
//!     .flat_map(|i| {
//!         let (x, y) = ((i % 16) as f64, (i / 16) as f64);
//!         [(x + 0.3 + 0.4 * ((i * 7 % 5) as f64 / 5.0)) / 16.0, (y + 0.5) / 16.0]
//!     })
//!     .collect();
//! let bounds = Bounds::unit(2, true);
//! let done = relax(&mut pts, &bounds, &Relax::new().with_iterations(20).with_keep_radius(Some(0.04)), &mut |_, _| {}).unwrap();
//! assert_eq!(poisson_relax::pairs_nearer(&pts, &bounds, 0.04), 0);
//! assert!(done.energy.last() < done.energy.first());
//! ```

mod bounds;
mod grid;
mod keep;
pub mod step;

pub use bounds::{Bounds, MAX_DIM};
pub use keep::pairs_nearer;
use poisson_geom::error::{Error, Result};

/// The kernel's width unless told otherwise, in mean spacings `(V / N)^(1 / d)`: at N = 4,096
/// on the 2D torus, 100 iterations from a Bridson set reach a low band of 1.3e-5 at 1.0, 4.3e-5
/// at 0.9 and 9.2e-4 at 1.2 (measured with the kernel cut at 4 sigma) (`cargo test --release -p poisson-relax --test quality -- --nocapture`).
pub const DEFAULT_SIGMA: f64 = 1.0;
/// The step unless told otherwise (the gradient times sigma^2 times this): 0.3 descends
/// steadily where 0.6 diverges, in the same measure.
pub const DEFAULT_STEP: f64 = 0.3;
/// Iterations unless told otherwise.
pub const DEFAULT_ITERATIONS: usize = 100;
/// Rounds of the spacing guarantee's pushes before a radius is declared out of reach.
pub const KEEP_ROUNDS: usize = 1000;

/// How a set is relaxed: built by [`Relax::new`] and its `with_*` builders.
#[derive(Debug, Clone, PartialEq)]
pub struct Relax {
    iterations: usize,
    sigma: f64,
    step: f64,
    keep_radius: Option<f64>,
    threads: usize,
}

impl Default for Relax {
    fn default() -> Self {
        Self::new()
    }
}

impl Relax {
    /// [`DEFAULT_ITERATIONS`] iterations at [`DEFAULT_SIGMA`] and [`DEFAULT_STEP`], no radius
    /// kept, every core.
    #[must_use]
    pub fn new() -> Self {
        Self {
            iterations: DEFAULT_ITERATIONS,
            sigma: DEFAULT_SIGMA,
            step: DEFAULT_STEP,
            keep_radius: None,
            threads: 0,
        }
    }

    /// Iterations, at least 1.
    #[must_use]
    pub fn with_iterations(mut self, iterations: usize) -> Self {
        self.iterations = iterations;
        self
    }

    /// The kernel's width in mean spacings `(V / N)^(1 / d)`.
    #[must_use]
    pub fn with_sigma(mut self, sigma: f64) -> Self {
        self.sigma = sigma;
        self
    }

    /// The step (the gradient times sigma^2 times this).
    #[must_use]
    pub fn with_step(mut self, step: f64) -> Self {
        self.step = step;
        self
    }

    /// After the run, no pair nearer than this (`None`: no guarantee).
    #[must_use]
    pub fn with_keep_radius(mut self, radius: Option<f64>) -> Self {
        self.keep_radius = radius;
        self
    }

    /// Threads; 0 uses every core. Any thread count gives the same bytes.
    #[must_use]
    pub fn with_threads(mut self, threads: usize) -> Self {
        self.threads = threads;
        self
    }

    fn validate(&self) -> Result<()> {
        if self.iterations == 0 {
            return Err(Error::parameter_error(
                "iterations",
                "must be at least 1, got 0",
            ));
        }
        for (name, v) in [("sigma", self.sigma), ("step", self.step)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::parameter_error(
                    name,
                    format!("must be a finite number > 0, got {v}"),
                ));
            }
        }
        if let Some(r) = self.keep_radius
            && !(r.is_finite() && r > 0.0)
        {
            return Err(Error::parameter_error(
                "keep_radius",
                format!("must be a finite number > 0, got {r}"),
            ));
        }
        Ok(())
    }
}

/// What a relaxation did.
#[derive(Debug, Clone, PartialEq)]
pub struct Relaxed {
    /// The energy before each iteration and after the last (`iterations + 1` values; the sum
    /// over pairs of the cut kernel).
    pub energy: Vec<f64>,
    /// The kernel's width in the bounds' units.
    pub sigma: f64,
    /// Rounds the spacing guarantee took (0 without one, or with no pair near).
    pub keep_rounds: usize,
}

/// Refuses a radius no `n` points can keep in `bounds`: above the densest packing's
/// ([`poisson_geom::packing::r_max`]; a walled axis counts `r` wider, as disks may overhang it).
fn check_packs(n: usize, bounds: &Bounds, r: f64) -> Result<()> {
    let dim = bounds.dim();
    let room: f64 = (0..dim)
        .map(|k| bounds.extent(k) + if bounds.periodic(k) { 0.0 } else { r })
        .product();
    match poisson_geom::packing::r_max(n, room, dim) {
        Some(most) if r > most => Err(Error::parameter_error(
            "keep_radius",
            format!(
                "{r} is more than {n} points can keep in these bounds (the densest packing \
                 allows {most:.6})"
            ),
        )),
        _ => Ok(()),
    }
}

/// Relaxes `points` (flat, `bounds.dim()` coordinates a point) in place, calling `progress`
/// with each finished iteration and its energy.
///
/// # Errors
/// [`Error::Parameter`] for bad options (`iterations`, `sigma`, `step`, `keep_radius`), points
/// that are not whole, finite or inside `bounds` (`points`), and a radius the set cannot keep.
pub fn relax(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Relaxed> {
    options.validate()?;
    let dim = bounds.dim();
    if dim == 0 || dim > MAX_DIM {
        return Err(Error::parameter_error(
            "bounds",
            format!("relaxes 1 to {MAX_DIM} axes, got {dim}"),
        ));
    }
    if !points.len().is_multiple_of(dim) {
        return Err(Error::parameter_error(
            "points",
            format!("{} coordinates are not whole points of {dim}", points.len()),
        ));
    }
    if let Some((i, p)) = points
        .chunks_exact(dim)
        .enumerate()
        .find(|(_, p)| !bounds.contains(p))
    {
        return Err(Error::parameter_error(
            "points",
            format!("has point {i} at {p:?} outside the bounds (points must be inside them)"),
        ));
    }
    let n = points.len() / dim;
    if let Some(r) = options.keep_radius {
        check_packs(n, bounds, r)?;
    }
    let spacing = (bounds.volume() / n.max(1) as f64).powf(1.0 / dim as f64);
    let sigma = options.sigma * spacing;
    let kernel = step::Kernel::new(sigma, options.step, bounds);
    let threads = match options.threads {
        0 => std::thread::available_parallelism().map_or(1, usize::from),
        t => t,
    };
    let mut energy = Vec::with_capacity(options.iterations + 1);
    let mut next = vec![0.0; points.len()];
    let mut shares = vec![0.0; n];
    for it in 0..options.iterations {
        step::step(points, bounds, &kernel, threads, &mut next, &mut shares);
        // Summed in point order: the same energy on any thread count.
        let e = shares.iter().sum();
        energy.push(e);
        points.copy_from_slice(&next);
        progress(it + 1, e);
    }
    // The energy after the last step, by one more pass whose positions are dropped.
    step::step(points, bounds, &kernel, threads, &mut next, &mut shares);
    energy.push(shares.iter().sum());
    let keep_rounds = match options.keep_radius {
        Some(r) => keep::keep_radius(points, bounds, r, KEEP_ROUNDS)?,
        None => 0,
    };
    Ok(Relaxed {
        energy,
        sigma,
        keep_rounds,
    })
}
