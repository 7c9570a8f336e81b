//! Tiled runs: every core, bounded memory, and a set that depends on the seed alone.
//!
//! The domain's bounding box is cut into tiles of about [`Sampler::with_tile_size`] expected
//! samples (and at least [`MIN_TILE_R`] radii a side). Tiles are processed row by row along
//! the last axis; inside a row they fall into 2^(d-1) phases by the parity of their other
//! coordinates, and the tiles of one phase are at least a tile apart, so they cannot
//! interact and run in parallel (after Wei, "Parallel Poisson disk sampling", SIGGRAPH
//! 2008, whose phase groups use every axis; rows along one axis keep only two rows of
//! samples alive, which is what streaming needs). The phase order of each row is shuffled
//! from the seed, so no order shows in the set.
//!
//! A tile runs Bridson (or the surface variant, or darts) in its own small grid that also
//! holds every finished sample within r of it (its *halo*; across a periodic seam shifted by
//! the period), draws from a generator seeded by (seed, tile index), and restarts its growth
//! from darts until [`TILE_RESEED_FAILS`] darts in a row fail, so every part of the tile's
//! domain is reached. A tile's samples depend only on the seed and on the tiles finished
//! before it in this fixed order, never on the thread count or the scheduling, and the
//! output is the tiles' samples in that order. Maximal mode fills the remaining gaps once
//! over the whole domain after the tiles.

use super::run::validate;
use super::{Algorithm, MIN_TILE_R, Progress, Sampler, Samples};
use crate::Result;
use crate::domain::{Aabb, Shape};
use crate::metrics::packing_density;
use crate::rng::Rng;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};

/// Tiles per axis at most.
const MAX_TILES_AXIS: f64 = (1u64 << 24) as f64;

/// How a domain is cut into tiles.
#[derive(Debug, Clone)]
pub(super) struct Plan<const N: usize> {
    bounds: Aabb<N>,
    /// Tiles along each axis.
    pub(super) n: [usize; N],
    periodic: [bool; N],
}

/// Samples per volume r^N at the densest known packing (an upper estimate of a set's density).
pub(super) fn samples_per_r_volume(dim: usize) -> f64 {
    packing_density(dim).unwrap_or(1.0) * libm::pow(2.0, dim as f64)
        / crate::domain::unit_ball_volume(dim)
}

impl<const N: usize> Plan<N> {
    /// The tiling of a validated sampler, or `None` when the run is one tile: the domain
    /// holds about one tile, or a periodic axis is shorter than two tiles.
    pub(super) fn new(s: &Sampler<N>, bounds: &Aabb<N>) -> Option<Self> {
        let per_tile = s.tile_samples as f64 / samples_per_r_volume(N);
        let side = s.radius * libm::pow(per_tile, 1.0 / N as f64).max(MIN_TILE_R);
        let extent = bounds.extent();
        let mut n = [1usize; N];
        for i in 0..N {
            let c = libm::floor(extent[i] / side);
            let mut c = if c >= 1.0 {
                c.min(MAX_TILES_AXIS) as usize
            } else {
                1
            };
            if s.periodic[i] {
                if c < 2 {
                    return None;
                }
                // Within a row, phases alternate along an axis: a periodic one needs an
                // even count, or its first and last tiles would share a phase.
                if i + 1 < N && c % 2 == 1 {
                    c -= 1;
                }
            }
            n[i] = c;
        }
        if n.iter().all(|&c| c == 1) {
            return None;
        }
        Some(Self {
            bounds: *bounds,
            n,
            periodic: s.periodic,
        })
    }

    /// The coordinate of tile boundary `k` along `axis` (boundary `n` is the bounds' max).
    fn edge(&self, axis: usize, k: usize) -> f64 {
        let (lo, hi) = (self.bounds.min[axis], self.bounds.max[axis]);
        if k == self.n[axis] {
            hi
        } else {
            lo + (hi - lo) * k as f64 / self.n[axis] as f64
        }
    }

