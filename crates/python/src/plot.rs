//! Stipples and tours (issue 47): `poisson_lab.stipple` ([`poisson_relax::stipple`]) and
//! `poisson_lab.tour` ([`poisson_core::tour`]), as the CLI's `stipple` and `--order tour`
//! make them (the same bytes).

use crate::bridge::{aligned, array, value_error};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray2};
use poisson_core::PointSet;
use poisson_core::field::Luma;
use poisson_core::tour::{TourOptions, path_length, tour as tour_of};
use poisson_relax::stipple::{Stipple, stipple as stipple_of};
use pyo3::prelude::*;

/// Dots as Python gets them: an `(n, 2)` array and each dot's darkness.
type Dots<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>);

/// Stipples of the `(h, w)` picture `values` (in `[0, 1]`, row 0 at the top) over `bounds`:
/// the dots and each dot's darkness.
#[pyfunction]
#[pyo3(signature = (values, count, bounds, iterations, gamma, threads, capacity))]
#[allow(
    clippy::too_many_arguments,
    reason = "the keyword arguments of poisson_lab.stipple"
)]
pub(crate) fn stipple<'py>(
    py: Python<'py>,
    values: PyReadonlyArray2<'py, f64>,
    count: usize,
    bounds: [(f64, f64); 2],
    iterations: usize,
    gamma: f64,
    threads: usize,
    capacity: bool,
) -> PyResult<Dots<'py>> {
    let v = aligned(&values)?;
    let v = v.as_array();
    let (h, w) = v.dim();
    let luma = Luma::new(w, h, v.iter().copied().collect())
        .map_err(|e| value_error(format!("picture: {e}")))?;
    let opts = Stipple {
        count,
        iterations,
        gamma,
        threads,
        capacity,
    };
    let got = py
        .detach(|| stipple_of(&luma, bounds, &opts))
        .map_err(value_error)?;
    Ok((
        array(
            py,
            PointSet {
                dim: 2,
                coords: got.points,
            },
        )?,
        got.tone.into_pyarray(py),
    ))
}

/// The tour through `points` (an `(n, d)` array): their indices in path order.
#[pyfunction]
#[pyo3(signature = (points, threads))]
pub(crate) fn tour<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    threads: usize,
) -> PyResult<Bound<'py, PyArray1<i64>>> {
    let p = aligned(&points)?;
    let p = p.as_array();
    let dim = p.ncols();
    let coords: Vec<f64> = p.iter().copied().collect();
    let opts = TourOptions {
        threads,
        ..TourOptions::default()
    };
    let order = py
        .detach(|| tour_of(&coords, dim.max(1), &opts))
        .map_err(value_error)?;
    Ok(order
        .into_iter()
        .map(|i| i as i64)
        .collect::<Vec<_>>()
        .into_pyarray(py))
}

/// The length of the path through `points` in their order.
#[pyfunction]
pub(crate) fn pen_up_length(points: PyReadonlyArray2<'_, f64>) -> PyResult<f64> {
    let p = aligned(&points)?;
    let p = p.as_array();
    let coords: Vec<f64> = p.iter().copied().collect();
    let order: Vec<usize> = (0..p.nrows()).collect();
    Ok(path_length(&coords, p.ncols().max(1), &order))
}
