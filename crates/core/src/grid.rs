//! The background grid shared by every algorithm.
//!
//! Two layouts, chosen by dimension:
//! - **slot grid** (d <= 3): Bridson's grid of cell side at most r/sqrt(d), so a cell holds at
//!   most one sample; a query visits a precomputed list of cell offsets, every offset whose cell
//!   can hold a point closer than r (about ceil(sqrt(d)) cells each way, corners pruned), nearest
//!   first. Dense `u32` per cell.
//! - **bucket grid** (d >= 4): cells of side at least r, each a linked list of samples, so a
//!   conflict is at most one cell away on each axis; a query walks the 3^d neighbourhood
//!   depth-first and prunes every cell farther than r from the candidate. A fixed window of
//!   r/sqrt(d) cells grows as (2 ceil(sqrt d) + 1)^d and is hopeless from 5D up; this one visits
//!   about sum_j C(d, j) V_j cells. Dense heads while they fit the memory budget, an
//!   open-addressing hash of cell coordinates beyond it.
//!
//! Both layouts size cells to divide each extent exactly, which keeps periodic seams exact.

use poisson_geom::cells::ulp;
use poisson_geom::domain::Aabb;

/// Extra reach added to every pruning test, so that rounding in cell assignment can never
/// hide a conflict: a relative 2^-20 of r plus 16 ulps of the coordinates.
fn margin(r: f64, magnitude: f64) -> f64 {
    r * (1.0 / (1u64 << 20) as f64) + 16.0 * ulp(magnitude.max(r))
}

/// The linear index of cell `c` in a dense grid with these strides.
#[inline]
pub(crate) fn linear<const N: usize>(c: &[u64; N], strides: &[u64; N]) -> u64 {
    (0..N).map(|i| c[i] * strides[i]).sum()
}

/// Cell layout and coordinate arithmetic.
#[derive(Debug, Clone)]
pub(crate) struct Geom<const N: usize> {
    pub lo: [f64; N],
    pub hi: [f64; N],
    pub extent: [f64; N],
    pub cell: [f64; N],
    pub inv_cell: [f64; N],
    pub dims: [u64; N],
    pub periodic: [bool; N],
    pub any_periodic: bool,
    pub r2: f64,
    /// `(r + margin)^2`, the pruning threshold.
    pub reach2: f64,
}

impl<const N: usize> Geom<N> {
    /// Cells of side at most `side` (slot) or at least `side` (bucket), dividing each extent.
    pub fn new(b: &Aabb<N>, periodic: [bool; N], r: f64, side: f64, at_least: bool) -> Self {
        let extent = b.extent();
        let mut dims = [1u64; N];
        let mut cell = [0.0; N];
        for i in 0..N {
            let n = extent[i] / side;
            let n = if at_least { n.floor() } else { n.ceil() };
            // Saturating float-to-int conversion; the budget check rejects huge counts.
            dims[i] = (n as u64).max(1);
            cell[i] = extent[i] / dims[i] as f64;
        }
        let m = r + margin(r, b.magnitude());
        Self {
            lo: b.min,
            hi: b.max,
            extent,
            cell,
            inv_cell: core::array::from_fn(|i| 1.0 / cell[i]),
            dims,
            periodic,
            any_periodic: periodic.iter().any(|&p| p),
            r2: r * r,
            reach2: m * m,
        }
    }

    /// Number of cells, or `None` past u128 (never for a budgeted grid).
    pub fn cell_count(&self) -> Option<u128> {
        self.dims
            .iter()
            .try_fold(1u128, |acc, &d| acc.checked_mul(u128::from(d)))
    }

    /// The cell holding `p` (clamped into the grid).
    #[inline]
    pub fn cell_of(&self, p: &[f64; N]) -> [u64; N] {
        // `as u64` truncates toward zero and saturates (negative and NaN give 0), which is
        // floor for the non-negative offsets here and avoids a libm call per axis.
        core::array::from_fn(|i| {
            (((p[i] - self.lo[i]) * self.inv_cell[i]) as u64).min(self.dims[i] - 1)
        })
    }

    /// The cell at offset `o` from cell `c`: wrapped on periodic axes, `None` past the edge
    /// of the others.
    #[inline]
    pub fn neighbour(&self, c: &[u64; N], o: &[i64; N]) -> Option<[u64; N]> {
        let mut n = [0u64; N];
        for i in 0..N {
            let v = c[i] as i64 + o[i];
            let dims = self.dims[i] as i64;
            n[i] = if (0..dims).contains(&v) {
                v as u64
            } else if self.periodic[i] {
                v.rem_euclid(dims) as u64
            } else {
                return None;
            };
        }
        Some(n)
    }

