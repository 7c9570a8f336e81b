//! Where a run may place samples and draw darts ([`Area`]): the domain, a tile's region, the
//! box tested first and the box darts are drawn in.

use super::drive;
use super::tiling::Region;
use crate::grid::Geom;
use poisson_geom::domain::{Aabb, Shape};
use poisson_geom::error::Result;
use poisson_geom::rng::Rng;

/// Where a run places samples and draws darts.
pub(super) struct Area<const N: usize> {
    /// The domain.
    pub(super) shape: Shape<N>,
    /// In a tile's run, where candidates may go: the tile and the near part of the
    /// neighbours that come later (see `tiled.rs`); `None` in a whole-domain run.
    pub(super) region: Option<Region<N>>,
    /// A box wholly inside the domain (and the tile's region), tested first.
    pub(super) fast: Aabb<N>,
    /// Where first points and darts are drawn: the grid's box in a whole-domain run, the
    /// tile's part of the domain's bounds in a tile.
    pub(super) draw_lo: [f64; N],
    pub(super) draw_extent: [f64; N],
    /// Samples of finished neighbouring tiles held in the grid ahead of this run's own
    /// (`points[1..=halo]`): they block candidates but are neither active nor output.
    pub(super) halo: usize,
    /// In a tile, growth that runs dry is restarted from a dart until this many darts in a
    /// row fail, so every part of the tile's domain is reached; 0 in a whole-domain run.
    pub(super) reseed: usize,
    /// In a tile, the domain's seeds inside it (one per polygon part there), tried once the
    /// darts fail, so a small island is reached however little of the tile it covers.
    pub(super) seeds: Vec<[f64; N]>,
    /// In a tile of maximal mode, the box whose gaps the tile fills (its part of the
    /// domain's bounds); `None`: the whole grid's.
    pub(super) fill_box: Option<Aabb<N>>,
}

impl<const N: usize> Area<N> {
    /// The whole of `shape`, darts drawn over the grid's box; a box domain is its own fast box.
    pub(super) fn new(shape: Shape<N>, geom: &Geom<N>) -> Self {
        let fast = match &shape {
            Shape::Box(b) => *b,
            _ => Aabb::EMPTY,
        };
        Self {
            shape,
            region: None,
            fast,
            draw_lo: geom.lo,
            draw_extent: geom.extent,
            halo: 0,
            reseed: 0,
            seeds: Vec::new(),
            fill_box: None,
        }
    }

    /// Finds the starting sample (not yet inserted).
    pub(super) fn first_point(&self, rng: &mut Rng) -> Result<[f64; N]> {
        let (lo, extent) = (&self.draw_lo, &self.draw_extent);
        let shape = &self.shape;
        drive::first_point(
            || core::array::from_fn(|i| lo[i] + extent[i] * rng.next_f64()),
            |p| shape.contains(p),
        )
    }

    /// Whether a candidate lies in the domain (and in the tile, for a tile's run).
    #[inline]
    pub(super) fn inside(&self, p: &[f64; N]) -> bool {
        // Most candidates land in `fast`, a box wholly inside: the domain's box, or a tile
        // of a box domain.
        self.fast.contains(p) || self.inside_slow(p)
    }

    /// [`Self::inside`] for a candidate outside the fast box.
    #[inline(never)]
    pub(super) fn inside_slow(&self, p: &[f64; N]) -> bool {
        match &self.region {
            None => !matches!(self.shape, Shape::Box(_)) && self.shape.contains(p),
            Some(r) if r.tile.contains(p) => self.shape.contains(p),
            Some(r) => r.allows(p) && self.shape.contains(p),
        }
    }

    /// Whether [`Self::inside_slow`] costs less than a conflict test: a box or a ball
    /// domain (a few comparisons), not a polygon's or a mask's.
    #[inline]
    pub(super) fn cheap_test(&self) -> bool {
        !matches!(self.shape, Shape::Custom(_))
    }

    /// A dart uniform in the box darts are drawn in.
    #[inline]
    pub(super) fn dart(&self, rng: &mut Rng) -> [f64; N] {
        let (lo, extent) = (&self.draw_lo, &self.draw_extent);
        core::array::from_fn(|i| lo[i] + extent[i] * rng.next_f64())
    }

    /// Whether a sample at `p` becomes a parent: always in a whole-domain run, inside the
    /// region's growing part in a tile (the rest is the tile's front).
    #[inline]
    pub(super) fn grows(&self, p: &[f64; N]) -> bool {
        self.region.as_ref().is_none_or(|r| r.grows(p))
    }
}
