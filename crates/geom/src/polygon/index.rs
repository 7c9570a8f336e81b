//! An index of a polygon's edges, built once: a grid over the polygon's box whose cells are
//! each *clean* (no edge's box meets the closed cell, so every ring's crossing parity is the
//! same all over it: those parities are stored) or *boundary* (the edges whose boxes meet
//! the closed cell are listed).
//!
//! A point in a clean cell is answered from the cell. A point `p` in a boundary cell walks
//! along its row to the nearest clean cell's side `q` (right, or to the grid's right side,
//! where every parity is even; or left, where fewer edges lie that way). Each ring's parity at `p` is its parity at `q` changed by
//! the edges whose term of the ray test differs between `p` and `q`; such an edge crosses
//! the segment `pq`, so it is listed in a cell of the walk, and each term is decided by the
//! same exact predicate as the edge-by-edge test ([`super::rings::in_ring`]). Summed step by step
//! over the walk's cells (each step's segment lies in its closed cell), the differences
//! telescope, so no edge needs to be counted once only. The answer is therefore the
//! edge-by-edge test's for every point, on an edge, a vertex or a cell's side included.
//! The cells' coordinates are one function of their index ([`EdgeGrid::side`]), used both to
//! place points and to list edges, so the two agree bit for bit.

use super::exact::orient;
use crate::domain::Aabb;

/// Polygons with fewer edges are tested edge by edge.
const MIN_EDGES: usize = 64;
/// About this many cells per edge, at most [`MAX_CELLS`]: on the 177-country map at
/// r = 0.5 degrees, 16 gave fewer edge tests than 4 or 8 at about the same speed
/// (`cargo run --release -p poisson-core --example polygon`).
const CELLS_PER_EDGE: usize = 16;
const MAX_CELLS: usize = 1 << 22;
/// The most rings one query tracks; a point where more change parity is tested edge by edge.
const MAX_RINGS: usize = 24;

/// A cell's state.
const OUTSIDE: u8 = 0;
const INSIDE: u8 = 1;
const BOUNDARY: u8 = 2;
/// A boundary cell whose walk goes left: fewer edges lie between it and the clean cell on
/// its left than on its right.
const BOUNDARY_LEFT: u8 = 3;

/// One edge of a ring, `a -> b`.
#[derive(Debug, Clone, Copy)]
struct Edge {
    a: [f64; 2],
    b: [f64; 2],
    ring: u32,
}

impl Edge {
    /// The edge's term in the ray test of [`super::rings::in_ring`]: it spans `p`'s y (half-open)
    /// and crosses the ray from `p` towards +x.
    #[inline]
    fn crosses(&self, p: &[f64; 2]) -> bool {
        let (a, b) = (&self.a, &self.b);
        if (a[1] > p[1]) == (b[1] > p[1]) {
            return false;
        }
        let o = orient(a, b, p);
        (b[1] > a[1] && o > 0) || (b[1] < a[1] && o < 0)
    }

    /// Whether the edge's term differs between `(x0, y)` and `(x1, y)`, `x0 <= x1`.
    #[inline]
    fn flips(&self, x0: f64, x1: f64, y: f64) -> bool {
        let (a, b) = (&self.a, &self.b);
        if (a[1] > y) == (b[1] > y) {
            return false;
        }
        // Wholly left of both points (neither counts) or wholly right (both do).
        if a[0].max(b[0]) < x0 || a[0].min(b[0]) > x1 {
            return false;
        }
        self.crosses(&[x0, y]) != self.crosses(&[x1, y])
    }
}

/// The rings whose parity is odd, as a small set (toggled as a walk crosses their edges).
struct Rings {
    ids: [u32; MAX_RINGS],
    len: usize,
}

impl Rings {
    fn new() -> Self {
        Self {
            ids: [0; MAX_RINGS],
            len: 0,
        }
    }