    /// Squared distance, toroidal on periodic axes.
    #[inline]
    pub fn dist2(&self, a: &[f64; N], b: &[f64; N]) -> f64 {
        let mut s = 0.0;
        for i in 0..N {
            let mut d = (a[i] - b[i]).abs();
            if self.any_periodic && self.periodic[i] && d > 0.5 * self.extent[i] {
                d = self.extent[i] - d;
            }
            s += d * d;
        }
        s
    }

    /// Wraps periodic coordinates of `p` into `[lo, hi)`; a no-op on other axes.
    #[inline]
    pub fn wrap(&self, p: &mut [f64; N]) {
        if !self.any_periodic {
            return;
        }
        for i in 0..N {
            if self.periodic[i] {
                p[i] = wrap_coord(p[i], self.lo[i], self.hi[i], self.extent[i]);
            }
        }
    }
}

/// `x` wrapped into `[lo, hi)` on an axis of period `extent = hi - lo`.
#[inline]
pub(crate) fn wrap_coord(x: f64, lo: f64, hi: f64, extent: f64) -> f64 {
    if x >= lo && x < hi {
        return x;
    }
    let mut t = (x - lo).rem_euclid(extent);
    if !(t < extent) {
        t = 0.0;
    }
    let x = lo + t;
    // lo + t can round up to hi: that is the seam, the same point as lo.
    if x >= hi { lo } else { x }
}

/// Open-addressing map from cell coordinates to a `u32` (0 = absent). Lookups only ever
/// depend on keys, never on iteration order, so results are the same on every platform.
#[derive(Debug, Clone)]
pub(crate) struct CellMap<const N: usize> {
    keys: Vec<[u64; N]>,
    vals: Vec<u32>,
    len: usize,
    mask: usize,
}

impl<const N: usize> CellMap<N> {
    pub fn new() -> Self {
        let cap = 1024;
        Self {
            keys: vec![[0; N]; cap],
            vals: vec![0; cap],
            len: 0,
            mask: cap - 1,
        }
    }

    #[inline]
    fn hash(key: &[u64; N]) -> usize {
        let mut h: u64 = 0x243F_6A88_85A3_08D3;
        for &k in key {
            h = (h ^ k).wrapping_mul(0x9E37_79B9_7F4A_7C15);
            h ^= h >> 29;
        }
        h as usize
    }

    #[inline]
    pub fn get(&self, key: &[u64; N]) -> u32 {
        let mut i = Self::hash(key) & self.mask;
        loop {
            let v = self.vals[i];
            if v == 0 {
                return 0;
            }
            if self.keys[i] == *key {
                return v;
            }
            i = (i + 1) & self.mask;
        }
    }

    pub fn set(&mut self, key: [u64; N], val: u32) {
        if 2 * (self.len + 1) > self.keys.len() {
            self.grow();
        }
        let mut i = Self::hash(&key) & self.mask;
        loop {
            if self.vals[i] == 0 {
                self.keys[i] = key;
                self.vals[i] = val;
                self.len += 1;
                return;
            }
            if self.keys[i] == key {
                self.vals[i] = val;
                return;
            }
            i = (i + 1) & self.mask;
        }
    }

    fn grow(&mut self) {
        let cap = self.keys.len() * 2;
        let keys = core::mem::replace(&mut self.keys, vec![[0; N]; cap]);
        let vals = core::mem::replace(&mut self.vals, vec![0; cap]);
        self.mask = cap - 1;
        self.len = 0;
        for (k, v) in keys.into_iter().zip(vals) {
            if v != 0 {
                self.set(k, v);
            }
        }
    }
}

/// Cell storage: `index + 1` of a sample (slot grid) or of a list head (bucket grid).
#[derive(Debug, Clone)]
pub(crate) enum Cells<const N: usize> {
    Dense { slots: Vec<u32>, strides: [u64; N] },
    Sparse(CellMap<N>),
}

impl<const N: usize> Cells<N> {
    pub fn dense(g: &Geom<N>, count: usize) -> Self {
        let mut strides = [0u64; N];
        let mut s = 1u64;
        for i in (0..N).rev() {
            strides[i] = s;
            s = s.saturating_mul(g.dims[i]);
        }
        Self::Dense {
            slots: vec![0; count],
            strides,
        }
    }

