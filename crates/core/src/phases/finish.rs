//! The finish: the parts of the domain the lattice could not decide, searched on a lattice
//! `2^fine_bits` times finer, on the host, after the CPU twin or the GPU.
//!
//! A settled cell is *open* when some box of one lattice step was neither covered by one
//! sample nor held a free lattice point: a gap narrower than a step may be there. The
//! bounded axes whose lower bound is not on the lattice leave a slab under one step wide
//! below the first cells, which no cell's boxes reach. The finish walks each open cell and
//! each cell along such a face (with its box reaching down to the bound), a colour at a time
//! as the passes do (a colour's cells on any number of threads), on the fine lattice: after Ebeida et al. 2011, level by level, a box one sample covers is
//! dropped, every other gets one dart (kept when free), and the boxes left are halved, down to
//! one fine step. The decisions are integer (`i128`) with the same 1/256-step margins as the
//! lattice's, so no pair is under the radius and every dropped box is covered. What can be
//! left uncovered is a gap narrower than one fine step (`2^-fine_bits` of a lattice step,
//! about `2^-31` of the radius wherever coordinates allow).

use super::{EMPTY, Lattice, MARGIN, PhasePlan, draw, finest_exact};
use std::collections::HashMap;

/// The first stream of the finish's darts (each try takes 4).
const FINISH_STREAM: u32 = 0xc000_0000;
/// The most halvings of a lattice step: a cell of `2^13` steps stays under `2^32` fine
/// steps, so a dart's offset is one multiply-shift of a 32-bit word.
pub const MAX_FINE_BITS: u32 = 19;

/// What a phases run leaves: the lattice's grid, the cells it left open, and the samples the
/// finish placed ([`PhasePlan::run`]; `poisson_gpu::phases` makes the same).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grid {
    /// `dim` words a cell: the sample's offsets in steps from the cell's corner, or [`EMPTY`]
    /// first.
    pub words: Vec<u32>,
    /// One bit a cell (cell `id` is bit `id % 32` of word `id / 32`): settled empty with a box
    /// of one step that was neither covered by one sample nor held a free lattice point, so a
    /// gap narrower than a step may be there.
    pub open: Vec<u32>,
    /// The finish's samples in absolute [`Fine`] steps (unused axes 0), in the order found.
    pub fine: Vec<[i64; 3]>,
}

/// The finish's lattice ([`PhasePlan::fine`]): `2^bits` fine steps a lattice step, and the
/// integer bounds of its decisions, in absolute fine steps (a coordinate is
/// `g * unit / 2^bits` for an integer `g`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fine {
    /// Dimensions.
    pub dim: usize,
    /// Halvings of a lattice step: [`MAX_FINE_BITS`], or fewer where f64 cannot place a
    /// sample finer (far from the origin).
    pub bits: u32,
    /// The smallest free squared distance: at least `(radius / fine step + 1/256)^2`.
    pub conflict: u128,
    /// The largest squared distance counted as covered: at most
    /// `(radius / fine step - 1/256)^2`.
    pub cover: u128,
    /// The domain's first fine step on each axis (`ceil(min / fine step)`): darts are at or
    /// past it.
    pub lo: [i64; 3],
    /// The domain's end on each axis (`ceil(max / fine step)`): darts are before it.
    pub hi: [i64; 3],
    /// The lattice's period in fine steps on a periodic axis (0 elsewhere).
    pub period: [i64; 3],
}

/// `ceil(a^2)` (`up`) or `floor(a^2)` of a finite `a >= 0`, exactly.
fn square(a: f64, up: bool) -> u128 {
    if a == 0.0 {
        return 0;
    }
    let bits = a.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let (m, e) = if exp == 0 {
        (bits & ((1 << 52) - 1), -1074)
    } else {
        ((bits & ((1 << 52) - 1)) | (1 << 52), exp - 1075)
    };
    let sq = u128::from(m) * u128::from(m);
    let shift = 2 * e;
    if shift >= 0 {
        sq << shift
    } else if -shift >= 128 {
        u128::from(up)
    } else {
        let s = (-shift) as u32;
        let q = sq >> s;
        if up && q << s != sq { q + 1 } else { q }
    }
}

impl Fine {
    /// The finish's lattice under `l` for `radius` over the box `[lo, hi)`: as fine as f64
    /// places coordinates there exactly (`|x| / fine step` under `2^52`, or `2^44` on a
    /// periodic axis, as for the lattice), at most [`MAX_FINE_BITS`].
    pub(super) fn new(l: &Lattice, radius: f64, lo: &[f64], hi: &[f64]) -> Self {
        let step = libm::log2(l.unit) as i32;
        let room = step.saturating_sub(finest_exact(lo, hi, &l.periodic[..l.dim]));
        let bits = room.clamp(0, MAX_FINE_BITS as i32) as u32;
        let unit = libm::ldexp(l.unit, -(bits as i32));
        let q = radius / unit;
        let scale = 1i64 << bits;
        let mut f = Self {
            dim: l.dim,
            bits,
            conflict: square(q + MARGIN, true),
            cover: square((q - MARGIN).max(0.0), false),
            lo: [0; 3],
            hi: [1; 3],
            period: [0; 3],
        };
        for i in 0..l.dim {
            f.lo[i] = libm::ceil(lo[i] / unit) as i64;
            f.hi[i] = libm::ceil(hi[i] / unit) as i64;
            if l.periodic[i] {
                f.period[i] = i64::from(l.extent[i]) * scale;
            }
        }
        f
    }