    /// Flips `ring`'s parity; false when the set is full.
    fn toggle(&mut self, ring: u32) -> bool {
        if let Some(i) = self.ids[..self.len].iter().position(|&r| r == ring) {
            self.len -= 1;
            self.ids[i] = self.ids[self.len];
            return true;
        }
        if self.len == MAX_RINGS {
            return false;
        }
        self.ids[self.len] = ring;
        self.len += 1;
        true
    }

    fn as_slice(&self) -> &[u32] {
        &self.ids[..self.len]
    }
}

/// The grid's geometry: cell `i` on an axis spans `[side(i), side(i + 1))`.
#[derive(Debug, Clone)]
struct EdgeGrid {
    lo: [f64; 2],
    hi: [f64; 2],
    step: [f64; 2],
    dims: [usize; 2],
}

impl EdgeGrid {
    /// The lower side of cell `i` on `axis`; `hi` for `i == dims`. Nondecreasing in `i`.
    #[inline]
    fn side(&self, axis: usize, i: usize) -> f64 {
        if i >= self.dims[axis] {
            self.hi[axis]
        } else {
            self.lo[axis] + i as f64 * self.step[axis]
        }
    }

    /// The cell on `axis` holding `x`: `side(i) <= x < side(i + 1)`, clamped to the grid.
    #[inline]
    fn cell(&self, axis: usize, x: f64) -> usize {
        let n = self.dims[axis];
        // Truncation is the floor here (a negative guess saturates to 0); no libm call.
        let guess = (x - self.lo[axis]) / self.step[axis];
        let mut i = (guess as usize).min(n - 1);
        while i > 0 && x < self.side(axis, i) {
            i -= 1;
        }
        while i + 1 < n && x >= self.side(axis, i + 1) {
            i += 1;
        }
        i
    }

    /// The cells on `axis` whose closed span meets `[lo, hi]`.
    fn span(&self, axis: usize, lo: f64, hi: f64) -> core::ops::Range<usize> {
        let mut first = self.cell(axis, lo);
        while first > 0 && self.side(axis, first) >= lo {
            first -= 1;
        }
        while first < self.dims[axis] && self.side(axis, first + 1) < lo {
            first += 1;
        }
        let last = self.cell(axis, hi);
        if first > last || self.side(axis, last) > hi {
            return 0..0;
        }
        first..last + 1
    }
}

/// The index: cells, their states, their edges and the odd rings of the clean ones.
#[derive(Debug, Clone)]
pub(super) struct EdgeIndex {
    grid: EdgeGrid,
    /// Per cell (row by row): [`OUTSIDE`], [`INSIDE`], [`BOUNDARY`] or [`BOUNDARY_LEFT`].
    state: Vec<u8>,
    /// Per cell, where its edges start in `lists` (one entry more than cells).
    starts: Vec<u32>,
    /// Each boundary cell's edges, ascending.
    lists: Vec<u32>,
    /// Per cell, where its odd rings start in `odd` (one entry more than cells): empty for a
    /// boundary cell.
    odd_starts: Vec<u32>,
    odd: Vec<u32>,
    /// The edges in the polygon's order: parts, rings, vertices.
    edges: Vec<Edge>,
    /// Per ring, its part; per part, its first (outer) ring.
    ring_part: Vec<u32>,
    part_ring: Vec<u32>,
}

