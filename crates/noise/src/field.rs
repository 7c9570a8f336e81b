//! The energy of a binary pattern under a kernel, kept incrementally (one splat per change),
//! and the pattern's tightest cluster and largest void, found through per-tile minima and a
//! tournament tree over the tiles.
//!
//! Why splats and not an FFT per step (as the `blue-noise` crate does): a change moves the
//! energy of the kernel's footprint only (121 pixels for sigma 1.5), against n log n for a
//! whole-image convolution; the search for the extreme then touches the few tiles the
//! footprint meets and walks the tree up from them, so a step costs about a thousand integer
//! operations at any size.

use crate::kernel::Kernel;
use crate::shape::Shape;

/// Bits of a key that hold the pixel's tie-break priority (a mask holds at most 2^24 pixels).
pub(crate) const PRIO_BITS: u32 = 24;
const PRIO_MASK: u64 = (1 << PRIO_BITS) - 1;
const NONE: u64 = u64::MAX;

/// A binary pattern on the torus and its energy: `energy[i]` is the kernel summed over the
/// pattern's pixels at their offsets from `i` (its own weight included when `i` is set).
#[derive(Clone)]
pub(crate) struct Field<'k> {
    shape: Shape,
    kernel: &'k Kernel,
    /// Each tap's offset in the flat index, for pixels whose footprint does not wrap.
    delta: Vec<isize>,
    pub energy: Vec<u64>,
    pub on: Vec<bool>,
}

impl<'k> Field<'k> {
    /// An empty pattern (zero energy everywhere).
    pub(crate) fn new(shape: Shape, kernel: &'k Kernel) -> Self {
        let (w, h) = (shape.len(0) as isize, shape.len(1) as isize);
        let delta = kernel
            .taps
            .iter()
            .map(|t| t.d[0] + w * (t.d[1] + h * t.d[2]))
            .collect();
        let n = shape.pixels();
        Self {
            shape,
            kernel,
            delta,
            energy: vec![0; n],
            on: vec![false; n],
        }
    }

    /// Sets pixel `i` if it is clear, clears it if it is set, and moves the energy of its
    /// footprint by the kernel.
    pub(crate) fn toggle(&mut self, i: usize) {
        let add = !self.on[i];
        self.on[i] = add;
        let c = self.shape.coords(i);
        let r = self.kernel.radius;
        let inside = (0..3).all(|a| {
            let len = self.shape.len(a) as isize;
            c[a] as isize >= r[a] && c[a] as isize + r[a] < len
        });
        if inside {
            for (tap, &d) in self.kernel.taps.iter().zip(&self.delta) {
                let j = (i as isize + d) as usize;
                if add {
                    self.energy[j] += tap.w;
                } else {
                    self.energy[j] -= tap.w;
                }
            }
            return;
        }
        for tap in &self.kernel.taps {
            let mut q = [0usize; 3];
            for a in 0..3 {
                let len = self.shape.len(a) as isize;
                q[a] = (c[a] as isize + tap.d[a]).rem_euclid(len) as usize;
            }
            let j = self.shape.index(q);
            if add {
                self.energy[j] += tap.w;
            } else {
                self.energy[j] -= tap.w;
            }
        }
    }
}

/// The tiles the search keeps a minimum for.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tiles {
    pub side: [usize; 3],
    pub count: [usize; 3],
}

impl Tiles {
    /// Tiles of about 256 pixels: 256 in 1D, 16x16 in 2D, 8x8x8 for a volume and 8x8x2 for
    /// a spatiotemporal mask (whose footprint is a slice's disk and a pixel's column).
    pub(crate) fn new(shape: &Shape, spatiotemporal: bool) -> Self {
        let want = match (shape.axes(), spatiotemporal) {
            (1, _) => [256, 1, 1],
            (2, _) => [16, 16, 1],
            (_, false) => [8, 8, 8],
            (_, true) => [8, 8, 2],
        };
        let side: [usize; 3] = std::array::from_fn(|a| want[a].min(shape.len(a)));
        let count = std::array::from_fn(|a| shape.len(a).div_ceil(side[a]));
        Self { side, count }
    }

