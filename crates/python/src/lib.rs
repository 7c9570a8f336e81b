//! `poisson_lab._core`: the Rust side of the Python package. The Python layer
//! (`python/poisson_lab`) gives these functions their keyword signatures and defaults and
//! builds the scipy drop-in on `Engine`.
//!
//! Every function releases the GIL while it works, raises `ValueError` with the library's
//! message for bad input, and stops a long run on Ctrl-C (`KeyboardInterrupt`) through the
//! core's cancellation flag. Arrays come back built from the sampler's own buffer, without a
//! per-element copy.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2};
use poisson_core::{
    Algorithm, Params, PointSet, Sampler, Samples, ShapeKind, Spacing, WithSampler,
};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex, PoisonError};
use std::time::Duration;

/// A library error as a Python `ValueError` with its message.
fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Runs `work` on a thread of its own with the GIL released, waking at once when it ends
/// and every 20 ms to check for Ctrl-C; on a signal it sets the flag `work` watches, waits
/// for it to stop, and raises.
fn cancellable<T: Send>(py: Python<'_>, work: impl FnOnce(&AtomicBool) -> T + Send) -> PyResult<T> {
    let cancel = AtomicBool::new(false);
    let done = (Mutex::new(false), Condvar::new());
    std::thread::scope(|s| {
        let handle = s.spawn(|| {
            let out = work(&cancel);
            *done.0.lock().unwrap_or_else(PoisonError::into_inner) = true;
            done.1.notify_all();
            out
        });
        let finished = || {
            let guard = done.0.lock().unwrap_or_else(PoisonError::into_inner);
            let (guard, _) = done
                .1
                .wait_timeout_while(guard, Duration::from_millis(20), |d| !*d)
                .unwrap_or_else(PoisonError::into_inner);
            *guard
        };
        while !py.detach(finished) {
            if let Err(e) = py.check_signals() {
                cancel.store(true, Ordering::Relaxed);
                let _ = py.detach(|| handle.join());
                return Err(e);
            }
        }
        py.detach(|| handle.join())
            .map_err(|_| PyRuntimeError::new_err("the sampler thread panicked"))
    })
}

/// Core parameters from the Python arguments.
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of generate"
)]
fn params(
    dim: usize,
    spacing: Spacing,
    k: usize,
    seed: u64,
    shape: &str,
    bounds: Option<Vec<(f64, f64)>>,
    periodic: bool,
    algorithm: Option<&str>,
) -> PyResult<Params> {
    // The algorithm, when none is given, is the spacing's default (decided in the core).
    let mut p = Params::new(dim, spacing);
    if let Some(a) = algorithm {
        p.algorithm = a.parse::<Algorithm>().map_err(value_error)?;
    }
    p.shape = shape.parse::<ShapeKind>().map_err(value_error)?;
    p.k = k;
    p.seed = seed;
    p.bounds = bounds.unwrap_or_default();
    p.periodic = periodic;
    p.validate().map_err(value_error)?;
    Ok(p)
}

/// An `(n, dim)` float64 array that owns `coords` (no copy).
fn array(py: Python<'_>, set: PointSet) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let n = set.len();
    let a = Array2::from_shape_vec((n, set.dim), set.coords).map_err(value_error)?;
    Ok(a.into_pyarray(py))
}

