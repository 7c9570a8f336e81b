//! The background grid's layout ([`Layout`]): one sample per slot of side r / sqrt(d) up to
//! 3D, lists in buckets of side r beyond, chosen by dimension and the memory budget.

use super::checks::Budget;
use super::{Algorithm, SURFACE_EPS, Sampler};
use crate::grid::{CellMap, Cells, Geom, Offsets};
use poisson_geom::domain::Aabb;
use poisson_geom::error::Result;

/// The squared reach of a parent's gathered neighbourhood: a candidate lies less than 2r
/// from its parent (r(1 + eps) for the surface variant), so every sample that can conflict
/// with it lies within 3r (or r(2 + eps)); `reach2` carries the rounding margin.
pub(super) fn gather_reach2<const N: usize>(algorithm: Algorithm, g: &Geom<N>) -> f64 {
    let factor = if algorithm == Algorithm::Surface {
        2.0 + SURFACE_EPS
    } else {
        3.0
    };
    factor * factor * g.reach2
}

/// The slot grid serves dimensions up to this one; the bucket grid those above.
const MAX_SLOT_DIM: usize = 3;

/// How the grid holds samples.
pub(super) enum Layout<const N: usize> {
    /// `offs` reaches r around a candidate; `pick` reaches [`gather_reach2`] around a parent
    /// (2D only, empty otherwise), which holds every sample that can conflict with any of its
    /// candidates.
    Slot {
        slots: Cells<N>,
        offs: Offsets<N>,
        pick: Offsets<N>,
    },
    /// Buckets of side r, each a list threaded through `next`.
    Bucket { heads: Cells<N>, next: Vec<u32> },
}

impl<const N: usize> Sampler<N> {
    /// The grid: slots of side r / sqrt(d) up to 3D, buckets of side r beyond (dense while they
    /// fit the budget, hashed past it).
    pub(super) fn layout(&self, bounds: &Aabb<N>, b: &Budget) -> Result<(Geom<N>, Layout<N>)> {
        let r = self.radius;
        let budget = b.bytes as f64;
        // A slot holds one sample: initial points closer than r may share one, so buckets.
        if N <= MAX_SLOT_DIM && self.initial.is_none() {
            let side = r / (N as f64).sqrt() * (1.0 - 1.0 / 256.0);
            let geom = Geom::new(bounds, self.periodic, r, side, false);
            let cells = geom.cell_count().map_or(f64::INFINITY, |c| c as f64);
            let needed = cells * 4.0 + b.est * b.per_point;
            if needed > budget {
                return Err(b.over(needed, "background grid and samples"));
            }
            let layout = self.slot_layout(&geom);
            return Ok((geom, layout));
        }
        let geom = Geom::new(bounds, self.periodic, r, r, true);
        let cells = geom.cell_count().map_or(f64::INFINITY, |c| c as f64);
        let points = b.est * b.per_point;
        let heads = if cells * 4.0 + points <= budget.min(budget * 0.5 + points) {
            Cells::dense(&geom, cells as usize)
        } else if self.algorithm == Algorithm::Maximal {
            // Gap filling walks every cell: it needs the dense grid.
            return Err(b.over(cells * 4.0 + points, "maximal mode's dense grid"));
        } else {
            let needed = points + b.est * 4.0 * (8 * N + 4) as f64;
            if needed > budget {
                return Err(b.over(needed, "sparse grid and samples"));
            }
            Cells::Sparse(CellMap::new())
        };
        Ok((
            geom,
            Layout::Bucket {
                heads,
                next: Vec::new(),
            },
        ))
    }

    /// A tile's grid: always dense (a tile is small), never periodic (the halo holds the
    /// samples across a periodic seam, shifted by the period).
    pub(super) fn tile_layout(&self, grid: &Aabb<N>) -> (Geom<N>, Layout<N>) {
        let r = self.radius;
        // Initial points closer than r may share a slot: buckets, as in one grid.
        if N <= MAX_SLOT_DIM && self.initial.is_none() {
            let side = r / (N as f64).sqrt() * (1.0 - 1.0 / 256.0);
            let geom = Geom::new(grid, [false; N], r, side, false);
            let layout = self.slot_layout(&geom);
            return (geom, layout);
        }
        let geom = Geom::new(grid, [false; N], r, r, true);
        let cells = geom.cell_count().map_or(usize::MAX, |c| c as usize);
        let heads = Cells::dense(&geom, cells);
        (
            geom,
            Layout::Bucket {
                heads,
                next: Vec::new(),
            },
        )
    }

    /// The slot layout over `geom`: dense slots, the conflict offsets and (2D) the gather window.
    fn slot_layout(&self, geom: &Geom<N>) -> Layout<N> {
        let cells = geom.cell_count().map_or(usize::MAX, |c| c as usize);
        let slots = Cells::dense(geom, cells);
        let strides = match &slots {
            Cells::Dense { strides, .. } => *strides,
            Cells::Sparse(_) => [0; N],
        };
        let offs = Offsets::new(geom, &strides);
        let pick = if N == 2 {
            Offsets::within(geom, &strides, gather_reach2(self.algorithm, geom), false)
        } else {
            Offsets::default()
        };
        Layout::Slot { slots, offs, pick }
    }
}
