//! Exactly `N_i` samples of each class: the radii searched, then each class's surplus
//! thinned.
//!
//! Each run scales class `i`'s radius by `s_i`; after a run that made `n_i` samples of it,
//! `s_i` becomes `s_i (n_i / (a N_i))^(1/d)` (a class's count goes as its radius to the
//! `-d`; `a` a little over 1, growing a run, and the exponent damped after two runs, as the
//! classes push on each other), the rule rebuilding the cross radii from the scaled radii (a given matrix is scaled
//! as one, by the class that falls shortest). Once every class has at least its count and at
//! most 4% over (after five runs: at least its count), each class's surplus is removed: the samples of the class whose hash of
//! their bits is largest, a uniform random thinning that keeps every distance (a set with
//! fewer samples cannot break a radius).

use super::matrix::RMatrix;
use super::options::{Scatter, Scattered, mix};
use super::scatter::scatter;
use super::spec::{Classes, Cross};
use poisson_geom::error::{Error, Result};

/// Runs at most.
const MAX_RUNS: usize = 16;

/// A class's count may be this much over before thinning.
const SLACK: f64 = 0.04;

/// After this many runs, any set with enough of every class is taken.
const ACCEPT_AFTER: usize = 5;

/// Scatters exactly `counts[i]` samples of each class over `bounds` (of `volume`, the
/// domain's, for the first guess), the other parts from `base` (its matrix is replaced).
/// Returns the set and the matrix it keeps.
///
/// # Errors
/// [`scatter`]'s, and [`Error::Parameter`] naming `class_count` when no radii give the counts
/// within 16 runs.
pub fn scatter_counts(
    bounds: &[(f64, f64)],
    base: &Scatter,
    classes: &Classes,
    counts: &[usize],
    volume: f64,
) -> Result<(Scattered, RMatrix)> {
    let dim = bounds.len();
    let n = classes.len();
    let d = dim as f64;
    if let Some(init) = &base.initial {
        for (c, &want) in counts.iter().enumerate() {
            let have = init.class.iter().filter(|&&k| k as usize == c).count();
            if have > want {
                return Err(Error::parameter_error(
                    "class_count",
                    format!("class {c} has {have} points placed already, over its count {want}"),
                ));
            }
        }
    }
    let one_matrix = matches!(classes.cross(), Cross::Matrix(_));
    // The first guess: each class as dense as a maximal set of its count alone
    // (N r^d / V near 0.65 in 2D), the whole matrix by its densest class.
    let guess =
        |i: usize| libm::pow(0.65 * volume / counts[i] as f64, 1.0 / d) / classes.radii()[i];
    let mut scale: Vec<f64> = if one_matrix {
        vec![(0..n).map(guess).fold(f64::INFINITY, f64::min); n]
    } else {
        (0..n).map(guess).collect()
    };
    let mut best: Option<(usize, Scattered, RMatrix)> = None;
    for run in 0..MAX_RUNS {
        let matrix = classes.matrix(dim, &scale)?;
        let opts = Scatter {
            matrix: matrix.clone(),
            ..base.clone()
        };
        let set = scatter(bounds, &opts).map_err(|e| match e.parameter() {
            Some("classes") => Error::parameter_error(
                "class_count",
                format!("asks for more samples than the domain can hold ({counts:?}): {e}"),
            ),
            _ => e,
        })?;
        let mut got = vec![0usize; n];
        for &c in &set.class {
            got[c as usize] += 1;
        }
        let enough = got.iter().zip(counts).all(|(&g, &c)| g >= c);
        let surplus: usize = got
            .iter()
            .zip(counts)
            .map(|(&g, &c)| g.saturating_sub(c))
            .sum();
        let close = got
            .iter()
            .zip(counts)
            .all(|(&g, &c)| g as f64 <= c as f64 * (1.0 + SLACK));
        if enough && best.as_ref().is_none_or(|b| surplus < b.0) {
            best = Some((surplus, set, matrix));
        }
        if enough && (close || one_matrix || run >= ACCEPT_AFTER) {
            break;
        }
        // The classes push on each other: later steps are damped, and aim a little higher
        // each run so that every class soon has enough.
        let aim = 1.01 + 0.01 * run as f64;
        let damp = if run < 2 { 1.0 } else { 0.6 };
        let ratio = |i: usize| libm::pow(got[i].max(1) as f64 / (aim * counts[i] as f64), damp / d);
        if one_matrix {
            let r = (0..n).map(ratio).fold(f64::INFINITY, f64::min);
            scale.iter_mut().for_each(|s| *s *= r);
        } else {
            for (i, s) in scale.iter_mut().enumerate() {
                *s *= ratio(i);
            }
        }
    }
    let Some((_, set, matrix)) = best else {
        return Err(Error::parameter_error(
            "class_count",
            format!("no radii gave {counts:?} samples in {MAX_RUNS} runs"),
        ));
    };
    let placed = base.initial.as_ref().map_or(0, |p| p.class.len());
    Ok((thin(set, counts, base.seed, placed), matrix))
}

/// Keeps `counts[i]` samples of each class `i` of `set`: its first `placed` (the points
/// placed before the run), then those whose hash is smallest.
fn thin(set: Scattered, counts: &[usize], seed: u64, placed: usize) -> Scattered {
    let dim = set.set.dim;
    let key = |k: usize| {
        set.set.coords[k * dim..(k + 1) * dim]
            .iter()
            .fold(mix(seed ^ 0x7468_696e), |h, x| mix(h ^ x.to_bits()))
    };
    let mut keep = vec![false; set.class.len()];
    for (c, &want) in counts.iter().enumerate() {
        let mut of: Vec<(bool, u64, usize)> = (0..set.class.len())
            .filter(|&k| set.class[k] as usize == c)
            .map(|k| (k >= placed, key(k), k))
            .collect();
        of.sort_unstable();
        for &(_, _, k) in of.iter().take(want) {
            keep[k] = true;
        }
    }
    let mut out = Scattered {
        set: poisson_geom::pointset::PointSet {
            dim,
            coords: Vec::with_capacity(counts.iter().sum::<usize>() * dim),
        },
        class: Vec::new(),
        scale: Vec::new(),
    };
    for k in (0..keep.len()).filter(|&k| keep[k]) {
        out.set
            .coords
            .extend_from_slice(&set.set.coords[k * dim..(k + 1) * dim]);
        out.class.push(set.class[k]);
        out.scale.push(set.scale[k]);
    }
    out
}
