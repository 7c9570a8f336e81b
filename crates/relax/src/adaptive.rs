//! Adaptive Gaussian blue noise: the kernel follows a radius field, so a set drawn under a
//! density relaxes without losing it (after the adaptive variant of Ahmed, Ren and Wonka 2022: each point's
//! kernel is as wide as the local spacing).
//!
//! Point `i` has its own width `sigma_i = s c r(p_i)`: `s` the option's width in spacings,
//! `r` the field, and `c = (V / sum_j r(p_j)^d)^(1/d)` from the start, so the widths are the
//! local mean spacings of a set whose points each hold a volume proportional to `r^d`. A pair
//! has the mean width `sigma_ij^2 = (sigma_i^2 + sigma_j^2) / 2` and weighs `g = exp(-|p -
//! q|^2 / (2 sigma_ij^2))` (the uniform kernel when the widths agree), and point `i` moves by
//! `tau sigma_i sum_j (sigma_j / sigma_ij)^(d/2) (p_i - p_j) g / sigma_ij`: each push measured
//! in its pair's width and weighed by the square root of the volume its neighbour holds
//! against the kernel's. That is the weight a set whose density follows the field rests
//! under, found by measure (the counts in ten strips of a gradient's set, 2,054 points in the
//! unit square, radii 0.01 to 0.03, against their share of the integral of 1/r^2, after 100
//! iterations): with no weight (the kernel's own gradient) points flowed from dense to sparse
//! ground (0.88 of the share at the dense end, 1.25 at the sparse), with the whole volume
//! (`^d`) the other way (1.13 and 0.83); with `^(d/2)` every strip held 0.99 to 1.01 (and
//! 0.98 to 1.02 after 300). With equal widths this
//! is the uniform step. A pair is cut past `REACH` of its mean width. Walls are mirrors as in the lattice's step: a point near a wall meets its
//! neighbours' reflections, and its own. Each point's move reads the positions before the
//! step only and its sum runs in the grid's fixed order, so any thread count gives the same
//! bytes; this path is f64 on the CPU (no GPU twin).

use crate::bounds::{Bounds, MAX_DIM};
use crate::gbn;
use crate::gbn::REACH;
use crate::grid::Grid;
use crate::keep::{self, Field};
use crate::options::{KEEP_ROUNDS, Method, Relax, Relaxed, check, resolve};
use poisson_geom::error::{Error, Result};

/// Relaxes `points` under the radius field `field` on the CPU: adaptive Gaussian blue noise,
/// each point's kernel as wide as the local spacing the field sets, so the set keeps its
/// density (see [`Field`]'s module notes in the source); `field` is read at the moving points each
/// iteration. `with_keep_field` keeps the field's spacing afterwards.
///
/// # Errors
/// As [`crate::relax`]; `method` other than gbn; `keep_radius` (under a field the kept spacing is
/// the field's: `with_keep_field`); `radius_field` where the field is not finite and > 0 at
/// a point.
pub fn relax_field(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    field: &Field<'_>,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Relaxed> {
    check(points, bounds, options)?;
    if options.method != Method::Gbn {
        return Err(Error::parameter_error(
            "method",
            format!(
                "{} does not follow a radius field (gbn does)",
                options.method.name()
            ),
        ));
    }
    if options.keep_radius.is_some() {
        return Err(Error::parameter_error(
            "keep_radius",
            "is one radius; under a radius field the spacing kept is the field's (keep_field)",
        ));
    }
    let dim = bounds.dim();
    let check_field = |pts: &[f64]| -> Result<f64> {
        let mut most = 0.0f64;
        for (i, p) in pts.chunks_exact(dim).enumerate() {
            let r = field(p);
            if !(r.is_finite() && r > 0.0) {
                return Err(Error::parameter_error(
                    "radius_field",
                    format!("must be finite and > 0 at every point, got {r} at point {i} {p:?}"),
                ));
            }
            most = most.max(r);
        }
        Ok(most)
    };
    check_field(points)?;
    let scale = options.sigma * fill_constant(points, bounds, field);
    let tau = options.step * std::f64::consts::TAU.powf(1.0 - 0.5 * dim as f64);
    let half = (0..dim)
        .filter(|&k| bounds.periodic(k))
        .map(|k| 0.5 * bounds.extent(k))
        .fold(f64::INFINITY, f64::min);
    let threads = resolve(options.threads);
    let mut energy = Vec::with_capacity(options.iterations + 1);
    let mut next = vec![0.0; points.len()];
    let one = |pts: &[f64], next: &mut [f64]| {
        let sigma = widths(pts, bounds, field, scale);
        let widest = sigma.iter().copied().fold(0.0, f64::max);
        let step = Step {
            bounds,
            sigma: &sigma,
            reach: (gbn::REACH * widest).min(half),
            tau,
        };
        adaptive_step(&step, pts, threads, next)
    };
    for it in 0..options.iterations {
        let e = one(points, &mut next);
        energy.push(e);
        points.copy_from_slice(&next);
        progress(it + 1, e);
    }
    energy.push(one(points, &mut next));
    let most = check_field(points)?;
    let keep_rounds = if options.keep_field {
        keep::keep_field(points, bounds, field, most, KEEP_ROUNDS)?
    } else {
        0
    };
    Ok(Relaxed {
        energy,
        sigma: scale,
        keep_rounds,
    })
}

