//! The grids of a variable-radius run: one level per radius class, so that a conflict test
//! costs a few cells per level whatever the ratio `r_max / r_min`.
//!
//! A sample of radius `r` has class `c = floor(log2(r / r_min))` (capped at the top class),
//! so every sample of class `c` or below has a radius below `R_c = r_min * 2^(c + 1)`.
//! Level `c` is a grid of cells of side at least `R_c` with two lists per cell: `own`, the
//! samples of class exactly `c`, and `all`, the samples of class `c` or below.
//!
//! Samples `p`, `q` conflict when `|p - q| < max(r(p), r(q))`. For a candidate `q` of class
//! `c` that test needs
//! - the samples of class `c` or below within `R_c` (their radius and `r(q)` are both
//!   below it): the `all` lists of level `c`, at most 3 cells (4 with rounding) an axis;
//! - for each level `l > c`, the samples of class `l` within `R_l` (`r(q) < R_c <= R_l`):
//!   the `own` lists of level `l`, again a few cells an axis.
//!
//! So a test reads `O(3^d * levels)` cells, with `levels = log2(r_max / r_min) + 1`, instead of
//! `(r_max / r_min)^d` cells of one grid of side `r_min`; a list holds only samples that can
//! be that close, so the points read stay bounded in smooth fields. The `all` lists cost one
//! link per sample per level at or above its own.

use crate::grid::{CellMap, Cells, Geom};
use poisson_geom::domain::Aabb;

/// Cells a span holds at most: a range of `2 reach` over cells of side at least
/// `reach / 3.25` (the gather's reach), plus one for rounding.
const SPAN: usize = 8;

/// Candidates lie within this many parent radii of the parent (the shell is `[r, 2r)`; the
/// surface variant pushes out to `2r` at most), with a margin for rounding.
pub(super) const GATHER_REACH: f64 = 2.001;

/// A cell range along one axis, or every cell of a short periodic axis.
#[derive(Clone, Copy)]
struct Span {
    cells: [u64; SPAN],
    len: usize,
}

impl Span {
    const EMPTY: Self = Self {
        cells: [0; SPAN],
        len: 0,
    };
}

struct Level<const N: usize> {
    geom: Geom<N>,
    /// Upper bound on the radius of every sample of this class or below.
    reach: f64,
    own: Cells<N>,
    all: Cells<N>,
    /// Samples of this class.
    count: usize,
}

/// The samples of a variable-radius run and their level grids: the conflict index of the
/// bigger-disks rule (samples p and q conflict when `|p - q| < max(r(p), r(q))`), which the
/// sampler grows and `poisson-measure` reuses to count a set's conflicts.
pub struct Levels<const N: usize> {
    levels: Vec<Level<N>>,
    /// Periodic axes and their periods, for the toroidal distance.
    periodic: [bool; N],
    extent: [f64; N],
    /// Each sample and its radius, in the order placed.
    pub(super) entries: Vec<([f64; N], f64)>,
    /// `R_c` per class.
    reaches: Vec<f64>,
    inv_r_min: f64,
    next_own: Vec<u32>,
    /// Per level, the link of each sample in its `all` list (0 below the sample's class).
    next_all: Vec<Vec<u32>>,
}

/// Cells of every level together, for the memory budget.
pub(super) fn cell_count<const N: usize>(
    bounds: &Aabb<N>,
    periodic: [bool; N],
    r_min: f64,
    r_max: f64,
) -> f64 {
    let top = class_of(r_max / r_min, usize::MAX);
    (0..=top)
        .map(|c| {
            let g = Geom::new(
                bounds,
                periodic,
                reach_of(r_min, c),
                reach_of(r_min, c),
                true,
            );
            g.cell_count().map_or(f64::INFINITY, |n| n as f64)
        })
        .sum()
}

/// `R_c`, the bound on radii of class `c` and below (exact: a power of two times `r_min`).
fn reach_of(r_min: f64, c: usize) -> f64 {
    r_min * libm::ldexp(2.0, c as i32)
}

