//! Triangle meshes: vertices and triangles, their areas and bounds, uniform darts on the
//! surface through an alias table, and closest points ([`closest`]). `poisson-core`'s
//! `MeshSampler` samples them.
//!
//! ```
//! use poisson_geom::mesh::Mesh;
//! // A unit square made of two triangles.
//! let mesh = Mesh::new(
//!     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
//!     vec![[0, 1, 2], [0, 2, 3]],
//! )
//! .unwrap();
//! assert!((mesh.area() - 1.0).abs() < 1e-12);
//! assert_eq!(mesh.live().len(), 2);
//! ```

pub mod closest;

use crate::domain::Aabb;
use crate::error::{Error, Result};
use crate::rng::Rng;
use crate::scale::SCALE_MAX;

/// An indexed triangle mesh: vertices and the three vertex indices of each triangle.
///
/// Triangles of zero area (two equal indices, or three collinear vertices) are kept in the
/// numbering but never sampled; [`Mesh::degenerate`] counts them.
#[derive(Debug, Clone)]
pub struct Mesh {
    vertices: Vec<[f64; 3]>,
    triangles: Vec<[u32; 3]>,
    /// The triangles of non-zero area, as indices into `triangles`.
    live: Vec<u32>,
    /// Per live triangle: its first vertex and its two edges from it, `[a, b - a, c - a]`.
    frames: Vec<[[f64; 3]; 3]>,
    /// Area-weighted choice of a live triangle.
    alias: Alias,
    area: f64,
    /// The sum of the live triangles' perimeters.
    perimeter: f64,
    bounds: Aabb<3>,
}

impl Mesh {
    /// A mesh from its vertices and triangles (indices into `vertices`).
    ///
    /// # Errors
    /// [`Error::Parameter`] named `mesh` when there is no triangle, a vertex is not finite or
    /// beyond 1e150 in magnitude, an index is out of range, or every triangle has zero area.
    pub fn new(vertices: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> Result<Self> {
        let bad = |message: String| Error::parameter_error("mesh", message);
        if triangles.is_empty() {
            return Err(bad(
                "has no triangles; a mesh needs at least one triangle of non-zero area".into(),
            ));
        }
        for (i, v) in vertices.iter().enumerate() {
            if !v.iter().all(|c| c.is_finite()) {
                return Err(bad(format!(
                    "vertex {i} is ({}, {}, {}); every coordinate must be a finite number",
                    v[0], v[1], v[2]
                )));
            }
            if v.iter().any(|c| c.abs() > SCALE_MAX) {
                return Err(bad(format!(
                    "vertex {i} is ({:e}, {:e}, {:e}); coordinates must be at most {SCALE_MAX:e} \
                     in magnitude",
                    v[0], v[1], v[2]
                )));
            }
        }
        let n = vertices.len();
        for (t, tri) in triangles.iter().enumerate() {
            if let Some(&v) = tri.iter().find(|&&v| v as usize >= n) {
                return Err(bad(format!(
                    "triangle {t} uses vertex {v}, but there are {n} vertices (indices 0..{n})"
                )));
            }
        }
        let mut live = Vec::with_capacity(triangles.len());
        let mut frames = Vec::with_capacity(triangles.len());
        let mut areas = Vec::with_capacity(triangles.len());
        let mut perimeter = 0.0;
        let mut bounds = Aabb::<3>::EMPTY;
        for (t, tri) in triangles.iter().enumerate() {
            let [a, b, c] = tri.map(|i| vertices[i as usize]);
            let e1 = sub(&b, &a);
            let e2 = sub(&c, &a);
            let area = 0.5 * norm(&cross(&e1, &e2));
            if !(area > 0.0 && area.is_finite()) {
                continue;
            }
            for p in [a, b, c] {
                for axis in 0..3 {
                    bounds.min[axis] = bounds.min[axis].min(p[axis]);
                    bounds.max[axis] = bounds.max[axis].max(p[axis]);
                }
            }
            live.push(t as u32);
            frames.push([a, e1, e2]);
            areas.push(area);
            perimeter += norm(&e1) + norm(&e2) + norm(&sub(&c, &b));
        }
        if live.is_empty() {
            return Err(bad(format!(
                "has no triangle of non-zero area (all {} are degenerate)",
                triangles.len()
            )));
        }
        let area = areas.iter().sum();
        let alias = Alias::new(&areas);
        Ok(Self {
            vertices,
            triangles,
            live,
            frames,
            alias,
            area,
            perimeter,
            bounds,
        })
    }

    /// The vertices.
    #[must_use]
    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }

    /// The triangles, degenerate ones included.
    #[must_use]
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The total area of the triangles.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The most samples `r` apart the surface can hold: each sample's disk of radius r/2 in
    /// its triangle's plane lies in the triangle grown by r/2, whose area is
    /// `A + P r / 2 + pi r^2 / 4`, so a triangle holds at most that over `pi r^2 / 4`. Summed
    /// over the triangles it bounds meshes thinner than r too (they hold about a sample per
    /// r of their length, far more than their area suggests).
    #[must_use]
    pub fn most_samples(&self, r: f64) -> f64 {
        let disk = core::f64::consts::FRAC_PI_4 * r * r;
        (self.area + 0.5 * r * self.perimeter) / disk + self.live.len() as f64
    }

    /// How many triangles have zero area and are never sampled.
    #[must_use]
    pub fn degenerate(&self) -> usize {
        self.triangles.len() - self.live.len()
    }

    /// The smallest box holding every triangle of non-zero area.
    #[must_use]
    pub fn bounds(&self) -> Aabb<3> {
        self.bounds
    }

    /// The length of the bounding box's diagonal: the mesh's scale.
    #[must_use]
    pub fn scale(&self) -> f64 {
        norm(&sub(&self.bounds.max, &self.bounds.min))
    }

    /// The point at barycentric `(u, v)` of triangle `face`: `a + u (b - a) + v (c - a)`,
    /// the same arithmetic the sampler places samples with. `None` when `face` is out of range.
    #[must_use]
    pub fn point(&self, face: usize, u: f64, v: f64) -> Option<[f64; 3]> {
        let [a, b, c] = self.triangles.get(face)?.map(|i| self.vertices[i as usize]);
        Some(at(&[a, sub(&b, &a), sub(&c, &a)], u, v))
    }

    /// `n` independent uniform random points of the surface (area-weighted, no spacing): the
    /// probes of a coverage estimate, or white noise to compare a set with.
    #[must_use]
    pub fn random_points(&self, n: usize, seed: u64) -> Vec<[f64; 3]> {
        let mut rng = Rng::new(seed);
        (0..n).map(|_| self.dart(&mut rng).2).collect()
    }

    /// The triangles darts land on (those of non-zero area), as indices into
    /// [`Mesh::triangles`]: a dart's slot names one of them.
    #[must_use]
    pub fn live(&self) -> &[u32] {
        &self.live
    }

    /// A uniform random point of the surface (area-weighted): the live triangle's slot (an
    /// index into [`Mesh::live`]), its barycentric `(u, v)` and the point.
    #[must_use]
    pub fn dart(&self, rng: &mut Rng) -> (u32, [f64; 2], [f64; 3]) {
        self.dart_by(&self.alias, rng)
    }

    /// The mean curvature's magnitude at each vertex, by the cotangent Laplacian over the
    /// barycentric area (Meyer, Desbrun, Schröder and Barr, "Discrete differential-geometry
    /// operators for triangulated 2-manifolds", 2003): `|H| = |sum (cot a + cot b)(x_j - x_i)| /
    /// (4 A_i)`, `A_i` a third of the areas around vertex `i`. 0 at vertices no triangle of
    /// non-zero area uses. A sphere of radius R gives 1/R.
    #[must_use]
    pub fn mean_curvature(&self) -> Vec<f64> {
        let v = self.vertices();
        let mut lap = vec![[0.0f64; 3]; v.len()];
        let mut area = vec![0.0f64; v.len()];
        for &t in self.live() {
            let tri = self.triangles()[t as usize];
            let p = tri.map(|i| v[i as usize]);
            let twice = norm(&cross(&sub(&p[1], &p[0]), &sub(&p[2], &p[0])));
            for k in 0..3 {
                let (i, j, l) = (k, (k + 1) % 3, (k + 2) % 3);
                // The angle at corner i faces edge (j, l).
                let (a, b) = (sub(&p[j], &p[i]), sub(&p[l], &p[i]));
                let cot = dot(&a, &b) / twice;
                let e = sub(&p[l], &p[j]);
                for axis in 0..3 {
                    lap[tri[j] as usize][axis] += cot * e[axis];
                    lap[tri[l] as usize][axis] -= cot * e[axis];
                }
                area[tri[i] as usize] += twice / 6.0;
            }
        }
        lap.iter()
            .zip(&area)
            .map(|(l, &a)| if a > 0.0 { norm(l) / (4.0 * a) } else { 0.0 })
            .collect()
    }

