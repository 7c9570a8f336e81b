//! The order of a tiled run and its scheduler: which tiles may start, what each reads, and
//! the order finished tiles are handed over in (see `tiled.rs`).

use super::tiling::{Plan, tile_seed};
use poisson_geom::error::Result;
use poisson_geom::rng::Rng;
use std::collections::BTreeMap;

/// A tile's place in the fixed order: row, the position of its phase in the row's shuffled
/// phase order, and its index in the row. Neighbouring tiles never share a key's first two
/// parts and an index, so of two neighbours exactly one comes first.
pub(super) type Key = (usize, usize, usize);

/// A finished tile's samples, shared with the tiles that read them as a halo.
pub(super) type Finished<const N: usize> = std::sync::Arc<TileOutput<N>>;

/// A finished tile ([`TileGraph::run`](super::TileGraph::run)): its samples, and which of
/// them are its front (placed in a later neighbour past the growth reach, never grown
/// from), where the later tiles resume growth. The later neighbours read all of it.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct TileOutput<const N: usize> {
    /// Every sample the tile holds, its initial points first.
    pub points: Vec<[f64; N]>,
    /// Per point, whether it is on the front.
    pub front: Vec<bool>,
    /// The first `given` points are the run's initial points in this tile: they block and
    /// grow like its samples, but were output before every tile.
    pub given: usize,
}

impl<const N: usize> TileOutput<N> {
    /// The samples this tile adds to the set (its points after the initial ones).
    #[must_use]
    pub fn samples(&self) -> &[[f64; N]] {
        &self.points[self.given.min(self.points.len())..]
    }
}

/// A tile to run: where it is, and the finished samples of the neighbours before it (each
/// neighbour once; across a periodic seam each sample is taken at its image near the tile).
pub(super) struct Job<const N: usize> {
    pub(super) key: Key,
    pub(super) coords: [usize; N],
    pub(super) before: Vec<Finished<N>>,
    /// For each of the 3^N offsets (axis 0 fastest, digit 0 below, 1 own, 2 above),
    /// whether that tile is this one or comes later: where candidates may go.
    pub(super) later_or_own: Vec<bool>,
}

/// What one tile produced.
pub(super) struct TileOut<const N: usize> {
    pub(super) key: Key,
    pub(super) done: TileOutput<N>,
    pub(super) candidates: u64,
}

/// Rows ahead of the first unfinished one that may start: enough to keep every core busy
/// across a row's end, few enough that memory stays a band of rows.
pub(super) const WINDOW_ROWS: usize = 3;

/// The scheduler's view of the tiles: which have finished, which wait on how many
/// neighbours, and the order they are handed over in.
pub(super) struct Schedule<const N: usize> {
    plan: Plan<N>,
    /// Per row, the position of each phase in the row's order.
    pos: Vec<Vec<usize>>,
    /// Per row, the row's tile indices in key order.
    order: Vec<Vec<usize>>,
    finished: std::collections::HashMap<(usize, usize), Finished<N>>,
    waiting: std::collections::HashMap<(usize, usize), usize>,
    /// Finished tiles not yet handed over, by key.
    pending: BTreeMap<Key, Finished<N>>,
    /// The next tile to hand over: (row, place in the row's order).
    pub(super) next: (usize, usize),
    /// Rows whose tiles have been counted into `waiting`.
    pub(super) entered: usize,
    /// Tiles finished per row.
    done_in_row: Vec<usize>,
    /// Rows below this one are finished (and, but for a kept row 0, dropped).
    closed: usize,
}

