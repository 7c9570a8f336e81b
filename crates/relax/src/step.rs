//! One iteration of Gaussian blue noise: `step`, as the compute shader's entry point will be
//! named (issue 46), is its CPU twin.
//!
//! The energy is Ahmed, Ren and Wonka's ("Gaussian Blue Noise", ACM TOG 41(6), 2022):
//! `E = sum over pairs of exp(-|p - q|^2 / (2 sigma^2))`, descended by its gradient, each
//! point moving by `tau * sum_q (p - q) exp(-|p - q|^2 / (2 sigma^2))` (the gradient times
//! `sigma^2`, so `tau` has no unit). The kernel is cut at [`REACH`] sigma, where it is below
//! 4e-5 of its peak, so a point reads only the points of the cells around its own: an
//! iteration costs O(N), not the paper's O(N^2). A wall is a mirror: a point near it is
//! pushed by the reflections of its neighbours (and of itself) across it, as if the set went
//! on beyond, so the set neither piles up against a wall nor leaves a gap along it.
//!
//! Each point's next position reads only the current ones (a Jacobi step), so the points can
//! be split across any number of threads and the bytes do not change.

use crate::bounds::{Bounds, MAX_DIM};
use crate::grid::Grid;

/// How far the kernel reaches, in sigmas: `exp(-REACH^2 / 2)` = 4e-5. At N = 4,096 in 2D,
/// 100 iterations reach a low band of 1.269e-5 cut at 4, 1.158e-5 at 4.5 and 1.154e-5 at 5,
/// the all-pairs reference's (the quality test); an iteration costs 1.25x and 1.46x the
/// 4-sigma one (the speed example at 2.5e5 points).
pub const REACH: f64 = 4.5;

/// The kernel of one run: its width, its reach (cut to half a periodic axis, where the
/// nearest image stops being the only one) and the step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kernel {
    /// `1 / (2 sigma^2)`.
    inv_two_s2: f64,
    /// The cut-off distance.
    pub(crate) reach: f64,
    /// The step, in units of the gradient times sigma^2.
    tau: f64,
    /// How far apart coincident points are taken to be: a thousandth of sigma.
    tiny: f64,
}

impl Kernel {
    /// The kernel of width `sigma`, the step `tau` given as in 2D: the kernel's mass over a
    /// set of mean spacing sigma is `(2 pi)^(d/2)`, so the step is scaled by `(2 pi)^(1 - d/2)`
    /// to descend alike in every dimension (unscaled, 0.3 diverges in 3D).
    pub(crate) fn new(sigma: f64, tau: f64, bounds: &Bounds) -> Self {
        let d = bounds.dim() as f64;
        let tau = tau * std::f64::consts::TAU.powf(1.0 - 0.5 * d);
        let half = (0..bounds.dim())
            .filter(|&k| bounds.periodic(k))
            .map(|k| 0.5 * bounds.extent(k))
            .fold(f64::INFINITY, f64::min);
        Self {
            inv_two_s2: 0.5 / (sigma * sigma),
            reach: (REACH * sigma).min(half),
            tau,
            tiny: 1e-3 * sigma,
        }
    }
}

/// A wall a point is near: the axis and the wall's coordinate.
#[derive(Clone, Copy)]
struct Wall {
    axis: usize,
    at: f64,
}

/// The next positions of `points` (flat, `bounds.dim()` a point) into `out`, and each point's
/// share of the energy into `energy` (half its pairs' kernel values), on `threads` threads.
pub(crate) fn step(
    points: &[f64],
    bounds: &Bounds,
    kernel: &Kernel,
    threads: usize,
    out: &mut [f64],
    energy: &mut [f64],
) {
    let dim = bounds.dim();
    let n = points.len() / dim;
    let grid = Grid::new(points, bounds, kernel.reach);
    let per = n.div_ceil(threads.max(1)).max(1);
    std::thread::scope(|scope| {
        for (t, (o, e)) in out
            .chunks_mut(per * dim)
            .zip(energy.chunks_mut(per))
            .enumerate()
        {
            let grid = &grid;
            scope.spawn(move || {
                for (m, (next, share)) in o.chunks_exact_mut(dim).zip(e.iter_mut()).enumerate() {
                    *share = move_one(points, bounds, kernel, grid, t * per + m, next);
                }
            });
        }
    });
}

