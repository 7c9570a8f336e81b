//! The accepted samples in their background grid ([`Store`]): the grid's layout, insertion
//! and the queries (the conflict test, a parent's gathered neighbourhood, the bucket walks).

use super::buffers::{Gathered, RECENT, Recent, gather_min_k};
use super::checks::Budget;
use super::layout::{Layout, gather_reach2};
use super::{Algorithm, Sampler};
use crate::grid::{Cells, Geom, linear};
use poisson_geom::domain::Aabb;
use poisson_geom::error::Result;

/// The accepted samples and the background grid that finds them near a point.
pub(super) struct Store<const N: usize> {
    /// The grid's geometry: bounds, cells, the squared radius and its reach.
    pub(super) geom: Geom<N>,
    /// Slots or buckets.
    pub(super) layout: Layout<N>,
    /// Index 0 is a sentinel at infinity: slot value v reads `points[v]` unchecked.
    pub(super) points: Vec<[f64; N]>,
}

/// Squared Euclidean distance, for sets with no periodic axis (else [`Geom::dist2`]).
#[inline]
pub(super) fn euclid2<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    (0..N).map(|i| (a[i] - b[i]) * (a[i] - b[i])).sum()
}

impl<const N: usize> Store<N> {
    /// The store of a whole-domain run over `bounds`: slots of side r / sqrt(d) up to 3D,
    /// buckets of side r beyond (dense while they fit the budget, hashed past it).
    pub(super) fn new(s: &Sampler<N>, bounds: &Aabb<N>, b: &Budget) -> Result<Self> {
        let (geom, layout) = s.layout(bounds, b)?;
        Ok(Self::with(geom, layout))
    }

    /// The store of a tile's run, whose grid covers `grid`: always dense (a tile is small),
    /// never periodic (the halo holds the samples across a periodic seam, shifted by the
    /// period). Its point list has room for `halo` samples and a quarter more than the
    /// tile's expected count, so it is not copied as it grows.
    pub(super) fn for_tile(s: &Sampler<N>, grid: &Aabb<N>, halo: usize) -> Self {
        let (geom, layout) = s.tile_layout(grid);
        let mut store = Self::with(geom, layout);
        let expected = s.tile_samples.min(1 << 20);
        store.points.reserve(halo + expected + expected / 4);
        store
    }

    fn with(geom: Geom<N>, layout: Layout<N>) -> Self {
        Self {
            geom,
            layout,
            points: vec![[f64::INFINITY; N]],
        }
    }

    /// The gathered neighbourhood buffers this layout needs: one entry per cell of the 2D
    /// window (a slot holds at most one sample), on from k = [`gather_min_k`].
    pub(super) fn gathered(&self, s: &Sampler<N>) -> Gathered<N> {
        let mut gathered = Gathered {
            points: Vec::new(),
            len: 0,
            ids: Vec::new(),
            on: false,
        };
        if let Layout::Slot { pick, .. } = &self.layout
            && !pick.offsets.is_empty()
        {
            gathered.on = s.k >= gather_min_k(s.algorithm);
            gathered.points = vec![[0.0; N]; pick.offsets.len()];
            gathered.ids = vec![0; pick.offsets.len()];
        }
        gathered
    }

    /// Puts `p` in the grid and the point list; its index among the samples.
    pub(super) fn place(&mut self, p: [f64; N]) -> usize {
        let idx = self.points.len() - 1;
        let c = self.geom.cell_of(&p);
        match &mut self.layout {
            Layout::Slot { slots, .. } => slots.set(&c, idx as u32 + 1),
            Layout::Bucket { heads, next } => {
                next.push(heads.get(&c));
                heads.set(&c, idx as u32 + 1);
            }
        }
        self.points.push(p);
        idx
    }