    #[inline]
    pub fn get(&self, c: &[u64; N]) -> u32 {
        match self {
            Self::Dense { slots, strides } => {
                let idx: u64 = linear(c, strides);
                slots[idx as usize]
            }
            Self::Sparse(m) => m.get(c),
        }
    }

    #[inline]
    pub fn set(&mut self, c: &[u64; N], v: u32) {
        match self {
            Self::Dense { slots, strides } => {
                let idx: u64 = linear(c, strides);
                slots[idx as usize] = v;
            }
            Self::Sparse(m) => m.set(*c, v),
        }
    }
}

/// Precomputed neighbourhood of the slot grid.
#[derive(Debug, Clone)]
pub(crate) struct Offsets<const N: usize> {
    /// Cell offsets, nearest first.
    pub offsets: Vec<[i64; N]>,
    /// The same offsets as deltas of the dense linear index.
    pub deltas: Vec<isize>,
    /// Largest |offset| on each axis.
    pub reach: [u64; N],
}

impl<const N: usize> Default for Offsets<N> {
    /// No offsets at all.
    fn default() -> Self {
        Self {
            offsets: Vec::new(),
            deltas: Vec::new(),
            reach: [0; N],
        }
    }
}

impl<const N: usize> Offsets<N> {
    /// Whether every offset from cell `c` stays inside a grid of `dims` cells, so the dense
    /// index deltas apply without wrapping or bounds checks per axis.
    #[inline]
    pub fn fits(&self, c: &[u64; N], dims: &[u64; N]) -> bool {
        (0..N).all(|i| c[i] >= self.reach[i] && c[i] + self.reach[i] < dims[i])
    }

    /// Every offset whose cell can hold a point closer than r to a point of cell 0, nearest
    /// first.
    pub fn new(g: &Geom<N>, strides: &[u64; N]) -> Self {
        Self::within(g, strides, g.reach2, true)
    }

    /// Every offset whose cell can hold a point closer than `sqrt(reach2)` to a point of cell
    /// 0 (the closest approach of two cells `d` apart on an axis is `(|d| - 1) * cell`):
    /// nearest first when `sorted`, in row-major order (the order of memory) otherwise.
    pub fn within(g: &Geom<N>, strides: &[u64; N], reach2: f64, sorted: bool) -> Self {
        // Never wider than the grid itself: a radius many times the domain (a periodic box
        // far narrower than r) would otherwise overflow the cell count.
        let reach: [u64; N] = core::array::from_fn(|i| {
            let r = reach2.sqrt();
            ((r * g.inv_cell[i]).ceil() as u64).clamp(1, g.dims[i])
        });
        let mut offsets: Vec<([i64; N], f64)> = Vec::new();
        let mut cur = [0i64; N];
        Self::collect(g, &reach, reach2, 0, 0.0, &mut cur, &mut offsets);
        if sorted {
            // Nearest centre first (the cells likeliest to hold a conflict: a face
            // neighbour before a corner one, though both touch cell 0), then closest approach.
            let centre2 = |o: &[i64; N]| -> f64 {
                (0..N)
                    .map(|i| (o[i] as f64 * g.cell[i]) * (o[i] as f64 * g.cell[i]))
                    .sum()
            };
            offsets.sort_by(|a, b| {
                centre2(&a.0)
                    .total_cmp(&centre2(&b.0))
                    .then(a.1.total_cmp(&b.1))
                    .then(a.0.cmp(&b.0))
            });
        }
        let deltas = offsets
            .iter()
            .map(|(o, _)| (0..N).map(|i| o[i] as isize * strides[i] as isize).sum())
            .collect();
        Self {
            offsets: offsets.into_iter().map(|(o, _)| o).collect(),
            deltas,
            reach,
        }
    }

    fn collect(
        g: &Geom<N>,
        reach: &[u64; N],
        reach2: f64,
        axis: usize,
        acc: f64,
        cur: &mut [i64; N],
        out: &mut Vec<([i64; N], f64)>,
    ) {
        if axis == N {
            out.push((*cur, acc));
            return;
        }
        let r = reach[axis] as i64;
        for d in -r..=r {
            let gap = (d.unsigned_abs().saturating_sub(1)) as f64 * g.cell[axis];
            let acc2 = acc + gap * gap;
            if acc2 < reach2 {
                cur[axis] = d;
                Self::collect(g, reach, reach2, axis + 1, acc2, cur, out);
            }
        }
    }
}