/// Generates one set; see `poisson_lab.generate`.
#[pyfunction]
#[pyo3(signature = (dim, radius, k, seed, shape, bounds, periodic, algorithm, count = None, progressive = false, threads = 0, device = "cpu", adapter = None))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of generate"
)]
fn generate<'py>(
    py: Python<'py>,
    dim: usize,
    radius: Option<f64>,
    k: usize,
    seed: u64,
    shape: &str,
    bounds: Option<Vec<(f64, f64)>>,
    periodic: bool,
    algorithm: Option<&str>,
    count: Option<usize>,
    progressive: bool,
    threads: usize,
    device: &str,
    adapter: Option<&str>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let spacing = match (count, radius) {
        (Some(_), Some(_)) => return Err(value_error("count and radius are exclusive: give one")),
        (Some(n), None) => Spacing::Count(n),
        (None, Some(r)) => Spacing::Radius(r),
        (None, None) => {
            return Err(value_error(
                "radius is required: the minimum distance, a number > 0 (or count)",
            ));
        }
    };
    let gpu = match device {
        "cpu" => false,
        "gpu" => true,
        _ => {
            return Err(value_error(format!(
                "device must be \"cpu\" or \"gpu\", got {device:?}"
            )));
        }
    };
    let algorithm = match (gpu, algorithm) {
        (true, None | Some("phases")) => Some("phases"),
        (true, Some(other)) => {
            return Err(value_error(format!(
                "device \"gpu\" runs algorithm \"phases\" only, got algorithm {other:?}"
            )));
        }
        (false, a) => a,
    };
    let mut p = params(dim, spacing, k, seed, shape, bounds, periodic, algorithm)?;
    p.progressive = progressive;
    p.resources.threads = threads;
    if gpu {
        let set = on_gpu(py, &p, adapter)?;
        return array(py, set);
    }
    let set = cancellable(py, |cancel| {
        poisson_core::generate_dyn(&p, |_| {}, Some(cancel))
    })?
    .map_err(value_error)?;
    array(py, set)
}

/// `device="gpu"`: the phases algorithm on the adapter (the first whose name contains
/// `adapter`), the CPU's points; refused, naming the feature, in a build without `gpu`.
fn on_gpu(py: Python<'_>, p: &Params, adapter: Option<&str>) -> PyResult<PointSet> {
    #[cfg(feature = "gpu")]
    {
        let plan = poisson_core::phases::plan_dyn(p).map_err(value_error)?;
        let gpu =
            poisson_gpu::Gpu::new(adapter).map_err(|e| value_error(format!("device: {e}")))?;
        let run = py
            .detach(|| poisson_gpu::phases::run(&gpu, &plan))
            .map_err(|e| value_error(format!("device: {e}")))?;
        Ok(plan.set(&run.grid))
    }
    #[cfg(not(feature = "gpu"))]
    {
        let _ = (py, p, adapter);
        Err(value_error(
            "device must be \"cpu\": this build of poisson_lab has no GPU support (build it \
             with `maturin develop --features gpu`)",
        ))
    }
}

/// Flat row-major coordinates of an `(n, d)` array.
fn flat(points: &PyReadonlyArray2<'_, f64>) -> PointSet {
    let a = points.as_array();
    PointSet {
        dim: a.ncols(),
        coords: a.iter().copied().collect(),
    }
}

/// The measures of `stats --json`, as that JSON text; see `poisson_lab.stats`.
#[pyfunction]
#[pyo3(signature = (points, radius, bounds, shape, periodic, probes))]
fn stats<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    radius: f64,
    bounds: Option<Vec<(f64, f64)>>,
    shape: &str,
    periodic: bool,
    probes: usize,
) -> PyResult<String> {
    let set = flat(&points);
    if set.dim == 0 {
        return Err(value_error("points must have at least one column"));
    }
    let mut p = Params::new(set.dim, Spacing::Radius(radius));
    p.shape = shape.parse::<ShapeKind>().map_err(value_error)?;
    p.bounds = bounds.unwrap_or_default();
    p.periodic = periodic;
    let st = py
        .detach(|| poisson_measure::stats(&set, &p, probes))
        .map_err(value_error)?;
    Ok(st.to_json().to_string())
}

/// The measures of `spectrum --json`, as that JSON text; see `poisson_lab.spectrum`.
#[pyfunction]
#[pyo3(signature = (sets, radius, bounds, disk, periodic, frequencies, gpu))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of spectrum"
)]
fn spectrum<'py>(
    py: Python<'py>,
    sets: Vec<PyReadonlyArray2<'py, f64>>,
    radius: Option<f64>,
    bounds: Option<[(f64, f64); 2]>,
    disk: bool,
    periodic: bool,
    frequencies: Option<usize>,
    gpu: bool,
) -> PyResult<String> {
    use poisson_measure::psa::{Domain, Request};
    let sets: Vec<Vec<[f64; 2]>> = sets
        .iter()
        .map(|s| {
            let a = s.as_array();
            if a.ncols() != 2 {
                return Err(value_error(format!(
                    "points must be an (n, 2) array, got {} columns",
                    a.ncols()
                )));
            }
            Ok(a.rows().into_iter().map(|r| [r[0], r[1]]).collect())
        })
        .collect::<PyResult<_>>()?;
    let request = Request {
        domain: Domain {
            bounds: bounds.unwrap_or([(0.0, 1.0), (0.0, 1.0)]),
            disk,
            periodic,
        },
        radius,
        frequencies,
    };
    let an = py.detach(|| analyse(&sets, &request, gpu))?;
    Ok(an.to_json().to_string())
}