    /// Collects into `out` every sample within [`gather_reach2`] of `parent`: a superset of
    /// the samples that can conflict with any of its candidates (triangle inequality; the
    /// margin in `reach2` covers rounding). False when the layout has no window (bucket grid).
    pub(super) fn gather(
        &self,
        parent: &[f64; N],
        algorithm: Algorithm,
        out: &mut Gathered<N>,
    ) -> bool {
        let Layout::Slot {
            slots: Cells::Dense { slots, strides },
            pick,
            ..
        } = &self.layout
        else {
            return false;
        };
        let g = &self.geom;
        let lim = gather_reach2(algorithm, g);
        let c = g.cell_of(parent);
        let ids: &mut [u32] = &mut out.ids;
        let slots: &[u32] = slots;
        // Two passes without a data-dependent branch: the occupied cells of the window
        // (occupancy is a coin flip a branch would mispredict), then the samples among them
        // within reach of the parent.
        let mut n = 0;
        if pick.fits(&c, &g.dims) {
            let base = linear(&c, strides);
            let base = base as isize;
            for &d in &pick.deltas {
                let v = slots[(base + d) as usize];
                ids[n] = v;
                n += usize::from(v != 0);
            }
        } else {
            for o in &pick.offsets {
                let Some(cell) = g.neighbour(&c, o) else {
                    continue;
                };
                let idx = linear(&cell, strides);
                let v = slots[idx as usize];
                ids[n] = v;
                n += usize::from(v != 0);
            }
        }
        let near: &mut [[f64; N]] = &mut out.points;
        let points: &[[f64; N]] = &self.points;
        let mut m = 0;
        if g.any_periodic {
            for &v in &ids[..n] {
                let q = points[v as usize];
                near[m] = q;
                m += usize::from(g.dist2(parent, &q) < lim);
            }
        } else {
            for &v in &ids[..n] {
                let q = points[v as usize];
                near[m] = q;
                m += usize::from(euclid2(parent, &q) < lim);
            }
        }
        out.len = m;
        true
    }

    /// Whether some accepted sample is closer than r to `p`.
    #[inline]
    pub(super) fn conflicts(&self, p: &[f64; N]) -> bool {
        self.blocker(p).is_some()
    }

    /// [`Self::conflicts`] for a parent's candidates: the samples that blocked its recent
    /// candidates are tested first (a parent's candidates mostly fall to the same few
    /// neighbours), then the grid; a sample the grid finds joins them. The answer is the
    /// grid's own: a remembered sample is in the grid, so it blocks only what the grid's
    /// test would block.
    #[inline]
    pub(super) fn conflicts_recent(&self, p: &[f64; N], recent: &mut Recent<N>) -> bool {
        let g = &self.geom;
        let mut hit = false;
        if g.any_periodic {
            for q in &recent.points {
                hit |= g.dist2(p, q) < g.r2;
            }
        } else {
            for q in &recent.points {
                hit |= euclid2(p, q) < g.r2;
            }
        }
        if hit {
            return true;
        }
        let Some(q) = self.blocker(p) else {
            return false;
        };
        recent.points[recent.next] = q;
        recent.next = (recent.next + 1) % RECENT;
        true
    }

    /// The conflict test: a sample closer than r to `p`, if there is one. Kept out of line:
    /// inlined into the growth loop it was measured 9% slower in 3D (the walk's near-border
    /// path then left it instead).
    #[inline(never)]
    fn blocker(&self, p: &[f64; N]) -> Option<[f64; N]> {
        let g = &self.geom;
        let c = g.cell_of(p);
        match &self.layout {
            Layout::Slot { slots, offs, .. } => {
                if let Cells::Dense { slots: s, strides } = slots
                    && offs.fits(&c, &g.dims)
                {
                    let base = linear(&c, strides);
                    // An occupied own cell is a conflict without a distance: its
                    // diagonal is shorter than r.
                    let own = s[base as usize];
                    if own != 0 {
                        return Some(self.points[own as usize]);
                    }
                    let base = base as isize;
                    // An empty slot reads the sentinel at infinity, so the only branch
                    // is the (rarely taken) conflict exit: occupancy itself is a coin
                    // flip that a branch would mispredict.
                    for &d in &offs.deltas {
                        let q = &self.points[s[(base + d) as usize] as usize];
                        if g.dist2(p, q) < g.r2 {
                            return Some(*q);
                        }
                    }
                    return None;
                }
                let mut found = None;
                self.near_any(p, first_within(g, p, &mut found));
                found
            }
            Layout::Bucket { heads, next } => {
                let (lists, lens) = self.bucket_lists(p, &c);
                if let Cells::Dense { slots, strides } = heads {
                    let v = if N <= 4 {
                        self.walk4(strides, &lists, &lens, |at| {
                            self.first_in_bucket(slots[at], next, |q| self.within_r(p, q))
                        })
                    } else {
                        self.walk_dense(slots, strides, next, &lists, &lens, p)
                    };
                    return match v {
                        0 => None,
                        v => Some(self.points[v as usize]),
                    };
                }
                let (mut cur, mut found) = ([0u64; N], None);
                let mut hit = first_within(g, p, &mut found);
                self.visit(heads, next, &lists, &lens, 0, 0.0, &mut cur, &mut hit);
                drop(hit);
                found
            }
        }
    }

