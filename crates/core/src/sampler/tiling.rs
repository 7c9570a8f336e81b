//! The tiling of a domain: how its box is cut into tiles ([`Plan`]), each tile's generator
//! seed, and the region a tile's candidates and growing samples may reach ([`Region`]).
//! The run loop over the tiles is `tiled.rs`, their order and scheduling `schedule.rs`.

use super::Sampler;
use crate::grid::wrap_coord;
use crate::packing::packing_density;
use poisson_geom::domain::Aabb;

/// A tile is at least this many radii on a side (see `tiled.rs`: tiles that are not
/// neighbours must not meet).
pub(super) const MIN_TILE_R: f64 = 13.0;

/// How far a tile's candidates may reach into its later neighbours, in radii: past the
/// reach of any candidate of a growing sample (ACTIVE_R + 2), so no candidate meets that
/// limit and nothing packs against it.
const GROW_R: f64 = ACTIVE_R + 2.01;
/// Samples up to this many radii into the later neighbours grow on; those beyond are the
/// front the later tile resumes from.
const ACTIVE_R: f64 = 3.0;
// A tile's samples lie within GROW_R radii of its box and its halo within GROW_R + 1, so
// tiles that are not neighbours cannot meet while MIN_TILE_R exceeds 2 GROW_R + 1.

/// Slices per axis in which a field's probes sum their work for a tiling's edges
/// ([`Plan::by_work`]).
pub(super) const WORK_BINS: usize = 64;

/// Tiles per axis at most.
const MAX_TILES_AXIS: f64 = (1u64 << 24) as f64;
/// Tiles in all at most for a custom domain (see [`Plan::new`]).
const MAX_CUSTOM_TILES: f64 = (1u64 << 20) as f64;

/// How a domain is cut into tiles.
#[derive(Debug, Clone)]
pub(super) struct Plan<const N: usize> {
    pub(super) bounds: Aabb<N>,
    /// Tiles along each axis.
    pub(super) n: [usize; N],
    pub(super) periodic: [bool; N],
    /// The radius the tiles are measured in: the run's, or a field's largest.
    pub(super) radius: f64,
    /// Per axis, the inner tile edges where they are not evenly spaced (a field's tiling by
    /// work, [`Plan::by_work`]); empty where they are.
    cuts: [Vec<f64>; N],
}

/// Samples per volume r^N at the densest known packing (an upper estimate of a set's density).
pub(super) fn samples_per_r_volume(dim: usize) -> f64 {
    packing_density(dim).unwrap_or(1.0) * libm::pow(2.0, dim as f64)
        / poisson_geom::domain::unit_ball_volume(dim)
}

impl<const N: usize> Plan<N> {
    /// The tiling of a validated sampler at radius `r`, or `None` when the run is one tile:
    /// the domain holds about one tile, or a periodic axis is shorter than two tiles.
    pub(super) fn new(s: &Sampler<N>, bounds: &Aabb<N>, r: f64) -> Option<Self> {
        let per_tile = s.tile_samples as f64 / samples_per_r_volume(N);
        let side = r * libm::pow(per_tile, 1.0 / N as f64).max(MIN_TILE_R);
        Self::even(s, bounds, r, side)
    }

    /// The tiling of a field run measured at its `r_max` (`r`) that balances its work: as
    /// many tiles as its `est` expected samples fill at the sampler's tile size (none
    /// narrower than [`MIN_TILE_R`] `r`), their edges on each axis that is not periodic cut
    /// at equal shares of `work` (the probes' work in equal slices of each axis), so that a
    /// dense part of the field is cut finer and the threads' tiles take about equally long.
    pub(super) fn by_work(
        s: &Sampler<N>,
        bounds: &Aabb<N>,
        r: f64,
        est: f64,
        work: &[[f64; WORK_BINS]; N],
    ) -> Option<Self> {
        let tiles = (est / s.tile_samples as f64).max(1.0);
        let side = libm::pow(bounds.volume() / tiles, 1.0 / N as f64).max(MIN_TILE_R * r);
        let mut plan = Self::even(s, bounds, r, side)?;
        for i in 0..N {
            if !plan.periodic[i] && plan.n[i] > 1 {
                plan.cuts[i] = cut_by_work(
                    &work[i],
                    bounds.min[i],
                    bounds.max[i],
                    plan.n[i],
                    MIN_TILE_R * r,
                );
            }
        }
        Some(plan)
    }

