//! The sampler: Bridson's algorithm, the surface variant and dart throwing over one grid.
//!
//! This file is the public API ([`Sampler`], with every one of its methods, and
//! [`Progress`]); the run over one grid ([`Samples`]) and its parts, each a type that owns
//! its state, live beside it:
//! - `run.rs`: [`Samples`]: starting a run (validate, budget, store), the first sample,
//!   insertion, darts;
//! - `query.rs`: `Store`, the samples in their background grid (conflicts, the gather,
//!   the bucket walks), laid out as `layout.rs` decides (slots or buckets);
//! - `area.rs`: `Area`, where samples may go and darts are drawn;
//! - `candidates.rs`: `Growth`, Bridson's growth: the one-by-one and the grouped candidate
//!   loops that must stay bit-identical, and the test that holds them;
//! - `shell.rs`: candidate generation (`ShellBuffer`, directions);
//! - `fill.rs`: `Fill`, maximal mode's gap filling;
//! - `counted/`: the runs wrapped on the user's terms: exact counts (`streamed.rs` for a
//!   large count that streams), progressive order and per-axis radii;
//! - `radius_field.rs`: a radius field's run over level grids (`radius_field/tile.rs`: a
//!   tile of one).

use crate::achieved::Achieved;
use crate::limits::{
    DEFAULT_K, DEFAULT_MEMORY_BUDGET, DEFAULT_TILE_SAMPLES, MAXIMAL_MAX_DIM, SCALE_MAX,
    SURFACE_EPS, check_radius,
};
use crate::phases::PhasePlan;
use poisson_geom::domain::{Aabb, Ball, Domain, Shape};
use poisson_geom::error::{Error, Result};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

mod algorithm;
mod area;
mod buffers;
mod candidates;
mod checks;
mod counted;
mod drive;
mod fill;
mod graph;
mod layout;
mod levels;
mod phases;
mod plan;
mod query;
mod radius_field;
mod run;
mod schedule;
mod shell;
mod tiled;
mod tiling;
pub use algorithm::Algorithm;
pub use counted::Counted;
pub use graph::{TileGraph, TileOutput};
pub use levels::Levels;
pub use plan::RunKind;
use plan::RunPlan;
use poisson_geom::field::RadiusField;
pub(crate) use radius_field::FieldSpec;
pub use run::Samples;

/// Progress of a running generation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Samples accepted so far.
    pub samples: usize,
    /// Samples still active.
    pub active: usize,
    /// Candidates tested so far.
    pub candidates: u64,
}

/// A Poisson-disk sampler in `N` dimensions, configured with consuming `with_*` methods.
///
/// ```
/// use poisson_core::Sampler;
/// let pts = Sampler::<2>::new(0.05).with_seed(1).generate().unwrap();
/// assert!(pts.len() > 200);
/// // No two samples closer than the radius (`poisson-measure` checks large sets in O(n)).
/// for (i, p) in pts.iter().enumerate() {
///     for q in &pts[..i] {
///         assert!((p[0] - q[0]).hypot(p[1] - q[1]) >= 0.05);
///     }
/// }
/// ```
#[derive(Debug, Clone)]
pub struct Sampler<const N: usize> {
    shape: Shape<N>,
    periodic: [bool; N],
    radius: f64,
    k: usize,
    seed: u64,
    algorithm: Algorithm,
    budget: u64,
    threads: usize,
    tile_samples: usize,
    field: Option<FieldSpec<N>>,
    count: Option<usize>,
    progressive: bool,
    initial: Option<Arc<Vec<[f64; N]>>>,
    axis_radii: Option<[f64; N]>,
}

impl<const N: usize> Sampler<N> {
    /// A sampler of the unit box `[0, 1)^N` with minimum distance `radius`, k = 30, seed 0.
    #[must_use]
    pub fn new(radius: f64) -> Self {
        Self {
            shape: Shape::Box(Aabb::UNIT),
            periodic: [false; N],
            radius,
            k: DEFAULT_K,
            seed: 0,
            algorithm: Algorithm::Bridson,
            budget: DEFAULT_MEMORY_BUDGET,
            threads: 0,
            tile_samples: DEFAULT_TILE_SAMPLES,
            field: None,
            count: None,
            progressive: false,
            initial: None,
            axis_radii: None,
        }
    }

    /// Samples the box `[min, max)`.
    #[must_use]
    pub fn with_box(mut self, min: [f64; N], max: [f64; N]) -> Self {
        self.shape = Shape::Box(Aabb::new(min, max));
        self
    }

