//! How a set is relaxed ([`Relax`], [`Method`]), what a run did ([`Relaxed`]), and the checks
//! every run makes of its options and points.

use crate::bounds::{Bounds, MAX_DIM};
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
    pub(crate) method: Method,
    pub(crate) iterations: usize,
    pub(crate) sigma: f64,
    pub(crate) step: f64,
    pub(crate) keep_radius: Option<f64>,
    pub(crate) keep_field: bool,
    pub(crate) threads: usize,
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
            keep_field: false,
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

    /// Under a radius field ([`crate::relax_field`]): after the run no pair nearer than the larger
    /// of the field's radii at its points, the rule of every set drawn under a field.
    #[must_use]
    pub fn with_keep_field(mut self, keep: bool) -> Self {
        self.keep_field = keep;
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
    /// mean spacing `(V / N)^(1 / d)`; under a radius field, [`crate::relax_field`], the width per
    /// unit of the field's radius).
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

/// Checks the options and the points for `bounds`; returns the number of points.
pub(crate) fn check(points: &[f64], bounds: &Bounds, options: &Relax) -> Result<usize> {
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

/// Threads asked for, 0 meaning every core.
pub(crate) fn resolve(threads: usize) -> usize {
    match threads {
        0 => std::thread::available_parallelism().map_or(1, usize::from),
        t => t,
    }
}

/// Refuses Lloyd outside 2D and 3D.
pub(crate) fn lloyd_dims(dim: usize) -> Result<()> {
    if (2..=3).contains(&dim) {
        Ok(())
    } else {
        Err(Error::parameter_error(
            "method",
            format!("lloyd relaxes 2 or 3 axes, got {dim} (gbn relaxes 1 to {MAX_DIM})"),
        ))
    }
}
