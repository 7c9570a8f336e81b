//! Sets on triangle meshes: `sample_mesh` and `mesh_stats` over numpy arrays of vertices and
//! faces (what `trimesh.Trimesh.vertices` and `.faces` hold).

use crate::bridge::{aligned, cancellable, value_error};
use crate::measures::to_python;
use crate::sample::{Spec, described, names_a_spacing, params, radius_map, spacing_of};
use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArray3, PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3,
};
use poisson_core::Spacing;
use poisson_core::field::{Luma, RadiusMap};
use poisson_core::mesh::{
    Mesh, MeshSampler, SurfaceFn, curvature_radii, face_radii, picture_radii,
};
use pyo3::prelude::*;
use std::sync::Arc;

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
/// `surface` holds the densities of the surface: per-face weights (with `radius`), the mean
/// curvature (with `rmin` and `rmax` in `spec`), or a picture's values through per-corner UVs.
#[pyfunction]
#[pyo3(signature = (vertices, faces, spec, vertex_radii, initial, surface = None))]
pub(crate) fn sample_mesh<'py>(
    py: Python<'py>,
    vertices: PyReadonlyArray2<'py, f64>,
    faces: PyReadonlyArray2<'py, i64>,
    spec: Spec,
    vertex_radii: Option<PyReadonlyArray1<'py, f64>>,
    initial: Option<PyReadonlyArray2<'py, f64>>,
    surface: Option<SurfaceArgs<'py>>,
) -> PyResult<Surface<'py>> {
    let m = mesh(&vertices, &faces)?;
    let surface = surface.unwrap_or_default();
    let density = surface.curvature || surface.picture.is_some();
    if density && (names_a_spacing(&spec) || vertex_radii.is_some()) {
        return Err(value_error(
            "density and radius are exclusive: the field gives the radius (give rmin and rmax)",
        ));
    }
    if !density && names_a_spacing(&spec) == vertex_radii.is_some() {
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
    let (params, field) = if surface.curvature {
        let radii = curvature_radii(&m, &radius_map(&spec)?).map_err(value_error)?;
        let p = described(&spec, Spacing::VertexRadii(radii), initial.as_ref())?;
        (p, None)
    } else if let Some(values) = &surface.picture {
        let map = radius_map(&spec)?;
        let field = picture_field(&m, values, surface.uvs.as_ref(), map)?;
        let p = described(&spec, Spacing::Radius(map.r_min), initial.as_ref())?;
        (p, Some((field, map.r_min, map.r_max)))
    } else if let Some(w) = &surface.face_weights {
        let Some(r) = names_a_spacing(&spec).then(|| radius_of(&spec)).flatten() else {
            return Err(value_error(
                "face_weights needs radius (the radius on the heaviest faces) alone",
            ));
        };
        let (radii, lo, hi) = face_radii(&m, aligned(w)?.as_slice()?, r).map_err(value_error)?;
        let field: Arc<SurfaceFn> = Arc::new(move |t, _| radii[t]);
        (
            described(&spec, Spacing::Radius(lo), initial.as_ref())?,
            Some((field, lo, hi)),
        )
    } else {
        let p = match &vertex_radii {
            Some(r) => {
                let radii = Spacing::VertexRadii(aligned(r)?.as_array().to_vec());
                described(&spec, radii, initial.as_ref())?
            }
            None => params(&spec, None, initial.as_ref())?,
        };
        (p, None)
    };
    let set = cancellable(py, |cancel| {
        MeshSampler::new(&m, &params).and_then(|s| {
            let s = match &field {
                Some((f, lo, hi)) => {
                    let f = Arc::clone(f);
                    s.with_surface_field(move |t, uv| f(t, uv), *lo, *hi)
                }
                None => s,
            };
            s.with_cancel(cancel).generate()
        })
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

/// The densities of a surface that `Spacing` cannot say (`_core.sample_mesh`'s `surface`).
#[derive(FromPyObject, Default)]
#[pyo3(from_item_all)]
pub(crate) struct SurfaceArgs<'py> {
    /// A weight per triangle.
    #[pyo3(default)]
    face_weights: Option<PyReadonlyArray1<'py, f64>>,
    /// The mean curvature through `rmin`/`rmax` (always given).
    curvature: bool,
    /// A picture's values in `[0, 1]`, row 0 at the top.
    #[pyo3(default)]
    picture: Option<PyReadonlyArray2<'py, f64>>,
    /// Per triangle, its corners' UVs: `(m, 3, 2)`, OBJ's convention (`v` up).
    #[pyo3(default)]
    uvs: Option<PyReadonlyArray3<'py, f64>>,
}

/// The one radius `spec` gives, if it gives one.
fn radius_of(spec: &Spec) -> Option<f64> {
    match spacing_of(spec) {
        Some(Spacing::Radius(r)) => Some(r),
        _ => None,
    }
}

/// The radius field of a picture through per-corner UVs.
fn picture_field(
    m: &Mesh,
    values: &PyReadonlyArray2<'_, f64>,
    uvs: Option<&PyReadonlyArray3<'_, f64>>,
    map: RadiusMap,
) -> PyResult<Arc<SurfaceFn>> {
    let Some(uvs) = uvs else {
        return Err(value_error(
            "density: a picture on a mesh follows its UVs: give uvs, an (m, 3, 2) array of each \
             triangle's corners' UVs (read_mesh returns them)",
        ));
    };
    let u = aligned(uvs)?;
    let u = u.as_array();
    if u.shape() != [m.triangles().len(), 3, 2] {
        return Err(value_error(format!(
            "uvs must be an (m, 3, 2) array for the mesh's {} triangles, got shape {:?}",
            m.triangles().len(),
            u.shape()
        )));
    }
    let corners: Vec<[[f64; 2]; 3]> = u
        .outer_iter()
        .map(|t| core::array::from_fn(|c| [t[[c, 0]], t[[c, 1]]]))
        .collect();
    let values = aligned(values)?;
    let a = values.as_array();
    let (h, w) = a.dim();
    let luma = Luma::new(w, h, a.iter().copied().collect())
        .map_err(|e| value_error(format!("density: {e}")))?;
    let f = picture_radii(m, Arc::new(luma), corners.into(), map).map_err(value_error)?;
    Ok(Arc::new(f))
}

/// A mesh file's vertices, triangles and per-corner UVs (`poisson_lab.read_mesh`).
type MeshArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<i64>>,
    Option<Bound<'py, PyArray3<f64>>>,
);

/// Reads a mesh file (OBJ, PLY, STL, glTF, GLB) as `generate --mesh` does.
#[pyfunction]
pub(crate) fn read_mesh<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
) -> PyResult<MeshArrays<'py>> {
    let name = path.to_string_lossy().into_owned();
    let bytes = std::fs::read(&path).map_err(|e| {
        pyo3::exceptions::PyOSError::new_err(format!("mesh {name:?}: cannot read: {e}"))
    })?;
    let file = poisson_io::read_mesh_file(&bytes, &name).map_err(value_error)?;
    let v = file.mesh.vertices();
    let t = file.mesh.triangles();
    let vertices = Array2::from_shape_vec((v.len(), 3), v.iter().flatten().copied().collect())
        .map_err(value_error)?;
    let faces = Array2::from_shape_vec(
        (t.len(), 3),
        t.iter().flatten().map(|&i| i64::from(i)).collect(),
    )
    .map_err(value_error)?;
    let uvs = match file.uvs {
        Some(u) => Some(
            Array3::from_shape_vec(
                (u.len(), 3, 2),
                u.iter().flatten().flatten().copied().collect(),
            )
            .map_err(value_error)?
            .into_pyarray(py),
        ),
        None => None,
    };
    Ok((vertices.into_pyarray(py), faces.into_pyarray(py), uvs))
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
