//! Sets on triangle meshes: `sample_mesh` and `mesh_stats` over numpy arrays of vertices and
//! faces (what `trimesh.Trimesh.vertices` and `.faces` hold).

use crate::bridge::{aligned, cancellable, value_error};
use crate::measures::to_python;
use crate::sample::{Spec, described, names_a_spacing, params};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use poisson_core::Spacing;
use poisson_core::mesh::{Mesh, MeshSampler};
use pyo3::prelude::*;

/// The mesh of an `(n, 3)` float64 vertex array and an `(m, 3)` int64 face array.
fn mesh(vertices: &PyReadonlyArray2<'_, f64>, faces: &PyReadonlyArray2<'_, i64>) -> PyResult<Mesh> {
    let (vertices, faces) = (aligned(vertices)?, aligned(faces)?);
    let v = vertices.as_array();
    let f = faces.as_array();
    if v.ncols() != 3 {
        return Err(value_error(format!(
            "vertices must be an (n, 3) array, got shape {:?}",
            v.shape()
        )));
    }
    if f.ncols() != 3 {
        return Err(value_error(format!(
            "faces must be an (m, 3) array of vertex indices (triangles), got shape {:?}",
            f.shape()
        )));
    }
    let vertices: Vec<[f64; 3]> = v.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect();
    let mut triangles = Vec::with_capacity(f.nrows());
    for (t, row) in f.rows().into_iter().enumerate() {
        let mut tri = [0u32; 3];
        for (slot, &i) in tri.iter_mut().zip(row) {
            *slot = u32::try_from(i).map_err(|_| {
                value_error(format!(
                    "faces: triangle {t} uses vertex {i}, but there are {} vertices (indices \
                     0..{})",
                    vertices.len(),
                    vertices.len()
                ))
            })?;
        }
        triangles.push(tri);
    }
    Mesh::new(vertices, triangles).map_err(value_error)
}

/// The points, faces, barycentric coordinates and radius of a set on a mesh
/// (`poisson_lab.sample_mesh`).
type Surface<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i64>>,
    Bound<'py, PyArray2<f64>>,
    f64,
);

/// A Poisson-disk set on a mesh; see `poisson_lab.sample_mesh`. `spec` is the one
/// description `generate` takes (`_args.spec`: its radius or count, seed, k, threads), and
/// the run's `Params` come from the one builder ([`described`]).
#[pyfunction]
#[pyo3(signature = (vertices, faces, spec, vertex_radii, initial))]
pub(crate) fn sample_mesh<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: PyReadonlyArray2<'py, i64>,
    spec: Spec,
    vertex_radii: Option<PyReadonlyArray1<'py, f64>>,
    initial: Option<PyReadonlyArray2<'py, f64>>,
) -> PyResult<Surface<'py>> {
    let m = mesh(&vertices, &faces)?;
    if names_a_spacing(&spec) == vertex_radii.is_some() {
        return Err(value_error(
            "give one of radius, count or vertex_radii (the minimum distance, a number of \
             samples, or a radius per vertex)",
        ));
    }
    if let Some(a) = &initial {
        let a = aligned(a)?;
        let a = a.as_array();
        if a.ncols() != 3 && a.nrows() > 0 {
            return Err(value_error(format!(
                "initial must be an (m, 3) array of points on the mesh, got shape {:?}",
                a.shape()
            )));
        }
    }
    // No initial points at all is no initial points, whatever its width.
    let initial = initial.filter(|a| a.as_array().nrows() > 0);
    let params = match &vertex_radii {
        Some(r) => {
            let radii = Spacing::VertexRadii(aligned(r)?.as_array().to_vec());
            described(&spec, radii, initial.as_ref())?
        }
        None => params(&spec, None, initial.as_ref())?,
    };
    let set = cancellable(py, |cancel| {
        MeshSampler::new(&m, &params).and_then(|s| s.with_cancel(cancel).generate())
    })?
    .map_err(value_error)?;
    let n = set.points.len();
    let points = Array2::from_shape_vec((n, 3), set.points.into_iter().flatten().collect())
        .map_err(value_error)?;
    let faces = Array1::from_vec(set.faces.into_iter().map(i64::from).collect());
    let bary = Array2::from_shape_vec((n, 2), set.barycentric.into_iter().flatten().collect())
        .map_err(value_error)?;
    Ok((
        points.into_pyarray(py),
        faces.into_pyarray(py),
        bary.into_pyarray(py),
        set.achieved.radius,
    ))
}

/// The measures of `stats --mesh --json` as a dict; see `poisson_lab.mesh_stats`.
#[pyfunction]
#[pyo3(signature = (points, vertices, faces, radius, probes))]
pub(crate) fn mesh_stats<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: PyReadonlyArray2<'py, i64>,
    radius: f64,
    probes: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let m = mesh(&vertices, &faces)?;
    let points = aligned(&points)?;
    let a = points.as_array();
    if a.ncols() != 3 && a.nrows() > 0 {
        return Err(value_error(format!(
            "points must be an (n, 3) array, got shape {:?}",
            a.shape()
        )));
    }
    let pts: Vec<[f64; 3]> = a.rows().into_iter().map(|r| [r[0], r[1], r[2]]).collect();
    let st = py
        .detach(|| poisson_measure::mesh_stats(&m, &pts, radius, probes))
        .map_err(value_error)?;
    to_python(py, &st.to_json())
}
