//! A local edit made locally: after a change confined to a box (a density painted, a class's
//! field changed there), only a window around it is run again and spliced into the set.
//!
//! The window is the edit's box grown by `margin` on every side; its run draws the same
//! hashes as a run over the whole box ([`Scatter::window`]), so away from the window's edge
//! it decides as the whole run would. The set keeps its old samples outside the edit's box
//! grown by `margin / 2`, takes the window's inside it, and drops the few new samples that
//! come nearer than their radius to a kept old one across that seam: the result is exact.

use super::matrix::RMatrix;
use super::options::{Scatter, Scattered};
use super::scatter::scatter;
use poisson_geom::error::Result;
use poisson_geom::pointset::PointSet;

/// `old` (a set of `opts` over `bounds`) with the box `edit` run again: see the module.
/// `margin` should be several of the largest radii (8 `r_max` keeps nearly every decision
/// of a whole run).
///
/// # Errors
/// [`scatter`]'s.
pub fn respliced(
    old: &Scattered,
    bounds: &[(f64, f64)],
    opts: &Scatter,
    edit: &[(f64, f64)],
    margin: f64,
) -> Result<Scattered> {
    let dim = bounds.len();
    let grow =
        |by: f64| -> Vec<(f64, f64)> { edit.iter().map(|&(a, b)| (a - by, b + by)).collect() };
    let inner = grow(margin / 2.0);
    let window = Scatter {
        window: Some(grow(margin)),
        ..opts.clone()
    };
    let fresh = scatter(bounds, &window)?;
    let within = |p: &[f64]| p.iter().zip(&inner).all(|(x, &(a, b))| *x >= a && *x < b);
    let mut out = Scattered {
        set: PointSet {
            dim,
            coords: Vec::with_capacity(old.set.coords.len()),
        },
        class: Vec::with_capacity(old.class.len()),
        scale: Vec::with_capacity(old.scale.len()),
    };
    let m = &opts.matrix;
    let far = (0..m.classes()).map(|c| m.reach(c)).fold(0.0, f64::max);
    let seam = grow(margin / 2.0 + far);
    let near = |p: &[f64]| p.iter().zip(&seam).all(|(x, &(a, b))| *x >= a && *x < b);
    // The old samples kept within the largest radius of the inner box: all a new one can
    // clash with.
    let mut border = Vec::new();
    for (k, p) in old.set.coords.chunks_exact(dim).enumerate() {
        if !within(p) {
            if near(p) {
                border.push(out.class.len());
            }
            push(&mut out, p, old.class[k], old.scale[k]);
        }
    }
    for (k, p) in fresh.set.coords.chunks_exact(dim).enumerate() {
        if !within(p) {
            continue;
        }
        let (c, s) = (fresh.class[k], fresh.scale[k]);
        // Near the seam only: the old samples within the largest radius of the inner box.
        let near_seam = p
            .iter()
            .zip(&inner)
            .any(|(x, &(a, b))| *x - a < far || b - *x <= far);
        if near_seam && clashes(&out, &border, m, p, c, s) {
            continue;
        }
        push(&mut out, p, c, s);
    }
    Ok(out)
}

fn push(out: &mut Scattered, p: &[f64], class: u32, scale: f64) {
    out.set.coords.extend_from_slice(p);
    out.class.push(class);
    out.scale.push(scale);
}

/// Whether one of the samples `border` of `out` is nearer to `p` than their radius.
fn clashes(out: &Scattered, border: &[usize], m: &RMatrix, p: &[f64], c: u32, s: f64) -> bool {
    let dim = p.len();
    border.iter().any(|&q| {
        let r = m.get(c as usize, out.class[q] as usize) * s.max(out.scale[q]);
        let d2: f64 = (0..dim)
            .map(|k| {
                let e = p[k] - out.set.coords[q * dim + k];
                e * e
            })
            .sum();
        d2 < r * r
    })
}
