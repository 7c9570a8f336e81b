//! The tile graph of a tiled run as a public, pure step: which tiles a tile reads, and the
//! tile itself as a function of those tiles' outputs. The in-process scheduler
//! (`tiled.rs`) and any other engine (a distributed one: `poisson_lab.dask`) call the same
//! [`run_tile`], so the set cannot depend on which ran it.

use super::Sampler;
use super::plan::RunPlan;
use super::schedule::{Finished, Schedule};
use super::tiled::Given;
use super::tiling::Plan;
use poisson_geom::error::{Error, Result};
use std::collections::HashMap;
use std::sync::atomic::AtomicBool;

pub use super::schedule::TileOutput;

/// The tiles of a tiled run in their fixed order, each with the earlier tiles it reads
/// ([`TileGraph::new`]).
///
/// The set [`Sampler::generate`] returns is the run's initial points followed by
/// [`TileOutput::samples`] of every tile in id order, each tile run by [`TileGraph::run`]
/// over the outputs of [`TileGraph::before`]; tiles whose dependencies are done may run
/// anywhere, in any order.
///
/// ```
/// use poisson_core::{Sampler, tiles::{TileGraph, TileOutput}};
/// use std::sync::Arc;
/// let s = Sampler::<2>::new(0.01).with_seed(3).with_tile_size(500);
/// let graph = TileGraph::new(&s).unwrap().unwrap();
/// let mut outputs: Vec<Arc<TileOutput<2>>> = Vec::new();
/// let mut set = graph.initial().to_vec();
/// for id in 0..graph.len() {
///     let before: Vec<_> = graph.before(id).iter().map(|&j| outputs[j].clone()).collect();
///     let out = graph.run(id, &before, None).unwrap();
///     set.extend_from_slice(out.samples());
///     outputs.push(Arc::new(out));
/// }
/// assert_eq!(set, s.generate().unwrap());
/// ```
pub struct TileGraph<const N: usize> {
    sampler: Sampler<N>,
    plan: Plan<N>,
    schedule: Schedule<N>,
    given: Given<N>,
    /// Every tile's coordinates, by id.
    tiles: Vec<[usize; N]>,
    /// Every tile's earlier neighbours, by id (distinct, in the scheduler's order).
    before: Vec<Vec<usize>>,
}

impl<const N: usize> TileGraph<N> {
    /// The tile graph of `sampler`'s tiled run, or `None` when [`Sampler::generate`]
    /// does not run in tiles ([`Sampler::tile_counts`] is `None`: one grid, a count, the
    /// phases algorithm, or a radius field with initial points).
    ///
    /// # Errors
    /// As [`Sampler::generate`]'s checks before the first tile.
    pub fn new(sampler: &Sampler<N>) -> Result<Option<Self>> {
        let tiling = match sampler.run_plan()? {
            RunPlan::Tiled(_, tiling) => {
                sampler.check_memory(&tiling)?;
                tiling
            }
            RunPlan::FieldTiled(spec, tiling) => {
                sampler.check_field_tiled(spec, Some(&tiling))?;
                tiling
            }
            _ => return Ok(None),
        };
        sampler.check_initial()?;
        let schedule = Schedule::new(tiling.clone(), sampler.seed);
        let tiles: Vec<[usize; N]> = schedule.in_order().collect();
        let ids: HashMap<[usize; N], usize> =
            tiles.iter().enumerate().map(|(i, c)| (*c, i)).collect();
        let before = tiles
            .iter()
            .map(|c| {
                schedule
                    .ordered_neighbours(c, true)
                    .iter()
                    .map(|nc| ids[nc])
                    .collect()
            })
            .collect();
        Ok(Some(Self {
            given: Given::new(&tiling, sampler.initial()),
            sampler: sampler.clone(),
            plan: tiling,
            schedule,
            tiles,
            before,
        }))
    }

    /// How many tiles there are (ids `0..len`).
    #[must_use]
    pub fn len(&self) -> usize {
        self.tiles.len()
    }

    /// Whether there are no tiles (never, for a tiled run).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.tiles.is_empty()
    }

    /// Tiles along each axis.
    #[must_use]
    pub fn counts(&self) -> [usize; N] {
        self.plan.n
    }

    /// The coordinates of tile `id` (its row is the last).
    ///
    /// # Panics
    /// When `id >= len()`.
    #[must_use]
    pub fn coords(&self, id: usize) -> [usize; N] {
        self.tiles[id]
    }

    /// The earlier tiles tile `id` reads, as distinct ids, each below `id`:
    /// [`TileGraph::run`] takes their outputs in this order (the halo is built in it).
    ///
    /// # Panics
    /// When `id >= len()`.
    #[must_use]
    pub fn before(&self, id: usize) -> &[usize] {
        &self.before[id]
    }

    /// The run's initial points, output before every tile's samples.
    #[must_use]
    pub fn initial(&self) -> &[[f64; N]] {
        self.sampler.initial()
    }

    /// Runs tile `id` over `before`, the outputs of [`TileGraph::before`]`(id)` in that
    /// order: the same function the in-process scheduler runs, so the output depends only
    /// on the sampler, the id and those outputs. Stops with [`Error::Cancelled`] soon after
    /// `cancel` becomes true.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`tile`) for an id out of range or the wrong number of
    /// outputs, [`Error::Cancelled`], and the run's own errors.
    pub fn run(
        &self,
        id: usize,
        before: &[Finished<N>],
        cancel: Option<&AtomicBool>,
    ) -> Result<TileOutput<N>> {
        if id >= self.tiles.len() {
            return Err(Error::Parameter {
                name: "tile",
                message: format!("must be below {} (the tiles), got {id}", self.tiles.len()),
            });
        }
        if before.len() != self.before[id].len() {
            return Err(Error::Parameter {
                name: "tile",
                message: format!(
                    "{id} reads {} earlier tiles, got {} outputs",
                    self.before[id].len(),
                    before.len()
                ),
            });
        }
        let job = self.schedule.job_with(self.tiles[id], before.to_vec());
        let out = self
            .sampler
            .run_tile(&self.plan, &self.given, job, cancel)?;
        Ok(out.done)
    }
}
