//! `Engine`: an incremental run that `take(n)` continues, the engine of
//! `poisson_lab.qmc.PoissonDisk`.

use crate::bridge::{array, cancellable, value_error};
use numpy::PyArray2;
use poisson_core::{Algorithm, Params, PointSet, Sampler, Samples, Spacing, WithSampler};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// A lazy run of any dimension: samples one at a time.
trait Run: Send + Sync {
    /// Appends up to `n` more samples to `out`, stopping early once `cancel` is set; returns
    /// how many.
    fn take(&mut self, n: usize, out: &mut Vec<f64>, cancel: &AtomicBool) -> usize;
}

impl<const N: usize> Run for Samples<N> {
    fn take(&mut self, n: usize, out: &mut Vec<f64>, cancel: &AtomicBool) -> usize {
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

/// Starts a lazy run in the dimension of the parameters.
struct Start;

impl WithSampler for Start {
    type Output = poisson_core::Result<Box<dyn Run>>;
    fn run<const N: usize>(self, sampler: Sampler<N>) -> Self::Output {
        Ok(Box::new(sampler.iter()?))
    }
}

/// An incremental Poisson-disk run: `take(n)` continues the same set. The engine of
/// `poisson_lab.qmc.PoissonDisk`.
#[pyclass(module = "poisson_lab._core")]
pub(crate) struct Engine {
    params: Params,
    run: Box<dyn Run>,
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
        params.algorithm = algorithm.parse::<Algorithm>().map_err(value_error)?;
        params.k = k;
        params.seed = seed;
        params.bounds = bounds;
        params.validate().map_err(value_error)?;
        let run = poisson_core::with_sampler(&params, Start)
            .and_then(|r| r)
            .map_err(value_error)?;
        Ok(Self { params, run })
    }

    /// Up to `n` more samples of the same set, as an `(m, dim)` array (m < n once the
    /// domain is full).
    fn take<'py>(&mut self, py: Python<'py>, n: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let run = &mut self.run;
        let mut coords = Vec::new();
        cancellable(py, |cancel| run.take(n, &mut coords, cancel))?;
        let dim = self.params.dim;
        array(py, PointSet { dim, coords })
    }

    /// Back to the start: the same samples again.
    fn reset(&mut self) -> PyResult<()> {
        self.run = poisson_core::with_sampler(&self.params, Start)
            .and_then(|r| r)
            .map_err(value_error)?;
        Ok(())
    }
}
