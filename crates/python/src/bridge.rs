//! What every function of the module shares: library errors as `ValueError`, work off the
//! GIL that Ctrl-C stops, and point sets handed to numpy without a copy.

use numpy::ndarray::Array2;
use numpy::ndarray::Dimension;
use numpy::{Element, IntoPyArray, PyArray2, PyReadonlyArray, PyUntypedArrayMethods};
use poisson_core::PointSet;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex, PoisonError};
use std::time::Duration;

/// A library error as a Python `ValueError` with its message.
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Runs `work` on a thread of its own with the GIL released, waking at once when it ends
/// and every 20 ms to check for Ctrl-C; on a signal it sets the flag `work` watches, waits
/// for it to stop, and raises.
pub(crate) fn cancellable<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> T + Send,
) -> PyResult<T> {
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

/// An `(n, dim)` float64 array that owns `coords` (no copy).
pub(crate) fn array(py: Python<'_>, set: PointSet) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let n = set.len();
    let a = Array2::from_shape_vec((n, set.dim), set.coords).map_err(value_error)?;
    Ok(a.into_pyarray(py))
}

/// `a` in memory Rust can read in place. numpy allows an array whose data is not aligned to
/// its element (a view of a buffer at an odd offset, `np.frombuffer(b, offset=1)`), which
/// Rust cannot read where it lies (reading it panicked); such an array is copied first,
/// numpy's copies being aligned. Any other array comes back as it is, strided or not.
pub(crate) fn aligned<'py, T: Element, D: Dimension>(
    a: &PyReadonlyArray<'py, T, D>,
) -> PyResult<PyReadonlyArray<'py, T, D>> {
    if a.is_aligned() {
        return Ok(a.clone());
    }
    a.as_any().call_method0("copy")?.extract()
}