    /// Samples the open ball of `radius` around `center`.
    #[must_use]
    pub fn with_ball(mut self, center: [f64; N], radius: f64) -> Self {
        self.shape = Shape::Ball(Ball { center, radius });
        self
    }

    /// Samples a shape.
    #[must_use]
    pub fn with_shape(mut self, shape: Shape<N>) -> Self {
        self.shape = shape;
        self
    }

    /// Samples a user domain.
    #[must_use]
    pub fn with_domain(mut self, domain: impl Domain<N> + 'static) -> Self {
        self.shape = Shape::Custom(Arc::new(domain));
        self
    }

    /// Makes every axis periodic (toroidal), or none. Boxes only.
    #[must_use]
    pub fn with_periodic(mut self, periodic: bool) -> Self {
        self.periodic = [periodic; N];
        self
    }

    /// Chooses periodic axes one by one. Boxes only.
    #[must_use]
    pub fn with_periodic_axes(mut self, periodic: [bool; N]) -> Self {
        self.periodic = periodic;
        self
    }

    /// Candidates per active sample (Bridson's k), at least 1.
    #[must_use]
    pub fn with_k(mut self, k: usize) -> Self {
        self.k = k;
        self
    }

    /// The seed: the same parameters and seed give bit-identical points everywhere.
    #[must_use]
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// The candidate scheme.
    #[must_use]
    pub fn with_algorithm(mut self, algorithm: Algorithm) -> Self {
        self.algorithm = algorithm;
        self
    }

    /// The most memory a run may use, in bytes (default 4 GiB).
    #[must_use]
    pub fn with_memory_budget(mut self, bytes: u64) -> Self {
        self.budget = bytes;
        self
    }

    /// Threads a run may use; 0 (the default) uses every core. The set does not depend on
    /// it: any thread count gives the same bits.
    #[must_use]
    pub fn with_threads(mut self, threads: usize) -> Self {
        self.threads = threads;
        self
    }

    /// Expected samples per tile of a tiled run (default [`DEFAULT_TILE_SAMPLES`], at least
    /// 1). A domain that holds more than about two tiles along an axis is generated tile by
    /// tile (see [`Sampler::generate`]); the tile size is a parameter of the set, as the seed
    /// is: another size gives another set.
    #[must_use]
    pub fn with_tile_size(mut self, samples: usize) -> Self {
        self.tile_samples = samples;
        self
    }

    /// Makes the radius a function of position: samples `p` and `q` conflict when
    /// `|p - q| < max(r(p), r(q))` (see [`RadiusField`]), Bridson's candidates around `p` lie
    /// in `[r(p), 2 r(p))`, and the radius given to [`Sampler::new`] is not used. The field
    /// must stay finite and within `r_min..=r_max` wherever it is asked (inside the domain);
    /// a value outside is an error that names the point. A conflict test costs a few cells per
    /// power of two in `r_max / r_min` (levels by radius class), so the run stays O(N) at large
    /// ratios.
    ///
    /// Bridson, the surface variant and dart throwing take a field; maximal mode does not
    /// ([`Error::Unsupported`]). A large domain is tiled with distances in `r_max`, on
    /// every thread, and streamed ([`RunKind::FieldTiled`]; the same set on any thread
    /// count); a small domain, or one with initial points, is one grid on one thread.
    #[must_use]
    pub fn with_radius_field(
        self,
        field: impl RadiusField<N> + 'static,
        r_min: f64,
        r_max: f64,
    ) -> Self {
        self.with_shared_field(Arc::new(field), r_min, r_max)
    }

    /// [`Sampler::with_radius_field`] with a field already shared.
    #[must_use]
    pub fn with_shared_field(
        mut self,
        field: Arc<dyn RadiusField<N>>,
        r_min: f64,
        r_max: f64,
    ) -> Self {
        self.field = Some(FieldSpec {
            field,
            r_min,
            r_max,
        });
        self
    }

    /// The radius range of the field, `None` for a uniform radius.
    #[must_use]
    pub fn field_range(&self) -> Option<(f64, f64)> {
        self.field.as_ref().map(|f| (f.r_min, f.r_max))
    }

    /// The radius at `p`: the field's value there, or the uniform radius.
    #[must_use]
    pub fn radius_at(&self, p: &[f64; N]) -> f64 {
        self.field
            .as_ref()
            .map_or(self.radius, |f| f.field.radius(p))
    }