/// `floor(log2(q))` for `q >= 1`, capped at `top`: read from the exponent bits, so the bound
/// `q < 2^(class + 1)` holds exactly for the rounded quotient and hence for the radius.
fn class_of(q: f64, top: usize) -> usize {
    let e = ((q.to_bits() >> 52) & 0x7ff) as i64 - 1023;
    (e.max(0) as usize).min(top)
}

impl<const N: usize> Levels<N> {
    /// Empty levels over `bounds` for radii in `[r_min, r_max]`; a level's cells are dense
    /// while `dense_cells` allows, hashed past it.
    #[must_use]
    pub fn new(
        bounds: &Aabb<N>,
        periodic: [bool; N],
        r_min: f64,
        r_max: f64,
        dense_cells: f64,
    ) -> Self {
        let top = class_of(r_max / r_min, usize::MAX);
        let mut dense_left = dense_cells;
        let levels: Vec<Level<N>> = (0..=top)
            .rev()
            .map(|c| {
                let reach = reach_of(r_min, c);
                let geom = Geom::new(bounds, periodic, reach, reach, true);
                let cells = geom.cell_count().map_or(f64::INFINITY, |n| n as f64);
                let make = |dense: bool| {
                    if dense {
                        Cells::dense(&geom, cells as usize)
                    } else {
                        Cells::Sparse(CellMap::new())
                    }
                };
                // Coarse levels first: they are the cheapest to keep dense.
                let dense = 2.0 * cells <= dense_left;
                if dense {
                    dense_left -= 2.0 * cells;
                }
                Level {
                    own: make(dense),
                    all: make(dense),
                    geom,
                    reach,
                    count: 0,
                }
            })
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        Self {
            next_all: vec![Vec::new(); levels.len()],
            levels,
            periodic,
            extent: bounds.extent(),
            entries: Vec::new(),
            reaches: (0..=top).map(|c| reach_of(r_min, c)).collect(),
            inv_r_min: 1.0 / r_min,
            next_own: Vec::new(),
        }
    }

    /// The class of radius `r` (in `[r_min, r_max]`): a `c` with `r < R_c` (the smallest, or
    /// one above where the product rounds up to a power of two), from the exponent of
    /// `r * (1 / r_min)`, corrected where rounding fell short.
    #[inline]
    fn class(&self, r: f64) -> usize {
        let top = self.levels.len() - 1;
        let c = class_of(r * self.inv_r_min, top);
        if c < top && r >= self.reaches[c] {
            c + 1
        } else {
            c
        }
    }

    /// Adds a sample of radius `r`; returns its index.
    pub fn insert(&mut self, p: [f64; N], r: f64) -> usize {
        let idx = self.entries.len();
        let c = self.class(r);
        let lv = &mut self.levels[c];
        let cell = lv.geom.cell_of(&p);
        self.next_own.push(lv.own.get(&cell));
        lv.own.set(&cell, idx as u32 + 1);
        lv.count += 1;
        for (l, lv) in self.levels.iter_mut().enumerate() {
            if l < c {
                self.next_all[l].push(0);
                continue;
            }
            let cell = lv.geom.cell_of(&p);
            self.next_all[l].push(lv.all.get(&cell));
            lv.all.set(&cell, idx as u32 + 1);
        }
        self.entries.push((p, r));
        idx
    }

    /// Whether a sample at `q` of radius `rq` would conflict with one already placed.
    #[inline]
    #[must_use]
    pub fn conflicts(&self, q: &[f64; N], rq: f64) -> bool {
        let mut hit = false;
        self.visit(q, rq, |_| {
            hit = true;
            false
        });
        hit
    }

    /// Samples already placed that conflict with `q` of radius `rq`.
    #[must_use]
    pub fn count_conflicts(&self, q: &[f64; N], rq: f64) -> u64 {
        let mut n = 0;
        self.visit(q, rq, |_| {
            n += 1;
            true
        });
        n
    }