    /// Fine steps a lattice step, `2^bits`.
    #[must_use]
    pub fn scale(&self) -> i64 {
        1 << self.bits
    }

    /// Whether `p` is at least the radius from every sample near.
    fn free(&self, p: [i64; 3], near: &[[i64; 3]]) -> bool {
        near.iter().all(|q| {
            let s: u128 = (0..self.dim)
                .map(|i| {
                    let d = u128::from((p[i] - q[i]).unsigned_abs());
                    d * d
                })
                .sum();
            s >= self.conflict
        })
    }

    /// Whether one sample near covers the box `[lo, hi]`.
    fn covered(&self, lo: [i64; 3], hi: [i64; 3], near: &[[i64; 3]]) -> bool {
        near.iter().any(|q| {
            let s: u128 = (0..self.dim)
                .map(|i| {
                    let d = u128::from(
                        (lo[i] - q[i])
                            .unsigned_abs()
                            .max((hi[i] - q[i]).unsigned_abs()),
                    );
                    d * d
                })
                .sum();
            s <= self.cover
        })
    }
}

/// `floor(h * n / 2^32)` for an `n` past `u32`.
fn scale64(h: u32, n: u64) -> u64 {
    ((u128::from(h) * u128::from(n)) >> 32) as u64
}

/// Below this many cells a colour's finish runs on the calling thread.
const THREADED_FROM: u64 = 4;

/// The finish of a lattice run on `threads` threads (0: every core): the cells to walk, a
/// colour at a time (the colours in index order, a colour's cells in cell order), so that no
/// two cells walked at once read each other's samples (they are 3 cells apart, the walks
/// read 2) and the grid is the same on any thread count. It holds the lattice's words, its
/// open bits and the finish's samples.
pub(super) fn finish(plan: &PhasePlan, words: Vec<u32>, open: Vec<u32>, threads: usize) -> Grid {
    let l = &plan.lattice;
    let f = &plan.fine;
    // The bounded axes whose lower face lies below the first lattice step.
    let slab: Vec<usize> = (0..l.dim)
        .filter(|&i| !l.periodic[i] && f.lo[i] < l.origin[i] * f.scale())
        .collect();
    let mut todo: Vec<u32> = (0..plan.cell_count() as u32)
        .filter(|&id| {
            open.get(id as usize / 32)
                .is_some_and(|w| w >> (id % 32) & 1 == 1)
        })
        .collect();
    for &i in &slab {
        // Every cell with coordinate 0 on axis i.
        let n: [u32; 3] = core::array::from_fn(|k| if k == i { 1 } else { l.cells[k] });
        for c2 in 0..n[2] {
            for c1 in 0..n[1] {
                for c0 in 0..n[0] {
                    todo.push(l.index([c0, c1, c2]));
                }
            }
        }
    }
    todo.sort_unstable();
    todo.dedup();
    let colours = l.colours.iter().product::<u32>() as usize;
    let mut by_colour: Vec<Vec<u32>> = vec![Vec::new(); colours];
    for id in todo {
        by_colour[l.colour_index(l.coords(id)) as usize].push(id);
    }
    let threads = crate::parallel::resolve(threads);
    let mut done = Done::default();
    for cells in by_colour {
        let found =
            crate::parallel::on_threads(threads, cells.len() as u64, THREADED_FROM, |a, b| {
                walk_cells(plan, &words, &done, &cells[a as usize..b as usize])
            });
        for (id, ps) in found {
            for p in ps {
                done.by_cell.entry(id).or_default().push(done.fine.len());
                done.fine.push(p);
            }
        }
    }
    Grid {
        words,
        open,
        fine: done.fine,
    }
}

/// The finish's samples so far, and where each cell's are.
#[derive(Default)]
struct Done {
    fine: Vec<[i64; 3]>,
    by_cell: HashMap<u32, Vec<usize>>,
}

