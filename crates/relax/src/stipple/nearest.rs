//! Every dark sample's nearest dot, cell by cell of the dots' grid: the dots of a cell's 3 x 3
//! block are gathered once and tried against each of its samples in a flat loop. A sample
//! whose nearest among them is farther than the block's edge can be (a cell side) is searched
//! ring by ring; so each sample gets its exact nearest dot (ties: the lower index), the one
//! the ring search alone finds.

use super::cells::{Diagram, Samples};

/// The dots bucketed by grid cell, for queries from many threads.
pub(super) struct Grid<'a> {
    diagram: &'a Diagram,
    start: Vec<u32>,
    items: Vec<u32>,
    dots: &'a [f64],
}

impl<'a> Grid<'a> {
    /// The dots of `diagram`'s grid.
    pub(super) fn new(diagram: &'a Diagram, dots: &'a [f64]) -> Self {
        let cells = diagram.gx * diagram.gy;
        let mut start = vec![0u32; cells + 1];
        let of: Vec<usize> = dots
            .chunks_exact(2)
            .map(|p| {
                let (x, y) = diagram.cell(p[0], p[1]);
                y * diagram.gx + x
            })
            .collect();
        for &c in &of {
            start[c + 1] += 1;
        }
        for c in 0..cells {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut items = vec![0u32; of.len()];
        for (i, &c) in of.iter().enumerate() {
            items[fill[c] as usize] = i as u32;
            fill[c] += 1;
        }
        Self {
            diagram,
            start,
            items,
            dots,
        }
    }

    /// Each sample's nearest dot, row by row (`u32::MAX` where the sample is white), on
    /// `threads` threads: bands of whole grid rows, each written by one thread.
    pub(super) fn owners(&self, samples: &Samples, threads: usize) -> Vec<u32> {
        let p = self.diagram;
        let (w, h) = (samples.width, samples.height);
        let xs: Vec<f64> = (0..w).map(|i| samples.position(i, 0)[0]).collect();
        let ys: Vec<f64> = (0..h).map(|j| samples.position(0, j)[1]).collect();
        let col_cell: Vec<usize> = xs.iter().map(|&x| p.cell(x, p.lo[1]).0).collect();
        let row_cell: Vec<usize> = ys.iter().map(|&y| p.cell(p.lo[0], y).1).collect();
        // Runs of sample columns in one grid column.
        let mut col_runs: Vec<(usize, usize, usize)> = Vec::new();
        for (i, &c) in col_cell.iter().enumerate() {
            match col_runs.last_mut() {
                Some((cell, _, end)) if *cell == c => *end = i + 1,
                _ => col_runs.push((c, i, i + 1)),
            }
        }
        // Runs of sample rows in one grid row, then bands of them a thread's work.
        let mut row_runs: Vec<(usize, usize, usize)> = Vec::new();
        for (j, &c) in row_cell.iter().enumerate() {
            match row_runs.last_mut() {
                Some((cell, _, end)) if *cell == c => *end = j + 1,
                _ => row_runs.push((c, j, j + 1)),
            }
        }
        let mut owner = vec![u32::MAX; w * h];
        let per_band = row_runs.len().div_ceil(threads.max(1) * 4).max(1);
        let view = Rows {
            xs: &xs,
            ys: &ys,
            col_runs: &col_runs,
        };
        std::thread::scope(|s| {
            let mut rest: &mut [u32] = &mut owner;
            let mut parts = Vec::new();
            for band in row_runs.chunks(per_band) {
                let rows = band[band.len() - 1].2 - band[0].1;
                let (mine, tail) = rest.split_at_mut(rows * w);
                rest = tail;
                let view = &view;
                parts.push(s.spawn(move || self.band(samples, view, band, mine)));
                if parts.len() >= threads {
                    for part in parts.drain(..) {
                        part.join().unwrap_or(());
                    }
                }
            }
            for part in parts {
                part.join().unwrap_or(());
            }
        });
        owner
    }

    /// The owners of a band of grid rows' samples (`out`: their rows, from the band's first).
    fn band(
        &self,
        samples: &Samples,
        view: &Rows<'_>,
        band: &[(usize, usize, usize)],
        out: &mut [u32],
    ) {
        let p = self.diagram;
        let w = samples.width;
        let first = band[0].1;
        // A dot farther than a cell side may lose to one outside the block (with a margin
        // for the rounding of the cell of a sample on a cell's edge).
        let reach = 0.99 * p.h * (0.99 * p.h);
        let (mut cx, mut cy, mut ci) = (Vec::new(), Vec::new(), Vec::new());
        for &(gy, j0, j1) in band {
            for &(gx, i0, i1) in view.col_runs {
                cx.clear();
                cy.clear();
                ci.clear();
                for by in gy.saturating_sub(1)..(gy + 2).min(p.gy) {
                    for bx in gx.saturating_sub(1)..(gx + 2).min(p.gx) {
                        let c = by * p.gx + bx;
                        for &i in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                            cx.push(self.dots[2 * i as usize]);
                            cy.push(self.dots[2 * i as usize + 1]);
                            ci.push(i);
                        }
                    }
                }
                for j in j0..j1 {
                    let y = view.ys[j];
                    let row = &samples.darkness[j * w..(j + 1) * w];
                    let out = &mut out[(j - first) * w..(j - first + 1) * w];
                    for i in i0..i1 {
                        if row[i] <= 0.0 {
                            continue;
                        }
                        let x = view.xs[i];
                        let mut best = (u32::MAX, f64::INFINITY);
                        for ((&dx, &dy), &id) in cx.iter().zip(&cy).zip(&ci) {
                            let (ex, ey) = (dx - x, dy - y);
                            let d = ex * ex + ey * ey;
                            if d < best.1 || (d == best.1 && id < best.0) {
                                best = (id, d);
                            }
                        }
                        out[i] = if best.1 <= reach {
                            best.0
                        } else {
                            self.nearest(x, y)
                        };
                    }
                }
            }
        }
    }