impl EdgeIndex {
    /// The index of `parts` (open rings) over `bounds` and every ring's box, or `None` for a polygon too small
    /// to need one or whose box the grid cannot resolve (extents outside 1e-150..1e150).
    pub(super) fn build(parts: &[Vec<Vec<[f64; 2]>>], bounds: &Aabb<2>) -> Option<Self> {
        let mut edges = Vec::new();
        let (mut ring_part, mut part_ring) = (Vec::new(), Vec::new());
        for (pi, part) in parts.iter().enumerate() {
            part_ring.push(ring_part.len() as u32);
            for r in part {
                let ring = ring_part.len() as u32;
                ring_part.push(pi as u32);
                edges.extend(super::rings::edges(r).map(|(a, b)| Edge { a: *a, b: *b, ring }));
            }
        }
        // Over every ring, holes included: a hole may reach past its outer ring (the walk's
        // right end must lie right of every edge), and the grid must hold the polygon's box.
        let (mut lo, mut hi) = (bounds.min, bounds.max);
        for e in &edges {
            for v in [e.a, e.b] {
                for i in 0..2 {
                    lo[i] = lo[i].min(v[i]);
                    hi[i] = hi[i].max(v[i].next_up());
                }
            }
        }
        let w = [hi[0] - lo[0], hi[1] - lo[1]];
        let mag = lo.iter().chain(&hi).fold(0.0f64, |m, x| m.max(x.abs()));
        let resolvable = w.iter().all(|&x| x > 1e-150 && x < 1e150) && mag < 1e150;
        if edges.len() < MIN_EDGES || edges.len() > u32::MAX as usize / 4 || !resolvable {
            return None;
        }
        let cells = (edges.len() * CELLS_PER_EDGE).min(MAX_CELLS);
        let nx = ((cells as f64 * w[0] / w[1]).sqrt().ceil() as usize).clamp(1, cells);
        let ny = cells.div_ceil(nx).clamp(1, cells);
        let grid = EdgeGrid {
            lo,
            hi,
            step: [w[0] / nx as f64, w[1] / ny as f64],
            dims: [nx, ny],
        };
        let mut index = Self {
            grid,
            state: Vec::new(),
            starts: Vec::new(),
            lists: Vec::new(),
            odd_starts: Vec::new(),
            odd: Vec::new(),
            edges,
            ring_part,
            part_ring,
        };
        index.list_edges();
        index.classify();
        index.choose_walks();
        Some(index)
    }

    /// Lists each edge in every cell its box meets (closed), in edge order per cell.
    fn list_edges(&mut self) {
        let g = &self.grid;
        let nx = g.dims[0];
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(self.edges.len() * 2);
        for (id, e) in self.edges.iter().enumerate() {
            let xs = g.span(0, e.a[0].min(e.b[0]), e.a[0].max(e.b[0]));
            let ys = g.span(1, e.a[1].min(e.b[1]), e.a[1].max(e.b[1]));
            for j in ys {
                for i in xs.clone() {
                    pairs.push(((j * nx + i) as u32, id as u32));
                }
            }
        }
        let cells = nx * g.dims[1];
        // Pairs are in edge order, so each cell's list comes out ascending.
        let (starts, lists) = crate::cells::cell_lists(cells, &pairs);
        self.state = (0..cells)
            .map(|c| {
                if starts[c + 1] > starts[c] {
                    BOUNDARY
                } else {
                    OUTSIDE
                }
            })
            .collect();
        self.starts = starts;
        self.lists = lists;
    }

    /// Finds each clean cell's odd rings by a walk from each row's right end (where every
    /// parity is even) along the row's lower side, and its state from them.
    fn classify(&mut self) {
        let [nx, ny] = self.grid.dims;
        let mut odd_starts = Vec::with_capacity(nx * ny + 1);
        odd_starts.push(0u32);
        let mut flat: Vec<u32> = Vec::new();
        // One row's snapshots, right to left, then stored left to right.
        let mut row: Vec<u32> = Vec::new();
        let mut row_ends: Vec<usize> = Vec::with_capacity(nx);
        for j in 0..ny {
            let y = self.grid.side(1, j);
            let mut odd: Vec<u32> = Vec::new();
            row.clear();
            row_ends.clear();
            for i in (0..nx).rev() {
                let c = j * nx + i;
                if self.state[c] == BOUNDARY {
                    let (x0, x1) = (self.grid.side(0, i), self.grid.side(0, i + 1));
                    for &id in self.list(c) {
                        let e = &self.edges[id as usize];
                        if e.flips(x0, x1, y) {
                            match odd.iter().position(|&r| r == e.ring) {
                                Some(k) => {
                                    odd.swap_remove(k);
                                }
                                None => odd.push(e.ring),
                            }
                        }
                    }
                } else {
                    self.state[c] = if self.inside(&odd) { INSIDE } else { OUTSIDE };
                    let from = row.len();
                    row.extend_from_slice(&odd);
                    row[from..].sort_unstable();
                }
                row_ends.push(row.len());
            }
            // row_ends[k] closes cell nx - 1 - k; its snapshot starts where k - 1 closed.
            for k in (0..nx).rev() {
                let from = if k == 0 { 0 } else { row_ends[k - 1] };
                flat.extend_from_slice(&row[from..row_ends[k]]);
                odd_starts.push(flat.len() as u32);
            }
        }
        self.odd_starts = odd_starts;
        self.odd = flat;
    }

