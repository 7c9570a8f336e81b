//! `Params`: the parameters of a run whose dimension is known only at run time, built by
//! [`Params::new`] from a [`Spacing`], and the one place where they become a [`Sampler`]
//! ([`Params::sampler`]).

use crate::classes::Classes;
use crate::dispatch::{WithDim, with_dim};
use crate::limits::{DEFAULT_DARTS_PER_SAMPLE, DEFAULT_K, MAX_DIM};
use crate::phases::PhasePlan;
use crate::runtime::AnySampler;
use crate::sampler::{Algorithm, RunKind, Sampler};
use crate::spacing::Spacing;
use poisson_geom::domain::Domain;
use poisson_geom::domain::{Aabb, Ball, Shape, unit_ball_volume};
use poisson_geom::error::{Error, Result};
use poisson_geom::pointset::PointSet;
use poisson_geom::polygon::Polygon;
use std::sync::Arc;

mod classes;
mod in_plane;
mod kinds;
mod parts;

use in_plane::InPlane;
pub use kinds::{Resources, ShapeKind};

/// Parameters of a run whose dimension is known only at run time: built by [`Params::new`]
/// and the `with_*` builders, read part by part; their fields are private.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Dimension, 1..=[`MAX_DIM`].
    dim: usize,
    /// How far apart the samples are: one radius, per-axis radii, a field, or a count over
    /// any of them.
    spacing: Spacing,
    /// Candidates per active sample.
    k: usize,
    /// Seed.
    seed: u64,
    /// Box or inscribed ball.
    shape: ShapeKind,
    /// `(min, max)` per axis; empty means `0:1` on every axis.
    bounds: Vec<(f64, f64)>,
    /// The periodic axes, ascending, each once (boxes only).
    periodic: Vec<usize>,
    /// Candidate scheme.
    algorithm: Algorithm,
    /// What the run may use: memory, threads, the size of its tiles.
    resources: Resources,
    /// Order the output so that every prefix is well spread ([`Sampler::with_progressive`]).
    progressive: bool,
    /// Points already placed, first in the output ([`Sampler::with_initial`]).
    initial: Option<PointSet>,
    /// The polygon of [`ShapeKind::Polygon`]; its bounding box replaces the bounds.
    polygon: Option<Arc<Polygon>>,
    /// Several classes at once ([`Params::with_classes`]); the spacing is then unused.
    classes: Option<Arc<Classes>>,
    /// A locally stable one-class set ([`Params::with_stable`]).
    stable: bool,
}

impl Default for Params {
    /// `Params::new(2, Spacing::Radius(0.01))`.
    fn default() -> Self {
        Self::new(2, Spacing::Radius(0.01))
    }
}

impl Params {
    /// The one constructor: `dim` dimensions spaced by `spacing`, with every other parameter
    /// at its default (the unit box, k = [`DEFAULT_K`], seed 0, every core) and the algorithm
    /// the spacing implies ([`Spacing::default_algorithm`]). Front ends build `Params` here and
    /// then set the fields their users chose.
    ///
    /// ```
    /// use poisson_core::{Algorithm, Params, Spacing};
    /// let p = Params::new(3, Spacing::Count(500));
    /// assert_eq!((p.dim(), p.count(), p.algorithm()), (3, Some(500), Algorithm::Surface));
    /// ```
    #[must_use]
    pub fn new(dim: usize, spacing: Spacing) -> Self {
        let algorithm = spacing.default_algorithm();
        Self {
            dim,
            spacing,
            k: DEFAULT_K,
            seed: 0,
            shape: ShapeKind::Box,
            bounds: Vec::new(),
            periodic: Vec::new(),
            algorithm,
            resources: Resources::default(),
            progressive: false,
            initial: None,
            polygon: None,
            classes: None,
            stable: false,
        }
    }