    /// The box of tile `c`, half-open like the domain's.
    fn tile_box(&self, c: &[usize; N]) -> Aabb<N> {
        Aabb {
            min: core::array::from_fn(|i| self.edge(i, c[i])),
            max: core::array::from_fn(|i| self.edge(i, c[i] + 1)),
        }
    }

    /// Tiles in one row (every axis but the last).
    fn row_tiles(&self) -> usize {
        self.n[..N - 1].iter().product()
    }

    /// The coordinates of tile `t` of row `row` (axis 0 fastest).
    fn coords(&self, row: usize, t: usize) -> [usize; N] {
        let mut c = [0usize; N];
        let mut rem = t;
        for i in 0..N - 1 {
            c[i] = rem % self.n[i];
            rem /= self.n[i];
        }
        c[N - 1] = row;
        c
    }

    /// The index of a tile within its row.
    fn index_in_row(&self, c: &[usize; N]) -> usize {
        let mut t = 0;
        for i in (0..N - 1).rev() {
            t = t * self.n[i] + c[i];
        }
        t
    }
}

/// A tile's generator seed, from the run's seed and the tile's index (SplitMix64's finaliser
/// over both, so neighbouring tiles get unrelated streams).
fn tile_seed(seed: u64, index: u64) -> u64 {
    let mut z = seed ^ index.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Whether any part of the domain can lie in `tile`.
fn may_meet<const N: usize>(shape: &Shape<N>, tile: &Aabb<N>) -> bool {
    match shape {
        Shape::Box(_) => true,
        Shape::Ball(b) => {
            let d2: f64 = (0..N)
                .map(|i| {
                    let d = b.center[i] - b.center[i].clamp(tile.min[i], tile.max[i]);
                    d * d
                })
                .sum();
            d2 < b.radius * b.radius
        }
        Shape::Custom(_) => true,
    }
}

/// The finished rows a tile may read: row index -> the samples of each of its tiles.
type Rows<const N: usize> = BTreeMap<usize, Vec<Vec<[f64; N]>>>;

/// What one tile produced.
struct TileOut<const N: usize> {
    points: Vec<[f64; N]>,
    candidates: u64,
}

/// Runs a tiled generation, handing each finished tile's samples to `sink` in the fixed
/// order; returns the number of samples.
pub(super) fn run<const N: usize>(
    s: &Sampler<N>,
    plan: &Plan<N>,
    sink: &mut dyn FnMut(&[[f64; N]]) -> Result<()>,
    progress: &mut dyn FnMut(&Progress),
    cancel: Option<&AtomicBool>,
) -> Result<usize> {
    validate(s)?;
    let threads = match s.threads {
        0 => std::thread::available_parallelism().map_or(1, usize::from),
        t => t,
    };
    let pool = if threads > 1 {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .ok()
    } else {
        None
    };
    let maximal = s.algorithm == Algorithm::Maximal;
    let mut kept: Vec<[f64; N]> = Vec::new();
    let rows_n = plan.n[N - 1];
    let row_tiles = plan.row_tiles();
    let phases = 1usize << (N - 1).min(20);
    let wrap_rows = plan.periodic[N - 1];
    let mut rows: Rows<N> = BTreeMap::new();
    let mut total = 0usize;
    let mut candidates = 0u64;
    for row in 0..rows_n {
        // Row `row` reads rows row - 1 and row + 1 (row 0 from the last, on a periodic axis).
        if row >= 2 && !(wrap_rows && row - 2 == 0) {
            rows.remove(&(row - 2));
        }
        rows.insert(row, vec![Vec::new(); row_tiles]);
        let mut order: Vec<usize> = (0..phases).collect();
        Rng::new(tile_seed(s.seed, u64::MAX - row as u64)).shuffle(&mut order);
        for &phase in &order {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(crate::Error::Cancelled);
            }
            let tiles: Vec<usize> = (0..row_tiles)
                .filter(|&t| {
                    let c = plan.coords(row, t);
                    (0..N - 1).fold(0usize, |p, i| p | ((c[i] & 1) << i)) == phase
                })
                .collect();
            let work = |&t: &usize| run_tile(s, plan, &plan.coords(row, t), &rows, cancel);
            let outs: Vec<Result<TileOut<N>>> = match &pool {
                Some(pool) => pool.install(|| tiles.par_iter().map(work).collect()),
                None => tiles.iter().map(work).collect(),
            };
            for (&t, out) in tiles.iter().zip(outs) {
                let out = out?;
                total += out.points.len();
                candidates += out.candidates;
                if maximal {
                    kept.extend_from_slice(&out.points);
                } else if !out.points.is_empty() {
                    sink(&out.points)?;
                }
                if let Some(r) = rows.get_mut(&row) {
                    r[t] = out.points;
                }
            }
        }
        progress(&Progress {
            samples: total,
            active: 0,
            candidates,
        });
    }
    drop(rows);
    if maximal {
        let mut fill = Samples::start_filled(s, &kept)?;
        drop(kept);
        let mut steps = 0u32;
        while fill.advance() {
            steps = steps.wrapping_add(1);
            if steps.is_multiple_of(256) && cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(crate::Error::Cancelled);
            }
        }
        let points = fill.into_points();
        total = points.len();
        progress(&Progress {
            samples: total,
            active: 0,
            candidates,
        });
        sink(&points)?;
    }
    Ok(total)
}

