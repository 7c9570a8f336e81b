//! A void-and-cluster run's starting point, shared by the CPU loop ([`crate::generate`]) and
//! a device that runs the loop itself (the `noise` shader of `poisson-gpu`): the kernel's
//! taps, the tie-break priorities, the prototype pattern and the tiles. Two runs from one
//! plan that each find the exact extreme at every step give the same ranks, whatever search
//! they use: every energy is an integer sum and every tie is broken by priority.

use crate::error::{NoiseError, Result};
use crate::field::Tiles;
use crate::kernel::Kernel;
use crate::mask::Mask;
use crate::settings::{Kind, Settings};
use crate::shape::Shape;
use poisson_geom::rng::Rng;

/// The prototype's share of the pixels (Ulichney starts from a sparse random pattern: 10%).
const PROTOTYPE_SHARE: usize = 10;

/// The most swaps the prototype makes, per pixel (it settles in far fewer; this only bounds
/// the loop).
const SWAPS_PER_PIXEL: usize = 4;

/// One offset of the kernel's footprint and its weight (2^16 at the centre).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tap {
    /// The offset along x, y and z (0 on axes the mask lacks).
    pub offset: [i32; 3],
    /// The weight.
    pub weight: u64,
}

/// A box of offsets (inclusive, per axis) that holds taps: the tiles a change at a pixel
/// touches are those that meet one of the plan's boxes around it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reach {
    /// The least offset per axis.
    pub lo: [i32; 3],
    /// The greatest offset per axis.
    pub hi: [i32; 3],
}

/// The starting point of a void-and-cluster run: see the module's documentation.
pub struct Plan {
    pub(crate) shape: Shape,
    pub(crate) kernel: Kernel,
    pub(crate) tiles: Tiles,
    /// Each pixel's tie-break priority, a random permutation.
    pub(crate) prio: Vec<u32>,
    /// The pixel of each priority (the inverse of `prio`).
    pub(crate) order: Vec<u32>,
    /// The prototype's pixels, before relaxing.
    pub(crate) prototype: Vec<u32>,
}

impl Plan {
    /// The plan of the scalar mask `settings` describes (the same draws as always: the
    /// priorities first, then the prototype).
    #[must_use]
    pub fn new(settings: &Settings) -> Self {
        let shape = settings.shape;
        let st = settings.kind == Kind::Stbn;
        let kernel = if st {
            Kernel::spatiotemporal(&shape, settings.sigma, settings.time_sigma)
        } else {
            Kernel::gaussian(&shape, settings.sigma)
        };
        let n = shape.pixels();
        let mut rng = Rng::new(settings.seed);
        let mut order: Vec<u32> = (0..n as u32).collect();
        rng.shuffle(&mut order);
        let mut prio = vec![0u32; n];
        for (p, &i) in order.iter().enumerate() {
            prio[i as usize] = p as u32;
        }
        let ones = (n / PROTOTYPE_SHARE).max(1);
        let mut pick: Vec<u32> = (0..n as u32).collect();
        rng.shuffle(&mut pick);
        pick.truncate(ones);
        Self {
            shape,
            kernel,
            tiles: Tiles::new(&shape, st),
            prio,
            order,
            prototype: pick,
        }
    }

    /// The mask's shape.
    #[must_use]
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// The kernel's taps, the centre among them; no two land on the same pixel.
    #[must_use]
    pub fn taps(&self) -> Vec<Tap> {
        self.kernel
            .taps
            .iter()
            .map(|t| Tap {
                offset: t.d.map(|d| d as i32),
                weight: t.w,
            })
            .collect()
    }

    /// The boxes that hold the taps.
    #[must_use]
    pub fn reach(&self) -> Vec<Reach> {
        self.kernel
            .reach
            .iter()
            .map(|r| Reach {
                lo: r.lo.map(|d| d as i32),
                hi: r.hi.map(|d| d as i32),
            })
            .collect()
    }

    /// The largest energy a pixel can have: every tap's weight summed.
    #[must_use]
    pub fn most_energy(&self) -> u64 {
        self.kernel.taps.iter().map(|t| t.w).sum()
    }

    /// The tiles the searches keep a minimum for: their side and their count, per axis.
    #[must_use]
    pub fn tiles(&self) -> ([usize; 3], [usize; 3]) {
        (self.tiles.side, self.tiles.count)
    }

    /// Each pixel's tie-break priority, a permutation of `0..n`: among pixels of equal energy
    /// the largest void is the one of least priority, the tightest cluster the one of most.
    #[must_use]
    pub fn priorities(&self) -> &[u32] {
        &self.prio
    }

    /// The pixel of each priority.
    #[must_use]
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    /// The prototype's pixels (a tenth of them, at least one), before relaxing.
    #[must_use]
    pub fn prototype(&self) -> &[u32] {
        &self.prototype
    }

    /// The most swaps the prototype's relaxation makes before it stops anyway.
    #[must_use]
    pub fn most_swaps(&self) -> usize {
        self.shape.pixels() * SWAPS_PER_PIXEL
    }

    /// The mask of a run: `removed` the prototype's pixels in the order the shrinking phase
    /// removed them (tightest cluster first), `added` the others in the order the growing
    /// phases set them (largest void first).
    ///
    /// # Errors
    /// [`NoiseError::Mismatch`](crate::NoiseError::Mismatch) when the two lists are not
    /// together every pixel once.
    pub fn ranks(&self, removed: &[u32], added: &[u32]) -> Result<Mask> {
        let n = self.shape.pixels();
        if removed.len() + added.len() != n {
            return Err(NoiseError::Mismatch {
                what: "mask",
                detail: format!(
                    "{} pixels removed and {} added for {} pixels",
                    removed.len(),
                    added.len(),
                    self.shape
                ),
            });
        }
        let mut ranks = vec![u32::MAX; n];
        // `removed` is in removal order: the last removed is rank 0.
        for (k, &i) in removed.iter().rev().chain(added).enumerate() {
            if let Some(r) = ranks.get_mut(i as usize) {
                *r = k as u32;
            }
        }
        Mask::from_ranks(self.shape, ranks)
    }
}
