//! `relax`: a point array relaxed to Gaussian blue noise ([`poisson_relax`]), as the CLI's
//! `relax` does it; see `poisson_lab.relax`.

use crate::bridge::{aligned, value_error};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2};
use poisson_relax::{Bounds, Relax};
use pyo3::prelude::*;

/// `points` relaxed in `bounds` (`periodic`: the wrapped axes) by these options.
#[pyfunction]
#[pyo3(signature = (points, bounds, periodic, iterations, sigma, step, keep_radius, threads))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of poisson_lab.relax"
)]
pub(crate) fn relax<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    bounds: Vec<(f64, f64)>,
    periodic: Vec<usize>,
    iterations: usize,
    sigma: f64,
    step: f64,
    keep_radius: Option<f64>,
    threads: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = aligned(&points)?;
    let a = a.as_array();
    let (n, dim) = a.dim();
    if bounds.len() != dim {
        return Err(value_error(format!(
            "bounds must give one (min, max) pair per axis: {} for {dim} axes",
            bounds.len()
        )));
    }
    let mut coords: Vec<f64> = a.iter().copied().collect();
    let wraps: Vec<bool> = (0..dim).map(|k| periodic.contains(&k)).collect();
    let bounds = Bounds::new(&bounds, &wraps).map_err(value_error)?;
    let options = Relax::new()
        .with_iterations(iterations)
        .with_sigma(sigma)
        .with_step(step)
        .with_keep_radius(keep_radius)
        .with_threads(threads);
    py.detach(|| poisson_relax::relax(&mut coords, &bounds, &options, &mut |_, _| {}))
        .map_err(value_error)?;
    let out = Array2::from_shape_vec((n, dim), coords).map_err(value_error)?;
    Ok(out.into_pyarray(py))
}