    /// Marks the boundary cells whose walk to a clean cell crosses fewer listed edges going
    /// left than going right (the right walk may end at the grid's side; the left one needs
    /// a clean cell, as the grid's left side can hold vertices).
    fn choose_walks(&mut self) {
        let [nx, ny] = self.grid.dims;
        let mut right = vec![0usize; nx];
        for j in 0..ny {
            let row = j * nx;
            for i in (0..nx).rev() {
                let (c, len) = (row + i, self.list(row + i).len());
                right[i] = match self.state[c] {
                    BOUNDARY if i + 1 < nx => len + right[i + 1],
                    BOUNDARY => len,
                    _ => 0,
                };
            }
            let mut left = usize::MAX;
            for i in 0..nx {
                let c = row + i;
                if self.state[c] < BOUNDARY {
                    left = 0;
                    continue;
                }
                left = left.saturating_add(self.list(c).len());
                // The right walk counts a clean cell's 0 past its end; both count this cell.
                let r = right[i];
                if left < r {
                    self.state[c] = BOUNDARY_LEFT;
                }
            }
        }
    }

    #[inline]
    fn list(&self, cell: usize) -> &[u32] {
        &self.lists[self.starts[cell] as usize..self.starts[cell + 1] as usize]
    }

    /// Whether rings of these parities make a point inside: some part's outer ring is odd
    /// and none of its holes is ([`super::in_part`] for every part).
    fn inside(&self, odd: &[u32]) -> bool {
        odd.iter().any(|&r| {
            let part = self.ring_part[r as usize];
            self.part_ring[part as usize] == r
                && !odd
                    .iter()
                    .any(|&h| h != r && self.ring_part[h as usize] == part)
        })
    }

    /// The odd rings at `p` (in the polygon's box), or `None` where more than
    /// [`MAX_RINGS`] change parity on the walk.
    fn odd_rings(&self, p: &[f64; 2]) -> Option<Rings> {
        let g = &self.grid;
        let (i, j) = (g.cell(0, p[0]), g.cell(1, p[1]));
        let nx = g.dims[0];
        let mut rings = Rings::new();
        let mut c = i;
        if self.state[j * nx + c] == BOUNDARY_LEFT {
            // Left to the clean cell's right side, where its parities hold too (no edge meets
            // the closed cell).
            let mut x1 = p[0];
            loop {
                let x0 = g.side(0, c);
                if !self.cross(&mut rings, j * nx + c, x0, x1, p[1]) {
                    return None;
                }
                x1 = x0;
                c -= 1;
                if self.state[j * nx + c] < BOUNDARY {
                    break;
                }
            }
            return self.add_snapshot(rings, j * nx + c);
        }
        let mut x0 = p[0];
        while c < nx && self.state[j * nx + c] >= BOUNDARY {
            let x1 = g.side(0, c + 1);
            if !self.cross(&mut rings, j * nx + c, x0, x1, p[1]) {
                return None;
            }
            x0 = x1;
            c += 1;
        }
        if c < nx {
            return self.add_snapshot(rings, j * nx + c);
        }
        Some(rings)
    }

