//! Blue-noise masks: `blue_noise`, `blue_noise_vectors` and `mask_spectrum`.

use crate::bridge::{cancellable, value_error};
use numpy::IntoPyArray;
use pyo3::prelude::*;

/// A mask's settings from the Python arguments (`shape` in NumPy order).
fn noise_settings(
    shape: &[usize],
    kind: &str,
    sigma: Option<f64>,
    time_sigma: Option<f64>,
) -> PyResult<poisson_noise::Settings> {
    use poisson_noise::{Kind, Settings};
    let kind = match kind {
        "void-cluster" => Kind::VoidCluster,
        "stbn" => Kind::Stbn,
        other => {
            return Err(value_error(format!(
                "kind must be void-cluster or stbn, got {other:?}"
            )));
        }
    };
    let dims: Vec<usize> = shape.iter().rev().copied().collect();
    let mut settings = Settings::new(&dims, kind).map_err(value_error)?;
    if let Some(s) = sigma {
        settings = settings.with_sigma(s).map_err(value_error)?;
    }
    if let Some(t) = time_sigma {
        settings = settings.with_time_sigma(t).map_err(value_error)?;
    }
    Ok(settings)
}

/// A unit-vector mask (`dim` 2 or 3 components) in NumPy order, the components last.
#[pyfunction]
#[pyo3(signature = (shape, kind, sigma, time_sigma, seed, dim, sweeps))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of blue_noise"
)]
pub(crate) fn blue_noise_vectors<'py>(
    py: Python<'py>,
    shape: Vec<usize>,
    kind: &str,
    sigma: Option<f64>,
    time_sigma: Option<f64>,
    seed: u64,
    dim: usize,
    sweeps: usize,
) -> PyResult<Bound<'py, numpy::PyArrayDyn<f32>>> {
    let settings = noise_settings(&shape, kind, sigma, time_sigma)?.with_seed(seed);
    let mask = cancellable(py, |_| {
        poisson_noise::generate_vectors(&settings, dim, sweeps)
    })?
    .map_err(value_error)?;
    let mut full = shape.clone();
    full.push(dim);
    let array = numpy::ndarray::ArrayD::from_shape_vec(
        numpy::ndarray::IxDyn(&full),
        mask.values().to_vec(),
    )
    .map_err(value_error)?;
    Ok(array.into_pyarray(py))
}

/// A blue-noise mask's ranks (a permutation of `0..n`) in NumPy order: `shape` is the
/// array's shape, slowest axis first (`(h, w)`, `(t, h, w)`).
/// `device` is "cpu" or "gpu" (the shader, the same ranks; `adapter` picks the first adapter
/// whose name contains it).
#[pyfunction]
#[pyo3(signature = (shape, kind, sigma, time_sigma, seed, threads, device, adapter))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of blue_noise"
)]
pub(crate) fn blue_noise<'py>(
    py: Python<'py>,
    shape: Vec<usize>,
    kind: &str,
    sigma: Option<f64>,
    time_sigma: Option<f64>,
    seed: u64,
    threads: usize,
    device: &str,
    adapter: Option<&str>,
) -> PyResult<Bound<'py, numpy::PyArrayDyn<u32>>> {
    let settings = noise_settings(&shape, kind, sigma, time_sigma)?;
    let settings = settings.with_seed(seed);
    let mask = match device {
        "cpu" => cancellable(py, |_| poisson_noise::generate(&settings, threads.max(1)))?
            .map_err(value_error)?,
        "gpu" => mask_on_gpu(py, &settings, adapter)?,
        _ => {
            return Err(value_error(format!(
                "device must be \"cpu\" or \"gpu\", got {device:?}"
            )));
        }
    };
    let array = numpy::ndarray::ArrayD::from_shape_vec(
        numpy::ndarray::IxDyn(&shape),
        mask.ranks().to_vec(),
    )
    .map_err(value_error)?;
    Ok(array.into_pyarray(py))
}

/// `device="gpu"`: the mask made by the `noise` shader, the CPU's ranks; refused, naming the
/// feature, in a build without `gpu`.
fn mask_on_gpu(
    py: Python<'_>,
    settings: &poisson_noise::Settings,
    adapter: Option<&str>,
) -> PyResult<poisson_noise::Mask> {
    #[cfg(feature = "gpu")]
    {
        let gpu =
            poisson_gpu::Gpu::new(adapter).map_err(|e| value_error(format!("device: {e}")))?;
        py.detach(|| poisson_gpu::noise::generate(&gpu, settings))
            .map_err(|e| value_error(format!("device: {e}")))
    }
    #[cfg(not(feature = "gpu"))]
    {
        let _ = (py, settings, adapter);
        Err(crate::sample::no_gpu())
    }
}

/// One level of [`mask_spectrum`]: the level, the pixels below it, the low band, the rings.
type Level = (f64, usize, f64, Vec<f64>);

/// `spectrum --mask`'s level measures of a mask of ranks (NumPy order shape, flattened C
/// order): `(level, ones, low_band, radial)` a level.
#[pyfunction]
pub(crate) fn mask_spectrum(
    shape: Vec<usize>,
    ranks: Vec<u32>,
    levels: Vec<f64>,
) -> PyResult<Vec<Level>> {
    let dims: Vec<usize> = shape.iter().rev().copied().collect();
    let out = poisson_measure::mask::mask_levels(&dims, &ranks, &levels).map_err(value_error)?;
    Ok(out
        .into_iter()
        .map(|s| (s.level, s.ones, s.low_band, s.radial))
        .collect())
}
