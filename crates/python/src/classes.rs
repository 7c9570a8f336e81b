//! Several classes at once: `generate(..., classes=[...])` and `stats(..., classes=ids)`,
//! the same description and the same run as the CLI's `--classes` flags.

use crate::bridge::{array, cancellable, value_error};
use crate::measures::to_python;
use crate::sample::{Spec, described};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use poisson_core::classes::{ClassRule, Classes, Cross, Placed, RMatrix};
use poisson_core::field::{Density, DensitySource, Luma, RadiusMap};
use poisson_core::{PointSet, Spacing};
use poisson_run::{Device, Run};
use pyo3::prelude::*;
use std::sync::Arc;

/// The classes' keyword arguments, as the Python layer passes them.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub(crate) struct ClassSpec {
    /// Each class's own radius.
    radii: Vec<f64>,
    /// A rule's name, or `None` with a matrix.
    rule: Option<String>,
    /// The whole matrix of radii, row by row.
    matrix: Option<Vec<Vec<f64>>>,
    /// Exactly this many samples of each class.
    counts: Option<Vec<usize>>,
    /// Each class's gradient axis, where its density is a gradient.
    gradients: Vec<Option<usize>>,
    /// The scale of a class's radii where its density is 0.
    density_min: f64,
}

/// The classes of `c`, with each class's picture (values in `[0, 1]`, row 0 at the top).
fn classes(
    c: &ClassSpec,
    dim: usize,
    pictures: &[Option<PyReadonlyArray2<'_, f64>>],
) -> PyResult<Classes> {
    let cross = match (&c.rule, &c.matrix) {
        (_, Some(rows)) => Cross::Matrix(RMatrix::from_rows(rows).map_err(value_error)?),
        (Some(name), None) => {
            let rule = ClassRule::ALL
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, r)| *r)
                .ok_or_else(|| {
                    value_error(format!(
                        "class_rule must be uniform, geometric, optimal or a matrix, got {name:?}"
                    ))
                })?;
            Cross::Rule(rule)
        }
        (None, None) => Cross::Rule(ClassRule::Optimal),
    };
    let mut out = Classes::new(c.radii.clone(), cross).map_err(value_error)?;
    if let Some(n) = &c.counts {
        out = out.with_counts(n.clone()).map_err(value_error)?;
    }
    if !c.gradients.is_empty() {
        let map = RadiusMap::new(c.density_min, 1.0);
        let densities = c
            .gradients
            .iter()
            .zip(pictures.iter().chain(std::iter::repeat(&None)))
            .map(|(g, pic)| -> PyResult<Option<Density>> {
                let source = match (g, pic) {
                    (Some(axis), _) => DensitySource::Gradient { axis: *axis },
                    (None, Some(p)) => {
                        let a = p.as_array();
                        let (h, w) = (a.shape()[0], a.shape()[1]);
                        let values: Vec<f64> = a.iter().copied().collect();
                        DensitySource::Image(Arc::new(
                            Luma::new(w, h, values).map_err(value_error)?,
                        ))
                    }
                    (None, None) => return Ok(None),
                };
                if let DensitySource::Gradient { axis } = source
                    && axis >= dim
                {
                    return Err(value_error(format!(
                        "class_density: the gradient axis must be below dim {dim}, got {axis}"
                    )));
                }
                Ok(Some(Density { source, map }))
            })
            .collect::<PyResult<Vec<_>>>()?;
        out = out.with_densities(densities).map_err(value_error)?;
    }
    Ok(out)
}

/// Points and each one's class.
type Labelled<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<u32>>);

/// A multi-class set and each sample's class; see `poisson_lab.generate(classes=...)`.
#[pyfunction]
#[pyo3(signature = (spec, classes_spec, pictures, initial))]
pub(crate) fn scatter<'py>(
    py: Python<'py>,
    spec: Spec,
    classes_spec: ClassSpec,
    pictures: Vec<Option<PyReadonlyArray2<'py, f64>>>,
    initial: Option<(PyReadonlyArray2<'py, f64>, PyReadonlyArray1<'py, u32>)>,
) -> PyResult<Labelled<'py>> {
    let mut c = classes(&classes_spec, spec.dim, &pictures)?;
    if let Some((points, ids)) = initial {
        let placed = Placed {
            set: crate::sample::points(&points)?,
            class: ids.as_array().iter().copied().collect(),
        };
        c = c.with_initial(placed).map_err(value_error)?;
    }
    let least = c.radii().iter().copied().fold(f64::INFINITY, f64::min);
    let p = described(&spec, Spacing::Radius(least), None)?.with_classes(c);
    let run = Run::new(&p, &Device::Cpu).map_err(|e| value_error(e.into_core()))?;
    let made = cancellable(py, |cancel| run.generate(&mut |_| {}, Some(cancel)))?
        .map_err(|e| value_error(e.into_core()))?;
    let class = made.classes.map(|c| c.class).unwrap_or_default();
    Ok((array(py, made.set)?, class.into_pyarray(py)))
}

/// The measures of `stats --classes --json` as a dict; see `poisson_lab.stats(classes=...)`.
#[pyfunction]
#[pyo3(signature = (points, class_ids, classes_spec, periodic))]
pub(crate) fn class_stats<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    class_ids: PyReadonlyArray1<'py, u32>,
    classes_spec: Option<ClassSpec>,
    periodic: Option<Vec<(f64, f64)>>,
) -> PyResult<Bound<'py, PyAny>> {
    let set: PointSet = crate::sample::points(&points)?;
    let class: Vec<u32> = class_ids.as_array().iter().copied().collect();
    if class.len() != set.len() {
        return Err(value_error(format!(
            "classes must be one class id a point ({}), got {}",
            set.len(),
            class.len()
        )));
    }
    let matrix = match &classes_spec {
        None => None,
        Some(c) => {
            let classes = classes(c, set.dim, &[])?;
            let m = classes
                .matrix(set.dim, &vec![1.0; classes.len()])
                .map_err(value_error)?;
            if let Some(&top) = class.iter().max()
                && top as usize >= m.classes()
            {
                return Err(value_error(format!(
                    "classes: the points hold class {top}, but class_radii has {} radii",
                    m.classes()
                )));
            }
            Some(m)
        }
    };
    let dim = set.dim;
    let v = py.detach(|| {
        poisson_measure::class_stats(&set, &class, matrix.as_ref(), None, periodic.as_deref())
            .to_json(dim, matrix.as_ref())
    });
    to_python(py, &v)
}