    /// Calls `f` with each sample that conflicts with `q` (radius `rq`), its own class first
    /// (where conflicts are likeliest), until `f` returns false.
    fn visit(&self, q: &[f64; N], rq: f64, mut f: impl FnMut(usize) -> bool) {
        let c = self.class(rq);
        let mut test = |idx: usize| {
            let (p, r) = &self.entries[idx];
            let m = rq.max(*r);
            !(self.dist2(q, p) < m * m) || f(idx)
        };
        for l in c..self.levels.len() {
            let Some((lv, heads, links)) = self.lists(l, c) else {
                continue;
            };
            if !walk(lv, heads, links, q, lv.reach, &mut test) {
                return;
            }
        }
    }

    /// The lists a query of class `c` reads at level `l >= c`: `all` at its own level, `own`
    /// above it (`None` where that level is empty).
    #[inline]
    fn lists(&self, l: usize, c: usize) -> Option<(&Level<N>, &Cells<N>, &[u32])> {
        let lv = &self.levels[l];
        if l == c {
            Some((lv, &lv.all, &self.next_all[l]))
        } else if lv.count == 0 {
            None
        } else {
            Some((lv, &lv.own, &self.next_own))
        }
    }

    /// Fills `near` with every sample that can conflict with a candidate of radius at most
    /// `rho` within `GATHER_REACH * rp` of `p` (a parent of radius `rp`): the samples `s`
    /// with `|p - s| < GATHER_REACH * rp + max(rho, r(s))`, by the triangle inequality.
    /// `rho` must be at most `1.25 rp` (the spans hold 8 cells). Not for periodic axes (the
    /// gathered coordinates are not wrapped).
    pub(super) fn gather(&self, p: &[f64; N], rp: f64, rho: f64, near: &mut Near<N>) {
        near.clear();
        let c = self.class(rp);
        let base = GATHER_REACH * rp;
        // A hair over the bounds: the candidates' tests are exact, the gather only has to
        // hold every sample they need.
        const MARGIN: f64 = 1.0 + 1e-9;
        let within2 = (base + rho) * (base + rho) * MARGIN;
        let mut keep = |idx: usize| {
            let (s, r) = &self.entries[idx];
            // No periodic axis here: the plain distance.
            let mut d2 = 0.0;
            for i in 0..N {
                let d = p[i] - s[i];
                d2 += d * d;
            }
            let cover = base + *r;
            if d2 < cover * cover * MARGIN {
                near.cover.push(*s);
                near.cover_r.push(*r);
            }
            if d2 < within2 {
                near.within.push(*s);
            }
            true
        };
        for l in c..self.levels.len() {
            let Some((lv, heads, links)) = self.lists(l, c) else {
                continue;
            };
            walk(lv, heads, links, p, base + rho.max(lv.reach), &mut keep);
        }
    }

    /// Squared distance, toroidal on periodic axes.
    #[inline]
    fn dist2(&self, a: &[f64; N], b: &[f64; N]) -> f64 {
        let mut s = 0.0;
        for i in 0..N {
            let mut d = (a[i] - b[i]).abs();
            if self.periodic[i] && d > 0.5 * self.extent[i] {
                d = self.extent[i] - d;
            }
            s += d * d;
        }
        s
    }

    /// Bytes held per sample (coordinates, radius, links), for the budget.
    pub(super) fn bytes_per_sample(&self) -> f64 {
        (8 * N + 8 + 4 + 4 * self.levels.len()) as f64
    }

    /// Samples placed so far.
    pub(super) fn count(&self) -> usize {
        self.entries.len()
    }

    /// The samples, in the order placed.
    pub(super) fn into_points(self) -> Vec<[f64; N]> {
        self.entries.into_iter().map(|(p, _)| p).collect()
    }
}

