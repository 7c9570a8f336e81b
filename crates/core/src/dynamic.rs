//! The runtime-dimension entry point, for the CLI and the viewer: [`Params::dim`] picks one of the
//! compiled-in const-generic samplers.

use crate::domain::Domain;
use crate::domain::{Aabb, Ball, Shape, unit_ball_volume};
use crate::field::Density;
use crate::polygon::Polygon;
use crate::{
    Algorithm, DEFAULT_K, DEFAULT_MEMORY_BUDGET, DEFAULT_TILE_SAMPLES, Error, Progress, Result,
    Sampler,
};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// The largest dimension [`generate_dyn`] serves.
pub const MAX_DIM: usize = 12;

/// The built-in shapes, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum ShapeKind {
    /// The box given by the bounds.
    #[default]
    Box,
    /// The ball inscribed in the bounds.
    Ball,
    /// The polygon of [`Params::polygon`] (2D).
    Polygon,
}

impl core::str::FromStr for ShapeKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "box" | "rectangle" | "rect" => Ok(Self::Box),
            "ball" | "circle" | "sphere" => Ok(Self::Ball),
            "polygon" => Ok(Self::Polygon),
            _ => Err(Error::parameter_error(
                "shape",
                format!("must be box, ball or polygon, got {s:?}"),
            )),
        }
    }
}

