//! The decisions of a multi-class run, tile by tile, on any number of threads with the same
//! bytes.
//!
//! Tiles of one colour are a tile apart, wider than any radius, so they cannot conflict and
//! are decided at once: each thread takes a run of them in tile order and keeps its samples
//! in its own buffer (the cells it fills hold [`LOCAL`] and the index there). A tile reads
//! only its own cells and those of the tiles beside it (other colours, decided before, whose
//! samples are in the merged set). After each colour the threads' buffers are appended in
//! thread order, which is tile order, and their cells renumbered: the set is the one a
//! single thread makes. The only cells two threads may both write are empty cells of a tile
//! between theirs, marked dead by both; a dead cell reads as an empty one in every test.

use super::grid::{
    Block, DEAD, EMPTY, Grid, Kept, LOCAL, PlacedCells, Tiles, bury, conflicts, near_placed,
};
use super::options::{Scatter, Scattered, mix, pick, unit};
use poisson_geom::pointset::PointSet;
use std::sync::atomic::Ordering::Relaxed;

/// What every tile's decisions read.
pub(super) struct Shared<'a> {
    pub(super) grid: Grid,
    pub(super) opts: &'a Scatter,
    pub(super) weights: Vec<f64>,
    pub(super) group: Vec<u64>,
    pub(super) nearest: Vec<f64>,
    pub(super) blocks: Vec<Block>,
    /// A class's block by a seam, reaching farther (empty: no axis wraps).
    pub(super) wide: Vec<Block>,
    pub(super) s_min: f64,
    /// The grid is the whole box's ([`Grid::whole`]): a cell's hash index is its own.
    pub(super) whole: bool,
    /// The points placed before the run, which lead the output, and their cells.
    pub(super) first: Scattered,
    pub(super) placed: PlacedCells,
}

/// One thread's buffers.
struct Worker {
    p: Vec<f64>,
    at: Vec<usize>,
    cands: Vec<(u64, u32, u32)>,
    /// The samples this thread kept this colour, and the cell of each.
    local: Scattered,
    cells: Vec<usize>,
}

impl Worker {
    fn new(dim: usize) -> Self {
        Self {
            p: vec![0.0; dim],
            at: vec![0; dim],
            cands: Vec::new(),
            local: empty(dim),
            cells: Vec::new(),
        }
    }
}

/// An empty set of `dim` dimensions.
pub(super) fn empty(dim: usize) -> Scattered {
    Scattered {
        set: PointSet {
            dim,
            coords: Vec::new(),
        },
        class: Vec::new(),
        scale: Vec::new(),
    }
}

/// Every round and colour of `tiles`, on `threads` threads; the kept samples in the order
/// one thread keeps them.
pub(super) fn run(sh: &Shared<'_>, tiles: &Tiles, threads: usize) -> Scattered {
    let dim = sh.grid.dim;
    let mut out = sh.first.clone();
    // The cells wholly within a placed point's least radius can take no sample.
    let mut at = vec![0; dim];
    for &(c, i) in &sh.placed.0 {
        let i = i as usize;
        sh.grid.coords(c, &mut at);
        let radius = sh.nearest[out.class[i] as usize] * out.scale[i];
        bury(
            &sh.grid,
            &out.set.coords[i * dim..(i + 1) * dim],
            &at,
            radius,
        );
    }
    let mut workers: Vec<Worker> = (0..threads.max(1)).map(|_| Worker::new(dim)).collect();
    let seed = mix(sh.opts.seed);
    // The tiles of each colour in tile order, the colours in order (those no tile has left
    // out: they decide nothing).
    let mut coloured: Vec<(usize, usize)> =
        (0..tiles.total).map(|t| (tiles.colour(t), t)).collect();
    coloured.sort_unstable();
    let by_colour: Vec<Vec<usize>> = coloured
        .chunk_by(|a, b| a.0 == b.0)
        .map(|run| run.iter().map(|&(_, t)| t).collect())
        .collect();
    for round in 0..sh.opts.rounds {
        let round_seed = mix(seed ^ mix(round as u64 + 1));
        for of_colour in &by_colour {
            let share = of_colour.len().div_ceil(workers.len()).max(1);
            let merged = &out;
            // Threads pay for themselves from a few dozen tiles each (a brush's window has
            // fewer).
            if workers.len() == 1 || of_colour.len() < 16 * workers.len() {
                for &t in of_colour {
                    workers[0].tile(sh, merged, round_seed, &tiles.cells(t, &sh.grid.counts));
                }
            } else {
                std::thread::scope(|scope| {
                    for (w, chunk) in workers.iter_mut().zip(of_colour.chunks(share)) {
                        scope.spawn(move || {
                            for &t in chunk {
                                w.tile(sh, merged, round_seed, &tiles.cells(t, &sh.grid.counts));
                            }
                        });
                    }
                });
            }
            for w in &mut workers {
                let base = out.class.len();
                for (i, &c) in w.cells.iter().enumerate() {
                    sh.grid.cell[c].store((base + i) as u32, Relaxed);
                }
                out.set.coords.append(&mut w.local.set.coords);
                out.class.append(&mut w.local.class);
                out.scale.append(&mut w.local.scale);
                w.cells.clear();
            }
        }
    }
    out
}