/// Calls `f` with every sample in the lists of `heads` (linked by `links`) in the cells
/// within `reach` of `q` on every axis; false once `f` said stop.
#[inline]
fn walk<const N: usize>(
    lv: &Level<N>,
    heads: &Cells<N>,
    links: &[u32],
    q: &[f64; N],
    reach: f64,
    f: &mut impl FnMut(usize) -> bool,
) -> bool {
    let mut spans = [Span::EMPTY; N];
    for i in 0..N {
        spans[i] = span(&lv.geom, i, q[i], reach);
        if spans[i].len == 0 {
            return true;
        }
    }
    let mut list = |mut j: u32| -> bool {
        while j != 0 {
            let idx = (j - 1) as usize;
            if !f(idx) {
                return false;
            }
            j = links[idx];
        }
        true
    };
    let mut at = [0usize; N];
    match heads {
        Cells::Dense { slots, strides } => {
            // The linear offset of each cell of each span, summed per cell.
            let mut offs = [[0usize; SPAN]; N];
            for i in 0..N {
                for a in 0..spans[i].len {
                    offs[i][a] = (spans[i].cells[a] * strides[i]) as usize;
                }
            }
            loop {
                let mut cell = 0;
                for i in 0..N {
                    cell += offs[i][at[i]];
                }
                if !list(slots[cell]) {
                    return false;
                }
                if !next(&mut at, &spans) {
                    return true;
                }
            }
        }
        Cells::Sparse(map) => loop {
            let mut cell = [0u64; N];
            for i in 0..N {
                cell[i] = spans[i].cells[at[i]];
            }
            if !list(map.get(&cell)) {
                return false;
            }
            if !next(&mut at, &spans) {
                return true;
            }
        },
    }
}

/// Steps `at` to the next cell of the spans, last axis fastest; false after the last.
#[inline]
fn next<const N: usize>(at: &mut [usize; N], spans: &[Span; N]) -> bool {
    let mut axis = N;
    while axis > 0 {
        axis -= 1;
        at[axis] += 1;
        if at[axis] < spans[axis].len {
            return true;
        }
        at[axis] = 0;
    }
    false
}

/// The cells along axis `i` within `reach` of `x`: wrapped on a periodic axis (every cell
/// once where the range covers the axis), clipped on the others.
#[inline]
fn span<const N: usize>(g: &Geom<N>, i: usize, x: f64, reach: f64) -> Span {
    let dims = g.dims[i];
    // Cells are at least `reach / 3.25` wide except where a whole axis is one cell (an axis
    // shorter than the level's radius), so the ends are clamped first: within a few cells
    // of the grid, truncation after adding 8 is floor (and needs no libm call), and a reach
    // of 1e18 cells cannot overflow the conversion.
    let cell = |t: f64| (t.clamp(-8.0, dims as f64 + 8.0) + 8.0) as i64 - 8;
    let lo = cell((x - reach - g.lo[i]) * g.inv_cell[i]);
    let hi = cell((x + reach - g.lo[i]) * g.inv_cell[i]);
    let mut s = Span::EMPTY;
    if g.periodic[i] {
        if hi - lo + 1 >= dims as i64 {
            // A short periodic axis (at most 8 cells): every cell, once.
            for c in 0..dims.min(SPAN as u64) {
                s.cells[s.len] = c;
                s.len += 1;
            }
            return s;
        }
        for c in lo..=hi.min(lo + SPAN as i64 - 1) {
            s.cells[s.len] = c.rem_euclid(dims as i64) as u64;
            s.len += 1;
        }
        return s;
    }
    let (lo, hi) = (lo.max(0), hi.min(dims as i64 - 1));
    debug_assert!(hi - lo < SPAN as i64, "a span of {} cells", hi - lo + 1);
    for c in lo..=hi.min(lo + SPAN as i64 - 1) {
        s.cells[s.len] = c as u64;
        s.len += 1;
    }
    s
}

/// The samples near a parent, gathered once for its candidates ([`Levels::gather`]), in
/// two lists: those whose own disk a candidate can fall in, and those within a candidate's
/// radius of it.
#[derive(Default)]
pub(super) struct Near<const N: usize> {
    cover: Vec<[f64; N]>,
    cover_r: Vec<f64>,
    within: Vec<[f64; N]>,
}

impl<const N: usize> Near<N> {
    /// Adds a sample placed near the parent (a child of it) to both lists.
    pub(super) fn push(&mut self, p: [f64; N], r: f64) {
        self.cover.push(p);
        self.cover_r.push(r);
        self.within.push(p);
    }