/// Parameters of a run whose dimension is known only at run time.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// Dimension, 1..=[`MAX_DIM`].
    pub dim: usize,
    /// Minimum distance.
    pub radius: f64,
    /// Candidates per active sample.
    pub k: usize,
    /// Seed.
    pub seed: u64,
    /// Box or inscribed ball.
    pub shape: ShapeKind,
    /// `(min, max)` per axis; empty means `0:1` on every axis.
    pub bounds: Vec<(f64, f64)>,
    /// Every axis periodic (boxes only).
    pub periodic: bool,
    /// Candidate scheme.
    pub algorithm: Algorithm,
    /// Memory budget in bytes.
    pub memory_budget: u64,
    /// Threads (0: every core); the set does not depend on it.
    pub threads: usize,
    /// Expected samples per tile of a tiled run ([`Sampler::with_tile_size`]).
    pub tile_size: usize,
    /// A radius field in place of `radius` ([`Sampler::with_radius_field`]), stretched over
    /// the bounds.
    pub density: Option<Density>,
    /// Exactly this many samples, the radius searched ([`Sampler::with_count`]).
    pub count: Option<usize>,
    /// Order the output so that every prefix is well spread ([`Sampler::with_progressive`]).
    pub progressive: bool,
    /// Points already placed, first in the output ([`Sampler::with_initial`]).
    pub initial: Option<PointSet>,
    /// One radius per axis ([`Sampler::with_axis_radii`]); empty for `radius` on every axis.
    pub axis_radii: Vec<f64>,
    /// The polygon of [`ShapeKind::Polygon`]; its bounding box replaces the bounds.
    pub polygon: Option<Arc<Polygon>>,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            dim: 2,
            radius: 0.01,
            k: DEFAULT_K,
            seed: 0,
            shape: ShapeKind::Box,
            bounds: Vec::new(),
            periodic: false,
            algorithm: Algorithm::Bridson,
            memory_budget: DEFAULT_MEMORY_BUDGET,
            threads: 0,
            tile_size: DEFAULT_TILE_SAMPLES,
            density: None,
            count: None,
            progressive: false,
            initial: None,
            axis_radii: Vec::new(),
            polygon: None,
        }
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

    /// Checks the dimension and the number of bounds.
    ///
    /// # Errors
    /// [`Error::InvalidDimension`] and [`Error::DimensionMismatch`].
    pub fn validate(&self) -> Result<()> {
        if self.dim == 0 || self.dim > MAX_DIM {
            return Err(Error::InvalidDimension {
                got: self.dim,
                max: MAX_DIM,
            });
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
        if let Some(n) = self.count {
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
        if !self.axis_radii.is_empty() {
            if self.axis_radii.len() != N {
                return Err(Error::parameter_error(
                    "radius",
                    format!(
                        "got {} per-axis radii for {N} dimensions; give one per axis (or one for all)",
                        self.axis_radii.len()
                    ),
                ));
            }
            s = s.with_axis_radii(core::array::from_fn(|i| self.axis_radii[i]));
        }
        Ok(match &self.density {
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

    /// The radius at `p`: the density's there, or the uniform radius; `None` when `p` has
    /// the wrong number of coordinates or the density does not fit the dimension.
    #[must_use]
    pub fn radius_at(&self, p: &[f64]) -> Option<f64> {
        if p.len() != self.dim {
            return None;
        }
        match &self.density {
            None => Some(self.radius),
            Some(d) => d.radius_at(p, &self.bounds()),
        }
    }

    /// These parameters with the spacing a run achieved: under a count (one radius, no field),
    /// the searched radius replaces the placeholder `radius`, so every later use of the
    /// parameters (an SVG's circles, rho, a spectrum's frequency range, a render's disks) sees
    /// the spacing the set has. Any other run kept its own radius: the parameters come back
    /// as they are.
    ///
    /// ```
    /// let p = poisson_core::Params { count: Some(500), ..Default::default() };
    /// let (_, got) = poisson_core::generate_counted_dyn(&p, |_| {}, None).unwrap();
    /// assert_eq!(p.achieved(&got).radius, got.radius);
    /// ```
    #[must_use]
    pub fn achieved(&self, got: &Achieved) -> Self {
        let mut p = self.clone();
        if self.count.is_some() && self.axis_radii.is_empty() && self.density.is_none() {
            p.radius = got.radius;
        }
        p
    }

    fn uniform_sampler<const N: usize>(&self) -> Result<Sampler<N>> {
        Ok(Sampler::new(self.radius)
            .with_shape(self.shape::<N>()?)
            .with_periodic(self.periodic)
            .with_k(self.k)
            .with_seed(self.seed)
            .with_algorithm(self.algorithm)
            .with_memory_budget(self.memory_budget)
            .with_threads(self.threads)
            .with_tile_size(self.tile_size))
    }
}

/// Work done with a sampler whose dimension is a const parameter: [`with_sampler`] calls
/// [`WithSampler::run`] with `N = params.dim`.
pub trait WithSampler {
    /// What the work returns.
    type Output;
    /// Does the work with the sampler of the parameters.
    fn run<const N: usize>(self, sampler: Sampler<N>) -> Self::Output;
}

/// Work that needs a runtime dimension as a constant: [`WithDim::run`] with `N = dim`, through
/// [`with_dim`].
pub trait WithDim {
    /// What the work returns.
    type Output;
    /// Does the work in `N` dimensions.
    fn run<const N: usize>(self) -> Self::Output;
}

/// The one dimension dispatch: runs `work` with `N = dim` (1..=[`MAX_DIM`]). Every runtime
/// dimension (the sampler's [`with_sampler`], the measures of a field set) goes through it.
///
/// # Errors
/// [`Error::InvalidDimension`] outside 1..=[`MAX_DIM`].
pub fn with_dim<W: WithDim>(dim: usize, work: W) -> Result<W::Output> {
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match dim {
                $($n => Ok(work.run::<$n>()),)*
                got => Err(Error::InvalidDimension { got, max: MAX_DIM }),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12)
}

/// Builds the sampler of `params` in the dimension `params.dim` (1..=[`MAX_DIM`], through
/// [`with_dim`]) and hands it to `work`.
///
/// # Errors
/// [`Params::validate`]'s.
pub fn with_sampler<W: WithSampler>(params: &Params, work: W) -> Result<W::Output> {
    struct Build<'a, W>(&'a Params, W);
    impl<W: WithSampler> WithDim for Build<'_, W> {
        type Output = Result<W::Output>;
        fn run<const N: usize>(self) -> Self::Output {
            Ok(self.1.run(self.0.sampler::<N>()?))
        }
    }
    params.validate()?;
    with_dim(params.dim, Build(params, work))?
}

/// Points of a runtime dimension, stored flat.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PointSet {
    /// Coordinates per point.
    pub dim: usize,
    /// `len() * dim` coordinates, point after point.
    pub coords: Vec<f64>,
}

impl PointSet {
    /// A set from flat coordinates.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] when the length is not a multiple of `dim`, and
    /// [`Error::InvalidDimension`] for `dim == 0`.
    pub fn new(dim: usize, coords: Vec<f64>) -> Result<Self> {
        if dim == 0 {
            return Err(Error::InvalidDimension {
                got: 0,
                max: usize::MAX,
            });
        }
        if !coords.len().is_multiple_of(dim) {
            return Err(Error::DimensionMismatch {
                what: "coordinates",
                expected: dim,
                got: coords.len() % dim,
            });
        }
        Ok(Self { dim, coords })
    }

    /// From const-generic points.
    #[must_use]
    pub fn from_points<const N: usize>(points: &[[f64; N]]) -> Self {
        Self {
            dim: N,
            coords: points.iter().flatten().copied().collect(),
        }
    }

    /// Number of points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.coords.len().checked_div(self.dim).unwrap_or(0)
    }

    /// Whether there are no points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.coords.is_empty()
    }

    /// The `i`-th point, if there is one.
    #[must_use]
    pub fn point(&self, i: usize) -> Option<&[f64]> {
        self.coords.get(i * self.dim..(i + 1) * self.dim)
    }

    /// The smallest box holding every point, per axis (see [`crate::bounding_box`]).
    #[must_use]
    pub fn bounding_box(&self) -> Vec<(f64, f64)> {
        crate::packing::bounding_box(&self.coords, self.dim)
    }

    /// Iterates over the points.
    pub fn iter(&self) -> impl Iterator<Item = &[f64]> {
        self.coords.chunks_exact(self.dim.max(1))
    }
}