    fn total(&self) -> usize {
        self.count.iter().product()
    }

    /// Appends to `out` the tiles that `kernel`'s footprint around pixel coordinates `c`
    /// meets (each once).
    pub(crate) fn touched(
        &self,
        shape: &Shape,
        kernel: &Kernel,
        c: [usize; 3],
        out: &mut Vec<usize>,
    ) {
        out.clear();
        for reach in &kernel.reach {
            let axis: [Vec<usize>; 3] = std::array::from_fn(|a| {
                let len = shape.len(a) as isize;
                let mut t: Vec<usize> = (reach.lo[a]..=reach.hi[a])
                    .map(|d| (c[a] as isize + d).rem_euclid(len) as usize / self.side[a])
                    .collect();
                t.sort_unstable();
                t.dedup();
                t
            });
            for &tz in &axis[2] {
                for &ty in &axis[1] {
                    for &tx in &axis[0] {
                        out.push(tx + self.count[0] * (ty + self.count[1] * tz));
                    }
                }
            }
        }
        out.sort_unstable();
        out.dedup();
    }
}

/// The extreme pixel of one side of the pattern: the largest void (the clear pixel of least
/// energy) or the tightest cluster (the set pixel of most energy). Ties go to the pixel of
/// lower priority, a random permutation, so no direction of the torus is favoured.
pub(crate) struct Extreme {
    /// Clusters (`true`) or voids (`false`).
    set: bool,
    leaves: usize,
    tree: Vec<u64>,
    tiles: Tiles,
}

impl Extreme {
    /// The search for one side, over every tile of `field`.
    pub(crate) fn new(set: bool, tiles: Tiles, field: &Field<'_>, prio: &[u32]) -> Self {
        let leaves = tiles.total().next_power_of_two();
        let mut e = Self {
            set,
            leaves,
            tree: vec![NONE; 2 * leaves],
            tiles,
        };
        for t in 0..tiles.total() {
            e.tree[leaves + t] = e.tile_min(t, field, prio);
        }
        for i in (1..leaves).rev() {
            e.tree[i] = e.tree[2 * i].min(e.tree[2 * i + 1]);
        }
        e
    }

    fn tile_min(&self, t: usize, field: &Field<'_>, prio: &[u32]) -> u64 {
        let s = &field.shape;
        let (cx, cy) = (self.tiles.count[0], self.tiles.count[1]);
        let tc = [t % cx, (t / cx) % cy, t / (cx * cy)];
        let lo: [usize; 3] = std::array::from_fn(|a| tc[a] * self.tiles.side[a]);
        let hi: [usize; 3] = std::array::from_fn(|a| (lo[a] + self.tiles.side[a]).min(s.len(a)));
        let mut best = NONE;
        for z in lo[2]..hi[2] {
            for y in lo[1]..hi[1] {
                let row = s.index([0, y, z]);
                for i in row + lo[0]..row + hi[0] {
                    if field.on[i] == self.set {
                        let key = (field.energy[i] << PRIO_BITS) | u64::from(prio[i]);
                        best = best.min(if self.set { !key } else { key });
                    }
                }
            }
        }
        best
    }

    /// Recomputes the minima of `tiles` after a change there.
    pub(crate) fn refresh(&mut self, tiles: &[usize], field: &Field<'_>, prio: &[u32]) {
        for &t in tiles {
            let mut i = self.leaves + t;
            self.tree[i] = self.tile_min(t, field, prio);
            while i > 1 {
                i /= 2;
                self.tree[i] = self.tree[2 * i].min(self.tree[2 * i + 1]);
            }
        }
    }

    /// The priority of the extreme pixel, `None` when this side is empty.
    pub(crate) fn top(&self) -> Option<u32> {
        let key = self.tree[1];
        if key == NONE {
            return None;
        }
        let key = if self.set { !key } else { key };
        Some((key & PRIO_MASK) as u32)
    }
}