/// Runs one tile against the finished samples around it.
fn run_tile<const N: usize>(
    s: &Sampler<N>,
    plan: &Plan<N>,
    c: &[usize; N],
    rows: &Rows<N>,
    cancel: Option<&AtomicBool>,
) -> Result<TileOut<N>> {
    let tile = plan.tile_box(c);
    let empty = TileOut {
        points: Vec::new(),
        candidates: 0,
    };
    if !may_meet(&s.shape, &tile) {
        return Ok(empty);
    }
    // The halo: every finished sample within r of the tile, plus a hair for rounding.
    let margin = s.radius * (1.0 + 1.0 / 1024.0);
    let lo: [f64; N] = core::array::from_fn(|i| tile.min[i] - margin);
    let hi: [f64; N] = core::array::from_fn(|i| tile.max[i] + margin);
    let extent = plan.bounds.extent();
    let mut halo = Vec::new();
    let neighbours = 3usize.pow(N as u32);
    'next: for code in 0..neighbours {
        let mut rem = code;
        let mut nc = [0usize; N];
        let mut shift = [0.0f64; N];
        let mut own = true;
        for i in 0..N {
            let d = (rem % 3) as i64 - 1;
            rem /= 3;
            own &= d == 0;
            let v = c[i] as i64 + d;
            let n = plan.n[i] as i64;
            nc[i] = if (0..n).contains(&v) {
                v as usize
            } else if plan.periodic[i] {
                // Across the seam: the neighbour's samples seen one period away.
                shift[i] = if v < 0 { -extent[i] } else { extent[i] };
                v.rem_euclid(n) as usize
            } else {
                continue 'next;
            };
        }
        if own {
            continue;
        }
        let Some(points) = rows
            .get(&nc[N - 1])
            .and_then(|r| r.get(plan.index_in_row(&nc)))
        else {
            continue;
        };
        for p in points {
            let q: [f64; N] = core::array::from_fn(|i| p[i] + shift[i]);
            if (0..N).all(|i| q[i] >= lo[i] && q[i] < hi[i]) {
                halo.push(q);
            }
        }
    }
    let index = (0..N)
        .rev()
        .fold(0u64, |t, i| t * plan.n[i] as u64 + c[i] as u64);
    let Some(mut run) = Samples::start_tile(s, &tile, margin, &halo, tile_seed(s.seed, index))
    else {
        return Ok(empty);
    };
    let mut steps = 0u32;
    while run.advance() {
        steps = steps.wrapping_add(1);
        if steps.is_multiple_of(256) && cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(crate::Error::Cancelled);
        }
    }
    let candidates = run.candidates();
    Ok(TileOut {
        points: run.into_points(),
        candidates,
    })
}