    /// A run on a mesh's surface ([`MeshSampler::new`](crate::mesh::MeshSampler::new)): three
    /// coordinates, `k` the surface's darts per sample placed
    /// ([`DEFAULT_DARTS_PER_SAMPLE`](crate::limits::DEFAULT_DARTS_PER_SAMPLE)), every other
    /// part as [`Params::new`] sets it.
    ///
    /// ```
    /// use poisson_core::{Params, Spacing};
    /// let p = Params::surface(Spacing::VertexRadii(vec![0.1, 0.2, 0.1]));
    /// assert_eq!((p.dim(), p.k()), (3, poisson_core::limits::DEFAULT_DARTS_PER_SAMPLE));
    /// ```
    #[must_use]
    pub fn surface(spacing: Spacing) -> Self {
        Self::new(3, spacing).with_k(DEFAULT_DARTS_PER_SAMPLE)
    }

    /// These parameters asked for exactly `n` samples, the spacing they had kept in shape
    /// (per-axis radii keep their ratios, a field its form) and its scale searched; the
    /// algorithm becomes a count's default ([`Spacing::default_algorithm`]), so set another
    /// after this call.
    #[must_use]
    pub fn with_count(mut self, n: usize) -> Self {
        self.spacing = self.spacing.counted(n);
        self.algorithm = self.spacing.default_algorithm();
        self
    }
}

