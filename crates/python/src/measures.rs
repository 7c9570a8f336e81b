//! `stats` and `spectrum`: the measures of `poisson-lab stats --json` and `spectrum --json`,
//! as dicts built here from the same JSON objects, so the keys are the CLI's by construction
//! (numpy arrays for the radial profiles; a missing or non-finite number is `None`, as the
//! JSON's null).

use crate::bridge::value_error;
use crate::sample::{Spec, params, points};
use numpy::{IntoPyArray, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use serde_json::Value;

/// A measure's JSON object (`Stats::to_json`, `Analysis::to_json`: the one place that names
/// the keys) as Python objects, no text between: objects become dicts, arrays of numbers
/// float64 arrays (null as NaN), other arrays lists, whole numbers ints, null `None`.
fn to_python<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) => u.into_pyobject(py)?.into_any(),
            (None, Some(i)) => i.into_pyobject(py)?.into_any(),
            (None, None) => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(a) if a.iter().all(|x| x.is_number() || x.is_null()) => {
            let values: Vec<f64> = a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect();
            values.into_pyarray(py).into_any()
        }
        Value::Array(a) => {
            let list = PyList::empty(py);
            for x in a {
                list.append(to_python(py, x)?)?;
            }
            list.into_any()
        }
        Value::Object(m) => {
            let dict = PyDict::new(py);
            for (k, x) in m {
                dict.set_item(k, to_python(py, x)?)?;
            }
            dict.into_any()
        }
    })
}

/// The measures of `stats --json` as a dict; see `poisson_lab.stats`.
#[pyfunction]
#[pyo3(signature = (points_, spec, density, probes))]
pub(crate) fn stats<'py>(
    py: Python<'py>,
    points_: PyReadonlyArray2<'py, f64>,
    spec: Spec,
    density: Option<PyReadonlyArray2<'py, f64>>,
    probes: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let set = points(&points_)?;
    if set.dim == 0 {
        return Err(value_error("points must have at least one column"));
    }
    let p = params(&spec, density.as_ref(), None)?;
    let st = py
        .detach(|| poisson_measure::stats(&set, &p, probes))
        .map_err(value_error)?;
    to_python(py, &st.to_json())
}

/// The measures of `spectrum --json` as a dict; see `poisson_lab.spectrum`.
#[pyfunction]
#[pyo3(signature = (sets, radius, bounds, disk, periodic, frequencies, gpu))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of spectrum"
)]
pub(crate) fn spectrum<'py>(
    py: Python<'py>,
    sets: Vec<PyReadonlyArray2<'py, f64>>,
    radius: Option<f64>,
    bounds: Option<[(f64, f64); 2]>,
    disk: bool,
    periodic: bool,
    frequencies: Option<usize>,
    gpu: bool,
) -> PyResult<Bound<'py, PyAny>> {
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
    to_python(py, &an.to_json())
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