    /// The dot nearest `(x, y)` (ties: the lower index), ring by ring of grid cells.
    fn nearest(&self, x: f64, y: f64) -> u32 {
        let p = self.diagram;
        let (cx, cy) = p.cell(x, y);
        let mut best = (u32::MAX, f64::INFINITY);
        let side = p.gx.max(p.gy) as i64;
        let (cx, cy) = (cx as i64, cy as i64);
        for r in 0..=side {
            if r == 0 {
                self.visit(cx, cy, x, y, &mut best);
            } else {
                for gx in cx - r..=cx + r {
                    self.visit(gx, cy - r, x, y, &mut best);
                    self.visit(gx, cy + r, x, y, &mut best);
                }
                for gy in cy - r + 1..cy + r {
                    self.visit(cx - r, gy, x, y, &mut best);
                    self.visit(cx + r, gy, x, y, &mut best);
                }
            }
            // Dots beyond ring r are at least r cells away.
            let reach = r as f64 * p.h;
            if best.0 != u32::MAX && best.1 <= reach * reach {
                break;
            }
        }
        best.0
    }

    /// The dots of grid cell `(gx, gy)` against the best so far.
    fn visit(&self, gx: i64, gy: i64, x: f64, y: f64, best: &mut (u32, f64)) {
        let p = self.diagram;
        if gx < 0 || gy < 0 || gx >= p.gx as i64 || gy >= p.gy as i64 {
            return;
        }
        let c = gy as usize * p.gx + gx as usize;
        for &i in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
            let (dx, dy) = (
                self.dots[2 * i as usize] - x,
                self.dots[2 * i as usize + 1] - y,
            );
            let d = dx * dx + dy * dy;
            if d < best.1 || (d == best.1 && i < best.0) {
                *best = (i, d);
            }
        }
    }
}

/// The samples' coordinates and the runs of sample columns in one grid column.
struct Rows<'a> {
    xs: &'a [f64],
    ys: &'a [f64],
    col_runs: &'a [(usize, usize, usize)],
}
