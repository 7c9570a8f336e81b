//! # poisson-relax: blue noise past Poisson disk, by relaxing a set on the cell grid
//!
//! Gaussian blue noise (Ahmed, Ren and Wonka, ACM TOG 41(6), 2022) with the kernel cut at
//! 4.5 sigmas, so an iteration reads each point's neighbouring cells only and costs O(N);
//! periodic and walled axes (a wall is a mirror, so a box neither piles up nor empties along
//! its walls); any dimension; the same bytes on any thread count; and a **spacing
//! guarantee**: with a radius to keep, pairs nearer than it are pushed apart after the run
//! until none is, by the exact f64 test every other set passes. Its one step is
//! [`gbn::gbn_step`], the CPU twin of the compute shader's entry point of that name: both
//! run on the fixed-point [`Plan`], so the GPU gives the CPU's bytes.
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
pub mod gbn;
mod grid;
mod keep;
mod lloyd;
pub mod plan;

pub use bounds::{Bounds, MAX_DIM};
pub use keep::pairs_nearer;
pub use plan::{GPU_MAX_DIM, Plan};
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
/// The most iterations a run takes: the energy of each is kept (8 bytes an iteration).
pub const MAX_ITERATIONS: usize = 10_000_000;
/// The largest step taken (0.6 already diverges in 2D).
pub const MAX_STEP: f64 = 2.0;
/// Rounds of the spacing guarantee's pushes before a radius is declared out of reach.
pub const KEEP_ROUNDS: usize = 1000;

/// The relaxation a run takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Gaussian blue noise (Ahmed, Ren and Wonka 2022) on the fixed-point lattice: any
    /// dimension, the CPU and the GPU alike.
    #[default]
    Gbn,
    /// Lloyd's relaxation (each point to its exact Voronoi cell's centroid, the cell clipped
    /// to walled axes and wrapped on periodic ones), in 2D and 3D, on the CPU; `sigma` and
    /// `step` do not apply.
    Lloyd,
}

impl Method {
    /// Every method, by [`Method::name`].
    pub const ALL: [Self; 2] = [Self::Gbn, Self::Lloyd];

    /// `gbn` or `lloyd`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Gbn => "gbn",
            Self::Lloyd => "lloyd",
        }
    }
}

impl std::str::FromStr for Method {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                Error::parameter_error("method", format!("must be gbn or lloyd, got {s:?}"))
            })
    }
}