/// Point `i`'s next position into `next`; returns its share of the energy.
fn move_one(
    points: &[f64],
    bounds: &Bounds,
    kernel: &Kernel,
    grid: &Grid,
    i: usize,
    next: &mut [f64],
) -> f64 {
    let dim = bounds.dim();
    let p = &points[i * dim..(i + 1) * dim];
    let reach2 = kernel.reach * kernel.reach;
    // The walls within reach (no allocation: this runs once a point an iteration).
    let mut wall_list = [Wall { axis: 0, at: 0.0 }; 2 * MAX_DIM];
    let mut nw = 0;
    for k in (0..dim).filter(|&k| !bounds.periodic(k)) {
        for (near, at) in [
            (p[k] - bounds.lo(k) < kernel.reach, bounds.lo(k)),
            (bounds.hi(k) - p[k] < kernel.reach, bounds.hi(k)),
        ] {
            if near {
                wall_list[nw] = Wall { axis: k, at };
                nw += 1;
            }
        }
    }
    let walls = &wall_list[..nw];
    let mut force = [0.0; MAX_DIM];
    let mut d_all = [0.0; MAX_DIM];
    let d = &mut d_all[..dim];
    let mut e = 0.0;
    let mut add = |d: &mut [f64], j: usize| {
        let mut d2: f64 = d.iter().map(|x| x * x).sum();
        if d2 == 0.0 {
            // Coincident points: the gradient is 0 there, so they part along a direction
            // drawn from the pair (opposite for the two), a thousandth of sigma apart.
            apart(i, j, kernel.tiny, d);
            d2 = kernel.tiny * kernel.tiny;
        }
        if d2 < reach2 {
            let w = (-d2 * kernel.inv_two_s2).exp();
            for (f, dk) in force.iter_mut().zip(d.iter()) {
                *f += dk * w;
            }
            e += 0.5 * w;
        }
    };
    grid.around(p, bounds, |j, q| {
        if walls.is_empty() {
            // Away from every wall: the neighbour itself, once.
            if j != i {
                for (k, dk) in d.iter_mut().enumerate() {
                    *dk = bounds.delta(k, p[k], q[k]);
                }
                add(d, j);
            }
            return;
        }
        // The neighbour itself (not the point), then its reflections across each set of
        // walls near the point (one wall an axis at a time).
        for mask in 0u32..(1 << walls.len()) {
            if mask == 0 && j == i {
                continue;
            }
            let mut used = 0u64;
            let mut twice = false;
            for (k, dk) in d.iter_mut().enumerate() {
                *dk = bounds.delta(k, p[k], q[k]);
            }
            for (w, wall) in walls.iter().enumerate() {
                if mask & (1 << w) != 0 {
                    twice |= used & (1 << wall.axis) != 0;
                    used |= 1 << wall.axis;
                    d[wall.axis] = p[wall.axis] - (2.0 * wall.at - q[wall.axis]);
                }
            }
            if !twice {
                add(d, j);
            }
        }
    });
    for k in 0..dim {
        next[k] = bounds.inside(k, p[k] + kernel.tau * force[k]);
    }
    e
}

/// The direction coincident points `i` and `j` part along, `len` long: drawn from the pair
/// (splitmix64 of the lower and higher index), opposite for the two.
fn apart(i: usize, j: usize, len: f64, d: &mut [f64]) {
    let (a, b) = (i.min(j) as u64, i.max(j) as u64);
    let mut x = a.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ b;
    let mut norm = 0.0;
    for dk in d.iter_mut() {
        x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = x;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        *dk = (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        norm += *dk * *dk;
    }
    let s = if i < j { len } else { -len } / norm.sqrt().max(1e-300);
    for dk in d.iter_mut() {
        *dk *= s;
    }
}
