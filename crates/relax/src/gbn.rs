//! One iteration of Gaussian blue noise on the lattice: [`gbn_step`], the CPU twin of
//! `shaders/gbn.wgsl`'s entry point of the same name, equal to it word for word.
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
//! Each point's next position reads only the current ones (a Jacobi step) and every sum is an
//! integer sum ([`Plan`]), so neither the thread count nor the order the GPU meets pairs in
//! changes a bit.

use crate::bounds::{Bounds, MAX_DIM};
use crate::options::{Method, Relax, check};
use crate::plan::{DIFF_BITS, ENERGY_SHIFT, Plan};
use poisson_geom::error::{Error, Result};

/// How far the kernel reaches, in sigmas: `exp(-REACH^2 / 2)` = 4e-5. At N = 4,096 in 2D,
/// 100 iterations reach a low band of 1.269e-5 cut at 4, 1.158e-5 at 4.5 (in f64; 1.172e-5 on the lattice) and 1.154e-5 at 5,
/// the all-pairs reference's (the quality test); an iteration costs 1.25x and 1.46x the
/// 4-sigma one (the speed example at 2.5e5 points).
pub const REACH: f64 = 4.5;

/// The lattice's points sorted by cell (a counting sort): `order[start[c]..start[c + 1]]` are
/// cell `c`'s, and `coords` their positions in that order.
struct Cells {
    start: Vec<u32>,
    order: Vec<u32>,
    coords: Vec<i32>,
}