/// How far a coincident pair (or a point on its own wall) is set apart to start parting, in
/// its width.
const NUDGE: f64 = 1e-3;

/// One step's constants.
pub(crate) struct Step<'a> {
    pub(crate) bounds: &'a Bounds,
    /// Each point's width.
    pub(crate) sigma: &'a [f64],
    /// The grid's reach: `REACH` times the widest width, cut to half the shortest period.
    pub(crate) reach: f64,
    /// The step (the gradient times sigma_i^2 times this).
    pub(crate) tau: f64,
}

/// The widths of `points` under `field`: `scale` times the field at each.
pub(crate) fn widths(points: &[f64], bounds: &Bounds, field: &Field<'_>, scale: f64) -> Vec<f64> {
    let dim = bounds.dim();
    points.chunks_exact(dim).map(|p| scale * field(p)).collect()
}

/// The constant `c` of the module's notes for `points` under `field`.
pub(crate) fn fill_constant(points: &[f64], bounds: &Bounds, field: &Field<'_>) -> f64 {
    let dim = bounds.dim();
    let held: f64 = points
        .chunks_exact(dim)
        .map(|p| field(p).powi(dim as i32))
        .sum();
    (bounds.volume() / held.max(f64::MIN_POSITIVE)).powf(1.0 / dim as f64)
}

/// One step: each point of `points` moved into `next`, on `threads` threads; returns the
/// energy (the sum over pairs of their weights, images counted as pairs).
pub(crate) fn adaptive_step(
    step: &Step<'_>,
    points: &[f64],
    threads: usize,
    next: &mut [f64],
) -> f64 {
    let dim = step.bounds.dim();
    let n = points.len() / dim;
    let grid = Grid::new(points, step.bounds, step.reach);
    let per = n.div_ceil(threads.max(1)).max(1);
    let mut shares = vec![0.0; n];
    std::thread::scope(|s| {
        let grid = &grid;
        for (t, (out, share)) in next
            .chunks_mut(per * dim)
            .zip(shares.chunks_mut(per))
            .enumerate()
        {
            s.spawn(move || {
                for (m, (o, e)) in out.chunks_exact_mut(dim).zip(share.iter_mut()).enumerate() {
                    *e = move_one(step, grid, points, t * per + m, o);
                }
            });
        }
    });
    // Summed in point order: the same total on any thread count.
    0.5 * shares.iter().sum::<f64>()
}

