//! The spacing guarantee: after relaxing, pairs nearer than the radius are pushed apart until
//! none is, so the set is a Poisson-disk set again, by the same f64 test as every other set.

use crate::bounds::Bounds;
use crate::grid::Grid;
use poisson_geom::error::{Error, Result};

/// A radius field: the radius at a point, in the bounds' units (finite and > 0).
pub type Field<'a> = dyn Fn(&[f64]) -> f64 + Sync + 'a;

/// A pair is pushed while nearer than `r (1 + SLACK)`: a pair that passes keeps `r` with room
/// for the last bits of another program's distance arithmetic.
const SLACK: f64 = 1e-12;
/// How far past `r` a pushed pair lands.
const MARGIN: f64 = 1e-9;

/// Pushes apart every pair of `points` nearer than `r`, both points half the shortfall along
/// their line (walls hold them inside, wrapped axes wrap them), round after round until no
/// pair is nearer, at most `rounds` rounds. Returns the rounds it took (0: none was near).
///
/// # Errors
/// [`Error::Parameter`] (`keep_radius`) when pairs are still nearer than `r` after `rounds`:
/// the set cannot hold that radius.
pub(crate) fn keep_radius(
    points: &mut [f64],
    bounds: &Bounds,
    r: f64,
    rounds: usize,
) -> Result<usize> {
    keep_field(points, bounds, &|_| r, r, rounds)
}

/// [`keep_radius`] under a radius field: no pair nearer than the larger of the field's radii
/// at its two points (the rule of every set drawn under a field); `most` is the field's
/// largest radius at the start.
///
/// # Errors
/// As [`keep_radius`].
pub(crate) fn keep_field(
    points: &mut [f64],
    bounds: &Bounds,
    field: &Field<'_>,
    most: f64,
    rounds: usize,
) -> Result<usize> {
    let dim = bounds.dim();
    let n = points.len() / dim;
    let mut push = vec![0.0; points.len()];
    let mut round = 0;
    // Only a pair with a point pushed in the round before can have come nearer: each round
    // after the first reads those points' neighbourhoods alone (every point's, the first).
    let mut active: Option<Vec<bool>> = None;
    loop {
        let radii: Vec<f64> = points.chunks_exact(dim).map(field).collect();
        // The grid reaches the largest radius now: a pushed point may reach a larger one.
        let most = radii.iter().copied().fold(most, f64::max);
        push.iter_mut().for_each(|x| *x = 0.0);
        let mut found = 0usize;
        let pair = |i: usize, j: usize| radii[i].max(radii[j]);
        let mut moved = vec![false; n];
        each_pair_among(
            points,
            bounds,
            most * (1.0 + SLACK),
            active.as_deref(),
            |i, j, d, d2| {
                let r = pair(i, j);
                if d2 >= (r * (1.0 + SLACK)).powi(2) {
                    return;
                }
                found += 1;
                (moved[i], moved[j]) = (true, true);
                let len = d2.sqrt();
                let by = 0.5 * (r * (1.0 + MARGIN) - len);
                for (k, &dk) in d.iter().enumerate() {
                    // Coincident points part along the first axis.
                    let u = if len > 0.0 {
                        dk / len
                    } else {
                        f64::from(u8::from(k == 0))
                    };
                    push[i * dim + k] += by * u;
                    push[j * dim + k] -= by * u;
                }
            },
        );
        if found == 0 {
            return Ok(round);
        }
        if round == rounds {
            return Err(Error::parameter_error(
                "keep_radius",
                format!(
                    "{found} pairs are still nearer than their radius (at most {most}) after \
                     {rounds} rounds: {n} points cannot keep it in these bounds (a smaller \
                     one can)"
                ),
            ));
        }
        for (i, p) in points.chunks_exact_mut(dim).enumerate() {
            for k in 0..dim {
                p[k] = bounds.inside(k, p[k] + push[i * dim + k]);
            }
        }
        active = Some(moved);
        round += 1;
    }
}

/// The pairs of `points` nearer than `r`, by the exact test `d^2 < r^2` (the nearest image on
/// wrapped axes).
#[must_use]
pub fn pairs_nearer(points: &[f64], bounds: &Bounds, r: f64) -> u64 {
    let mut pairs = 0;
    each_pair_nearer(points, bounds, r, |_, _, _, _| pairs += 1);
    pairs
}

/// Calls `f(i, j, p_i - p_j, |p_i - p_j|^2)` for each pair `i < j` with `d^2 < r^2`.
fn each_pair_nearer(
    points: &[f64],
    bounds: &Bounds,
    r: f64,
    f: impl FnMut(usize, usize, &[f64], f64),
) {
    each_pair_among(points, bounds, r, None, f);
}

/// [`each_pair_nearer`] over the pairs with a point of `active` (every pair for `None`), each
/// once, in a fixed order: a pair of two active points when met from the lower index, one
/// of an active and an inactive point from the active one.
fn each_pair_among(
    points: &[f64],
    bounds: &Bounds,
    r: f64,
    active: Option<&[bool]>,
    mut f: impl FnMut(usize, usize, &[f64], f64),
) {
    let dim = bounds.dim();
    let grid = Grid::new(points, bounds, r);
    let mut d = vec![0.0; dim];
    let on = |i: usize| active.is_none_or(|a| a[i]);
    for (i, p) in points.chunks_exact(dim).enumerate().filter(|&(i, _)| on(i)) {
        grid.around(p, bounds, |j, q| {
            if j == i || (j < i && on(j)) {
                return;
            }
            for (k, dk) in d.iter_mut().enumerate() {
                *dk = bounds.delta(k, p[k], q[k]);
            }
            let d2: f64 = d.iter().map(|x| x * x).sum();
            if d2 < r * r {
                f(i, j, &d, d2);
            }
        });
    }
}
