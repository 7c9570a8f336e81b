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
    DEFAULT_PER_CELL, DEFAULT_ROUNDS, Inside, MAX_CLASSES, ScaleField, Scatter, Scattered,
};
pub use scatter::scatter;
pub use spec::{Classes, Cross};

/// The pairs of `set` nearer than their radius (`r_ij` times the larger scale), by a sweep
/// over the first axis: an independent check of a multi-class set.
#[must_use]
pub fn violations(s: &Scattered, m: &RMatrix) -> usize {
    let dim = s.set.dim;
    let n = s.class.len();
    let coords = &s.set.coords;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| coords[a * dim].total_cmp(&coords[b * dim]));
    let far = (0..m.classes()).map(|c| m.reach(c)).fold(0.0, f64::max);
    let mut bad = 0;
    for (w, &a) in order.iter().enumerate() {
        for &b in &order[w + 1..] {
            if coords[b * dim] - coords[a * dim] >= far {
                break;
            }
            let r = m.get(s.class[a] as usize, s.class[b] as usize) * s.scale[a].max(s.scale[b]);
            let d2: f64 = (0..dim)
                .map(|k| {
                    let e = coords[a * dim + k] - coords[b * dim + k];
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