impl Cells {
    fn new(plan: &Plan, pos: &[i32]) -> Self {
        let dim = plan.dim();
        let of: Vec<u32> = pos.chunks_exact(dim).map(|p| cell_of(plan, p)).collect();
        let mut start = vec![0u32; plan.cell_count() + 1];
        for &c in &of {
            start[c as usize + 1] += 1;
        }
        for c in 0..plan.cell_count() {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut order = vec![0u32; of.len()];
        for (i, &c) in of.iter().enumerate() {
            order[fill[c as usize] as usize] = i as u32;
            fill[c as usize] += 1;
        }
        let coords = order
            .iter()
            .flat_map(|&i| &pos[i as usize * dim..(i as usize + 1) * dim])
            .copied()
            .collect();
        Self {
            start,
            order,
            coords,
        }
    }
}

/// The cell of lattice point `p`, the last axis fastest.
fn cell_of(plan: &Plan, p: &[i32]) -> u32 {
    (0..p.len()).fold(0, |c, k| c * plan.cells(k) + plan.cell(k, p[k]))
}

/// `x / 2^s` rounded to nearest (halves away from 0), so `-x` gives the negation;
/// `|x| <= 2^30` (a plain or periodic offset is; [`reflect`] holds an image's there).
#[inline]
fn shr0(x: i32, s: u32) -> i32 {
    let half = (1 << s) >> 1;
    let r = (x.abs() + half) >> s;
    let m = x >> 31;
    (r ^ m) - m
}

/// The direction coincident points `i` and `j` part along: one bit an axis of a hash of the
/// pair (the lower index first), opposite for the two.
#[inline]
fn apart(i: u32, j: u32, k: usize) -> i32 {
    let h = mix(i.min(j).wrapping_mul(0x9e37_79b9) ^ mix(i.max(j)));
    let s = if (h >> (k % 32)) & 1 == 1 { 1 } else { -1 };
    if i < j { s } else { -s }
}

/// A 32-bit integer hash (Chris Wellons' `lowbias32`).
#[inline]
fn mix(mut z: u32) -> u32 {
    z ^= z >> 16;
    z = z.wrapping_mul(0x7feb_352d);
    z ^= z >> 15;
    z = z.wrapping_mul(0x846c_a68b);
    z ^ (z >> 16)
}

/// One step of every point: the next positions of `pos` (lattice, `plan.dim()` a point) into
/// `out`, on `threads` threads; returns the energy's shares summed (see [`Plan::energy`]).
/// On entry `out` holds the positions before `pos` (a copy of `pos` on the first step): the
/// step carries [`MOMENTUM`] of each point's last move (heavy-ball momentum, Polyak 1964), as
/// the shader reads its output buffer before writing it.
pub fn gbn_step(plan: &Plan, pos: &[i32], out: &mut [i32], threads: usize) -> u64 {
    let dim = plan.dim();
    let n = pos.len() / dim;
    let cells = Cells::new(plan, pos);
    let mut sorted = vec![0i32; pos.len()];
    let before = out.to_vec();
    let before = &before[..];
    let per = n.div_ceil(threads.max(1)).max(1);
    let mut shares = 0u64;
    std::thread::scope(|scope| {
        let cells = &cells;
        let handles: Vec<_> = sorted
            .chunks_mut(per * dim)
            .enumerate()
            .map(|(t, chunk)| {
                scope.spawn(move || {
                    let mut sum = 0u64;
                    for (m, next) in chunk.chunks_exact_mut(dim).enumerate() {
                        let s = t * per + m;
                        let i = cells.order[s];
                        let p = &cells.coords[s * dim..(s + 1) * dim];
                        sum += u64::from(match dim {
                            1 => move_one::<1>(plan, cells, (i, p, before), next),
                            2 => move_one::<2>(plan, cells, (i, p, before), next),
                            3 => move_one::<3>(plan, cells, (i, p, before), next),
                            4 => move_one::<4>(plan, cells, (i, p, before), next),
                            5 => move_one::<5>(plan, cells, (i, p, before), next),
                            6 => move_one::<6>(plan, cells, (i, p, before), next),
                            _ => move_one::<0>(plan, cells, (i, p, before), next),
                        });
                    }
                    sum
                })
            })
            .collect();
        for h in handles {
            shares += h.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
        }
    });
    for (s, &i) in cells.order.iter().enumerate() {
        let i = i as usize;
        out[i * dim..(i + 1) * dim].copy_from_slice(&sorted[s * dim..(s + 1) * dim]);
    }
    shares
}

/// The share of a point's last move its next one carries: 3/4, as `v/2 + v/4` each rounded
/// (the shader's arithmetic; no 64-bit product). Measured at N = 4,096 on the 2D torus from a
/// Bridson set (step 0.3, which is near the plain step's limit: 0.45 diverges), the low band
/// after 20 / 30 / 40 iterations: 2.5e-4 / 1.6e-4 / 1.1e-4 plain, 6.9e-5 / 9.1e-6 / 2.2e-6 with
/// 0.7, 5.0e-4 / 6.0e-5 / 7.1e-6 with 0.8; 0.9 rings (6.5e-4 after 40).
pub const MOMENTUM: f64 = 0.75;

/// The move on axis `k` of a point at `now`, which was at `before` a step ago: the step's
/// own move `by` plus [`MOMENTUM`] of the last one (the nearest image's on a periodic axis),
/// held within the largest move a step takes.
#[inline]
fn carried(plan: &Plan, k: usize, now: i32, before: i32, by: i32) -> i32 {
    let mut v = now - before;
    if plan.periodic(k) {
        let l = plan.axis_len(k);
        v -= l * i32::from(2 * v > l);
        v += l * i32::from(2 * v < -l);
    }
    let most = plan.max_move();
    (by + shr0(v, 1) + shr0(v, 2)).clamp(-most, most)
}

/// A wall near a point: its axis and whether it is the upper one.
#[derive(Clone, Copy, Default)]
struct Wall {
    axis: usize,
    upper: bool,
}

/// The offsets to `q`'s reflection across the walls of `mask` (the bits of `walls`), over
/// the plain offsets in `ds`, each held within `2^30`; false where the mask holds both walls
/// of one axis.
fn reflect(walls: &[Wall], mask: u32, p: &[i32], q: &[i32], len: &[i32], ds: &mut [i32]) -> bool {
    let mut used = 0u32;
    for (w, wall) in walls.iter().enumerate() {
        if mask & (1 << w) != 0 {
            let k = wall.axis;
            if used & (1 << k) != 0 {
                return false;
            }
            used |= 1 << k;
            let l = len[k];
            // Held within 2^30 (the shader holds every offset so in `shr0`, the same values:
            // only an image's can pass it, reaching -2^31 for two points at 0 and the upper
            // wall): an offset that far is beyond any reach either way.
            ds[k] = if wall.upper {
                (p[k] - l) + (q[k] - l)
            } else {
                p[k] + q[k]
            }
            .clamp(-(1 << 30), 1 << 30);
        }
    }
    true
}

/// Offsets `ds` for a pair that coincides after the shift; returns their squared length. A
/// real neighbour (`mask` 0) parts along the pair's direction ([`apart`]); an image pushes
/// the point off the walls it was reflected in. Cold and apart, so that the compiler does not
/// hoist the pair's hash into the loop over every neighbour.
#[cold]
#[inline(never)]
fn coincident(walls: &[Wall], mask: u32, i: u32, j: u32, ds: &mut [i32]) -> i32 {
    let mut d2 = 0;
    for (k, x) in ds.iter_mut().enumerate() {
        *x = if mask == 0 {
            apart(i, j, k)
        } else {
            walls
                .iter()
                .enumerate()
                .filter(|(w, wall)| mask & (1 << w) != 0 && wall.axis == k)
                .map(|(_, wall)| if wall.upper { -1 } else { 1 })
                .sum()
        };
        d2 += *x * *x;
    }
    d2
}

/// The cells around `p`'s: per axis a first cell and a count, wrapped on periodic axes.
fn around(plan: &Plan, p: &[i32]) -> ([u32; MAX_DIM], [u32; MAX_DIM]) {
    let span = plan.span();
    let mut first = [0u32; MAX_DIM];
    let mut count = [0u32; MAX_DIM];
    for (k, &x) in p.iter().enumerate() {
        let (own, g) = (plan.cell(k, x), plan.cells(k));
        if plan.periodic(k) {
            if g <= 2 * span + 1 {
                (first[k], count[k]) = (0, g);
            } else {
                (first[k], count[k]) = ((own + g - span) % g, 2 * span + 1);
            }
        } else {
            let a = own.saturating_sub(span);
            (first[k], count[k]) = (a, (own + span).min(g - 1) - a + 1);
        }
    }
    (first, count)
}

/// Point `i` at `p` (its positions before the last step in `before`, every point's): its next
/// position into `next`; returns its share of the energy. `D` is the dimension, known to the
/// compiler (its loops unrolled), or 0 for any.
fn move_one<const D: usize>(
    plan: &Plan,
    cells: &Cells,
    (i, p, before): (u32, &[i32], &[i32]),
    next: &mut [i32],
) -> u32 {
    let dim = if D == 0 { plan.dim() } else { D };
    let (shift, reach2, gr) = (plan.shift(), plan.reach2(), plan.grid_reach());
    let limit = 1 << DIFF_BITS;
    let mut walls = [Wall::default(); 2 * MAX_DIM];
    let mut nw = 0;
    for k in (0..dim).filter(|&k| !plan.periodic(k)) {
        if p[k] < gr {
            walls[nw] = Wall {
                axis: k,
                upper: false,
            };
            nw += 1;
        }
        if plan.axis_len(k) - p[k] < gr {
            walls[nw] = Wall {
                axis: k,
                upper: true,
            };
            nw += 1;
        }
    }
    let walls = &walls[..nw];
    let mut force = [0i64; MAX_DIM];
    let mut energy = 0u32;
    let mut ds = [0i32; MAX_DIM];
    let (first, count) = around(plan, p);
    let mut pick = [0u32; MAX_DIM];
    let mut periodic = [false; MAX_DIM];
    let mut len = [0i32; MAX_DIM];
    for k in 0..dim {
        (periodic[k], len[k]) = (plan.periodic(k), plan.axis_len(k));
    }
    loop {
        let cell = (0..dim).fold(0usize, |acc, k| {
            let c = (first[k] + pick[k]) % plan.cells(k);
            acc * plan.cells(k) as usize + c as usize
        });
        let (a, b) = (cells.start[cell] as usize, cells.start[cell + 1] as usize);
        for s in a..b {
            let j = cells.order[s];
            let q = &cells.coords[s * dim..(s + 1) * dim];
            for mask in 0u32..(1 << walls.len()) {
                if mask == 0 && j == i {
                    continue;
                }
                for k in 0..dim {
                    let mut d = p[k] - q[k];
                    if periodic[k] {
                        d -= len[k] * i32::from(2 * d > len[k]);
                        d += len[k] * i32::from(2 * d < -len[k]);
                    }
                    ds[k] = d;
                }
                if mask != 0 && !reflect(walls, mask, p, q, &len, &mut ds) {
                    continue;
                }
                // Branch-free (half the neighbours met lie beyond the reach, at random): each
                // offset shifted and held within 2^DIFF_BITS, so squares stay under 2^28 and a
                // held one is beyond the reach.
                let mut d2 = 0i32;
                for x in &mut ds[..dim] {
                    *x = shr0(*x, shift).clamp(-limit, limit);
                    d2 = d2.saturating_add(*x * *x);
                }
                if d2 == 0 {
                    d2 = coincident(walls, mask, i, j, &mut ds[..dim]);
                }
                let w = plan.weight(d2.min(reach2)) * i32::from(d2 < reach2);
                for k in 0..dim {
                    force[k] += i64::from(ds[k] * w);
                }
                energy = energy.wrapping_add((w >> ENERGY_SHIFT) as u32);
            }
        }
        // The next cell, the last axis fastest.
        let mut k = dim;
        loop {
            if k == 0 {
                let was = &before[i as usize * dim..(i as usize + 1) * dim];
                for k in 0..dim {
                    let by = carried(plan, k, p[k], was[k], plan.advance(force[k]));
                    next[k] = plan.moved(k, p[k], by);
                }
                return energy;
            }
            k -= 1;
            pick[k] += 1;
            if pick[k] < count[k] {
                break;
            }
            pick[k] = 0;
        }
    }
}

/// Checks a gbn run and lays out its lattice: the kernel's width (returned with the plan, in
/// the bounds' units), the step scaled for the dimension and the reach cut to half the
/// shortest periodic axis.
pub(crate) fn plan_for(points: &[f64], bounds: &Bounds, options: &Relax) -> Result<(Plan, f64)> {
    let n = check(points, bounds, options)?;
    if options.method != Method::Gbn {
        return Err(Error::parameter_error(
            "method",
            format!(
                "{} runs on the CPU only (poisson_relax::relax); this engine relaxes by gbn",
                options.method.name()
            ),
        ));
    }
    let dim = bounds.dim();
    let spacing = (bounds.volume() / n.max(1) as f64).powf(1.0 / dim as f64);
    let sigma = options.sigma * spacing;
    // The step is given as in 2D: the kernel's mass over a set of mean spacing sigma is
    // (2 pi)^(d/2), so it is scaled by (2 pi)^(1 - d/2) to descend alike in every dimension
    // (unscaled, 0.3 diverges in 3D).
    let tau = options.step * std::f64::consts::TAU.powf(1.0 - 0.5 * dim as f64);
    // Cut to half the shortest periodic axis, where the nearest image stops being the only one.
    let half = (0..dim)
        .filter(|&k| bounds.periodic(k))
        .map(|k| 0.5 * bounds.extent(k))
        .fold(f64::INFINITY, f64::min);
    let plan = Plan::new(bounds, n, sigma, (REACH * sigma).min(half), tau)?;
    Ok((plan, sigma))
}
