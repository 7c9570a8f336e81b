//! Weighted sample elimination (Cem Yuksel, "Sample Elimination for Generating Poisson Disk
//! Sample Sets", Eurographics 2015): from a set of M points keep N, removing one by one the
//! point whose neighbours crowd it most. Exact counts trim a slightly denser Poisson set with
//! it, and a progressive order is the reverse of an elimination in halving stages.
//!
//! The weight of a pair at distance `d` is `(1 - d / R)^8` for `d < R`, where `R` is the
//! largest spacing `n` points can have ([`crate::packing::r_max`], twice Yuksel's `r_max`), and `d` is
//! clamped from below at `R (1 - (n / m)^1.5) 0.65` (Yuksel's weight limiting, section 3.4),
//! so a few very close pairs do not dominate. A point's weight is the sum over its neighbours;
//! the heaviest point goes first (ties to the higher index), and its neighbours lose its share.

use crate::grid::{CellMap, Geom};
use poisson_geom::domain::Aabb;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Yuksel's exponent of the weight function.
const ALPHA: i32 = 8;

/// Below this many points the neighbour lists are made on the calling thread.
const THREADED_FROM: u64 = 16_384;

/// Where an elimination runs: the bounds (periodic on some axes), the domain's volume (which
/// sets the weights' reach) and the threads the neighbour lists may use (the result is the
/// same on any count).
pub(crate) struct Space<const N: usize> {
    pub(crate) bounds: Aabb<N>,
    pub(crate) periodic: [bool; N],
    pub(crate) volume: f64,
    pub(crate) threads: usize,
}

/// The elimination of the live `points` (in `space`) down to `keep` samples, never removing
/// one of the first `protected`: the indices removed, first to last.
pub(crate) fn eliminate<const N: usize>(
    points: &[[f64; N]],
    alive: &mut [bool],
    space: &Space<N>,
    keep: usize,
    protected: usize,
) -> Vec<usize> {
    let volume = space.volume;
    let m = alive.iter().filter(|&&a| a).count();
    if m <= keep {
        return Vec::new();
    }
    let big_r = crate::packing::r_max(keep.max(1), volume, N).unwrap_or(f64::INFINITY);
    let big_r = if big_r.is_finite() && big_r > 0.0 {
        big_r
    } else {
        // Past the table of packing densities: the mean spacing.
        libm::pow(volume / keep.max(1) as f64, 1.0 / N as f64)
    };
    let d_floor = big_r * (1.0 - libm::pow(keep as f64 / m as f64, 1.5)) * 0.65;
    let geom = Geom::new(&space.bounds, space.periodic, big_r, big_r, true);
    let live: Vec<usize> = (0..points.len()).filter(|&i| alive[i]).collect();
    let weight_of = |d2: f64| {
        let d = d2.sqrt().max(d_floor);
        libm::pow(1.0 - d / big_r, f64::from(ALPHA))
    };
    let lists = Lists::new(points, &live, &geom, big_r, &weight_of, space.threads);
    // Each live point's weight, by slot.
    let mut weight: Vec<f64> = lists
        .parts
        .iter()
        .flat_map(|p| &p.weights)
        .copied()
        .collect();
    let mut heap: BinaryHeap<Entry> = live
        .iter()
        .enumerate()
        .filter(|&(_, &i)| i >= protected)
        .map(|(slot, _)| Entry {
            w: weight[slot],
            slot,
        })
        .collect();
    let mut removed = Vec::with_capacity(m - keep);
    let mut left = m;
    while left > keep {
        let Some(e) = heap.pop() else { break };
        let i = live[e.slot];
        if !alive[i] || e.w != weight[e.slot] {
            continue;
        }
        alive[i] = false;
        removed.push(i);
        left -= 1;
        for &(slot, w) in lists.of(e.slot) {
            let j = live[slot];
            if alive[j] {
                weight[slot] -= w;
                if j >= protected {
                    heap.push(Entry {
                        w: weight[slot],
                        slot,
                    });
                }
            }
        }
    }
    removed
}

/// A heap entry: the heaviest first, then the highest slot.
#[derive(Clone, Copy)]
struct Entry {
    w: f64,
    slot: usize,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        self.w.total_cmp(&other.w).then(self.slot.cmp(&other.slot))
    }
}

/// For a range of slots of `live`, each point's neighbours closer than the reach as (slot,
/// the pair's weight `weight_of(d^2)`), in CSR form (the list of the range's `k`-th slot is
/// `lists[offsets[k]..offsets[k + 1]]`), and its weight: the sum over its list, in order.
struct NeighbourLists {
    offsets: Vec<usize>,
    lists: Vec<(usize, f64)>,
    weights: Vec<f64>,
}