impl Params {
    /// The bounds, `0:1` on every axis when none were given.
    #[must_use]
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        if let (ShapeKind::Polygon, Some(p)) = (self.shape, &self.polygon) {
            let b = p.bounds();
            return (0..2).map(|i| (b.min[i], b.max[i])).collect();
        }
        if self.bounds.is_empty() {
            vec![(0.0, 1.0); self.dim]
        } else {
            self.bounds.clone()
        }
    }

    /// The volume of the domain.
    #[must_use]
    pub fn volume(&self) -> f64 {
        let b = self.bounds();
        match self.shape {
            ShapeKind::Polygon => self.polygon.as_ref().map_or(0.0, |p| p.area()),
            ShapeKind::Box => b.iter().map(|(lo, hi)| hi - lo).product(),
            ShapeKind::Ball => {
                let r = b
                    .iter()
                    .map(|(lo, hi)| hi - lo)
                    .fold(f64::INFINITY, f64::min)
                    * 0.5;
                unit_ball_volume(self.dim) * libm::pow(r, self.dim as f64)
            }
        }
    }

    /// Whether `p` lies in the domain.
    #[must_use]
    pub fn contains(&self, p: &[f64]) -> bool {
        let b = self.bounds();
        let inside_box = b.iter().zip(p).all(|((lo, hi), x)| x >= lo && x < hi);
        match self.shape {
            ShapeKind::Polygon => {
                p.len() == 2
                    && self
                        .polygon
                        .as_ref()
                        .is_some_and(|poly| poly.contains(&[p[0], p[1]]))
            }
            ShapeKind::Box => inside_box,
            ShapeKind::Ball => {
                let r = b
                    .iter()
                    .map(|(lo, hi)| hi - lo)
                    .fold(f64::INFINITY, f64::min)
                    * 0.5;
                let d2: f64 = b
                    .iter()
                    .zip(p)
                    .map(|((lo, hi), x)| (x - 0.5 * (lo + hi)) * (x - 0.5 * (lo + hi)))
                    .sum();
                d2 < r * r
            }
        }
    }

    /// Checks the dimension, the periodic axes and the number of bounds.
    ///
    /// # Errors
    /// [`Error::InvalidDimension`], [`Error::Parameter`] (`periodic`) and
    /// [`Error::DimensionMismatch`].
    pub fn validate(&self) -> Result<()> {
        if self.dim == 0 || self.dim > MAX_DIM {
            return Err(Error::InvalidDimension {
                got: self.dim,
                max: MAX_DIM,
            });
        }
        if let Some(&axis) = self.periodic.iter().find(|&&a| a >= self.dim) {
            return Err(Error::parameter_error(
                "periodic",
                format!(
                    "axis {axis} is past the {} axes (they are numbered from 0 to {})",
                    self.dim,
                    self.dim - 1
                ),
            ));
        }
        if !self.bounds.is_empty() && self.bounds.len() != self.dim {
            return Err(Error::DimensionMismatch {
                what: "bounds",
                expected: self.dim,
                got: self.bounds.len(),
            });
        }
        Ok(())
    }

    /// The shape in `N` dimensions: the box of the bounds, or the ball inscribed in it.
    ///
    /// # Errors
    /// [`Params::validate`]'s, and [`Error::DimensionMismatch`] when `N` is not `dim`.
    pub fn shape<const N: usize>(&self) -> Result<Shape<N>> {
        self.validate()?;
        if N != self.dim {
            return Err(Error::DimensionMismatch {
                what: "dim",
                expected: N,
                got: self.dim,
            });
        }
        let b = self.bounds();
        let aabb = Aabb::new(
            core::array::from_fn(|i| b[i].0),
            core::array::from_fn(|i| b[i].1),
        );
        Ok(match self.shape {
            ShapeKind::Box => Shape::Box(aabb),
            ShapeKind::Ball => Shape::Ball(Ball::inscribed(&aabb)),
            ShapeKind::Polygon => {
                let Some(poly) = &self.polygon else {
                    return Err(Error::parameter_error(
                        "polygon",
                        "is required by the polygon shape (a GeoJSON file)",
                    ));
                };
                if N != 2 {
                    return Err(Error::parameter_error(
                        "polygon",
                        format!("is a 2D shape, got {N} dimensions"),
                    ));
                }
                Shape::Custom(Arc::new(InPlane(poly.clone())))
            }
        })
    }

    /// The const-generic sampler for these parameters: the one place where parameters become
    /// a [`Sampler`]. A front end with a domain of its own (a mask) replaces the shape with
    /// [`Sampler::with_domain`].
    ///
    /// # Errors
    /// As [`Params::shape`].
    pub fn sampler<const N: usize>(&self) -> Result<Sampler<N>> {
        let mut s = self.uniform_sampler::<N>()?;
        if let Some(n) = self.spacing.count() {
            s = s.with_count(n);
        }
        s = s.with_progressive(self.progressive);
        if let Some(init) = &self.initial {
            if init.dim != N {
                return Err(Error::DimensionMismatch {
                    what: "initial",
                    expected: N,
                    got: init.dim,
                });
            }
            s = s.with_initial(
                init.iter()
                    .map(|p| core::array::from_fn(|i| p[i]))
                    .collect(),
            );
        }
        let axis_radii = self.spacing.axis_radii();
        if !axis_radii.is_empty() {
            if axis_radii.len() != N {
                return Err(Error::parameter_error(
                    "radius",
                    format!(
                        "got {} per-axis radii for {N} dimensions; give one per axis (or one for all)",
                        axis_radii.len()
                    ),
                ));
            }
            s = s.with_axis_radii(core::array::from_fn(|i| axis_radii[i]));
        }
        Ok(match self.spacing.density() {
            None => s,
            Some(d) => {
                let b = self.bounds();
                let bounds = Aabb::new(
                    core::array::from_fn(|i| b[i].0),
                    core::array::from_fn(|i| b[i].1),
                );
                s.with_shared_field(d.field::<N>(&bounds)?, d.map.r_min, d.map.r_max)
            }
        })
    }

    /// The radius at `p`: the density's there, or the smallest radius the spacing names;
    /// `None` when `p` has the wrong number of coordinates, the density does not fit the
    /// dimension, or a count has not found its radius yet (a set's circles come from the
    /// parameters with the spacing it achieved, [`Spacing::achieved`]).
    #[must_use]
    pub fn radius_at(&self, p: &[f64]) -> Option<f64> {
        if p.len() != self.dim {
            return None;
        }
        match self.spacing.density() {
            None => self.radius(),
            Some(d) => d.radius_at(p, &self.bounds()),
        }
    }

    /// The circles of a 2D `set` under these parameters, for a picture of it: each sample's
    /// centre and its own radius ([`Params::radius_at`]); the picture's frame is
    /// [`Params::bounds`], two pairs here.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] for a set or bounds that are not 2D.
    pub fn circles(&self, set: &PointSet) -> Result<Vec<[f64; 3]>> {
        let b = self.bounds();
        if set.dim != 2 || b.len() != 2 {
            return Err(Error::DimensionMismatch {
                what: "an SVG set",
                expected: 2,
                got: if set.dim == 2 { b.len() } else { set.dim },
            });
        }
        let Some(r) = self.radius() else {
            return Err(Error::parameter_error(
                "radius",
                "is not known before a count's run: draw the set's circles with the spacing \
                 it achieved (Spacing::achieved)",
            ));
        };
        let circles = set
            .iter()
            .map(|p| [p[0], p[1], self.radius_at(p).unwrap_or(r)])
            .collect();
        Ok(circles)
    }

    /// The sampler of these parameters in their runtime dimension, behind the object-safe
    /// [`AnySampler`]: the one place in the workspace where `dim` becomes the const generic
    /// `N` (through [`with_dim`]); generate, stream, the lazy run, the run's kind, a phases
    /// plan and the tile graph all start here.
    ///
    /// ```
    /// use poisson_core::{Params, Spacing};
    /// let any = Params::new(2, Spacing::Count(500)).build().unwrap();
    /// let (set, got) = any.generate_counted(&mut |_| {}, None).unwrap();
    /// assert_eq!(set.len(), 500);
    /// assert!(got.radius > 0.03 && got.radius < 0.05);
    /// ```
    ///
    /// # Errors
    /// [`Params::validate`]'s and [`Params::sampler`]'s.
    pub fn build(&self) -> Result<Box<dyn AnySampler>> {
        struct Build<'a>(&'a Params);
        impl WithDim for Build<'_> {
            type Output = Result<Box<dyn AnySampler>>;
            fn run<const N: usize>(self) -> Self::Output {
                Ok(Box::new(self.0.sampler::<N>()?))
            }
        }
        self.validate()?;
        with_dim(self.dim, Build(self))?
    }

    /// The kind of run these parameters make ([`Sampler::run_kind`], in `dim` dimensions).
    ///
    /// ```
    /// use poisson_core::{Params, RunKind, Spacing};
    /// assert_eq!(Params::new(2, Spacing::Count(500)).run_kind().unwrap(), RunKind::Counted);
    /// ```
    ///
    /// # Errors
    /// [`Params::build`]'s and [`Sampler::run_kind`]'s.
    pub fn run_kind(&self) -> Result<RunKind> {
        self.build()?.run_kind()
    }

    /// The phases plan of these parameters ([`Sampler::phase_plan`] in `dim` dimensions):
    /// what `poisson_gpu::phases::run` runs on a device.
    ///
    /// # Errors
    /// [`Params::build`]'s and [`Sampler::phase_plan`]'s.
    pub fn phase_plan(&self) -> Result<PhasePlan> {
        self.build()?.phase_plan()
    }

    fn uniform_sampler<const N: usize>(&self) -> Result<Sampler<N>> {
        // Under a count the sampler searches its radius from the domain and the count
        // (Sampler::with_count) and never reads the one it is built with: it starts from the
        // domain's widest extent, the top of any radius the search can reach.
        let start = || {
            self.bounds()
                .iter()
                .map(|(lo, hi)| hi - lo)
                .fold(0.0, f64::max)
        };
        let radius = self.spacing.min_radius().unwrap_or_else(start);
        if self.spacing.vertex_radii().is_some() {
            return Err(Error::Unsupported {
                what: "vertex radii off a mesh (they need a mesh's vertices)",
            });
        }
        Ok(Sampler::new(radius)
            .with_shape(self.shape::<N>()?)
            .with_periodic_axes(core::array::from_fn(|i| self.periodic.contains(&i)))
            .with_k(self.k)
            .with_seed(self.seed)
            .with_algorithm(self.algorithm)
            .with_memory_budget(self.resources.memory_budget)
            .with_threads(self.resources.threads)
            .with_tile_size(self.resources.tile_size))
    }
}
