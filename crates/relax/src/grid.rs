//! The cell grid a relaxation step reads its neighbours from: cells at least half the
//! kernel's reach wide ([`SPAN`]), rebuilt by a counting sort each step, so a point's
//! neighbours within the reach lie in the 5^d cells around its own.

use crate::bounds::{Bounds, MAX_DIM};

/// Cells per reach: a cell is at least `reach / SPAN` wide, and a point's neighbours lie in
/// the `(2 SPAN + 1)^d` cells around its own. Two cells a reach fit the disk better than one
/// (25 cells of a quarter the points against 9), 1.3x faster at 2.5e5 points in 2D.
const SPAN: usize = 2;

/// Points sorted by cell: `order[start[c]..start[c + 1]]` are the points of cell `c`, and
/// `coords` holds their coordinates in that order (a cell's points side by side in memory).
pub(crate) struct Grid {
    /// Cells per axis.
    pub(crate) cells: Vec<usize>,
    /// Each cell's width per axis.
    width: Vec<f64>,
    start: Vec<u32>,
    order: Vec<u32>,
    coords: Vec<f64>,
}

impl Grid {
    /// The grid of `points` (flat, `bounds.dim()` a point) for neighbours within `reach`.
    pub(crate) fn new(points: &[f64], bounds: &Bounds, reach: f64) -> Self {
        let dim = bounds.dim();
        let cells: Vec<usize> = (0..dim)
            .map(|k| ((SPAN as f64 * bounds.extent(k) / reach).floor() as usize).clamp(1, 1 << 12))
            .collect();
        let width: Vec<f64> = (0..dim)
            .map(|k| bounds.extent(k) / cells[k] as f64)
            .collect();
        let mut grid = Self {
            cells,
            width,
            start: Vec::new(),
            order: Vec::new(),
            coords: Vec::new(),
        };
        let total: usize = grid.cells.iter().product();
        let n = points.len() / dim;
        let of: Vec<u32> = points
            .chunks_exact(dim)
            .map(|p| grid.cell_of(p, bounds) as u32)
            .collect();
        let mut start = vec![0u32; total + 1];
        for &c in &of {
            start[c as usize + 1] += 1;
        }
        for c in 0..total {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut order = vec![0u32; n];
        for (i, &c) in of.iter().enumerate() {
            order[fill[c as usize] as usize] = i as u32;
            fill[c as usize] += 1;
        }
        grid.coords = order
            .iter()
            .flat_map(|&i| &points[i as usize * dim..(i as usize + 1) * dim])
            .copied()
            .collect();
        grid.start = start;
        grid.order = order;
        grid
    }

    /// The cell coordinate of `x` on axis `k`.
    fn coord(&self, x: f64, k: usize, bounds: &Bounds) -> usize {
        let t = ((x - bounds.lo(k)) / self.width[k]).floor();
        if t >= 0.0 {
            (t as usize).min(self.cells[k] - 1)
        } else {
            0
        }
    }

    fn cell_of(&self, p: &[f64], bounds: &Bounds) -> usize {
        (0..p.len()).fold(0, |c, k| c * self.cells[k] + self.coord(p[k], k, bounds))
    }

    /// Calls `f` with each point of the cells around `p`'s, its index and its coordinates
    /// (each cell once, wrapped on periodic axes, cut at the faces of the others).
    pub(crate) fn around(&self, p: &[f64], bounds: &Bounds, mut f: impl FnMut(usize, &[f64])) {
        let dim = p.len();
        // Per axis, the distinct cell coordinates around the point's own (no allocation: this
        // runs once a point an iteration).
        let mut own = [0usize; MAX_DIM];
        let mut choices = [[0usize; 2 * SPAN + 1]; MAX_DIM];
        let mut counts = [0usize; MAX_DIM];
        for k in 0..dim {
            own[k] = self.coord(p[k], k, bounds);
        }
        for k in 0..dim {
            let g = self.cells[k];
            let mut m = 0;
            for o in 0..=2 * SPAN {
                // Offsets 0, +1, -1, +2, -2, ...: the own cell first.
                let step = o.div_ceil(2);
                let c = if o % 2 == 1 {
                    if bounds.periodic(k) {
                        Some((own[k] + step) % g)
                    } else {
                        (own[k] + step < g).then_some(own[k] + step)
                    }
                } else if o == 0 {
                    Some(own[k])
                } else if bounds.periodic(k) {
                    Some((own[k] + g * step - step) % g)
                } else {
                    own[k].checked_sub(step)
                };
                // A wrapped axis of few cells meets a cell twice: once is enough.
                if let Some(c) = c
                    && !choices[k][..m].contains(&c)
                {
                    choices[k][m] = c;
                    m += 1;
                }
            }
            counts[k] = m;
        }
        let mut pick = [0usize; MAX_DIM];
        loop {
            let cell = (0..dim).fold(0, |acc, k| acc * self.cells[k] + choices[k][pick[k]]);
            let (a, b) = (self.start[cell] as usize, self.start[cell + 1] as usize);
            for (s, &j) in (a..b).zip(&self.order[a..b]) {
                f(j as usize, &self.coords[s * dim..(s + 1) * dim]);
            }
            // The next combination, the last axis fastest.
            let mut k = dim;
            loop {
                if k == 0 {
                    return;
                }
                k -= 1;
                pick[k] += 1;
                if pick[k] < counts[k] {
                    break;
                }
                pick[k] = 0;
            }
        }
    }
}