/// Point `i`'s next position into `out`; returns its half of its pairs' weights.
fn move_one(step: &Step<'_>, grid: &Grid, points: &[f64], i: usize, out: &mut [f64]) -> f64 {
    let b = step.bounds;
    let dim = b.dim();
    let p = &points[i * dim..(i + 1) * dim];
    let si2 = step.sigma[i] * step.sigma[i];
    // The walls within reach: (axis, upper).
    let mut walls = [(0usize, false); 2 * MAX_DIM];
    let mut nw = 0;
    for k in (0..dim).filter(|&k| !b.periodic(k)) {
        if p[k] - b.lo(k) < step.reach {
            walls[nw] = (k, false);
            nw += 1;
        }
        if b.hi(k) - p[k] < step.reach {
            walls[nw] = (k, true);
            nw += 1;
        }
    }
    let walls = &walls[..nw];
    let mut force = [0.0f64; MAX_DIM];
    let mut energy = 0.0;
    let mut d = [0.0f64; MAX_DIM];
    let mut add = |j: usize, q: &[f64]| {
        let sj = step.sigma[j];
        let s2 = si2 + sj * sj;
        let cut = 0.5 * REACH * REACH * s2;
        'masks: for mask in 0u32..(1 << walls.len()) {
            if mask == 0 && j == i {
                continue;
            }
            let mut used = 0u32;
            for (k, dk) in d.iter_mut().enumerate().take(dim) {
                *dk = b.delta(k, p[k], q[k]);
            }
            for (w, &(k, upper)) in walls.iter().enumerate() {
                if mask & (1 << w) != 0 {
                    if used & (1 << k) != 0 {
                        continue 'masks;
                    }
                    used |= 1 << k;
                    // p minus q's mirror image across the wall.
                    d[k] = if upper {
                        p[k] + q[k] - 2.0 * b.hi(k)
                    } else {
                        p[k] + q[k] - 2.0 * b.lo(k)
                    };
                }
            }
            let mut d2: f64 = d[..dim].iter().map(|x| x * x).sum();
            if d2 == 0.0 {
                d2 = nudge(&mut d[..dim], walls, mask, i, j, step.sigma[i]);
            }
            if d2 >= cut {
                continue;
            }
            let g = (-d2 / s2).exp();
            energy += g;
            let s = (0.5 * s2).sqrt();
            let w = g / s * (sj / s).powf(0.5 * dim as f64);
            for k in 0..dim {
                force[k] += w * d[k];
            }
        }
    };
    grid.around(p, b, |j, q| add(j, q));
    // The move, held within the point's width (a step past it would jump over neighbours).
    let mut mv = [0.0f64; MAX_DIM];
    for k in 0..dim {
        mv[k] = step.tau * step.sigma[i] * force[k];
    }
    let len = mv[..dim].iter().map(|x| x * x).sum::<f64>().sqrt();
    let most = step.sigma[i];
    let shrink = if len > most { most / len } else { 1.0 };
    for k in 0..dim {
        out[k] = b.inside(k, p[k] + shrink * mv[k]);
    }
    energy
}

/// Offsets for a pair at distance 0: a real neighbour parts along a direction hashed from
/// the pair (opposite for the two); a point meeting its own image steps off the walls.
/// Returns the squared length.
fn nudge(d: &mut [f64], walls: &[(usize, bool)], mask: u32, i: usize, j: usize, sigma: f64) -> f64 {
    let h = mix((i.min(j) as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ mix(i.max(j) as u64));
    for (k, x) in d.iter_mut().enumerate() {
        *x = if mask == 0 {
            let s = if (h >> (k % 64)) & 1 == 1 { 1.0 } else { -1.0 };
            if i < j { s } else { -s }
        } else {
            walls
                .iter()
                .enumerate()
                .filter(|(w, wall)| mask & (1 << w) != 0 && wall.0 == k)
                .map(|(_, wall)| if wall.1 { -1.0 } else { 1.0 })
                .sum()
        } * NUDGE
            * sigma;
    }
    d.iter().map(|x| x * x).sum()
}

/// SplitMix64's finaliser (Steele, Lea and Flood 2014).
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}