impl Worker {
    /// The candidates of a round in the empty cells of one tile, decided in priority order.
    fn tile(&mut self, sh: &Shared<'_>, out: &Scattered, round_seed: u64, cells: &[usize]) {
        self.cands.clear();
        for &c in cells {
            if sh.grid.cell[c].load(Relaxed) != EMPTY {
                // A sample's, or within every radius of one.
                continue;
            }
            let g = if sh.whole {
                c as u64
            } else {
                sh.grid.coords(c, &mut self.at);
                sh.grid.global_index(&self.at)
            };
            for slot in 0..sh.opts.per_cell {
                let base = mix(round_seed ^ mix(g << 8 | slot as u64));
                let class = pick(&sh.weights, unit(mix(base ^ 1)));
                let key = (sh.group[class] << 56) | (mix(base ^ 2) >> 8);
                self.cands
                    .push((key, c as u32, (slot as u32) << 8 | class as u32));
            }
        }
        self.cands.sort_unstable();
        let cands = std::mem::take(&mut self.cands);
        for &(_, c, slot_class) in &cands {
            self.decide(sh, out, round_seed, c as usize, slot_class);
        }
        self.cands = cands;
    }

    /// Keeps the candidate of cell `c` (its slot and class) unless a kept sample is too near.
    fn decide(
        &mut self,
        sh: &Shared<'_>,
        out: &Scattered,
        round_seed: u64,
        c: usize,
        slot_class: u32,
    ) {
        let grid = &sh.grid;
        let (h, dim) = (grid.h, grid.dim);
        if grid.cell[c].load(Relaxed) != EMPTY {
            return;
        }
        let (slot, class) = (u64::from(slot_class >> 8), (slot_class & 0xff) as usize);
        grid.coords(c, &mut self.at);
        let g = if sh.whole {
            c as u64
        } else {
            grid.global_index(&self.at)
        };
        let base = mix(round_seed ^ mix(g << 8 | slot));
        for k in 0..dim {
            let u = unit(mix(base ^ (3 + k as u64)));
            self.p[k] = grid.lo[k] + ((self.at[k] + grid.offset[k]) as f64 + u) * h;
            if self.p[k] >= grid.hi[k] {
                return;
            }
        }
        if sh.opts.inside.as_ref().is_some_and(|f| !f(&self.p)) {
            return;
        }
        let s = sh
            .opts
            .field
            .as_ref()
            .map_or(1.0, |(f, _)| f(&self.p, class).clamp(sh.s_min, 1.0));
        let kept = Kept {
            coords: &out.set.coords,
            class: &out.class,
            scale: &out.scale,
        };
        let mine = Kept {
            coords: &self.local.set.coords,
            class: &self.local.class,
            scale: &self.local.scale,
        };
        let (p, at) = (&self.p[..], &self.at[..]);
        let m = &sh.opts.matrix;
        if conflicts(
            grid,
            [kept, mine],
            m,
            (p, at),
            (class, s),
            (&sh.blocks[class], sh.wide.get(class)),
        ) {
            return;
        }
        if !sh.placed.0.is_empty()
            && near_placed(
                grid,
                &sh.placed,
                (kept, m),
                (p, at),
                (class, s),
                sh.wide.get(class).unwrap_or(&sh.blocks[class]),
            )
        {
            return;
        }
        let index = self.local.class.len();
        debug_assert!(index < (DEAD & !LOCAL) as usize);
        grid.cell[c].store(LOCAL | index as u32, Relaxed);
        self.cells.push(c);
        bury(grid, p, at, sh.nearest[class] * s);
        self.local.set.coords.extend_from_slice(p);
        self.local.class.push(class as u32);
        self.local.scale.push(s);
    }
}
