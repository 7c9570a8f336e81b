//! A multi-class set measured: each class's count, the least distance between every two
//! classes, and against a matrix of radii the pairs nearer than their `r_ij`.

use crate::metrics::{PairGrid, Periodic};
use poisson_core::PointSet;
use poisson_core::classes::RMatrix;

/// What [`class_stats`] measures; matrices are `classes x classes`, row-major, symmetric.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassStats {
    /// Classes (one more than the largest class id, or the matrix's).
    pub classes: usize,
    /// Samples of each class.
    pub counts: Vec<usize>,
    /// The least distance between a sample of class `i` and one of class `j` (`i == j`:
    /// two of the class); infinite where no pair lies within the search's window.
    pub min_distance: Vec<f64>,
    /// The window searched: pairs farther apart are not seen.
    pub window: f64,
    /// With a matrix: the pairs of classes `i`, `j` nearer than `r_ij`.
    pub violations: Option<Vec<usize>>,
}

impl ClassStats {
    /// The object `poisson-lab stats --classes --json` prints and `poisson_lab.stats(...,
    /// classes=...)` returns: `count`, `dim`, `classes`, `counts`, `window`, `pairs` (one
    /// object for each `i <= j`: `i`, `j`, `min_distance` (null past the window), `radius`
    /// and `violations`, null without a matrix) and `violations` (their sum, or null).
    #[must_use]
    pub fn to_json(&self, dim: usize, matrix: Option<&RMatrix>) -> serde_json::Value {
        let n = self.classes;
        let radius = |i: usize, j: usize| {
            matrix
                .filter(|m| i < m.classes() && j < m.classes())
                .map(|m| m.get(i, j))
        };
        let pairs: Vec<serde_json::Value> = (0..n)
            .flat_map(|i| (i..n).map(move |j| (i, j)))
            .map(|(i, j)| {
                let d = self.min_distance[i * n + j];
                serde_json::json!({
                    "i": i,
                    "j": j,
                    "min_distance": d.is_finite().then_some(d),
                    "radius": radius(i, j),
                    "violations": self.violations.as_ref().map(|v| v[i * n + j]),
                })
            })
            .collect();
        let total: Option<usize> = self
            .violations
            .as_ref()
            .map(|v| (0..n).flat_map(|i| (i..n).map(move |j| v[i * n + j])).sum());
        serde_json::json!({
            "count": self.counts.iter().sum::<usize>(),
            "dim": dim,
            "classes": n,
            "counts": self.counts,
            "window": self.window,
            "pairs": pairs,
            "violations": total,
        })
    }
}

/// Measures `set` whose sample `k` is of class `class[k]`: pairs up to `window` apart are
/// found on a grid of that side (every pair within it, each once; `None`: four mean spacings
/// of the set's bounding box). With `matrix` the window is at least its largest entry and
/// every pair nearer than its `r_ij` is counted. With `periodic` (the box, one `(min, max)`
/// an axis) every axis wraps: a pair's distance is its nearest images' (the window at most
/// half a period).
///
/// # Panics
/// Never for `class` of one a sample; extra or missing classes are ignored.
#[must_use]
pub fn class_stats(
    set: &PointSet,
    class: &[u32],
    matrix: Option<&RMatrix>,
    window: Option<f64>,
    periodic: Periodic<'_>,
) -> ClassStats {
    let window = window.unwrap_or_else(|| 4.0 * mean_spacing(set));
    let n_seen = class.iter().map(|&c| c as usize + 1).max().unwrap_or(0);
    let classes = matrix.map_or(n_seen, |m| m.classes().max(n_seen));
    let reach = matrix.map_or(0.0, |m| {
        (0..m.classes()).map(|i| m.reach(i)).fold(0.0, f64::max)
    });
    let half_period = periodic
        .unwrap_or_default()
        .iter()
        .map(|(a, b)| 0.5 * (b - a))
        .fold(f64::INFINITY, f64::min);
    let window = window.min(half_period).max(reach).max(f64::MIN_POSITIVE);
    let n = set.len().min(class.len());
    let mut counts = vec![0usize; classes];
    for &c in &class[..n] {
        counts[c as usize] += 1;
    }
    let mut min_distance = vec![f64::INFINITY; classes * classes];
    let mut violations = matrix.map(|_| vec![0usize; classes * classes]);
    let grid = PairGrid::new(&set.coords[..n * set.dim], set.dim, window, periodic);
    grid.pairs(|a, b, d2| {
        let (i, j) = (class[a] as usize, class[b] as usize);
        let d = d2.sqrt();
        if d <= window {
            let m = &mut min_distance[i * classes + j];
            *m = m.min(d);
            min_distance[j * classes + i] = *m;
        }
        if let (Some(v), Some(mat)) = (&mut violations, matrix)
            && i < mat.classes()
            && j < mat.classes()
        {
            let r = mat.get(i, j);
            if d2 < r * r {
                v[i * classes + j] += 1;
                if i != j {
                    v[j * classes + i] += 1;
                }
            }
        }
        true
    });
    ClassStats {
        classes,
        counts,
        min_distance,
        window,
        violations,
    }
}