    /// Toggles in `rings` the ring of each edge listed in `cell` that the stretch from `x0`
    /// to `x1` at height `y` crosses; false once `rings` is full.
    fn cross(&self, rings: &mut Rings, cell: usize, x0: f64, x1: f64, y: f64) -> bool {
        self.list(cell).iter().all(|&id| {
            let e = &self.edges[id as usize];
            !e.flips(x0, x1, y) || rings.toggle(e.ring)
        })
    }

    /// `rings` changed by the odd rings of clean cell `cell`.
    fn add_snapshot(&self, mut rings: Rings, cell: usize) -> Option<Rings> {
        let s = &self.odd[self.odd_starts[cell] as usize..self.odd_starts[cell + 1] as usize];
        s.iter().all(|&r| rings.toggle(r)).then_some(rings)
    }

    /// Whether `p` (in the polygon's box) is inside, or `None` to test edge by edge.
    #[inline]
    pub(super) fn contains(&self, p: &[f64; 2]) -> Option<bool> {
        let g = &self.grid;
        let cell = g.cell(1, p[1]) * g.dims[0] + g.cell(0, p[0]);
        match self.state[cell] {
            INSIDE => Some(true),
            OUTSIDE => Some(false),
            _ => self.odd_rings(p).map(|r| self.inside(r.as_slice())),
        }
    }

    /// Whether `p` (in the polygon's box) is inside part `part`, or `None` to test edge by
    /// edge.
    pub(super) fn in_part(&self, part: usize, p: &[f64; 2]) -> Option<bool> {
        let rings = self.odd_rings(p)?;
        let odd = rings.as_slice();
        let outer = self.part_ring[part];
        Some(
            odd.contains(&outer)
                && !odd
                    .iter()
                    .any(|&h| h != outer && self.ring_part[h as usize] as usize == part),
        )
    }

    /// Whether the closed box `[lo, hi]` is wholly inside (`Some(true)`) or wholly outside
    /// (`Some(false)`); `None` where a cell it meets is a boundary cell, or both kinds meet.
    pub(super) fn box_state(&self, lo: &[f64; 2], hi: &[f64; 2]) -> Option<bool> {
        let g = &self.grid;
        // The polygon's box is half-open: a point beyond it is outside.
        let beyond = (0..2).any(|i| lo[i] < g.lo[i] || hi[i] >= g.hi[i]);
        let mut state = beyond.then_some(OUTSIDE);
        for j in g.span(1, lo[1], hi[1]) {
            for i in g.span(0, lo[0], hi[0]) {
                let s = self.state[j * g.dims[0] + i];
                if s >= BOUNDARY || state.is_some_and(|t| t != s) {
                    return None;
                }
                state = Some(s);
            }
        }
        Some(state.unwrap_or(OUTSIDE) == INSIDE)
    }

    /// The edges whose boxes meet the closed box `[lo, hi]` (and perhaps a few more whose
    /// boxes meet its cells), in the polygon's order.
    pub(super) fn edges_near(&self, lo: &[f64; 2], hi: &[f64; 2]) -> Vec<([f64; 2], [f64; 2])> {
        let g = &self.grid;
        let (xs, ys) = (g.span(0, lo[0], hi[0]), g.span(1, lo[1], hi[1]));
        let mut ids: Vec<u32> = Vec::new();
        for j in ys {
            for i in xs.clone() {
                ids.extend_from_slice(self.list(j * g.dims[0] + i));
            }
        }
        ids.sort_unstable();
        ids.dedup();
        ids.iter()
            .map(|&id| {
                let e = &self.edges[id as usize];
                (e.a, e.b)
            })
            .collect()
    }

    /// Every cell side on each axis (for tests that probe them).
    #[cfg(test)]
    pub(super) fn sides(&self) -> (Vec<f64>, Vec<f64>) {
        let g = &self.grid;
        let axis = |a: usize| (0..=g.dims[a]).map(|i| g.side(a, i)).collect();
        (axis(0), axis(1))
    }
}