/// The neighbour lists of every live point, in the ranges of slots the threads made them in
/// (kept apart: joining them would copy every list on one thread). Each pair's weight is
/// computed once, there; the elimination's serial loop only subtracts it.
struct Lists {
    parts: Vec<NeighbourLists>,
    /// The first slot of each part.
    starts: Vec<usize>,
}

impl Lists {
    /// The lists of every live point, made in fixed ranges of slots on `threads` threads:
    /// the same lists and weights on any thread count.
    fn new<const N: usize>(
        points: &[[f64; N]],
        live: &[usize],
        geom: &Geom<N>,
        reach: f64,
        weight_of: &(impl Fn(f64) -> f64 + Sync),
        threads: usize,
    ) -> Self {
        // A bucket grid of cells at least `reach` wide: every neighbour is in the 3^N cells around.
        let mut heads: CellMap<N> = CellMap::new();
        let mut next = vec![0u32; live.len()];
        for (slot, &i) in live.iter().enumerate() {
            let c = geom.cell_of(&points[i]);
            next[slot] = heads.get(&c);
            heads.set(c, slot as u32 + 1);
        }
        let buckets = Buckets {
            points,
            live,
            geom,
            heads: &heads,
            next: &next,
            reach2: reach * reach,
        };
        let threads = crate::parallel::resolve(threads);
        let parts =
            crate::parallel::on_threads(threads, live.len() as u64, THREADED_FROM, |a, b| {
                vec![(a as usize, buckets.range(a as usize, b as usize, weight_of))]
            });
        let (starts, parts) = parts.into_iter().unzip();
        Self { parts, starts }
    }

    /// The list of `slot`.
    #[inline]
    fn of(&self, slot: usize) -> &[(usize, f64)] {
        let k = self.starts.partition_point(|&s| s <= slot) - 1;
        let (part, at) = (&self.parts[k], slot - self.starts[k]);
        &part.lists[part.offsets[at]..part.offsets[at + 1]]
    }
}

/// The live points bucketed in cells of at least the reach: a linked list per cell.
struct Buckets<'a, const N: usize> {
    points: &'a [[f64; N]],
    live: &'a [usize],
    geom: &'a Geom<N>,
    heads: &'a CellMap<N>,
    next: &'a [u32],
    reach2: f64,
}

impl<const N: usize> Buckets<'_, N> {
    /// The lists and weights of slots `a..b` (offsets from 0).
    fn range(&self, a: usize, b: usize, weight_of: &impl Fn(f64) -> f64) -> NeighbourLists {
        let mut offsets = Vec::with_capacity(b - a + 1);
        offsets.push(0);
        let mut lists = Vec::new();
        let mut weights = Vec::with_capacity(b - a);
        let mut cells: Vec<[u64; N]> = Vec::new();
        for slot in a..b {
            let p = &self.points[self.live[slot]];
            let c = self.geom.cell_of(p);
            cells.clear();
            let mut o = [-1i64; N];
            loop {
                if let Some(n) = self.geom.neighbour(&c, &o)
                    && !cells.contains(&n)
                {
                    cells.push(n);
                }
                // The next offset in {-1, 0, 1}^N.
                let mut k = 0;
                while k < N && o[k] == 1 {
                    o[k] = -1;
                    k += 1;
                }
                if k == N {
                    break;
                }
                o[k] += 1;
            }
            let start = lists.len();
            for n in &cells {
                let mut v = self.heads.get(n);
                while v != 0 {
                    let other = v as usize - 1;
                    if other != slot {
                        let d2 = self.geom.dist2(p, &self.points[self.live[other]]);
                        if d2 < self.reach2 {
                            lists.push((other, weight_of(d2)));
                        }
                    }
                    v = self.next[other];
                }
            }
            weights.push(lists[start..].iter().map(|&(_, w)| w).sum());
            offsets.push(lists.len());
        }
        NeighbourLists {
            offsets,
            lists,
            weights,
        }
    }
}

/// A progressive order of `points[protected..]`: the indices of every point, the
/// `protected` ones first as they are, then the others so that each prefix is well spread.
/// Eliminates in stages that halve the set (each with the weights of its own target, as in
/// Yuksel's section 5) and reverses the order of removal.
pub(crate) fn progressive_order<const N: usize>(
    points: &[[f64; N]],
    space: &Space<N>,
    protected: usize,
) -> Vec<usize> {
    let n = points.len();
    let mut alive = vec![true; n];
    let mut removed = Vec::with_capacity(n);
    let mut left = n;
    while left > protected.max(1) {
        let keep = (left / 2).max(protected).max(1);
        let stage = eliminate(points, &mut alive, space, keep, protected);
        if stage.is_empty() {
            break;
        }
        left -= stage.len();
        removed.extend(stage);
    }
    let mut order: Vec<usize> = (0..n).filter(|&i| alive[i]).collect();
    order.extend(removed.iter().rev());
    order
}
