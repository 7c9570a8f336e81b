//! Densities that follow the model: per-face weights, mean curvature, and a picture through
//! the mesh's UVs, each turned into the radius fields [`MeshSampler`](super::MeshSampler)
//! takes. A surface set's count goes as `1 / r^2`, so each maps what the user gives to a
//! radius by that law (weights) or by the [`RadiusMap`] a picture uses (curvature, UVs).

use poisson_geom::error::{Error, Result};
use poisson_geom::field::{Luma, RadiusMap};
use poisson_geom::mesh::Mesh;
use std::sync::Arc;

/// The largest ratio of weights a face-weight field takes: a radius 100 times the smallest.
pub const MAX_WEIGHT_RATIO: f64 = 1e4;

/// A radius per triangle (as [`Mesh::triangles`] numbers them) from per-face weights, so that
/// a face's share of the samples follows its weight times its area: `r / sqrt(w / w_max)`,
/// `r` on the heaviest faces; a face of weight 0 gets none (infinity). Returns the radii and
/// their finite range.
///
/// # Errors
/// [`Error::Parameter`] named `face_weights`: a count other than the triangles', a weight
/// that is negative or not finite, no positive weight, or positive weights more than
/// [`MAX_WEIGHT_RATIO`] apart.
pub fn face_radii(mesh: &Mesh, weights: &[f64], r: f64) -> Result<(Vec<f64>, f64, f64)> {
    let bad = |m: String| Error::parameter_error("face_weights", m);
    let n = mesh.triangles().len();
    if weights.len() != n {
        return Err(bad(format!(
            "has {} weights; the mesh has {n} triangles (one weight each, in the file's \
             triangle order)",
            weights.len()
        )));
    }
    if let Some((i, w)) = weights
        .iter()
        .enumerate()
        .find(|(_, w)| !(w.is_finite() && **w >= 0.0))
    {
        return Err(bad(format!(
            "has {w} for triangle {i}; a weight must be a finite number >= 0"
        )));
    }
    let live = mesh.live().iter().map(|&t| weights[t as usize]);
    let top = live.clone().fold(0.0, f64::max);
    let low = live.filter(|&w| w > 0.0).fold(f64::INFINITY, f64::min);
    if !(top > 0.0) {
        return Err(bad(
            "has no positive weight on a triangle of non-zero area: no sample could be placed"
                .into(),
        ));
    }
    if top / low > MAX_WEIGHT_RATIO {
        return Err(bad(format!(
            "ranges from {low} to {top}; positive weights may be at most {MAX_WEIGHT_RATIO} \
             apart (a radius at most 100 times another)"
        )));
    }
    let radii = weights
        .iter()
        .map(|&w| {
            if w > 0.0 {
                (r * (top / w).sqrt()).max(r)
            } else {
                f64::INFINITY
            }
        })
        .collect();
    Ok((radii, r, r * (top / low).sqrt()))
}

/// A radius per vertex from the mean curvature ([`Mesh::mean_curvature`]): the value `t` is
/// `|H|` over its 95th percentile, at most one, and the radius `map.radius(1 - t)`, so the
/// most curved places take `r_min` and flat ones `r_max` (`map.invert` swaps them), as a
/// picture's black and white do. `|H|` is averaged over each vertex's neighbours (three
/// passes) first, and the percentile keeps a few spiky vertices from flattening the rest.
///
/// # Errors
/// [`RadiusMap::validate`]'s.
pub fn curvature_radii(mesh: &Mesh, map: &RadiusMap) -> Result<Vec<f64>> {
    map.validate()?;
    let h = smoothed(mesh, &mesh.mean_curvature(), SMOOTHING);
    let mut used: Vec<f64> = h.iter().copied().filter(|&x| x > 0.0).collect();
    used.sort_by(f64::total_cmp);
    let top = used
        .get((used.len() * 95 / 100).min(used.len().saturating_sub(1)))
        .copied()
        .unwrap_or(1.0);
    let top = if top > 0.0 { top } else { 1.0 };
    Ok(h.iter()
        .map(|&x| map.radius(1.0 - (x / top).min(1.0)))
        .collect())
}

/// Passes of one-ring averaging on the curvature: a scan's vertex-to-vertex noise would
/// otherwise make the radius change faster than the spacing it sets.
const SMOOTHING: usize = 3;

/// `values` (one per vertex) averaged `passes` times with each vertex's neighbours along the
/// live triangles' edges, the vertex itself counted once.
fn smoothed(mesh: &Mesh, values: &[f64], passes: usize) -> Vec<f64> {
    let mut v = values.to_vec();
    for _ in 0..passes {
        let mut sum = v.clone();
        let mut count = vec![1.0f64; v.len()];
        for &t in mesh.live() {
            let tri = mesh.triangles()[t as usize];
            for k in 0..3 {
                let (a, b) = (tri[k] as usize, tri[(k + 1) % 3] as usize);
                sum[a] += v[b];
                sum[b] += v[a];
                count[a] += 1.0;
                count[b] += 1.0;
            }
        }
        v = sum.iter().zip(&count).map(|(s, c)| s / c).collect();
    }
    v
}

/// A radius on the surface from a picture through the mesh's UVs: the picture's value at the
/// place's UV (interpolated from its triangle's corners, wrapped into `[0, 1)` as glTF's
/// default sampler repeats, `v = 1` the picture's top edge as in OBJ) mapped by `map`.
/// `uvs` holds each triangle's corners' UVs, as [`Mesh::triangles`] numbers them.
///
/// # Errors
/// [`RadiusMap::validate`]'s; [`Error::DimensionMismatch`] when `uvs` does not have one entry
/// per triangle.
pub fn picture_radii(
    mesh: &Mesh,
    picture: Arc<Luma>,
    uvs: Arc<[[[f64; 2]; 3]]>,
    map: RadiusMap,
) -> Result<impl Fn(usize, [f64; 2]) -> f64 + Send + Sync + 'static> {
    map.validate()?;
    if uvs.len() != mesh.triangles().len() {
        return Err(Error::DimensionMismatch {
            what: "uvs",
            expected: mesh.triangles().len(),
            got: uvs.len(),
        });
    }
    Ok(move |t: usize, [u, v]: [f64; 2]| {
        let [a, b, c] = uvs[t];
        let w = 1.0 - u - v;
        let s = w * a[0] + u * b[0] + v * c[0];
        let q = w * a[1] + u * b[1] + v * c[1];
        let wrap = |x: f64| {
            if (0.0..=1.0).contains(&x) {
                x
            } else {
                x.rem_euclid(1.0)
            }
        };
        map.radius(picture.sample(wrap(s), wrap(q)))
    })
}
