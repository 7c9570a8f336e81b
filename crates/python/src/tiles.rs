//! `TileGraph`: the core's tile graph (`poisson_core::tiles`) for engines that schedule
//! tiles themselves, the step `poisson_lab.dask` hands to its workers.

use crate::bridge::{aligned, array, value_error};
use crate::sample::{Spec, params};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use poisson_core::PointSet;
use poisson_core::tiles::{DynTileGraph, TileData};
use pyo3::prelude::*;
use std::borrow::Cow;

/// A tile's output as Python holds it: `(points (m, dim) float64, front (m,) bool, given)`.
type Output<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<bool>>, usize);

/// A tile output's arrays as read (in place, or copied when not contiguous).
type Held<'a> = (Cow<'a, [f64]>, Cow<'a, [bool]>, usize);

/// The tiles of a tiled run, each a pure step of the outputs of the earlier tiles it
/// reads; built by `tile_graph`, which gives `None` for a run that is not tiled.
#[pyclass(module = "poisson_lab._core", frozen)]
pub(crate) struct TileGraph {
    graph: DynTileGraph,
}

/// The tile graph of the set `spec` describes, or `None` where `generate` runs it as one
/// grid (or counted); the same arguments as `generate`.
#[pyfunction]
#[pyo3(signature = (spec, density, initial))]
pub(crate) fn tile_graph(
    spec: Spec,
    density: Option<PyReadonlyArray2<'_, f64>>,
    initial: Option<PyReadonlyArray2<'_, f64>>,
) -> PyResult<Option<TileGraph>> {
    let p = params(&spec, density.as_ref(), initial.as_ref())?;
    if p.stable() {
        // A stable set is made whole (by the multi-class sampler).
        return Ok(None);
    }
    Ok(p.build()
        .and_then(|s| s.tile_graph())
        .map_err(value_error)?
        .map(|graph| TileGraph { graph }))
}

#[pymethods]
impl TileGraph {
    /// How many tiles (ids `0..len`).
    fn __len__(&self) -> usize {
        self.graph.len()
    }

    /// The dimension.
    #[getter]
    fn dim(&self) -> usize {
        self.graph.dim()
    }

    /// Tiles along each axis.
    #[getter]
    fn counts(&self) -> Vec<usize> {
        self.graph.counts()
    }

    /// The coordinates of tile `id` (its row along the last axis is the last).
    fn coords(&self, id: usize) -> PyResult<Vec<usize>> {
        self.check(id)?;
        Ok(self.graph.coords(id))
    }

    /// The ids of the earlier tiles that tile `id` reads, in the order `run` takes their
    /// outputs.
    fn before(&self, id: usize) -> PyResult<Vec<usize>> {
        self.check(id)?;
        Ok(self.graph.before(id).to_vec())
    }

    /// The run's initial points, output before every tile's samples.
    fn initial<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let dim = self.graph.dim();
        array(
            py,
            PointSet {
                dim,
                coords: self.graph.initial(),
            },
        )
    }

    /// Runs tile `id` over the outputs of `before(id)`, in that order; returns its output
    /// `(points, front, given)`, whose `points[given:]` are the samples it adds to the set.
    fn run<'py>(
        &self,
        py: Python<'py>,
        id: usize,
        before: Vec<(
            PyReadonlyArray2<'py, f64>,
            PyReadonlyArray1<'py, bool>,
            usize,
        )>,
    ) -> PyResult<Output<'py>> {
        self.check(id)?;
        // Contiguous arrays are read in place; others (after some transports) copied, and
        // misaligned ones copied into aligned arrays first.
        let before = before
            .into_iter()
            .map(|(points, front, given)| Ok((aligned(&points)?, aligned(&front)?, given)))
            .collect::<PyResult<Vec<_>>>()?;
        let owned: Vec<Held<'_>> = before
            .iter()
            .map(|(points, front, given)| {
                // Read in place only in row-major order: numpy's `as_slice` also hands over a
                // Fortran-ordered array's memory, whose order is not the points' (it gave
                // the wrong tiles).
                let (pv, fv) = (points.as_array(), front.as_array());
                let p = pv
                    .to_slice()
                    .map_or_else(|| Cow::Owned(pv.iter().copied().collect()), Cow::Borrowed);
                let f = fv
                    .to_slice()
                    .map_or_else(|| Cow::Owned(fv.iter().copied().collect()), Cow::Borrowed);
                (p, f, *given)
            })
            .collect();
        let data: Vec<TileData<'_>> = owned
            .iter()
            .map(|(points, front, given)| TileData {
                points,
                front,
                given: *given,
            })
            .collect();
        let graph = &self.graph;
        // A tile is short: it runs on this thread with the GIL released (a thread of its
        // own per tile, as `cancellable` makes for long calls, is not needed).
        let out = py
            .detach(|| graph.run(id, &data, None))
            .map_err(value_error)?;
        let dim = self.graph.dim();
        let points = array(
            py,
            PointSet {
                dim,
                coords: out.points,
            },
        )?;
        Ok((points, out.front.into_pyarray(py), out.given))
    }
}

impl TileGraph {
    /// `id` names a tile, or the error says what is allowed.
    fn check(&self, id: usize) -> PyResult<()> {
        if id < self.graph.len() {
            Ok(())
        } else {
            Err(value_error(format!(
                "tile must be below {} (the tiles), got {id}",
                self.graph.len()
            )))
        }
    }
}

/// The `.npy` header `poisson-lab generate --out` writes for `n` points of `dim`
/// coordinates (float64, C order), for writers that put the data down by parts.
#[pyfunction]
pub(crate) fn npy_header<'py>(
    py: Python<'py>,
    n: u64,
    dim: usize,
) -> Bound<'py, pyo3::types::PyBytes> {
    pyo3::types::PyBytes::new(py, &poisson_io::npy_header(n, dim))
}