/// Generates a set in the dimension `params.dim`, calling `progress` as it goes and stopping
/// when `cancel` becomes true.
///
/// ```
/// let p = poisson_core::Params { dim: 5, radius: 0.3, ..Default::default() };
/// let set = poisson_core::generate_dyn(&p, |_| {}, None).unwrap();
/// assert_eq!(set.dim, 5);
/// ```
///
/// # Errors
/// As [`Sampler::iter`], plus [`Params::validate`]'s.
pub fn generate_dyn(
    params: &Params,
    progress: impl FnMut(&Progress),
    cancel: Option<&AtomicBool>,
) -> Result<PointSet> {
    struct Generate<'a, F> {
        progress: F,
        cancel: Option<&'a AtomicBool>,
    }
    impl<F: FnMut(&Progress)> WithSampler for Generate<'_, F> {
        type Output = Result<PointSet>;
        fn run<const N: usize>(self, sampler: Sampler<N>) -> Result<PointSet> {
            sampler
                .generate_with(self.progress, self.cancel)
                .map(|p| PointSet::from_points(&p))
        }
    }
    with_sampler(params, Generate { progress, cancel })?
}

/// [`Sampler::stream_with`] for a runtime dimension: `sink` receives each finished tile's
/// coordinates, flat (`dim` per sample), in [`generate_dyn`]'s order; returns the count.
///
/// # Errors
/// As [`generate_dyn`], and whatever `sink` returns.
pub fn stream_dyn(
    params: &Params,
    sink: impl FnMut(&[f64]) -> Result<()>,
    progress: impl FnMut(&Progress),
    cancel: Option<&AtomicBool>,
) -> Result<usize> {
    struct Stream<'a, S, F> {
        sink: S,
        progress: F,
        cancel: Option<&'a AtomicBool>,
    }
    impl<S: FnMut(&[f64]) -> Result<()>, F: FnMut(&Progress)> WithSampler for Stream<'_, S, F> {
        type Output = Result<usize>;
        fn run<const N: usize>(mut self, sampler: Sampler<N>) -> Result<usize> {
            sampler.stream_with(
                |tile| (self.sink)(tile.as_flattened()),
                self.progress,
                self.cancel,
            )
        }
    }
    with_sampler(
        params,
        Stream {
            sink,
            progress,
            cancel,
        },
    )?
}

/// What a run achieved, for a runtime dimension ([`crate::Counted`] without the points).
#[derive(Debug, Clone, PartialEq)]
pub struct Achieved {
    /// The minimum distance every pair keeps (the searched radius under a count; with
    /// per-axis radii, the factor applied to them).
    pub radius: f64,
    /// The radius each axis keeps.
    pub axis_radii: Vec<f64>,
    /// Runs made (more than one when a count searched the radius).
    pub runs: usize,
}

/// [`generate_dyn`] that also reports the radius achieved ([`Sampler::generate_counted`]).
///
/// ```
/// let p = poisson_core::Params { count: Some(500), ..Default::default() };
/// let (set, got) = poisson_core::generate_counted_dyn(&p, |_| {}, None).unwrap();
/// assert_eq!(set.len(), 500);
/// assert!(got.radius > 0.03 && got.radius < 0.05);
/// ```
///
/// # Errors
/// As [`generate_dyn`].
pub fn generate_counted_dyn(
    params: &Params,
    progress: impl FnMut(&Progress),
    cancel: Option<&AtomicBool>,
) -> Result<(PointSet, Achieved)> {
    struct Generate<'a, F> {
        progress: F,
        cancel: Option<&'a AtomicBool>,
    }
    impl<F: FnMut(&Progress)> WithSampler for Generate<'_, F> {
        type Output = Result<(PointSet, Achieved)>;
        fn run<const N: usize>(self, sampler: Sampler<N>) -> Self::Output {
            let run = sampler.generate_counted(self.progress, self.cancel)?;
            Ok((
                PointSet::from_points(&run.points),
                Achieved {
                    radius: run.radius,
                    axis_radii: run.axis_radii.to_vec(),
                    runs: run.runs,
                },
            ))
        }
    }
    with_sampler(params, Generate { progress, cancel })?
}

/// A polygon as a domain of `N = 2` dimensions (the dimension is checked before).
struct InPlane<const N: usize>(Arc<Polygon>);

impl<const N: usize> Domain<N> for InPlane<N> {
    fn contains(&self, p: &[f64; N]) -> bool {
        N == 2 && self.0.contains(&[p[0], p[1]])
    }
    fn bounds(&self) -> Aabb<N> {
        let b = Domain::<2>::bounds(&*self.0);
        Aabb::new(
            core::array::from_fn(|i| b.min[i.min(1)]),
            core::array::from_fn(|i| b.max[i.min(1)]),
        )
    }
    fn volume(&self) -> Option<f64> {
        Some(self.0.area())
    }
    fn hull_in_box(&self, lo: &[f64; N], hi: &[f64; N]) -> Option<Vec<[f64; N]>> {
        (N == 2).then(|| {
            self.0
                .vertices_in_box(&[lo[0], lo[1]], &[hi[0], hi[1]])
                .into_iter()
                .map(|p| core::array::from_fn(|i| p[i.min(1)]))
                .collect()
        })
    }
    fn seeds(&self) -> Vec<[f64; N]> {
        self.0
            .interior_points()
            .into_iter()
            .map(|p| core::array::from_fn(|i| p[i.min(1)]))
            .collect()
    }
}