    /// The conflict walk of the dense bucket grid: depth first over the axes, as
    /// [`Self::visit`], without recursion and with the linear cell index built as it goes.
    /// The index of the first sample found closer than r to `p`, or 0 for none.
    fn walk_dense(
        &self,
        heads: &[u32],
        strides: &[u64; N],
        next: &[u32],
        lists: &[[(u64, f64); 3]; N],
        lens: &[usize; N],
        p: &[f64; N],
    ) -> u32 {
        let g = &self.geom;
        let reach2 = g.reach2;
        let mut pos = [0usize; N];
        let mut acc = [0.0f64; N];
        let mut lin = [0u64; N];
        let mut axis = 0;
        loop {
            if pos[axis] < lens[axis] {
                let (cell, gap2) = lists[axis][pos[axis]];
                pos[axis] += 1;
                let (acc0, lin0) = if axis == 0 {
                    (0.0, 0)
                } else {
                    (acc[axis - 1], lin[axis - 1])
                };
                let sum = acc0 + gap2;
                if sum < reach2 {
                    let at = lin0 + cell * strides[axis];
                    if axis + 1 == N {
                        let v =
                            self.first_in_bucket(heads[at as usize], next, |q| self.within_r(p, q));
                        if v != 0 {
                            return v;
                        }
                    } else {
                        acc[axis] = sum;
                        lin[axis] = at;
                        axis += 1;
                        pos[axis] = 0;
                    }
                }
            } else if axis == 0 {
                return 0;
            } else {
                axis -= 1;
            }
        }
    }

    /// The first sample of the bucket list starting at `head` for which `pred` holds, or 0:
    /// the leaf of every bucket walk (the conflict test's and `near_any`'s). Always inlined:
    /// it is their innermost loop.
    #[inline(always)]
    fn first_in_bucket(
        &self,
        head: u32,
        next: &[u32],
        mut pred: impl FnMut(&[f64; N]) -> bool,
    ) -> u32 {
        let mut v = head;
        while v != 0 {
            if pred(&self.points[v as usize]) {
                return v;
            }
            v = next[v as usize - 1];
        }
        0
    }

    /// Whether `q` is closer than r to `p`: the conflict test's predicate.
    #[inline(always)]
    fn within_r(&self, p: &[f64; N], q: &[f64; N]) -> bool {
        self.geom.dist2(p, q) < self.geom.r2
    }

    /// [`Self::walk_dense`] for up to four axes, as four nested loops (the missing leading
    /// axes are one cell with no gap): the same cells in the same order (axis 0 outermost,
    /// as [`Self::visit`]), the same sums of gaps (adding a zero is exact). Each cell's
    /// linear index goes to `leaf`; the first non-zero answer is returned, or 0. The nested
    /// loops keep the walk's state in registers, where the general walk indexes arrays by
    /// its axis; in 4D that was 742 instructions and 17 mispredicted branches a conflict
    /// test (cachegrind), most of the run.
    #[inline(always)]
    fn walk4(
        &self,
        strides: &[u64; N],
        lists: &[[(u64, f64); 3]; N],
        lens: &[usize; N],
        mut leaf: impl FnMut(usize) -> u32,
    ) -> u32 {
        const ONE: [(u64, f64); 1] = [(0, 0.0)];
        let reach2 = self.geom.reach2;
        let pad = 4 - N.min(4);
        let axis = |i: usize| -> (&[(u64, f64)], u64) {
            if i < pad {
                (&ONE, 0)
            } else {
                (&lists[i - pad][..lens[i - pad]], strides[i - pad])
            }
        };
        let ((l0, s0), (l1, s1), (l2, s2), (l3, s3)) = (axis(0), axis(1), axis(2), axis(3));
        for &(c0, a0) in l0 {
            if !(a0 < reach2) {
                continue;
            }
            let b0 = c0 * s0;
            for &(c1, g1) in l1 {
                let a1 = a0 + g1;
                if !(a1 < reach2) {
                    continue;
                }
                let b1 = b0 + c1 * s1;
                for &(c2, g2) in l2 {
                    let a2 = a1 + g2;
                    if !(a2 < reach2) {
                        continue;
                    }
                    let b2 = b1 + c2 * s2;
                    for &(c3, g3) in l3 {
                        if !(a2 + g3 < reach2) {
                            continue;
                        }
                        let v = leaf((b2 + c3 * s3) as usize);
                        if v != 0 {
                            return v;
                        }
                    }
                }
            }
        }
        0
    }