impl<const N: usize> Schedule<N> {
    pub(super) fn new(plan: Plan<N>, seed: u64) -> Self {
        let rows = plan.n[N - 1];
        let phases = 1usize << (N - 1).min(20);
        let mut pos = Vec::with_capacity(rows);
        let mut order = Vec::with_capacity(rows);
        for row in 0..rows {
            let mut phase_order: Vec<usize> = (0..phases).collect();
            Rng::new(tile_seed(seed, u64::MAX - row as u64)).shuffle(&mut phase_order);
            let mut p = vec![0; phases];
            for (i, &ph) in phase_order.iter().enumerate() {
                p[ph] = i;
            }
            let mut tiles: Vec<usize> = (0..plan.row_tiles()).collect();
            tiles.sort_by_key(|&t| (p[phase(&plan.coords(row, t))], t));
            pos.push(p);
            order.push(tiles);
        }
        Self {
            plan,
            pos,
            order,
            finished: Default::default(),
            waiting: Default::default(),
            pending: BTreeMap::new(),
            next: (0, 0),
            entered: 0,
            done_in_row: vec![0; rows],
            closed: 0,
        }
    }

    fn key(&self, c: &[usize; N]) -> Key {
        let row = c[N - 1];
        (row, self.pos[row][phase(c)], self.plan.index_in_row(c))
    }

    /// A tile's place in `finished` and `waiting`: (row, index in the row).
    fn id(&self, c: &[usize; N]) -> (usize, usize) {
        (c[N - 1], self.plan.index_in_row(c))
    }

    /// The distinct neighbours of tile `c` that come before it (`before`) or after it,
    /// sorted.
    pub(super) fn ordered_neighbours(&self, c: &[usize; N], before: bool) -> Vec<[usize; N]> {
        let key = self.key(c);
        let mut out: Vec<[usize; N]> = self
            .neighbours(c)
            .into_iter()
            .map(|(nc, _)| nc)
            .filter(|nc| (self.key(nc) < key) == before)
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The distinct neighbours of tile `c` with the shift that brings each across a
    /// periodic seam (a tile can neighbour another twice, once each way round a short
    /// periodic axis).
    fn neighbours(&self, c: &[usize; N]) -> Vec<([usize; N], [f64; N])> {
        let plan = &self.plan;
        let extent = plan.bounds.extent();
        let mut out = Vec::new();
        'next: for code in 0..3usize.pow(N as u32) {
            let mut rem = code;
            let mut nc = [0usize; N];
            let mut shift = [0.0f64; N];
            let mut own = true;
            for i in 0..N {
                let d = (rem % 3) as i64 - 1;
                rem /= 3;
                own &= d == 0;
                let v = c[i] as i64 + d;
                let n = plan.n[i] as i64;
                nc[i] = if (0..n).contains(&v) {
                    v as usize
                } else if plan.periodic[i] {
                    // Across the seam: the neighbour's samples seen one period away.
                    shift[i] = if v < 0 { -extent[i] } else { extent[i] };
                    v.rem_euclid(n) as usize
                } else {
                    continue 'next;
                };
            }
            if !own && nc != *c {
                out.push((nc, shift));
            }
        }
        out
    }

    /// Counts the unfinished earlier neighbours of every tile of the next row; returns the
    /// tiles of that row that can start now.
    pub(super) fn enter_row(&mut self) -> Vec<Job<N>> {
        let row = self.entered;
        self.entered += 1;
        let mut ready = Vec::new();
        for t in self.order[row].clone() {
            let c = self.plan.coords(row, t);
            let wait = self
                .ordered_neighbours(&c, true)
                .iter()
                .filter(|nc| !self.finished.contains_key(&self.id(nc)))
                .count();
            if wait == 0 {
                ready.push(self.job(c));
            } else {
                self.waiting.insert((row, t), wait);
            }
        }
        ready
    }

    /// The job of tile `c`, whose earlier neighbours have all finished.
    fn job(&self, c: [usize; N]) -> Job<N> {
        let before = self
            .ordered_neighbours(&c, true)
            .iter()
            .map(|nc| self.finished[&self.id(nc)].clone())
            .collect();
        self.job_with(c, before)
    }