    /// The area of each live triangle, in [`Mesh::live`]'s order.
    #[must_use]
    pub fn live_areas(&self) -> Vec<f64> {
        self.frames
            .iter()
            .map(|[_, e1, e2]| 0.5 * norm(&cross(e1, e2)))
            .collect()
    }

    /// A random point of the surface with the live triangle chosen by `alias` (built over
    /// [`Mesh::live`]'s slots) and uniform on it: [`Mesh::dart`] with other weights.
    #[must_use]
    pub fn dart_by(&self, alias: &Alias, rng: &mut Rng) -> (u32, [f64; 2], [f64; 3]) {
        let slot = alias.pick(rng);
        let (mut u, mut v) = (rng.next_f64(), rng.next_f64());
        if u + v > 1.0 {
            // The reflection through the diagonal keeps the density uniform on the triangle.
            (u, v) = (1.0 - u, 1.0 - v);
        }
        let p = at(&self.frames[slot], u, v);
        (slot as u32, [u, v], p)
    }
}

/// `a + u e1 + v e2` for a frame `[a, e1, e2]`.
#[inline]
fn at(frame: &[[f64; 3]; 3], u: f64, v: f64) -> [f64; 3] {
    let [a, e1, e2] = frame;
    [
        a[0] + u * e1[0] + v * e2[0],
        a[1] + u * e1[1] + v * e2[1],
        a[2] + u * e1[2] + v * e2[2],
    ]
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: &[f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// Walker's alias method for choosing an index with probability proportional to its weight in
/// O(1), built by Vose's stable construction (M. D. Vose, "A linear algorithm for generating
/// random numbers with a given distribution", IEEE TSE 17(9), 1991).
#[derive(Debug, Clone)]
pub struct Alias {
    /// The chance of keeping slot `i` rather than taking `alias[i]`.
    keep: Vec<f64>,
    alias: Vec<u32>,
}

impl Alias {
    /// The table for these weights (finite, `>= 0`, not all 0).
    #[must_use]
    pub fn new(weights: &[f64]) -> Self {
        let n = weights.len();
        let total: f64 = weights.iter().sum();
        let mut keep: Vec<f64> = weights.iter().map(|w| w * n as f64 / total).collect();
        let mut alias: Vec<u32> = (0..n as u32).collect();
        let (mut small, mut large): (Vec<u32>, Vec<u32>) =
            (0..n as u32).partition(|&i| keep[i as usize] < 1.0);
        while !small.is_empty() && !large.is_empty() {
            let (Some(s), Some(&l)) = (small.pop(), large.last()) else {
                break;
            };
            alias[s as usize] = l;
            keep[l as usize] -= 1.0 - keep[s as usize];
            if keep[l as usize] < 1.0 {
                large.pop();
                small.push(l);
            }
        }
        // What is left is 1 up to rounding.
        for i in small.into_iter().chain(large) {
            keep[i as usize] = 1.0;
        }
        Self { keep, alias }
    }

    /// An index, with probability proportional to its weight.
    #[inline]
    pub fn pick(&self, rng: &mut Rng) -> usize {
        let i = rng.below(self.keep.len());
        if rng.next_f64() < self.keep[i] {
            i
        } else {
            self.alias[i] as usize
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_alias_table_draws_in_proportion_to_the_weights() {
        let alias = Alias::new(&[1.0, 4.0, 0.5, 2.5]);
        let mut rng = Rng::new(3);
        let mut hits = [0usize; 4];
        for _ in 0..800_000 {
            hits[alias.pick(&mut rng)] += 1;
        }
        for (h, w) in hits.iter().zip([1.0, 4.0, 0.5, 2.5]) {
            let expected = 800_000.0 * w / 8.0;
            assert!((*h as f64 - expected).abs() < 0.01 * expected, "{hits:?}");
        }
    }

    #[test]
    fn bad_meshes_name_the_problem() {
        let v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let err = |v: Vec<[f64; 3]>, t: Vec<[u32; 3]>| Mesh::new(v, t).unwrap_err().to_string();
        assert!(err(v.clone(), vec![]).contains("no triangles"));
        assert!(err(v.clone(), vec![[0, 1, 3]]).contains("uses vertex 3"));
        assert!(err(v.clone(), vec![[0, 1, 1]]).contains("all 1 are degenerate"));
        let mut nan = v.clone();
        nan[1][2] = f64::NAN;
        assert!(err(nan, vec![[0, 1, 2]]).contains("vertex 1 is (1, 0, NaN)"));
        let mesh = Mesh::new(v, vec![[0, 1, 2], [0, 0, 2]]).unwrap();
        assert_eq!(mesh.degenerate(), 1);
        assert_eq!(mesh.area(), 0.5);
    }
}
