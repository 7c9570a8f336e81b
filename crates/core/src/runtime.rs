//! The one runtime-dimension entry: [`AnySampler`], an object-safe sampler whose dimension is
//! known only at run time. [`Params::build`](crate::Params::build) makes one (the one place
//! where a runtime dimension becomes the const generic `N`); generate, stream, the lazy run,
//! the run's kind, a phases plan and the tile graph are all served by it, so no front end
//! writes a dimension visitor of its own.

use crate::achieved::Achieved;
use crate::phases::PhasePlan;
use crate::sampler::{Levels, Progress, RunKind, Sampler, Samples, TileGraph};
use crate::tiles::DynTileGraph;
use poisson_geom::domain::Aabb;
use poisson_geom::error::{Error, Result};
use poisson_geom::pointset::PointSet;
use std::sync::atomic::{AtomicBool, Ordering};

/// A sampler of any dimension, behind one object-safe interface ([`Sampler`] in `N`
/// dimensions implements it; [`Params::build`](crate::Params::build) makes one).
///
/// ```
/// let any = poisson_core::Params::new(5, poisson_core::Spacing::Radius(0.3)).build().unwrap();
/// let set = any.generate(&mut |_| {}, None).unwrap();
/// assert_eq!((any.dim(), set.dim), (5, 5));
/// ```
pub trait AnySampler: Send + Sync + std::fmt::Debug {
    /// The dimension.
    fn dim(&self) -> usize;