    /// The job of tile `c` over `before`, the outputs of its earlier neighbours in
    /// [`Schedule::ordered_neighbours`]'s order.
    pub(super) fn job_with(&self, c: [usize; N], before: Vec<Finished<N>>) -> Job<N> {
        let key = self.key(&c);
        let mut later_or_own = vec![false; 3usize.pow(N as u32)];
        for (code, slot) in later_or_own.iter_mut().enumerate() {
            let mut rem = code;
            let mut nc = [0usize; N];
            let mut valid = true;
            for i in 0..N {
                let v = c[i] as i64 + (rem % 3) as i64 - 1;
                rem /= 3;
                let n = self.plan.n[i] as i64;
                if (0..n).contains(&v) {
                    nc[i] = v as usize;
                } else if self.plan.periodic[i] {
                    nc[i] = v.rem_euclid(n) as usize;
                } else {
                    // Past a wall of the domain: the shape refuses candidates there anyway.
                    valid = false;
                }
            }
            *slot = valid && (nc == c || self.key(&nc) > key);
        }
        Job {
            key,
            coords: c,
            before,
            later_or_own,
        }
    }

    /// Records a finished tile; returns the tiles it released.
    pub(super) fn finish(&mut self, out: TileOut<N>) -> Vec<Job<N>> {
        let (row, _, t) = out.key;
        let c = self.plan.coords(row, t);
        let points: Finished<N> = std::sync::Arc::new(out.done);
        self.finished.insert((row, t), points.clone());
        self.pending.insert(out.key, points);
        self.done_in_row[row] += 1;
        let mut ready = Vec::new();
        for nc in self.ordered_neighbours(&c, false) {
            let id = self.id(&nc);
            if let Some(w) = self.waiting.get_mut(&id) {
                *w -= 1;
                if *w == 0 {
                    self.waiting.remove(&id);
                    ready.push(self.job(nc));
                }
            }
        }
        ready
    }

    /// The finished tiles next in the fixed order, each once, with the rows no tile needs
    /// any more dropped.
    pub(super) fn hand_over(
        &mut self,
        sink: &mut dyn FnMut(&Finished<N>) -> Result<()>,
    ) -> Result<()> {
        let rows = self.plan.n[N - 1];
        while self.next.0 < rows {
            let (row, i) = self.next;
            let t = self.order[row][i];
            let key = self.key(&self.plan.coords(row, t));
            let Some(points) = self.pending.remove(&key) else {
                break;
            };
            sink(&points)?;
            self.next = if i + 1 == self.order[row].len() {
                (row + 1, 0)
            } else {
                (row, i + 1)
            };
        }
        // Row r is read by rows r and r + 1 (row 0 also by the last, on a periodic axis).
        let wrap = self.plan.periodic[N - 1];
        let row_tiles = self.plan.row_tiles();
        while self.closed + 1 < rows
            && self.done_in_row[self.closed] == row_tiles
            && self.done_in_row[self.closed + 1] == row_tiles
        {
            let r = self.closed;
            if !(wrap && r == 0) {
                for t in 0..row_tiles {
                    self.finished.remove(&(r, t));
                }
            }
            self.closed += 1;
        }
        Ok(())
    }

    /// Every tile in the fixed order: row by row, each row in its phases' shuffled order.
    pub(super) fn in_order(&self) -> impl Iterator<Item = [usize; N]> + '_ {
        self.order
            .iter()
            .enumerate()
            .flat_map(move |(row, tiles)| tiles.iter().map(move |&t| self.plan.coords(row, t)))
    }

    /// The first row with an unfinished tile.
    pub(super) fn first_open_row(&self) -> usize {
        let row_tiles = self.plan.row_tiles();
        self.done_in_row[self.closed..]
            .iter()
            .position(|&d| d < row_tiles)
            .map_or(self.done_in_row.len(), |i| self.closed + i)
    }
}

/// A tile's phase within its row: the parity of its coordinates on every axis but the last.
fn phase<const N: usize>(c: &[usize; N]) -> usize {
    (0..N - 1).fold(0usize, |p, i| p | ((c[i] & 1) << i))
}
