//! The measures of a point set on a triangle mesh: what `poisson-lab stats --mesh` prints.
//!
//! Distances are Euclidean in 3D, as the mesh sampler's rule is; rho is normalised as the 2D
//! rho with the mesh's area in place of the volume; the largest gap is estimated from probes
//! (uniform random points of the surface plus every vertex): the largest distance from a
//! probe to its nearest sample, a lower bound of the true covering radius that tightens as
//! the probes grow.

use crate::metrics::{count_close_pairs, min_distance, rho};
use poisson_core::Result;
use poisson_core::limits::check_radius;
use poisson_core::mesh::Mesh;
use std::collections::HashMap;

/// The measures of a set on a mesh against a radius.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshStats {
    /// Points.
    pub count: usize,
    /// The mesh's area.
    pub area: f64,
    /// The mesh's triangles, degenerate ones included.
    pub triangles: usize,
    /// Triangles of zero area.
    pub degenerate_triangles: usize,
    /// The exact minimum distance in 3D; `None` below two points.
    pub min_distance: Option<f64>,
    /// Pairs closer than the radius.
    pub pairs_closer_than_radius: u64,
    /// Lagae and Dutre's normalised radius with the mesh's area.
    pub rho: Option<f64>,
    /// The largest distance from a probe of the surface to its nearest sample; `None` with no
    /// sample.
    pub largest_gap: Option<f64>,
    /// The fraction of the random probes (the vertices left out) farther than the radius
    /// from every sample: where one more sample would fit.
    pub uncovered_fraction: f64,
    /// Probes used for the gap.
    pub probes: usize,
}

impl MeshStats {
    /// The object `poisson-lab stats --mesh --json` prints (non-finite numbers become null).
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "count": self.count,
            "dim": 3,
            "area": self.area,
            "triangles": self.triangles,
            "degenerate_triangles": self.degenerate_triangles,
            "min_distance": self.min_distance,
            "pairs_closer_than_radius": self.pairs_closer_than_radius,
            "rho": self.rho,
            "largest_gap": self.largest_gap,
            "uncovered_fraction": self.uncovered_fraction,
            "probes": self.probes,
        })
    }
}

/// Measures `points` on `mesh` against `radius`, with `probes` random probes of the surface
/// (plus the mesh's vertices) for the largest gap.
///
/// # Errors
/// A bad radius.
pub fn mesh_stats(
    mesh: &Mesh,
    points: &[[f64; 3]],
    radius: f64,
    probes: usize,
) -> Result<MeshStats> {
    check_radius(radius)?;
    let flat: Vec<f64> = points.iter().flatten().copied().collect();
    let mut probe_points = mesh.random_points(probes, 0x9E37_79B9);
    probe_points.extend_from_slice(mesh.vertices());
    // The grid's side is the set's mean spacing, whatever radius it is measured against.
    let side = (mesh.area() / points.len().max(1) as f64).sqrt();
    let gaps = gaps(points, &probe_points, side, mesh.scale());
    let far = gaps[..probes].iter().filter(|&&g| g > radius).count();
    Ok(MeshStats {
        count: points.len(),
        area: mesh.area(),
        triangles: mesh.triangles().len(),
        degenerate_triangles: mesh.degenerate(),
        min_distance: min_distance(&flat, 3, None),
        pairs_closer_than_radius: count_close_pairs(&flat, 3, radius, None),
        rho: rho(radius, points.len(), mesh.area(), 2),
        largest_gap: (!points.is_empty()).then(|| gaps.iter().copied().fold(0.0, f64::max)),
        uncovered_fraction: far as f64 / probes.max(1) as f64,
        probes: probe_points.len(),
    })
}

/// Each probe's distance to its nearest point, by a hash grid of side `side` over the points;
/// distances are searched out to `limit` (the mesh's scale), farther ones reported as the
/// search's reach. Infinite everywhere when there is no point.
fn gaps(points: &[[f64; 3]], probes: &[[f64; 3]], side: f64, limit: f64) -> Vec<f64> {
    if points.is_empty() {
        return vec![f64::INFINITY; probes.len()];
    }
    let key = |p: &[f64; 3]| p.map(|x| (x / side).floor() as i64);
    // Looked up only, never iterated: the answer does not depend on the map's order.
    let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    for (i, p) in points.iter().enumerate() {
        cells.entry(key(p)).or_default().push(i as u32);
    }
    let max_reach = ((limit / side).ceil() as i64).clamp(1, 64);
    let mut out = Vec::with_capacity(probes.len());
    for p in probes {
        let c = key(p);
        let mut best2 = f64::INFINITY;
        let mut reach: i64 = 1;
        loop {
            // The shell at Chebyshev distance `reach` (the whole cube the first time).
            for dz in -reach..=reach {
                for dy in -reach..=reach {
                    for dx in -reach..=reach {
                        let shell = dx.abs().max(dy.abs()).max(dz.abs());
                        if reach > 1 && shell < reach {
                            continue;
                        }
                        let Some(list) = cells.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) else {
                            continue;
                        };
                        for &i in list {
                            let q = points[i as usize];
                            let d = [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
                            best2 = best2.min(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                        }
                    }
                }
            }
            // Every point within `reach * side` of p lies in the cubes searched so far.
            let bound = reach as f64 * side;
            if best2 <= bound * bound || reach >= max_reach {
                break;
            }
            reach += 1;
        }
        out.push(if best2.is_finite() {
            best2.sqrt()
        } else {
            // Farther than the search: at least its radius.
            max_reach as f64 * side
        });
    }
    out
}
