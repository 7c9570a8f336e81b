//! `stats` and `spectrum`: the measures of `poisson-lab stats --json` and `spectrum --json`,
//! as dicts built here with the same keys (numpy arrays for the radial profiles; a missing or
//! non-finite number is `None`, as the JSON's null).

use crate::bridge::value_error;
use crate::sample::{Spec, params, points};
use numpy::{IntoPyArray, PyReadonlyArray2};
use poisson_measure::{FieldStats, Stats};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A float as the JSON prints it: `None` when missing or not finite.
fn number(x: Option<f64>) -> Option<f64> {
    x.filter(|v| v.is_finite())
}

/// The dict of `stats --json`.
fn stats_dict<'py>(py: Python<'py>, s: &Stats) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("count", s.count)?;
    d.set_item("covering_radius", number(s.covering_radius))?;
    d.set_item("maximal", s.maximal)?;
    d.set_item("dim", s.dim)?;
    d.set_item("min_distance", number(s.min_distance))?;
    d.set_item("pairs_closer_than_radius", s.pairs_closer_than_radius)?;
    d.set_item("rho", number(s.rho))?;
    d.set_item("uncovered_fraction", number(Some(s.uncovered_fraction)))?;
    d.set_item("uncovered_std_error", number(Some(s.uncovered_std_error)))?;
    d.set_item("probes", s.probes)?;
    let fidelity = s.density.as_ref().map(|f| field_dict(py, f)).transpose()?;
    d.set_item("density_fidelity", fidelity)?;
    Ok(d)
}

/// The dict under `density_fidelity`.
fn field_dict<'py>(py: Python<'py>, f: &FieldStats) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("r_min_at_samples", number(Some(f.radius_range.0)))?;
    d.set_item("r_max_at_samples", number(Some(f.radius_range.1)))?;
    d.set_item("cells_per_axis", f.cells)?;
    d.set_item("cells_used", f.cells_used)?;
    d.set_item("max_relative_error", number(Some(f.max_relative_error)))?;
    d.set_item("rms_relative_error", number(Some(f.rms_relative_error)))?;
    Ok(d)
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
) -> PyResult<Bound<'py, PyDict>> {
    let set = points(&points_)?;
    if set.dim == 0 {
        return Err(value_error("points must have at least one column"));
    }
    let p = params(&spec, density.as_ref(), None)?;
    let st = py
        .detach(|| poisson_measure::stats(&set, &p, probes))
        .map_err(value_error)?;
    stats_dict(py, &st)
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
) -> PyResult<Bound<'py, PyDict>> {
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
    let d = PyDict::new(py);
    d.set_item("n", an.n)?;
    d.set_item("sets", an.sets)?;
    d.set_item("frequencies", an.frequencies.clone().into_pyarray(py))?;
    d.set_item("radial", an.radial.clone().into_pyarray(py))?;
    d.set_item("anisotropy_db", an.anisotropy_db.clone().into_pyarray(py))?;
    d.set_item("effective_nyquist", number(Some(an.effective_nyquist)))?;
    d.set_item("oscillation", number(Some(an.oscillation)))?;
    d.set_item("squares", an.squares)?;
    d.set_item("side", number(Some(an.side)))?;
    d.set_item("radius", number(Some(an.radius)))?;
    d.set_item("windowed", an.windowed)?;
    d.set_item("frequencies_per_axis", an.spectrum.size)?;
    Ok(d)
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