    /// Whether `pred` holds for some accepted sample that can be within r of `p` (every
    /// sample closer than r is offered; farther ones may be).
    pub(super) fn near_any(&self, p: &[f64; N], mut pred: impl FnMut(&[f64; N]) -> bool) -> bool {
        let g = &self.geom;
        let c = g.cell_of(p);
        match &self.layout {
            Layout::Slot { slots, offs, .. } => {
                if let Cells::Dense { slots: s, strides } = slots
                    && offs.fits(&c, &g.dims)
                {
                    // Inside the grid the offsets are index deltas, in the same order: no
                    // wrapping or bounds per axis (maximal mode's cover tests in 3D spent
                    // 90% of the run in the per-axis path). Empty slots are skipped by a
                    // branch: offering the sentinel instead was measured slower, the
                    // predicate costing more than the mispredictions.
                    let base = linear(&c, strides) as isize;
                    for &d in &offs.deltas {
                        let v = s[(base + d) as usize];
                        if v != 0 && pred(&self.points[v as usize]) {
                            return true;
                        }
                    }
                    return false;
                }
                for o in &offs.offsets {
                    let Some(n) = g.neighbour(&c, o) else {
                        continue;
                    };
                    let v = slots.get(&n);
                    if v != 0 && pred(&self.points[v as usize]) {
                        return true;
                    }
                }
                false
            }
            Layout::Bucket { heads, next } => {
                let (lists, lens) = self.bucket_lists(p, &c);
                if N <= 4
                    && let Cells::Dense { slots, strides } = heads
                {
                    // The nested loops, in the recursive walk's order (maximal mode's
                    // cover tests with initial points spent half their time recursing).
                    // `pred` goes in through a closure: passed as `&mut pred` the leaf was
                    // measured 15% slower in 4D maximal mode.
                    let found = self.walk4(strides, &lists, &lens, |at| {
                        self.first_in_bucket(slots[at], next, |q| pred(q))
                    });
                    return found != 0;
                }
                let mut cur = [0u64; N];
                self.visit(heads, next, &lists, &lens, 0, 0.0, &mut cur, &mut pred)
            }
        }
    }

    /// Per axis of the bucket grid: the cell of `p` and each neighbour closer than r, with the
    /// squared gap to it. Always inlined: returned by value from a call, its lists were a
    /// `memcpy` per conflict test (5% of a 4D run's instructions under cachegrind).
    #[inline(always)]
    fn bucket_lists(&self, p: &[f64; N], c: &[u64; N]) -> ([[(u64, f64); 3]; N], [usize; N]) {
        let g = &self.geom;
        let mut lists = [[(0u64, 0.0f64); 3]; N];
        let mut lens = [0usize; N];
        for i in 0..N {
            let cell_lo = g.lo[i] + c[i] as f64 * g.cell[i];
            let f = (p[i] - cell_lo).max(0.0);
            let (gl, gr) = (f * f, (g.cell[i] - f).max(0.0) * (g.cell[i] - f).max(0.0));
            let dims = g.dims[i];
            lists[i][0] = (c[i], 0.0);
            let mut len = 1;
            let left = if c[i] > 0 {
                Some(c[i] - 1)
            } else if g.periodic[i] && dims > 1 {
                Some(dims - 1)
            } else {
                None
            };
            let right = if c[i] + 1 < dims {
                Some(c[i] + 1)
            } else if g.periodic[i] && dims > 1 {
                Some(0)
            } else {
                None
            };
            if let Some(l) = left.filter(|_| gl < g.reach2) {
                lists[i][len] = (l, gl);
                len += 1;
            }
            if let Some(rc) = right.filter(|_| gr < g.reach2) {
                if len == 2 && lists[i][1].0 == rc {
                    lists[i][1].1 = lists[i][1].1.min(gr);
                } else {
                    lists[i][len] = (rc, gr);
                    len += 1;
                }
            }
            lens[i] = len;
        }
        (lists, lens)
    }

    #[expect(clippy::too_many_arguments, reason = "a recursive walk over the axes")]
    fn visit(
        &self,
        heads: &Cells<N>,
        next: &[u32],
        lists: &[[(u64, f64); 3]; N],
        lens: &[usize; N],
        axis: usize,
        acc: f64,
        cur: &mut [u64; N],
        hit: &mut impl FnMut(&[f64; N]) -> bool,
    ) -> bool {
        let g = &self.geom;
        if axis == N {
            return self.first_in_bucket(heads.get(cur), next, |q| hit(q)) != 0;
        }
        for &(cell, gap2) in &lists[axis][..lens[axis]] {
            let acc2 = acc + gap2;
            if acc2 < g.reach2 {
                cur[axis] = cell;
                if self.visit(heads, next, lists, lens, axis + 1, acc2, cur, hit) {
                    return true;
                }
            }
        }
        false
    }
}

/// A predicate for the sparse walks: whether `q` is within r of `p`, recording in `found` the
/// sample that was (the walks stop at the first).
fn first_within<'a, const N: usize>(
    g: &'a Geom<N>,
    p: &'a [f64; N],
    found: &'a mut Option<[f64; N]>,
) -> impl FnMut(&[f64; N]) -> bool + 'a {
    move |q| {
        let hit = g.dist2(p, q) < g.r2;
        if hit {
            *found = Some(*q);
        }
        hit
    }
}

#[cfg(test)]
mod tests;
