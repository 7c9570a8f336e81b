//! A run's description part by part: the accessors that read it and the `with_*` builders
//! that change one part each (the fields stay private to `params`).

use super::{Params, Resources, ShapeKind};
use crate::sampler::Algorithm;
use crate::spacing::Spacing;
use poisson_geom::field::Density;
use poisson_geom::pointset::PointSet;
use poisson_geom::polygon::Polygon;
use std::sync::Arc;

/// The description, part by part: read here, changed only through the `with_*` builders, so a
/// run's description is built in one expression from [`Params::new`].
impl Params {
    /// The dimension, 1..=[`MAX_DIM`](crate::limits::MAX_DIM).
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// How far apart the samples are.
    #[must_use]
    pub fn spacing(&self) -> &Spacing {
        &self.spacing
    }

    /// The smallest distance the spacing asks for ([`Spacing::min_radius`]); `None` under a
    /// count, whose radius the run searches: its outcome has it ([`Achieved`](crate::Achieved),
    /// [`Spacing::achieved`]).
    #[must_use]
    pub fn radius(&self) -> Option<f64> {
        self.spacing.min_radius()
    }

    /// Candidates per active sample.
    #[must_use]
    pub fn k(&self) -> usize {
        self.k
    }

    /// The seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Whether every axis is periodic (boxes only); [`Params::periodic_axes`] names them one
    /// by one.
    #[must_use]
    pub fn periodic(&self) -> bool {
        self.dim > 0 && self.periodic.len() == self.dim && self.periodic_axes_valid()
    }

    /// The periodic axes, ascending, each once (empty: none).
    #[must_use]
    pub fn periodic_axes(&self) -> &[usize] {
        &self.periodic
    }

    /// Whether some axes are periodic and others not.
    #[must_use]
    pub fn partly_periodic(&self) -> bool {
        !self.periodic.is_empty() && !self.periodic()
    }

    fn periodic_axes_valid(&self) -> bool {
        self.periodic.iter().all(|&a| a < self.dim)
    }

    /// The candidate scheme.
    #[must_use]
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// What the run may use: memory, threads, the size of its tiles.
    #[must_use]
    pub fn resources(&self) -> Resources {
        self.resources
    }

    /// Exactly this many samples, the radius searched ([`Sampler::with_count`](crate::Sampler::with_count)).
    #[must_use]
    pub fn count(&self) -> Option<usize> {
        self.spacing.count()
    }

    /// Whether every prefix of the output is well spread ([`Sampler::with_progressive`](crate::Sampler::with_progressive)).
    #[must_use]
    pub fn progressive(&self) -> bool {
        self.progressive
    }

    /// The shape by name (the domain in `N` dimensions: [`Params::shape`]).
    #[must_use]
    pub fn shape_kind(&self) -> ShapeKind {
        self.shape
    }

    /// A radius field in place of one radius, stretched over the bounds.
    #[must_use]
    pub fn density(&self) -> Option<&Density> {
        self.spacing.density()
    }

    /// Points already placed, first in the output ([`Sampler::with_initial`](crate::Sampler::with_initial)).
    #[must_use]
    pub fn initial(&self) -> Option<&PointSet> {
        self.initial.as_ref()
    }

    /// One radius per axis ([`Sampler::with_axis_radii`](crate::Sampler::with_axis_radii)); empty for one radius on every axis.
    #[must_use]
    pub fn axis_radii(&self) -> &[f64] {
        self.spacing.axis_radii()
    }

    /// The polygon of [`ShapeKind::Polygon`]; its bounding box replaces the bounds.
    #[must_use]
    pub fn polygon(&self) -> Option<&Arc<Polygon>> {
        self.polygon.as_ref()
    }

    /// Whether the set is made locally stable ([`Params::with_stable`]).
    #[must_use]
    pub fn stable(&self) -> bool {
        self.stable
    }
}

/// `with_NAME(value)`: the description with one part changed (a builder a part).
macro_rules! builders {
    ($($(#[$doc:meta])* $name:ident($arg:ident: $ty:ty) => $($field:ident).+;)*) => {
        $($(#[$doc])* #[must_use] pub fn $name(mut self, $arg: $ty) -> Self {
            self.$($field).+ = $arg;
            self
        })*
    };
}

/// The builders: each returns the description with one part changed.
impl Params {
    /// Every axis periodic, or none (boxes only).
    #[must_use]
    pub fn with_periodic(mut self, periodic: bool) -> Self {
        self.periodic = if periodic {
            (0..self.dim).collect()
        } else {
            Vec::new()
        };
        self
    }

    /// These axes periodic and the others not (boxes only), in any order, repeats ignored;
    /// [`Params::validate`] refuses an axis past the dimension. `--periodic 0,2` in the CLI.
    ///
    /// ```
    /// use poisson_core::{Params, Spacing};
    /// let p = Params::new(3, Spacing::Radius(0.1)).with_periodic_axes(vec![2, 0, 2]);
    /// assert_eq!((p.periodic_axes(), p.periodic()), (&[0, 2][..], false));
    /// let all = Params::new(2, Spacing::Radius(0.1)).with_periodic_axes(vec![1, 0]);
    /// assert_eq!(all, Params::new(2, Spacing::Radius(0.1)).with_periodic(true));
    /// ```
    #[must_use]
    pub fn with_periodic_axes(mut self, mut axes: Vec<usize>) -> Self {
        axes.sort_unstable();
        axes.dedup();
        self.periodic = axes;
        self
    }

    /// The spacing replaced (a radius, per-axis radii, a field or a count); every other part
    /// kept, the algorithm too.
    #[must_use]
    pub fn with_spacing(self, spacing: Spacing) -> Self {
        Self { spacing, ..self }
    }

    builders! {
        /// Candidates per active sample.
        with_k(k: usize) => k;
        /// The seed.
        with_seed(seed: u64) => seed;
        /// The shape by name.
        with_shape(shape: ShapeKind) => shape;
        /// `(min, max)` per axis; empty means `0:1` on every axis.
        with_bounds(bounds: Vec<(f64, f64)>) => bounds;
        /// The candidate scheme.
        with_algorithm(algorithm: Algorithm) => algorithm;
        /// What the run may use (none of it changes the set).
        with_resources(resources: Resources) => resources;
        /// Threads (0: every core); the set does not depend on it.
        with_threads(threads: usize) => resources.threads;
        /// The memory budget in bytes.
        with_memory_budget(bytes: u64) => resources.memory_budget;
        /// Expected samples per tile of a tiled run (a parameter of the set, like the seed).
        with_tile_size(samples: usize) => resources.tile_size;
        /// Order the output so that every prefix is well spread.
        with_progressive(progressive: bool) => progressive;
        /// Points already placed, first in the output.
        with_initial(initial: Option<PointSet>) => initial;
        /// The polygon of [`ShapeKind::Polygon`].
        with_polygon(polygon: Option<Arc<Polygon>>) => polygon;
    }
}