/// `(V / N)^(1/d)` of the set's bounding box `V`.
fn mean_spacing(set: &PointSet) -> f64 {
    let dim = set.dim.max(1);
    let extent: f64 = (0..dim)
        .map(|k| {
            let (lo, hi) = set
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                    (l.min(p[k]), h.max(p[k]))
                });
            (hi - lo).max(0.0)
        })
        .product();
    (extent / set.len().max(1) as f64).powf(1.0 / dim as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use poisson_core::classes::ClassRule;

    #[test]
    fn pairs_and_violations_against_brute_force() {
        let mut s = 1u64;
        let mut next = || {
            s = s.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let coords: Vec<f64> = (0..1200).map(|_| next()).collect();
        let set = PointSet::new(2, coords).unwrap();
        let class: Vec<u32> = (0..600).map(|k| (k % 3) as u32).collect();
        let m = RMatrix::from_rule(2, &[0.03, 0.02, 0.01], ClassRule::Geometric).unwrap();
        let st = class_stats(&set, &class, Some(&m), Some(0.0), None);
        let mut min = vec![f64::INFINITY; 9];
        let mut bad = vec![0usize; 9];
        for a in 0..600 {
            for b in a + 1..600 {
                let (pa, pb) = (set.point(a).unwrap(), set.point(b).unwrap());
                let d2 = (pa[0] - pb[0]).powi(2) + (pa[1] - pb[1]).powi(2);
                let (i, j) = (class[a] as usize, class[b] as usize);
                let d = d2.sqrt();
                if d <= st.window {
                    min[i * 3 + j] = min[i * 3 + j].min(d);
                    min[j * 3 + i] = min[i * 3 + j];
                }
                if d2 < m.get(i, j).powi(2) {
                    bad[i * 3 + j] += 1;
                    if i != j {
                        bad[j * 3 + i] += 1;
                    }
                }
            }
        }
        assert_eq!(st.min_distance, min);
        assert_eq!(st.violations.unwrap(), bad);
        assert_eq!(st.counts, vec![200, 200, 200]);
        assert!(
            bad.iter().sum::<usize>() > 0,
            "the random set breaks some radius"
        );
    }
}

#[cfg(test)]
mod periodic_tests {
    use super::*;
    use poisson_core::classes::ClassRule;

    /// A pair across a seam is near where the axis wraps and far where it does not; a
    /// period of one or two cells counts each pair once.
    #[test]
    fn a_pair_across_the_seam() {
        let set = PointSet::new(2, vec![0.002, 0.5, 0.997, 0.5, 0.5, 0.5]).unwrap();
        let class = [0, 1, 0];
        let m = RMatrix::from_rule(2, &[0.01, 0.01], ClassRule::Uniform).unwrap();
        let wrapped = class_stats(&set, &class, Some(&m), None, Some(&[(0.0, 1.0); 2]));
        let plain = class_stats(&set, &class, Some(&m), None, None);
        assert_eq!(wrapped.to_json(2, Some(&m))["violations"], 1);
        assert_eq!(plain.to_json(2, Some(&m))["violations"], 0);
        assert!((wrapped.min_distance[1] - 0.005).abs() < 1e-12);
        let tiny = class_stats(&set, &class, Some(&m), Some(0.3), Some(&[(0.0, 1.0); 2]));
        assert_eq!(tiny.to_json(2, Some(&m))["violations"], 1);
    }
}