/// PSA's analysis: on the GPU when `gpu` (refused, naming the feature, in a build without
/// the `gpu` feature), else with the CPU twin.
fn analyse(
    sets: &[Vec<[f64; 2]>],
    request: &poisson_measure::psa::Request,
    gpu: bool,
) -> PyResult<poisson_measure::psa::Analysis> {
    if gpu {
        #[cfg(feature = "gpu")]
        {
            let device = poisson_gpu::Gpu::new(None).map_err(value_error)?;
            return poisson_measure::psa::analyse(sets, request, &device).map_err(value_error);
        }
        #[cfg(not(feature = "gpu"))]
        return Err(value_error(
            "gpu must be False: this build of poisson_lab has no GPU support (build it with \
             `maturin develop --features gpu`)",
        ));
    }
    poisson_measure::psa::analyse(sets, request, &poisson_measure::spectrum::Cpu)
        .map_err(value_error)
}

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
struct Engine {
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
        let params = params(
            dim,
            Spacing::Radius(radius),
            k,
            seed,
            "box",
            Some(bounds),
            false,
            Some(algorithm),
        )?;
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
fn blue_noise_vectors<'py>(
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
#[pyfunction]
#[pyo3(signature = (shape, kind, sigma, time_sigma, seed, threads))]
fn blue_noise<'py>(
    py: Python<'py>,
    shape: Vec<usize>,
    kind: &str,
    sigma: Option<f64>,
    time_sigma: Option<f64>,
    seed: u64,
    threads: usize,
) -> PyResult<Bound<'py, numpy::PyArrayDyn<u32>>> {
    let settings = noise_settings(&shape, kind, sigma, time_sigma)?;
    let settings = settings.with_seed(seed);
    let mask = cancellable(py, |_| poisson_noise::generate(&settings, threads.max(1)))?
        .map_err(value_error)?;
    let array = numpy::ndarray::ArrayD::from_shape_vec(
        numpy::ndarray::IxDyn(&shape),
        mask.ranks().to_vec(),
    )
    .map_err(value_error)?;
    Ok(array.into_pyarray(py))
}

/// One level of [`mask_spectrum`]: the level, the pixels below it, the low band, the rings.
type Level = (f64, usize, f64, Vec<f64>);

/// `spectrum --mask`'s level measures of a mask of ranks (NumPy order shape, flattened C
/// order): `(level, ones, low_band, radial)` a level.
#[pyfunction]
fn mask_spectrum(shape: Vec<usize>, ranks: Vec<u32>, levels: Vec<f64>) -> PyResult<Vec<Level>> {
    let dims: Vec<usize> = shape.iter().rev().copied().collect();
    let out = poisson_measure::mask::mask_levels(&dims, &ranks, &levels).map_err(value_error)?;
    Ok(out
        .into_iter()
        .map(|s| (s.level, s.ones, s.low_band, s.radial))
        .collect())
}

/// The extension module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(generate, m)?)?;
    m.add_function(wrap_pyfunction!(stats, m)?)?;
    m.add_function(wrap_pyfunction!(spectrum, m)?)?;
    m.add_function(wrap_pyfunction!(blue_noise, m)?)?;
    m.add_function(wrap_pyfunction!(blue_noise_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(mask_spectrum, m)?)?;
    m.add_class::<Engine>()?;
    m.add("MAX_DIM", poisson_core::limits::MAX_DIM)?;
    Ok(())
}
