//! Measures of a set made under a radius field: the conflicts of the "bigger disks" rule,
//! the probes where another sample would still fit, and how closely the density follows
//! the field.

use poisson_core::field::check_radii;
use poisson_core::{Error, Params, Result, Rng};

/// Measures of a set against its radius field ([`crate::stats()`] with [`Params::density`]).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldStats {
    /// The smallest and largest radius the field gave at the samples.
    pub radius_range: (f64, f64),
    /// Coarse cells per axis of the fidelity grid.
    pub cells: usize,
    /// The largest `|observed / expected - 1|` over the cells with at least 50 expected
    /// samples.
    pub max_relative_error: f64,
    /// The root mean square of `observed / expected - 1` over those cells.
    pub rms_relative_error: f64,
    /// How many cells had at least 50 expected samples.
    pub cells_used: usize,
}

impl FieldStats {
    /// The object under `density_fidelity` in `stats --json`.
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "r_min_at_samples": self.radius_range.0,
            "r_max_at_samples": self.radius_range.1,
            "cells_per_axis": self.cells,
            "cells_used": self.cells_used,
            "max_relative_error": self.max_relative_error,
            "rms_relative_error": self.rms_relative_error,
        })
    }
}

/// What the stats of a field set need, per point.
pub(crate) struct FieldMeasure {
    /// Pairs `p`, `q` with `|p - q| < max(r(p), r(q))`.
    pub pairs: u64,
    /// Probes inside the domain, and those where a sample would still fit.
    pub probes: usize,
    pub uncovered: usize,
    pub field: FieldStats,
}

/// Measures `coords` (`dim` per point) against the density of `params` with `probes` random
/// probes, in the dimension of `params` (its sampler's [`FieldGrid`](poisson_core::FieldGrid), the one runtime-dimension
/// entry: no visitor here).
pub(crate) fn measure(coords: &[f64], params: &Params, probes: usize) -> Result<FieldMeasure> {
    let Some(density) = params.density() else {
        return Err(Error::parameter_error("density", "is required here"));
    };
    density.map.validate()?;
    let (r_min, r_max) = (density.map.r_min, density.map.r_max);
    check_radii(r_min, r_max)?;
    let dim = params.dim();
    let b = params.bounds();
    let radius = |p: &[f64]| -> Result<f64> {
        let r = params.radius_at(p).ok_or(Error::DimensionMismatch {
            what: "a density image",
            expected: 2,
            got: dim,
        })?;
        Ok(r)
    };
    let points: Vec<&[f64]> = coords.chunks_exact(dim).collect();
    // The level grids cover the points too, wherever they lie.
    let mut grid_box = b.clone();
    for p in &points {
        for i in (0..dim).filter(|i| !params.periodic_axes().contains(i)) {
            grid_box[i].0 = grid_box[i].0.min(p[i]);
            grid_box[i].1 = grid_box[i].1.max(p[i] + r_min);
        }
    }
    let mut levels = params
        .build()?
        .field_grid(&grid_box, (r_min, r_max), 64e6)?;
    let (mut pairs, mut lo, mut hi) = (0u64, f64::INFINITY, 0.0f64);
    for p in &points {
        let r = radius(p)?;
        lo = lo.min(r);
        hi = hi.max(r);
        pairs += levels.count_conflicts(p, r);
        levels.insert(p, r);
    }
    // Probes: uncovered where no sample conflicts with a sample placed there.
    let mut rng = Rng::new(0x5eed);
    let (mut inside, mut uncovered) = (0usize, 0usize);
    let mut p = vec![0.0; dim];
    for _ in 0..probes {
        for (x, (lo, hi)) in p.iter_mut().zip(&b) {
            *x = rng.range(*lo, *hi);
        }
        if !params.contains(&p) {
            continue;
        }
        inside += 1;
        let r = radius(&p)?;
        uncovered += usize::from(!levels.conflicts(&p, r));
    }
    let field = fidelity(&points, params, &b, &radius)?;
    Ok(FieldMeasure {
        pairs,
        probes: inside,
        uncovered,
        field: FieldStats {
            radius_range: if points.is_empty() {
                (0.0, 0.0)
            } else {
                (lo, hi)
            },
            ..field
        },
    })
}

/// Observed against expected counts over a coarse grid of the bounds: the expected count of
/// a cell is the set's size times its share of the integral of `r(x)^-N` over the domain
/// (the local density of a uniform set at radius r goes as r^-N), integrated at 8 points an
/// axis per cell.
fn fidelity(
    points: &[&[f64]],
    params: &Params,
    bounds: &[(f64, f64)],
    radius: &dyn Fn(&[f64]) -> Result<f64>,
) -> Result<FieldStats> {
    const SUB: usize = 8;
    const MIN_EXPECTED: f64 = 50.0;
    let dim = bounds.len();
    let n = points.len();
    // About 200 expected samples a cell, at most 16 cells an axis (and 4096 cells).
    let root = |x: f64| libm::pow(x, 1.0 / dim as f64);
    let cells = (root(n as f64 / 200.0) as usize)
        .min(16)
        .min(root(4096.0) as usize)
        .max(1);
    let total_cells = cells.pow(dim as u32);
    let extent: Vec<f64> = bounds.iter().map(|(lo, hi)| hi - lo).collect();
    let cell_of = |p: &[f64]| -> Option<usize> {
        let mut idx = 0;
        for i in 0..dim {
            let t = (p[i] - bounds[i].0) / extent[i] * cells as f64;
            if !(t >= 0.0) {
                return None;
            }
            idx = idx * cells + (t as usize).min(cells - 1);
        }
        Some(idx)
    };
    let mut observed = vec![0.0f64; total_cells];
    for p in points {
        if let Some(c) = cell_of(p) {
            observed[c] += 1.0;
        }
    }
    let mut weight = vec![0.0f64; total_cells];
    let subs = SUB.pow(dim as u32);
    let mut q = vec![0.0; dim];
    let mut at = vec![0usize; dim];
    for (c, w) in weight.iter_mut().enumerate() {
        let mut rest = c;
        for i in (0..dim).rev() {
            at[i] = rest % cells;
            rest /= cells;
        }
        for s in 0..subs {
            let mut t = s;
            for i in (0..dim).rev() {
                let sub = t % SUB;
                t /= SUB;
                q[i] = bounds[i].0
                    + extent[i] * (at[i] as f64 + (sub as f64 + 0.5) / SUB as f64) / cells as f64;
            }
            if params.contains(&q) {
                let r = radius(&q)?;
                *w += libm::pow(r, -(dim as f64));
            }
        }
    }
    let sum_w: f64 = weight.iter().sum();
    let (mut max_err, mut sq, mut used) = (0.0f64, 0.0f64, 0usize);
    if sum_w > 0.0 {
        for (o, w) in observed.iter().zip(&weight) {
            let e = n as f64 * w / sum_w;
            if e >= MIN_EXPECTED {
                let rel = o / e - 1.0;
                max_err = max_err.max(rel.abs());
                sq += rel * rel;
                used += 1;
            }
        }
    }
    Ok(FieldStats {
        radius_range: (0.0, 0.0),
        cells,
        max_relative_error: max_err,
        rms_relative_error: if used > 0 {
            (sq / used as f64).sqrt()
        } else {
            0.0
        },
        cells_used: used,
    })
}