/// The walks of `cells` (all of one colour) over the samples `done` before their colour.
fn walk_cells(
    plan: &PhasePlan,
    words: &[u32],
    done: &Done,
    cells: &[u32],
) -> Vec<(u32, Vec<[i64; 3]>)> {
    let l = &plan.lattice;
    let f = &plan.fine;
    let mut near = Vec::new();
    let mut out = Vec::new();
    for &id in cells {
        let c = l.coords(id);
        gather(plan, f, words, done, c, &mut near);
        let mut root_lo = [0i64; 3];
        let mut root_hi = [0i64; 3];
        for i in 0..l.dim {
            let start = l.origin[i] + i64::from(l.corner(i, c[i]));
            root_lo[i] = start * f.scale();
            root_hi[i] = (start + i64::from(l.cell_extent(i, c[i]))) * f.scale();
            if !l.periodic[i] {
                // The box reaches the domain's faces: down to its bound below the first
                // step, and no farther than its end (the rest needs no cover).
                root_hi[i] = root_hi[i].min(f.hi[i]);
                if c[i] == 0 {
                    root_lo[i] = f.lo[i];
                }
            }
        }
        let found = walk(plan, f, id, root_lo, root_hi, &mut near);
        if !found.is_empty() {
            out.push((id, found));
        }
    }
    out
}

/// The samples near cell `c` in absolute fine steps: the lattice's within [`REACH`](super::REACH) cells and
/// the finish's found so far there (on a periodic axis, the image on the side reached from).
fn gather(
    plan: &PhasePlan,
    f: &Fine,
    words: &[u32],
    done: &Done,
    c: [u32; 3],
    near: &mut Vec<[i64; 3]>,
) {
    let l = &plan.lattice;
    near.clear();
    l.neighbours(c, |n, wrap| {
        let id = l.index(n);
        let at = id as usize * l.dim;
        let shift: [i64; 3] = core::array::from_fn(|i| i64::from(wrap[i]) * f.period[i]);
        if words[at] != EMPTY {
            near.push(core::array::from_fn(|i| {
                if i < l.dim {
                    let g = l.origin[i] + i64::from(l.corner(i, n[i])) + i64::from(words[at + i]);
                    g * f.scale() + shift[i]
                } else {
                    0
                }
            }));
        }
        for &k in done.by_cell.get(&id).map_or(&[][..], Vec::as_slice) {
            near.push(core::array::from_fn(|i| done.fine[k][i] + shift[i]));
        }
    });
}

/// Ebeida's level-by-level search of cell `id`'s box `[lo, hi]` (fine steps): the samples it
/// places, each also pushed on `near`.
fn walk(
    plan: &PhasePlan,
    f: &Fine,
    id: u32,
    lo: [i64; 3],
    hi: [i64; 3],
    near: &mut Vec<[i64; 3]>,
) -> Vec<[i64; 3]> {
    let d = f.dim;
    let mut found = Vec::new();
    let mut boxes = vec![(lo, hi)];
    let mut tries: u32 = 0;
    while !boxes.is_empty() {
        let mut next = Vec::new();
        for (lo, hi) in boxes {
            // Darts go in `[lo, min(hi, domain))`: a box past the domain's end (on a periodic
            // axis whose lattice runs past it) holds none.
            if (0..d).any(|i| lo[i] >= f.hi[i]) || f.covered(lo, hi, near) {
                continue;
            }
            let stream = FINISH_STREAM.wrapping_add(tries.wrapping_mul(4));
            tries = tries.wrapping_add(1);
            let p: [i64; 3] = core::array::from_fn(|i| {
                if i < d {
                    let n = (hi[i].min(f.hi[i]) - lo[i]).max(1) as u64;
                    lo[i] + scale64(draw(plan.keys, id, stream.wrapping_add(i as u32)), n) as i64
                } else {
                    0
                }
            });
            if f.free(p, near) {
                near.push(p);
                found.push(p);
                continue;
            }
            // Halve every side longer than a step; a box of one step on every side ends.
            let long = (0..d).fold(0u32, |m, i| m | u32::from(hi[i] - lo[i] > 1) << i);
            if long == 0 {
                continue;
            }
            // The children in the order of a counter over the long axes, the first fastest.
            for b in 0..1u32 << long.count_ones() {
                let (mut a, mut z) = (lo, hi);
                for (k, i) in (0..d).filter(|&i| long >> i & 1 == 1).enumerate() {
                    let mid = lo[i] + (hi[i] - lo[i]) / 2;
                    if b >> k & 1 == 0 {
                        z[i] = mid;
                    } else {
                        a[i] = mid;
                    }
                }
                next.push((a, z));
            }
        }
        boxes = next;
    }
    found
}

#[cfg(test)]
mod tests {
    use super::square;

    #[test]
    fn squares_are_exact_bounds() {
        for a in [
            0.0,
            0.5,
            1.0,
            3.0,
            4096.5,
            1234.567,
            f64::from(1u32 << 31) + 1.0 / 256.0,
            1e-3,
        ] {
            let lo = square(a, false);
            let hi = square(a, true);
            // Exact in f64 where the square fits 53 bits.
            let s = a * a;
            assert!(lo as f64 <= s && s <= hi as f64, "{a}: {lo} {hi}");
            assert!(hi - lo <= 1, "{a}");
        }
        assert_eq!(square(3.0, true), 9);
        assert_eq!(square(3.0, false), 9);
        assert_eq!(square(2.5, false), 6);
        assert_eq!(square(2.5, true), 7);
    }
}