    fn clear(&mut self) {
        self.cover.clear();
        self.cover_r.clear();
        self.within.clear();
    }

    /// Whether `q` lies inside the disk of a gathered sample (`|q - s| < r(s)`): a conflict
    /// whatever the radius at `q`.
    #[inline]
    pub(super) fn covered(&self, q: &[f64; N]) -> bool {
        any_at(q, &self.cover, |d2, t| {
            d2 < self.cover_r[t] * self.cover_r[t]
        })
    }

    /// Whether a gathered sample lies within `rq` of `q`. Where [`Near::covered`] is false,
    /// this is the conflict test of [`Levels::conflicts`] (the same arithmetic: the square
    /// of the larger radius is the larger square).
    #[inline]
    pub(super) fn within(&self, q: &[f64; N], rq: f64) -> bool {
        let r2 = rq * rq;
        any_at(q, &self.within, |d2, _| d2 < r2)
    }
}

/// Whether `test(|q - s|^2, index)` holds for some `s` of `pts`: eight at a time without a
/// branch.
#[inline]
fn any_at<const N: usize>(
    q: &[f64; N],
    pts: &[[f64; N]],
    test: impl Fn(f64, usize) -> bool,
) -> bool {
    let n = pts.len();
    let mut j = 0;
    while j < n {
        let end = (j + 8).min(n);
        let mut any = false;
        for t in j..end {
            let p = &pts[t];
            let mut d2 = 0.0;
            for i in 0..N {
                let d = q[i] - p[i];
                d2 += d * d;
            }
            any |= test(d2, t);
        }
        if any {
            return true;
        }
        j = end;
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_bound_the_radius() {
        let r_min = 0.003;
        let lv = Levels::<2>::new(&Aabb::UNIT, [false; 2], r_min, 0.1, 1e9);
        for i in 0..10_000 {
            let r = r_min + (0.1 - r_min) * i as f64 / 9999.0;
            let c = lv.class(r);
            assert!(r < reach_of(r_min, c), "{r} in class {c}");
            assert!(c == 0 || r >= reach_of(r_min, c - 1) * 0.999_999);
        }
        assert_eq!(lv.levels.len(), 6);
    }

    #[test]
    fn the_levels_and_the_gather_find_every_conflict() {
        // Random radii and points against brute force, box and periodic.
        for periodic in [[false; 2], [true, false], [true; 2]] {
            let mut rng = crate::Rng::new(9);
            let mut lv = Levels::<2>::new(&Aabb::UNIT, periodic, 0.01, 0.3, 1e9);
            let (mut pts, mut radii) = (Vec::new(), Vec::new());
            let mut near = Near::default();
            for _ in 0..400 {
                let p = [rng.next_f64(), rng.next_f64()];
                let r = 0.01 * libm::pow(30.0, rng.next_f64());
                let brute = |q: &[f64; 2], rq: f64| {
                    pts.iter()
                        .zip(&radii)
                        .filter(|(s, rs): &(&[f64; 2], &f64)| {
                            let m: f64 = rq.max(**rs);
                            lv.dist2(q, s) < m * m
                        })
                        .count() as u64
                };
                let n = brute(&p, r);
                assert_eq!(lv.count_conflicts(&p, r), n);
                assert_eq!(lv.conflicts(&p, r), n > 0);
                if periodic == [false; 2] {
                    // Candidates around p as a parent, radius up to 1.25 r.
                    lv.gather(&p, r, 1.25 * r, &mut near);
                    for _ in 0..20 {
                        let a = core::f64::consts::TAU * rng.next_f64();
                        let d = r * (1.0 + rng.next_f64());
                        let (s, c) = libm::sincos(a);
                        let q = [p[0] + d * c, p[1] + d * s];
                        let rq = r * (0.5 + 0.75 * rng.next_f64());
                        let hit = near.covered(&q) || near.within(&q, rq);
                        assert_eq!(hit, brute(&q, rq) > 0);
                    }
                }
                lv.insert(p, r);
                pts.push(p);
                radii.push(r);
            }
            assert_eq!(lv.count(), 400);
        }
    }
}