    /// The threads a run may use (0: every core).
    #[must_use]
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// How many tiles the run is cut into along each axis, or `None` when it runs as one
    /// grid over the whole domain (a small domain, or a periodic axis shorter than two
    /// tiles) or the parameters are invalid.
    #[must_use]
    pub fn tile_counts(&self) -> Option<[usize; N]> {
        match self.run_plan().ok()? {
            RunPlan::Tiled(_, p) | RunPlan::FieldTiled(_, p) => Some(p.n),
            _ => None,
        }
    }

    /// The kind of run [`Sampler::generate`] makes: counted, field, tiled or one grid, decided
    /// in one place for every entry point.
    ///
    /// ```
    /// use poisson_core::{RunKind, Sampler};
    /// assert_eq!(Sampler::<2>::new(0.001).run_kind().unwrap(), RunKind::Tiled);
    /// assert_eq!(Sampler::<2>::new(0.1).run_kind().unwrap(), RunKind::OneGrid);
    /// assert_eq!(Sampler::<2>::new(0.1).with_count(50).run_kind().unwrap(), RunKind::Counted);
    /// ```
    ///
    /// # Errors
    /// As [`Sampler::iter`], for a plain run's parameters.
    pub fn run_kind(&self) -> Result<RunKind> {
        self.run_plan().map(|p| p.kind())
    }

    /// The plan of the phases algorithm over this sampler's box, radius, periodic axes and
    /// seed (whatever its own algorithm): what `poisson_gpu::phases::run` runs on a device,
    /// with the output [`Algorithm::Phases`](super::Algorithm::Phases) gives here.
    ///
    /// ```
    /// use poisson_core::{Algorithm, PointSet, Sampler};
    /// let s = Sampler::<2>::new(0.05).with_seed(4).with_algorithm(Algorithm::Phases);
    /// let plan = s.phase_plan().unwrap();
    /// let grid = plan.run(1);
    /// assert_eq!(plan.set(&grid), PointSet::from_points(&s.generate().unwrap()));
    /// ```
    ///
    /// # Errors
    /// As [`Sampler::generate`] with [`Algorithm::Phases`](super::Algorithm::Phases).
    pub fn phase_plan(&self) -> Result<PhasePlan> {
        self.plan_phases()
    }

    /// The minimum distance.
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The shape sampled.
    #[must_use]
    pub fn shape(&self) -> &Shape<N> {
        &self.shape
    }

    /// The periodic axes.
    #[must_use]
    pub fn periodic(&self) -> [bool; N] {
        self.periodic
    }

    /// Starts a lazy run over one grid of the whole domain: the iterator yields each sample
    /// as it is accepted, with the active list and the parent visible (for watching Bridson
    /// grow). It is [`Sampler::generate`]'s set wherever that runs as one grid
    /// ([`Sampler::tile_counts`] is `None`); a tiled run's set differs.
    ///
    /// # Errors
    /// Any invalid parameter ([`Error::InvalidRadius`], [`Error::InvalidK`],
    /// [`Error::InvalidBounds`], [`Error::InvalidBall`], [`Error::PeriodicNeedsBox`]),
    /// [`Error::Unresolvable`] when f64 cannot resolve the radius at the domain's coordinates,
    /// [`Error::OverBudget`] when the run would not fit the memory budget, and
    /// [`Error::EmptyDomain`] when no starting point is found.
    ///
    /// A sampler with a radius field has no lazy run: [`Error::Unsupported`].
    pub fn iter(&self) -> Result<Samples<N>> {
        match self.run_plan()? {
            RunPlan::Field(_) | RunPlan::FieldTiled(..) => Err(Error::Unsupported {
                what: "a lazy run (iter) with a radius field",
            }),
            RunPlan::Counted | RunPlan::CountStream(_) => Err(Error::Unsupported {
                what: "a lazy run (iter) with a count, a progressive order or per-axis radii",
            }),
            RunPlan::Phases(_) => Err(Error::Unsupported {
                what: "a lazy run (iter) with the phases algorithm",
            }),
            RunPlan::Tiled(..) | RunPlan::OneGrid => Samples::start(self),
        }
    }

    /// Runs to completion and returns the samples: in the order they were accepted, tile by
    /// tile where the run is tiled ([`Sampler::tile_counts`]). The set depends on the
    /// parameters and the seed only, never on [`Sampler::with_threads`].
    ///
    /// # Errors
    /// As [`Sampler::iter`].
    pub fn generate(&self) -> Result<Vec<[f64; N]>> {
        self.generate_with(|_| {}, None)
    }

