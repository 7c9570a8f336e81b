//! `stats` and `spectrum`: the measures of `poisson-lab stats --json` and `spectrum --json`,
//! as dicts built here from the same JSON objects, so the keys are the CLI's by construction
//! (numpy arrays for the radial profiles; a missing or non-finite number is `None`, as the
//! JSON's null).

use crate::bridge::{aligned, value_error};
use crate::sample::{Spec, params, points};
use numpy::{IntoPyArray, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use serde_json::Value;

/// A measure's JSON object (`Stats::to_json`, `Analysis::to_json`: the one place that names
/// the keys) as Python objects, no text between: objects become dicts, arrays of numbers
/// float64 arrays (null as NaN), other arrays lists, whole numbers ints, null `None`.
pub(crate) fn to_python<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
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
            let s = aligned(s)?;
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

/// A band's share of the measures as Python holds it: `(pairs, min_distance, inside, far,
/// cover)` ([`poisson_measure::BandPart`]).
type Share = (u64, Option<f64>, usize, usize, Option<f64>);

/// `stats`'s parameters for `spec` with a memory budget of `memory_mib` MiB (the CLI's
/// `--memory-mib`).
fn band_params(spec: &Spec, memory_mib: u64) -> PyResult<poisson_core::Params> {
    let mut p = params(spec, None, None)?;
    p = p.with_memory_budget(memory_mib.saturating_mul(1 << 20));
    Ok(p)
}

/// How `stats FILE` cuts `rows` points of `dim` coordinates into bands along the first
/// axis under `memory_mib`: `(edges, halo)`, or `None` when it reads them whole.
#[pyfunction]
#[pyo3(signature = (spec, rows, dim, memory_mib))]
pub(crate) fn stats_band_edges(
    spec: Spec,
    rows: usize,
    dim: usize,
    memory_mib: u64,
) -> PyResult<Option<(Vec<f64>, f64)>> {
    let p = band_params(&spec, memory_mib)?;
    // The radius checked here, before any task, as `stats` checks it.
    let r = p.radius().ok_or_else(|| {
        value_error("radius is required: a set is measured against a radius, not a count")
    })?;
    poisson_core::limits::check_radius(r).map_err(value_error)?;
    Ok(poisson_measure::band_edges(&p, rows, dim))
}

/// One band's share of the measures, `(pairs, min_distance, inside, far, cover)`, from its
/// own points and its halo's left and right of it, each in the file's order.
#[pyfunction]
#[pyo3(signature = (own, left, right, spec, edges, band, probes))]
#[allow(
    clippy::too_many_arguments,
    reason = "a band, its two halos and where it is"
)]
pub(crate) fn stats_band(
    py: Python<'_>,
    own: PyReadonlyArray2<'_, f64>,
    left: PyReadonlyArray2<'_, f64>,
    right: PyReadonlyArray2<'_, f64>,
    spec: Spec,
    edges: Vec<f64>,
    band: usize,
    probes: usize,
) -> PyResult<Share> {
    if edges.len() < 2 || band + 1 >= edges.len() {
        return Err(value_error(format!(
            "band must be below {} (the bands), got {band}",
            edges.len().saturating_sub(1)
        )));
    }
    let p = params(&spec, None, None)?;
    let (own, left, right) = (points(&own)?, points(&left)?, points(&right)?);
    let dim = p.dim();
    let part = py
        .detach(|| {
            poisson_measure::measure_band(
                own.coords,
                &left.coords,
                &right.coords,
                dim,
                &p,
                &edges,
                band,
                probes,
            )
        })
        .map_err(value_error)?;
    Ok((
        part.pairs,
        part.min_distance,
        part.inside,
        part.far,
        part.cover,
    ))
}

/// The measures of `count` points from every band's share (`stats_band`), as `stats`'s dict,
/// and the wider halo to measure again with where the minimum distance exceeds `halo`.
#[pyfunction]
#[pyo3(signature = (parts, spec, count, edges, halo))]
pub(crate) fn stats_merge<'py>(
    py: Python<'py>,
    parts: Vec<Share>,
    spec: Spec,
    count: usize,
    edges: Vec<f64>,
    halo: f64,
) -> PyResult<(Bound<'py, PyAny>, Option<f64>)> {
    let p = params(&spec, None, None)?;
    let parts: Vec<poisson_measure::BandPart> = parts
        .into_iter()
        .map(
            |(pairs, min_distance, inside, far, cover)| poisson_measure::BandPart {
                pairs,
                min_distance,
                inside,
                far,
                cover,
            },
        )
        .collect();
    let st = poisson_measure::merge_bands(&parts, &p, p.dim(), count, halo);
    let wider = poisson_measure::wider_halo(st.min_distance, halo, &edges);
    Ok((to_python(py, &st.to_json())?, wider))
}
