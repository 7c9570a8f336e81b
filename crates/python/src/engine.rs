//! `Engine`: an incremental run that `take(n)` continues, the engine of
//! `poisson_lab.qmc.PoissonDisk`.

use crate::bridge::{array, cancellable, value_error};
use numpy::PyArray2;
use poisson_core::{Algorithm, FlatSamples, Params, PointSet, Spacing};
use pyo3::prelude::*;

/// An incremental Poisson-disk run: `take(n)` continues the same set. The engine of
/// `poisson_lab.qmc.PoissonDisk`.
#[pyclass(module = "poisson_lab._core")]
pub(crate) struct Engine {
    params: Params,
    run: Box<dyn FlatSamples>,
}

#[pymethods]
impl Engine {
    #[new]
    #[pyo3(signature = (dim, radius, k, seed, algorithm, bounds))]
    fn new(
        dim: usize,
        radius: f64,
        k: usize,
        seed: u64,
        algorithm: &str,
        bounds: Vec<(f64, f64)>,
    ) -> PyResult<Self> {
        let mut params = Params::new(dim, Spacing::Radius(radius));
        params = params.with_algorithm(algorithm.parse::<Algorithm>().map_err(value_error)?);
        params = params.with_k(k);
        params = params.with_seed(seed);
        params = params.with_bounds(bounds);
        params.validate().map_err(value_error)?;
        let run = params.build().and_then(|s| s.iter()).map_err(value_error)?;
        Ok(Self { params, run })
    }

    /// Up to `n` more samples of the same set, as an `(m, dim)` array (m < n once the
    /// domain is full).
    fn take<'py>(&mut self, py: Python<'py>, n: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let run = &mut self.run;
        let mut coords = Vec::new();
        cancellable(py, |cancel| run.take_into(n, &mut coords, cancel))?;
        let dim = self.params.dim();
        array(py, PointSet { dim, coords })
    }

    /// Back to the start: the same samples again.
    fn reset(&mut self) -> PyResult<()> {
        self.run = self
            .params
            .build()
            .and_then(|s| s.iter())
            .map_err(value_error)?;
        Ok(())
    }
}