    /// Runs to completion, calling `progress` as it goes (every 4096 samples, or every row of
    /// tiles) and stopping with [`Error::Cancelled`] soon after `cancel` becomes true.
    ///
    /// # Errors
    /// As [`Sampler::iter`], and [`Error::Cancelled`].
    pub fn generate_with(
        &self,
        mut progress: impl FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<Vec<[f64; N]>> {
        match self.run_plan()? {
            RunPlan::Counted | RunPlan::CountStream(_) => self
                .generate_counted(progress, cancel)
                .map(|run| run.points),
            RunPlan::Field(spec) => self.generate_field(spec, &mut progress, cancel),
            RunPlan::Phases(plan) => Ok(self.generate_phases(&plan)),
            RunPlan::FieldTiled(spec, plan) => {
                self.check_field_tiled(spec, None)?;
                let mut out = Vec::new();
                let mut keep = |tile: &[[f64; N]]| {
                    out.extend_from_slice(tile);
                    Ok(())
                };
                self.run_tiled(&plan, &mut keep, &mut progress, cancel)?;
                Ok(out)
            }
            RunPlan::Tiled(bounds, plan) => {
                // Only the samples stay in memory (each tile's grid is small).
                let est = self.budget(&bounds).map_or(f64::INFINITY, |b| b.est);
                let needed = est * (8 * N) as f64;
                if needed > self.budget as f64 {
                    return Err(Error::OverBudget {
                        radius: self.radius,
                        needed_bytes: needed.ceil().min(u128::MAX as f64) as u128,
                        budget_bytes: self.budget,
                        what: "samples held in memory (stream them instead)",
                    });
                }
                let mut out = Vec::new();
                self.run_tiled(
                    &plan,
                    &mut |tile| {
                        out.extend_from_slice(tile);
                        Ok(())
                    },
                    &mut progress,
                    cancel,
                )?;
                Ok(out)
            }
            RunPlan::OneGrid => {
                let mut run = Samples::start(self)?;
                drive::drive(&mut run, Some(&mut progress), cancel)?;
                Ok(run.into_points())
            }
        }
    }

    /// Runs to completion handing the samples to `sink` as they are finished, in
    /// [`Sampler::generate`]'s order, and returns how many there were. A tiled run holds only
    /// two rows of tiles at a time (and the first row, on a periodic last axis), so sets
    /// larger than memory go straight to a file (maximal mode too, and a count of
    /// [`STREAM_COUNT_FROM`](crate::limits::STREAM_COUNT_FROM) or more); a one-grid run hands over the whole set at the end.
    /// An error from `sink` stops the run and is returned.
    ///
    /// ```
    /// let s = poisson_core::Sampler::<2>::new(0.002).with_seed(3);
    /// let mut n = 0;
    /// let total = s.stream(|tile| { n += tile.len(); Ok(()) }).unwrap();
    /// assert_eq!(n, total);
    /// assert_eq!(total, s.generate().unwrap().len());
    /// ```
    ///
    /// # Errors
    /// As [`Sampler::generate_with`], and whatever `sink` returns.
    pub fn stream(&self, sink: impl FnMut(&[[f64; N]]) -> Result<()>) -> Result<usize> {
        self.stream_with(sink, |_| {}, None)
    }

    /// [`Sampler::stream`] with progress and cancellation as in [`Sampler::generate_with`].
    ///
    /// # Errors
    /// As [`Sampler::stream`].
    pub fn stream_with(
        &self,
        sink: impl FnMut(&[[f64; N]]) -> Result<()>,
        progress: impl FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<usize> {
        self.stream_counted(sink, progress, cancel).map(|got| got.0)
    }

    /// [`Sampler::stream_with`] that also reports what the run achieved: the samples
    /// handed over and, under [`Sampler::with_count`], the radius searched and the runs
    /// made (the radius given and 1 run otherwise).
    ///
    /// ```
    /// let s = poisson_core::Sampler::<2>::new(0.1).with_count(500).with_seed(1);
    /// let (n, got) = s.stream_counted(|_| Ok(()), |_| {}, None).unwrap();
    /// assert_eq!(n, 500);
    /// assert!(got.radius > 0.02 && got.radius < 0.06);
    /// ```
    ///
    /// # Errors
    /// As [`Sampler::stream`].
    pub fn stream_counted(
        &self,
        mut sink: impl FnMut(&[[f64; N]]) -> Result<()>,
        mut progress: impl FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(usize, Achieved)> {
        let plain = |samples| (samples, Achieved::uniform(self.radius, N, 1));
        match self.run_plan()? {
            RunPlan::CountStream(n) => {
                let (samples, r, runs) = self.stream_count(n, &mut sink, &mut progress, cancel)?;
                Ok((samples, Achieved::uniform(r, N, runs)))
            }
            RunPlan::Tiled(_, plan) | RunPlan::FieldTiled(_, plan) => self
                .run_tiled(&plan, &mut sink, &mut progress, cancel)
                .map(plain),
            RunPlan::Counted => {
                let run = self.generate_counted(progress, cancel)?;
                sink(&run.points)?;
                Ok((run.points.len(), run.achieved))
            }
            RunPlan::Field(_) | RunPlan::OneGrid | RunPlan::Phases(_) => {
                let points = self.generate_with(progress, cancel)?;
                sink(&points)?;
                Ok(plain(points.len()))
            }
        }
    }

    /// Asks for exactly `n` samples (the initial points included) in place of a radius. The
    /// radius is searched: a run at the radius that should give slightly more than `n`, runs
    /// nearer until one lands between `n` and a few percent over it (usually the first), and
    /// then weighted sample elimination (Yuksel 2015) removes the surplus, the most crowded
    /// sample first. Every pair keeps the radius of the run that was trimmed, reported by
    /// [`Sampler::generate_counted`]. The radius given to [`Sampler::new`] is not used.
    ///
    /// ```
    /// let s = poisson_core::Sampler::<2>::new(0.1).with_count(1000).with_seed(2);
    /// let run = s.generate_counted(|_| {}, None).unwrap();
    /// assert_eq!(run.points.len(), 1000);
    /// assert!(run.achieved.radius > 0.02 && run.achieved.radius < 0.04);
    /// ```
    #[must_use]
    pub fn with_count(mut self, n: usize) -> Self {
        self.count = Some(n);
        self
    }

    /// Orders the output so that every prefix is well spread: the first quarter of the
    /// samples is itself a Poisson-disk set at about twice the radius. The initial points
    /// stay first. The set is the same; only its order changes.
    #[must_use]
    pub fn with_progressive(mut self, progressive: bool) -> Self {
        self.progressive = progressive;
        self
    }

    /// Points already placed: they come first in the output, bit for bit, and every new
    /// sample keeps the radius from them (they are also parents, so Bridson grows from them).
    /// They must lie in the domain; pairs of them closer than the radius are kept. A large
    /// domain is tiled and threaded as without them (each tile holds those in its reach;
    /// the same set on any thread count); maximal mode and periodic axes keep one grid.
    #[must_use]
    pub fn with_initial(mut self, points: Vec<[f64; N]>) -> Self {
        self.initial = if points.is_empty() {
            None
        } else {
            Some(Arc::new(points))
        };
        self
    }

    /// A radius per axis: the exclusion region is the axis-aligned ellipsoid with these
    /// semi-axes, that is, distances are measured after dividing each coordinate by its
    /// axis's radius. The radius given to [`Sampler::new`] is not used.
    #[must_use]
    pub fn with_axis_radii(mut self, radii: [f64; N]) -> Self {
        self.axis_radii = Some(radii);
        self
    }

    /// The count asked for by [`Sampler::with_count`].
    #[must_use]
    pub fn count(&self) -> Option<usize> {
        self.count
    }

    /// The initial points of [`Sampler::with_initial`] (empty when none).
    #[must_use]
    pub fn initial(&self) -> &[[f64; N]] {
        self.initial.as_deref().map_or(&[], Vec::as_slice)
    }

    /// The per-axis radii of [`Sampler::with_axis_radii`].
    #[must_use]
    pub fn axis_radii(&self) -> Option<[f64; N]> {
        self.axis_radii
    }

    /// Runs to completion as [`Sampler::generate_with`] does, and reports the radius
    /// achieved (the searched one under [`Sampler::with_count`]) and the runs it took.
    ///
    /// # Errors
    /// As [`Sampler::generate_with`]; a count of 0 or below the initial points, bad
    /// per-axis radii, and a count the domain cannot hold at any usable radius are
    /// [`Error::Parameter`] (`count`, `radius`).
    pub fn generate_counted(
        &self,
        mut progress: impl FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<Counted<N>> {
        self.run_counted(&mut progress, cancel)
    }
}
