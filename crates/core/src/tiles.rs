//! The tile graph of a tiled run, for engines that schedule tiles themselves: the typed
//! [`TileGraph`] and, for a dimension known at run time, [`DynTileGraph`] over plain
//! slices (what the Python bindings hand to Dask), made by
//! [`AnySampler::tile_graph`](crate::AnySampler::tile_graph).

use poisson_geom::error::{Error, Result};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

pub use crate::sampler::{TileGraph, TileOutput};

/// A finished tile's output as plain data: coordinates flat (`dim` per point), the front
/// flags, and how many leading points are the run's initial points ([`TileOutput`]).
#[derive(Debug, Clone, Copy)]
pub struct TileData<'a> {
    /// Flat coordinates, `dim` per point.
    pub points: &'a [f64],
    /// Per point, whether it is on the front.
    pub front: &'a [bool],
    /// Leading points that are initial points.
    pub given: usize,
}

/// A tile's output in flat form ([`DynTileGraph::run`]).
#[derive(Debug, Clone, PartialEq)]
pub struct FlatTile {
    /// Flat coordinates, `dim` per point.
    pub points: Vec<f64>,
    /// Per point, whether it is on the front.
    pub front: Vec<bool>,
    /// Leading points that are initial points (output before every tile, not again).
    pub given: usize,
}

/// [`TileGraph`] whatever its dimension.
trait AnyGraph: Send + Sync {
    fn len(&self) -> usize;
    fn before(&self, id: usize) -> &[usize];
    fn coords(&self, id: usize) -> Vec<usize>;
    fn counts(&self) -> Vec<usize>;
    fn initial(&self) -> Vec<f64>;
    fn run(
        &self,
        id: usize,
        before: &[TileData<'_>],
        cancel: Option<&AtomicBool>,
    ) -> Result<FlatTile>;
}

impl<const N: usize> AnyGraph for TileGraph<N> {
    fn len(&self) -> usize {
        TileGraph::len(self)
    }

    fn before(&self, id: usize) -> &[usize] {
        TileGraph::before(self, id)
    }

    fn coords(&self, id: usize) -> Vec<usize> {
        TileGraph::coords(self, id).to_vec()
    }

    fn counts(&self) -> Vec<usize> {
        TileGraph::counts(self).to_vec()
    }

    fn initial(&self) -> Vec<f64> {
        TileGraph::initial(self).as_flattened().to_vec()
    }

    fn run(
        &self,
        id: usize,
        before: &[TileData<'_>],
        cancel: Option<&AtomicBool>,
    ) -> Result<FlatTile> {
        let mut outs = Vec::with_capacity(before.len());
        for (i, b) in before.iter().enumerate() {
            let (points, rest) = b.points.as_chunks::<N>();
            if !rest.is_empty() || points.len() != b.front.len() || b.given > points.len() {
                return Err(Error::Parameter {
                    name: "tile",
                    message: format!(
                        "{id}: output {i} holds {} coordinates and {} front flags (given {}), \
                         not {N} coordinates per flag",
                        b.points.len(),
                        b.front.len(),
                        b.given
                    ),
                });
            }
            outs.push(Arc::new(TileOutput {
                points: points.to_vec(),
                front: b.front.to_vec(),
                given: b.given,
            }));
        }
        let out = TileGraph::run(self, id, &outs, cancel)?;
        Ok(FlatTile {
            points: out.points.into_flattened(),
            front: out.front,
            given: out.given,
        })
    }
}

/// A [`TileGraph`] in its runtime dimension.
pub struct DynTileGraph {
    dim: usize,
    graph: Box<dyn AnyGraph>,
}

impl std::fmt::Debug for DynTileGraph {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DynTileGraph")
            .field("dim", &self.dim)
            .field("tiles", &self.graph.len())
            .finish()
    }
}

impl DynTileGraph {
    /// The runtime-dimension form of a typed graph (from parameters:
    /// [`AnySampler::tile_graph`](crate::AnySampler::tile_graph)).
    ///
    /// ```
    /// use poisson_core::{Params, Spacing};
    /// let g = Params::new(2, Spacing::Radius(0.003)).build().unwrap().tile_graph().unwrap().unwrap();
    /// assert!(g.len() > 1);
    /// let one_grid = Params::new(2, Spacing::Radius(0.2)).build().unwrap();
    /// assert!(one_grid.tile_graph().unwrap().is_none());
    /// ```
    #[must_use]
    pub fn from_graph<const N: usize>(graph: TileGraph<N>) -> Self {
        Self {
            dim: N,
            graph: Box::new(graph),
        }
    }

    /// The dimension.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// How many tiles there are (ids `0..len`).
    #[must_use]
    pub fn len(&self) -> usize {
        self.graph.len()
    }

    /// Whether there are no tiles (never, for a tiled run).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.graph.len() == 0
    }

    /// Tiles along each axis.
    #[must_use]
    pub fn counts(&self) -> Vec<usize> {
        self.graph.counts()
    }

    /// [`TileGraph::coords`].
    ///
    /// # Panics
    /// When `id >= len()`.
    #[must_use]
    pub fn coords(&self, id: usize) -> Vec<usize> {
        self.graph.coords(id)
    }

    /// [`TileGraph::before`].
    ///
    /// # Panics
    /// When `id >= len()`.
    #[must_use]
    pub fn before(&self, id: usize) -> &[usize] {
        self.graph.before(id)
    }

    /// The run's initial points, flat.
    #[must_use]
    pub fn initial(&self) -> Vec<f64> {
        self.graph.initial()
    }

    /// [`TileGraph::run`] over plain data.
    ///
    /// # Errors
    /// As [`TileGraph::run`], and [`crate::Error::Parameter`] (`tile`) for an output whose
    /// lengths do not agree.
    pub fn run(
        &self,
        id: usize,
        before: &[TileData<'_>],
        cancel: Option<&AtomicBool>,
    ) -> Result<FlatTile> {
        self.graph.run(id, before, cancel)
    }
}