/// How a set is relaxed: built by [`Relax::new`] and its `with_*` builders.
#[derive(Debug, Clone, PartialEq)]
pub struct Relax {
    method: Method,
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
            method: Method::Gbn,
            iterations: DEFAULT_ITERATIONS,
            sigma: DEFAULT_SIGMA,
            step: DEFAULT_STEP,
            keep_radius: None,
            threads: 0,
        }
    }

    /// The relaxation ([`Method::Gbn`] unless told otherwise).
    #[must_use]
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// The relaxation this runs.
    #[must_use]
    pub fn method(&self) -> Method {
        self.method
    }

    /// Iterations, 1 to [`MAX_ITERATIONS`].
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

    /// The step (the gradient times sigma^2 times this), in `(0, 2]`.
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
        if self.iterations == 0 || self.iterations > MAX_ITERATIONS {
            return Err(Error::parameter_error(
                "iterations",
                format!(
                    "must be 1 to {MAX_ITERATIONS} (the energy of each is kept), got {}",
                    self.iterations
                ),
            ));
        }
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return Err(Error::parameter_error(
                "sigma",
                format!("must be a finite number > 0, got {}", self.sigma),
            ));
        }
        if !(self.step.is_finite() && self.step > 0.0 && self.step <= MAX_STEP) {
            return Err(Error::parameter_error(
                "step",
                format!("must be a number in (0, {MAX_STEP}], got {}", self.step),
            ));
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
    /// The kernel's width in the bounds' units (for [`Method::Lloyd`], which has none, the
    /// mean spacing `(V / N)^(1 / d)`).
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

/// The iterations of a run on the lattice: given the plan, the positions (moved in place),
/// the number of iterations and a progress callback, it returns the energy before each
/// iteration and after the last. [`iterate`] is the CPU's; `poisson-gpu` has the device's.
pub type Engine<'a> =
    dyn FnMut(&Plan, &mut Vec<i32>, usize, &mut dyn FnMut(usize, f64)) -> Result<Vec<f64>> + 'a;

/// `iterations` steps of [`gbn::gbn_step`] over `pos` on `threads` threads (0: every core),
/// calling `progress` with each finished iteration and its energy; returns the energy before
/// each iteration and after the last.
pub fn iterate(
    plan: &Plan,
    pos: &mut Vec<i32>,
    iterations: usize,
    threads: usize,
    progress: &mut dyn FnMut(usize, f64),
) -> Vec<f64> {
    let threads = match threads {
        0 => std::thread::available_parallelism().map_or(1, usize::from),
        t => t,
    };
    let mut energy = Vec::with_capacity(iterations + 1);
    let mut next = vec![0; pos.len()];
    for it in 0..iterations {
        let e = plan.energy(gbn::gbn_step(plan, pos, &mut next, threads));
        energy.push(e);
        std::mem::swap(pos, &mut next);
        progress(it + 1, e);
    }
    // The energy after the last step, by one more pass whose positions are dropped.
    energy.push(plan.energy(gbn::gbn_step(plan, pos, &mut next, threads)));
    energy
}

/// Relaxes `points` (flat, `bounds.dim()` coordinates a point) in place on the CPU, calling
/// `progress` with each finished iteration and its energy.
///
/// # Errors
/// As [`relax_with`].
pub fn relax(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Relaxed> {
    let threads = options.threads;
    if options.method == Method::Lloyd {
        return relax_lloyd(points, bounds, options, progress);
    }
    relax_with(
        points,
        bounds,
        options,
        progress,
        &mut |plan, pos, its, progress| Ok(iterate(plan, pos, its, threads, progress)),
    )
}

/// [`Method::Lloyd`]'s run: checks, the steps, the kept radius.
fn relax_lloyd(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Relaxed> {
    let n = check(points, bounds, options)?;
    let dim = bounds.dim();
    if !(2..=3).contains(&dim) {
        return Err(Error::parameter_error(
            "method",
            format!("lloyd relaxes 2 or 3 axes, got {dim} (gbn relaxes 1 to {MAX_DIM})"),
        ));
    }
    let threads = match options.threads {
        0 => std::thread::available_parallelism().map_or(1, usize::from),
        t => t,
    };
    let mut energy = Vec::with_capacity(options.iterations + 1);
    let mut next = vec![0.0; points.len()];
    for it in 0..options.iterations {
        let e = lloyd::lloyd_step(points, bounds, threads, &mut next);
        energy.push(e);
        points.copy_from_slice(&next);
        progress(it + 1, e);
    }
    energy.push(lloyd::lloyd_step(points, bounds, threads, &mut next));
    let keep_rounds = match options.keep_radius {
        Some(r) => keep::keep_radius(points, bounds, r, KEEP_ROUNDS)?,
        None => 0,
    };
    Ok(Relaxed {
        energy,
        sigma: (bounds.volume() / n.max(1) as f64).powf(1.0 / dim as f64),
        keep_rounds,
    })
}

/// Checks the options and the points for `bounds`; returns the number of points.
fn check(points: &[f64], bounds: &Bounds, options: &Relax) -> Result<usize> {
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
    Ok(n)
}

/// Relaxes `points` (flat, `bounds.dim()` coordinates a point) in place, the iterations run
/// by `engine`, calling `progress` with each finished iteration and its energy: checks the
/// options and the points, puts them on the lattice ([`Plan`]), runs the engine, brings them
/// back and keeps the radius. Every front end and device relaxes through here.
///
/// # Errors
/// [`Error::Parameter`] for bad options (`iterations`, `sigma`, `step`, `keep_radius`), points
/// that are not whole, finite or inside `bounds` (`points`; a point on an upper bound is
/// taken), a radius the set cannot keep, and the engine's errors.
pub fn relax_with(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
    engine: &mut Engine<'_>,
) -> Result<Relaxed> {
    let n = check(points, bounds, options)?;
    if options.method != Method::Gbn {
        return Err(Error::parameter_error(
            "method",
            format!(
                "{} runs on the CPU only (poisson_relax::relax); this engine relaxes by gbn",
                options.method.name()
            ),
        ));
    }
    let dim = bounds.dim();
    let spacing = (bounds.volume() / n.max(1) as f64).powf(1.0 / dim as f64);
    let sigma = options.sigma * spacing;
    // The step is given as in 2D: the kernel's mass over a set of mean spacing sigma is
    // (2 pi)^(d/2), so it is scaled by (2 pi)^(1 - d/2) to descend alike in every dimension
    // (unscaled, 0.3 diverges in 3D).
    let tau = options.step * std::f64::consts::TAU.powf(1.0 - 0.5 * dim as f64);
    // Cut to half the shortest periodic axis, where the nearest image stops being the only one.
    let half = (0..dim)
        .filter(|&k| bounds.periodic(k))
        .map(|k| 0.5 * bounds.extent(k))
        .fold(f64::INFINITY, f64::min);
    let plan = Plan::new(bounds, n, sigma, (gbn::REACH * sigma).min(half), tau)?;
    let mut pos = plan.to_lattice(points);
    let energy = engine(&plan, &mut pos, options.iterations, progress)?;
    plan.from_lattice(&pos, points);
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
