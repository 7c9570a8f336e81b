//! `mri.poisson`'s sampler: sigpy's discrete variable-density Poisson-disk rule on a pixel
//! grid ([`poisson_core::mri`]), one call a trial slope of `poisson_lab.mri`'s search.

use crate::bridge::value_error;
use numpy::{IntoPyArray, PyArray2, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;

/// A `(ny, nx)` bool mask of the sampled pixels, from each pixel's radii along x and y
/// (`(ny, nx)` float64 arrays of values >= 1), `k` candidates a sample and `seed`.
#[pyfunction]
#[pyo3(signature = (radius_x, radius_y, k, seed))]
pub(crate) fn pixel_mask<'py>(
    py: Python<'py>,
    radius_x: PyReadonlyArray2<'py, f64>,
    radius_y: PyReadonlyArray2<'py, f64>,
    k: usize,
    seed: u64,
) -> PyResult<Bound<'py, PyArray2<bool>>> {
    let shape = radius_x.shape().to_vec();
    if radius_y.shape() != shape.as_slice() {
        return Err(value_error(format!(
            "radius_y must have radius_x's shape {shape:?}, got {:?}",
            radius_y.shape()
        )));
    }
    let (x, y) = (radius_x.as_slice()?, radius_y.as_slice()?);
    let radii = poisson_core::mri::PixelRadii {
        width: shape[1],
        height: shape[0],
        x,
        y,
    };
    let mask = py
        .detach(|| poisson_core::mri::pixel_mask(radii, k, seed))
        .map_err(value_error)?;
    let array =
        numpy::ndarray::Array2::from_shape_vec((shape[0], shape[1]), mask).map_err(value_error)?;
    Ok(array.into_pyarray(py))
}
