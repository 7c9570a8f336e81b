//! Several classes of samples at once (Li-Yi Wei, "Multi-class blue noise sampling",
//! SIGGRAPH 2010): each class with its own radius, each pair of classes with its own
//! `r_ij` ([`RMatrix`], given or by one of Wei's rules, [`ClassRule`]), every pair of samples
//! `p` of class `i` and `q` of class `j` at least `r_ij` apart (times the larger of their
//! scales under a field). [`scatter`] chooses the samples from candidates hashed from their
//! place, so a local edit changes the set only near it.

mod counts;
mod decide;
mod grid;
mod local;
mod matrix;
mod options;
mod scatter;
mod spec;

pub use counts::scatter_counts;
pub use grid::MAX_CELLS;
pub use local::respliced;
pub use matrix::{ClassRule, RMatrix};
pub use options::{
    DEFAULT_PER_CELL, DEFAULT_ROUNDS, Inside, MAX_CLASSES, Placed, ScaleField, Scatter, Scattered,
};
pub use scatter::scatter;
pub use spec::{Classes, Cross};

/// The pairs of `set` nearer than their radius (`r_ij` times the larger scale), by a sweep
/// over the first axis: an independent check of a multi-class set.
#[must_use]
pub fn violations(s: &Scattered, m: &RMatrix) -> usize {
    violations_wrapped(s, m, &[])
}

/// [`violations`] with the axes of `periods` periodic (each an axis and its period): a
/// pair's distance is its nearest images'. The radii must be under half of every period.
#[must_use]
pub fn violations_wrapped(s: &Scattered, m: &RMatrix, periods: &[(usize, f64)]) -> usize {
    let dim = s.set.dim;
    let n = s.class.len();
    let coords = &s.set.coords;
    let far = (0..m.classes()).map(|c| m.reach(c)).fold(0.0, f64::max);
    let period = |k: usize| periods.iter().find(|p| p.0 == k).map(|p| p.1);
    // Each sample at its first coordinate, and where the first axis wraps, those within
    // `far` of its lowest value again one period on: a pair across the seam meets there.
    let lowest = (0..n)
        .map(|i| coords[i * dim])
        .fold(f64::INFINITY, f64::min);
    let mut order: Vec<(f64, usize, bool)> = (0..n).map(|i| (coords[i * dim], i, false)).collect();
    if let Some(l) = period(0) {
        order.extend(
            (0..n)
                .filter(|&i| coords[i * dim] < lowest + far)
                .map(|i| (coords[i * dim] + l, i, true)),
        );
    }
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut bad = 0;
    for (w, &(xa, a, again_a)) in order.iter().enumerate() {
        for &(xb, b, again_b) in &order[w + 1..] {
            if xb - xa >= far {
                break;
            }
            // Two copies met once already, as themselves.
            if a == b || (again_a && again_b) {
                continue;
            }
            let r = m.get(s.class[a] as usize, s.class[b] as usize) * s.scale[a].max(s.scale[b]);
            let d2: f64 = (0..dim)
                .map(|k| {
                    let mut e = coords[a * dim + k] - coords[b * dim + k];
                    if let Some(l) = period(k) {
                        if e > 0.5 * l {
                            e -= l;
                        } else if e < -0.5 * l {
                            e += l;
                        }
                    }
                    e * e
                })
                .sum();
            if d2 < r * r {
                bad += 1;
            }
        }
    }
    bad
}

#[cfg(test)]
mod tests;
