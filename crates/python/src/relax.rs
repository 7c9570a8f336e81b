//! `relax`: a point array relaxed by Gaussian blue noise or Lloyd's ([`poisson_relax`]), as the
//! CLI's `relax` does it; see `poisson_lab.relax`.

use crate::bridge::{aligned, value_error};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2};
use poisson_relax::{Bounds, Relax};
use pyo3::prelude::*;

/// `points` relaxed in `bounds` (`periodic`: the wrapped axes) by these options, on `device`
/// (`"cpu"` or `"gpu"`: the first adapter whose name holds `adapter`).
#[pyfunction]
#[pyo3(signature = (points, bounds, periodic, method, iterations, sigma, step, keep_radius, threads, device, adapter))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of poisson_lab.relax"
)]
pub(crate) fn relax<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    bounds: Vec<(f64, f64)>,
    periodic: Vec<usize>,
    method: &str,
    iterations: usize,
    sigma: f64,
    step: f64,
    keep_radius: Option<f64>,
    threads: usize,
    device: &str,
    adapter: Option<String>,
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
    let method: poisson_relax::Method = method.parse().map_err(value_error)?;
    let options = Relax::new()
        .with_method(method)
        .with_iterations(iterations)
        .with_sigma(sigma)
        .with_step(step)
        .with_keep_radius(keep_radius)
        .with_threads(threads);
    match device {
        "cpu" => py
            .detach(|| poisson_relax::relax(&mut coords, &bounds, &options, &mut |_, _| {}))
            .map_err(value_error)?,
        "gpu" => on_gpu(py, &mut coords, &bounds, &options, adapter.as_deref())?,
        other => {
            return Err(value_error(format!(
                "device must be \"cpu\" or \"gpu\", got {other:?}"
            )));
        }
    };
    let out = Array2::from_shape_vec((n, dim), coords).map_err(value_error)?;
    Ok(out.into_pyarray(py))
}

/// The relaxation on the GPU (the CPU's bytes).
#[cfg(feature = "gpu")]
fn on_gpu(
    py: Python<'_>,
    coords: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    adapter: Option<&str>,
) -> PyResult<poisson_relax::Relaxed> {
    if options.method() != poisson_relax::Method::Gbn {
        return Err(value_error(format!(
            "method {:?} runs on the CPU (device=\"gpu\" relaxes by gbn)",
            options.method().name()
        )));
    }
    let gpu = poisson_gpu::Gpu::new(adapter).map_err(|e| value_error(format!("device: {e}")))?;
    py.detach(|| poisson_gpu::relax::relax(&gpu, coords, bounds, options, &mut |_, _| {}))
        .map_err(value_error)
}

/// `device="gpu"` in a build without the `gpu` feature.
#[cfg(not(feature = "gpu"))]
fn on_gpu(
    _py: Python<'_>,
    _coords: &mut [f64],
    _bounds: &Bounds,
    _options: &Relax,
    _adapter: Option<&str>,
) -> PyResult<poisson_relax::Relaxed> {
    Err(crate::sample::no_gpu())
}

/// `points` relaxed under the radius field of `spec` (a run's description, its density's
/// picture `density`): adaptive Gaussian blue noise ([`poisson_relax::relax_field`]),
/// `keep_field` keeping the field's rule afterwards.
#[pyfunction]
#[pyo3(signature = (points, spec, density, iterations, sigma, step, keep_field, threads))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of poisson_lab.relax"
)]
pub(crate) fn relax_field<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    spec: crate::sample::Spec,
    density: Option<PyReadonlyArray2<'py, f64>>,
    iterations: usize,
    sigma: f64,
    step: f64,
    keep_field: bool,
    threads: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let a = aligned(&points)?;
    let a = a.as_array();
    let (n, dim) = a.dim();
    let params = crate::sample::params(&spec, density.as_ref(), None)?;
    if params.dim() != dim {
        return Err(value_error(format!(
            "points must be an (n, {}) array for the field's dim, got shape ({n}, {dim})",
            params.dim()
        )));
    }
    let mut coords: Vec<f64> = a.iter().copied().collect();
    let wraps: Vec<bool> = (0..dim)
        .map(|k| params.periodic_axes().contains(&k))
        .collect();
    let bounds = Bounds::new(&params.bounds(), &wraps).map_err(value_error)?;
    let options = Relax::new()
        .with_iterations(iterations)
        .with_sigma(sigma)
        .with_step(step)
        .with_keep_field(keep_field)
        .with_threads(threads);
    let field = |x: &[f64]| params.radius_at(x).unwrap_or(f64::NAN);
    py.detach(|| {
        poisson_relax::relax_field(&mut coords, &bounds, &options, &field, &mut |_, _| {})
    })
    .map_err(value_error)?;
    let out = Array2::from_shape_vec((n, dim), coords).map_err(value_error)?;
    Ok(out.into_pyarray(py))
}