    /// Evenly spaced tiles about `side` wide (at least one per axis, periodic axes even), or
    /// `None` as [`Plan::new`] says.
    fn even(s: &Sampler<N>, bounds: &Aabb<N>, r: f64, side: f64) -> Option<Self> {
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
        // A custom domain far smaller than its box (a sliver along a diagonal) would tile
        // the box into millions of empty tiles, each scheduled: past 2^20 tiles it runs as
        // one grid, which the memory budget then admits or refuses at once.
        let tiles = n.iter().map(|&c| c as f64).product::<f64>();
        if matches!(s.shape, poisson_geom::domain::Shape::Custom(_)) && tiles > MAX_CUSTOM_TILES {
            return None;
        }
        Some(Self {
            bounds: *bounds,
            n,
            periodic: s.periodic,
            radius: r,
            cuts: core::array::from_fn(|_| Vec::new()),
        })
    }

    /// The coordinate of tile boundary `k` along `axis` (boundary `n` is the bounds' max).
    pub(super) fn edge(&self, axis: usize, k: usize) -> f64 {
        let (lo, hi) = (self.bounds.min[axis], self.bounds.max[axis]);
        if k == self.n[axis] {
            hi
        } else if k > 0 && !self.cuts[axis].is_empty() {
            self.cuts[axis][k - 1]
        } else {
            lo + (hi - lo) * k as f64 / self.n[axis] as f64
        }
    }