    /// The set ([`Sampler::generate_with`]), calling `progress` as it goes and stopping when
    /// `cancel` becomes true.
    ///
    /// # Errors
    /// As [`Sampler::generate_with`].
    fn generate(
        &self,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<PointSet>;

    /// The set and what the run achieved ([`Sampler::generate_counted`]: under a count, the
    /// radius searched).
    ///
    /// # Errors
    /// As [`Sampler::generate_counted`].
    fn generate_counted(
        &self,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(PointSet, Achieved)>;

    /// [`Sampler::stream_counted`]: `sink` receives each finished tile's coordinates, flat
    /// (`dim` per sample), in [`AnySampler::generate`]'s order; returns the count and what the
    /// run achieved.
    ///
    /// # Errors
    /// As [`Sampler::stream_counted`], and whatever `sink` returns.
    fn stream(
        &self,
        sink: &mut dyn FnMut(&[f64]) -> Result<()>,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(usize, Achieved)>;

    /// The lazy run ([`Sampler::iter`]), sample by sample.
    ///
    /// # Errors
    /// As [`Sampler::iter`].
    fn iter(&self) -> Result<Box<dyn FlatSamples>>;

    /// The kind of run ([`Sampler::run_kind`]).
    ///
    /// # Errors
    /// As [`Sampler::run_kind`].
    fn run_kind(&self) -> Result<RunKind>;

    /// The phases plan ([`Sampler::phase_plan`]): what `poisson_gpu::phases::run` runs on a
    /// device.
    ///
    /// # Errors
    /// As [`Sampler::phase_plan`].
    fn phase_plan(&self) -> Result<PhasePlan>;

    /// The tile graph ([`TileGraph::new`]), or `None` where the run is not tiled.
    ///
    /// # Errors
    /// As [`TileGraph::new`].
    fn tile_graph(&self) -> Result<Option<DynTileGraph>>;

    /// Empty [`Levels`] over `bounds` (one `(min, max)` per axis, as
    /// [`Params::bounds`](crate::Params::bounds) gives them) with this sampler's periodic axes,
    /// for radii in `[r_min, r_max]`: the grid that tests a radius field's bigger-disks rule,
    /// for a measure of a set made under one.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] for bounds that are not one per axis.
    fn field_grid(
        &self,
        bounds: &[(f64, f64)],
        radii: (f64, f64),
        dense_cells: f64,
    ) -> Result<Box<dyn FieldGrid>>;
}

/// [`Levels`] in a runtime dimension ([`AnySampler::field_grid`]): points are slices of the
/// grid's dimension.
pub trait FieldGrid: Send {
    /// Adds `p` with radius `r` ([`Levels::insert`]).
    fn insert(&mut self, p: &[f64], r: f64);
    /// Whether a sample at `p` with radius `r` conflicts with one held ([`Levels::conflicts`]).
    fn conflicts(&self, p: &[f64], r: f64) -> bool;
    /// The held samples `p` conflicts with ([`Levels::count_conflicts`]).
    fn count_conflicts(&self, p: &[f64], r: f64) -> u64;
}

impl<const N: usize> FieldGrid for Levels<N> {
    fn insert(&mut self, p: &[f64], r: f64) {
        Levels::insert(self, core::array::from_fn(|i| p[i]), r);
    }

    fn conflicts(&self, p: &[f64], r: f64) -> bool {
        Levels::conflicts(self, &core::array::from_fn(|i| p[i]), r)
    }

    fn count_conflicts(&self, p: &[f64], r: f64) -> u64 {
        Levels::count_conflicts(self, &core::array::from_fn(|i| p[i]), r)
    }
}

/// A lazy run of any dimension ([`AnySampler::iter`]).
pub trait FlatSamples: Send + Sync {
    /// Appends up to `n` more samples to `out` (flat, `dim` coordinates each), stopping early
    /// once `cancel` is set (checked every 1024 samples) or the domain is full; returns how
    /// many.
    fn take_into(&mut self, n: usize, out: &mut Vec<f64>, cancel: &AtomicBool) -> usize;
}

impl<const N: usize> FlatSamples for Samples<N> {
    fn take_into(&mut self, n: usize, out: &mut Vec<f64>, cancel: &AtomicBool) -> usize {
        let mut got = 0;
        while got < n {
            if got % 1024 == 1023 && cancel.load(Ordering::Relaxed) {
                break;
            }
            let Some(p) = self.next() else { break };
            out.extend_from_slice(&p);
            got += 1;
        }
        got
    }
}

impl<const N: usize> AnySampler for Sampler<N> {
    fn dim(&self) -> usize {
        N
    }

    fn generate(
        &self,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<PointSet> {
        self.generate_with(progress, cancel)
            .map(|p| PointSet::from_points(&p))
    }

    fn generate_counted(
        &self,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(PointSet, Achieved)> {
        let run = Sampler::generate_counted(self, progress, cancel)?;
        Ok((PointSet::from_points(&run.points), run.achieved))
    }

    fn stream(
        &self,
        sink: &mut dyn FnMut(&[f64]) -> Result<()>,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(usize, Achieved)> {
        self.stream_counted(|tile| sink(tile.as_flattened()), progress, cancel)
    }

    fn iter(&self) -> Result<Box<dyn FlatSamples>> {
        Ok(Box::new(Sampler::iter(self)?))
    }

    fn run_kind(&self) -> Result<RunKind> {
        Sampler::run_kind(self)
    }

    fn phase_plan(&self) -> Result<PhasePlan> {
        Sampler::phase_plan(self)
    }

    fn tile_graph(&self) -> Result<Option<DynTileGraph>> {
        Ok(TileGraph::new(self)?.map(DynTileGraph::from_graph))
    }

    fn field_grid(
        &self,
        bounds: &[(f64, f64)],
        (r_min, r_max): (f64, f64),
        dense_cells: f64,
    ) -> Result<Box<dyn FieldGrid>> {
        if bounds.len() != N {
            return Err(Error::DimensionMismatch {
                what: "a field grid's bounds",
                expected: N,
                got: bounds.len(),
            });
        }
        let bounds = Aabb::new(
            core::array::from_fn(|i| bounds[i].0),
            core::array::from_fn(|i| bounds[i].1),
        );
        let levels = Levels::new(&bounds, self.periodic(), r_min, r_max, dense_cells);
        Ok(Box::new(levels))
    }
}