    /// The tile holding `p` (a point of the bounds): on each axis the `k` with
    /// `edge(k) <= p < edge(k + 1)`, found among the same edges as [`Plan::tile_box`]'s.
    pub(super) fn tile_of(&self, p: &[f64; N]) -> [usize; N] {
        core::array::from_fn(|i| {
            let (mut lo, mut hi) = (0, self.n[i]);
            // The last k in 0..n with edge(k) <= p (edge(0) is the bounds' min).
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if self.edge(i, mid) <= p[i] {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        })
    }

    /// The box of tile `c`, half-open like the domain's.
    pub(super) fn tile_box(&self, c: &[usize; N]) -> Aabb<N> {
        Aabb {
            min: core::array::from_fn(|i| self.edge(i, c[i])),
            max: core::array::from_fn(|i| self.edge(i, c[i] + 1)),
        }
    }

    /// Wraps `p` into the bounds on periodic axes, as the one-grid run does.
    pub(super) fn wrap(&self, p: &mut [f64; N]) {
        let extent = self.bounds.extent();
        for i in 0..N {
            if self.periodic[i] {
                p[i] = wrap_coord(p[i], self.bounds.min[i], self.bounds.max[i], extent[i]);
            }
        }
    }

    /// Tiles in one row (every axis but the last).
    pub(super) fn row_tiles(&self) -> usize {
        self.n[..N - 1].iter().product()
    }

    /// The coordinates of tile `t` of row `row` (axis 0 fastest).
    pub(super) fn coords(&self, row: usize, t: usize) -> [usize; N] {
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
    pub(super) fn index_in_row(&self, c: &[usize; N]) -> usize {
        let mut t = 0;
        for i in (0..N - 1).rev() {
            t = t * self.n[i] + c[i];
        }
        t
    }
}

/// The `n - 1` inner edges that cut `lo..hi` into `n` parts of about equal work (`work`
/// summed in equal slices, linear within a slice), each part at least `min_w` wide (`n`
/// parts of `min_w` fit: [`Plan::even`] counted them so). Even cuts where there is no work.
fn cut_by_work(work: &[f64], lo: f64, hi: f64, n: usize, min_w: f64) -> Vec<f64> {
    let total: f64 = work.iter().sum();
    let slice = (hi - lo) / work.len() as f64;
    let mut cuts: Vec<f64> = Vec::with_capacity(n - 1);
    let (mut below, mut bin) = (0.0f64, 0usize);
    for k in 1..n {
        let x = if total > 0.0 && total.is_finite() {
            let goal = total * k as f64 / n as f64;
            while bin + 1 < work.len() && below + work[bin] < goal {
                below += work[bin];
                bin += 1;
            }
            let within = if work[bin] > 0.0 {
                ((goal - below) / work[bin]).clamp(0.0, 1.0)
            } else {
                0.0
            };
            lo + (bin as f64 + within) * slice
        } else {
            lo + (hi - lo) * k as f64 / n as f64
        };
        cuts.push(x);
    }
    // No part narrower than min_w: push cuts up from the low end, then down from the high.
    let mut prev = lo;
    for c in &mut cuts {
        *c = c.max(prev + min_w);
        prev = *c;
    }
    let mut next = hi;
    for c in cuts.iter_mut().rev() {
        *c = c.min(next - min_w);
        next = *c;
    }
    cuts
}

/// A tile's generator seed, from the run's seed and the tile's index (SplitMix64's finaliser
/// over both, so neighbouring tiles get unrelated streams).
pub(super) fn tile_seed(seed: u64, index: u64) -> u64 {
    let mut z = seed ^ index.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Where a tile's candidates may go, and which of its samples grow on: the tile, and the
/// parts of its neighbours that come later up to [`GROW_R`] (candidates) and [`ACTIVE_R`]
/// (growing samples) radii from it.
#[derive(Debug, Clone)]
pub(super) struct Region<const N: usize> {
    pub(super) tile: Aabb<N>,
    later_or_own: Vec<bool>,
    grow: f64,
    active: f64,
}

impl<const N: usize> Region<N> {
    pub(super) fn new(tile: &Aabb<N>, later_or_own: Vec<bool>, r: f64) -> Self {
        Self {
            tile: *tile,
            later_or_own,
            grow: GROW_R * r,
            active: ACTIVE_R * r,
        }
    }

    /// The neighbour holding `p` as a base-3 code, if `p` is within `reach` of the tile on
    /// every axis.
    #[inline]
    fn code(&self, p: &[f64; N], reach: f64) -> Option<usize> {
        let mut code = 0;
        let mut mult = 1;
        for i in 0..N {
            let digit = if p[i] < self.tile.min[i] {
                if p[i] < self.tile.min[i] - reach {
                    return None;
                }
                0
            } else if p[i] >= self.tile.max[i] {
                if p[i] >= self.tile.max[i] + reach {
                    return None;
                }
                2
            } else {
                1
            };
            code += digit * mult;
            mult *= 3;
        }
        Some(code)
    }

    /// Per axis, how far below and above the tile candidates may go.
    pub(super) fn reach(&self) -> [[f64; 2]; N] {
        let mut out = [[0.0; 2]; N];
        for (code, &ok) in self.later_or_own.iter().enumerate() {
            if !ok {
                continue;
            }
            let mut rem = code;
            for side in out.iter_mut() {
                match rem % 3 {
                    0 => side[0] = self.grow,
                    2 => side[1] = self.grow,
                    _ => {}
                }
                rem /= 3;
            }
        }
        out
    }

    /// Whether a candidate may go to `p`.
    #[inline]
    pub(super) fn allows(&self, p: &[f64; N]) -> bool {
        self.code(p, self.grow)
            .is_some_and(|c| self.later_or_own[c])
    }

    /// Whether a sample at `p` grows on.
    #[inline]
    pub(super) fn grows(&self, p: &[f64; N]) -> bool {
        self.code(p, self.active)
            .is_some_and(|c| self.later_or_own[c])
    }
}

#[cfg(test)]
mod tests {
    use super::cut_by_work;

    /// Work that rises 16-fold along the axis (a gradient field's `r^-2` from 2r to r/2) is
    /// cut into parts of equal work: narrow where it is dense, and never below the width.
    #[test]
    fn cuts_share_the_work_and_keep_the_width() {
        let bins: Vec<f64> = (0..64)
            .map(|b| {
                let x = (b as f64 + 0.5) / 64.0;
                let r = 2.0 - 1.5 * x;
                1.0 / (r * r)
            })
            .collect();
        let cuts = cut_by_work(&bins, 0.0, 1.0, 6, 0.05);
        assert_eq!(cuts.len(), 5);
        let edges: Vec<f64> = core::iter::once(0.0)
            .chain(cuts.iter().copied())
            .chain(core::iter::once(1.0))
            .collect();
        let widths: Vec<f64> = edges.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(widths.iter().all(|&w| w >= 0.05 - 1e-12), "{widths:?}");
        assert!(
            widths.windows(2).all(|w| w[1] < w[0]),
            "denser is narrower: {widths:?}"
        );
        // The work of each part, from the bins, within 5% of a sixth.
        let total: f64 = bins.iter().sum();
        for w in edges.windows(2) {
            let share: f64 = bins
                .iter()
                .enumerate()
                .map(|(b, v)| {
                    let (lo, hi) = (b as f64 / 64.0, (b + 1) as f64 / 64.0);
                    v * ((hi.min(w[1]) - lo.max(w[0])).max(0.0) * 64.0)
                })
                .sum();
            assert!(
                (share / total - 1.0 / 6.0).abs() < 0.05 / 6.0,
                "{share} of {total}"
            );
        }
        // A width that binds: every part at least that wide, all of them inside.
        let tight = cut_by_work(&bins, 0.0, 1.0, 6, 0.16);
        let mut prev = 0.0;
        for &c in tight.iter().chain(core::iter::once(&1.0)) {
            assert!(c - prev >= 0.16 - 1e-12, "{tight:?}");
            prev = c;
        }
        // No work at all: even cuts.
        let even = cut_by_work(&[0.0; 64], 2.0, 4.0, 4, 0.1);
        assert_eq!(even, vec![2.5, 3.0, 3.5]);
    }
}
