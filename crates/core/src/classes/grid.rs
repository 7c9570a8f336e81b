//! The cells of a multi-class run: the grid (a sample a cell at most), its tiles, the block
//! of cells a sample can conflict with, and the test of a candidate against the kept samples.

use super::matrix::RMatrix;
use poisson_geom::error::{Error, Result};
use std::sync::atomic::AtomicU32;
use std::sync::atomic::Ordering::Relaxed;

/// Cells the grid may have at most.
pub const MAX_CELLS: usize = 1 << 31;

/// The kept samples: coordinates, classes and scales.
#[derive(Clone, Copy)]
pub(super) struct Kept<'a> {
    pub(super) coords: &'a [f64],
    pub(super) class: &'a [u32],
    pub(super) scale: &'a [f64],
}

/// The grid and what it holds: the cells of the whole box, or of a window of it (the cells
/// `offset .. offset + counts` an axis of the whole box's `global` cells).
pub(super) struct Grid {
    pub(super) dim: usize,
    pub(super) h: f64,
    /// The whole box's lower corner: cell `i` of an axis starts at `lo + (offset + i) h`.
    pub(super) lo: Vec<f64>,
    pub(super) hi: Vec<f64>,
    pub(super) counts: Vec<usize>,
    pub(super) offset: Vec<usize>,
    pub(super) global: Vec<usize>,
    /// Each cell: [`EMPTY`], [`DEAD`], the index of its sample in the merged set, or
    /// [`LOCAL`] and the index in the deciding thread's buffer.
    pub(super) cell: Vec<AtomicU32>,
    /// Whether each axis wraps (periodic: its last cell, which may be cut short by the box,
    /// lies beside its first).
    pub(super) wrap: Vec<bool>,
}

impl Grid {
    /// Empty cells of side `h` over `bounds` (`smallest`: the radius that set `h`, for the
    /// message), or over the cells of `window` (whole tiles of `side` cells that meet it);
    /// the axes of `wrap` (empty: none) periodic.
    pub(super) fn new(
        bounds: &[(f64, f64)],
        h: f64,
        smallest: f64,
        window: Option<&[(f64, f64)]>,
        side: usize,
        wrap: &[bool],
    ) -> Result<Self> {
        let global: Vec<usize> = bounds
            .iter()
            .map(|&(a, b)| (((b - a) / h).ceil() as usize).max(1))
            .collect();
        let (offset, counts): (Vec<usize>, Vec<usize>) = match window {
            None => (vec![0; bounds.len()], global.clone()),
            Some(w) => (0..bounds.len())
                .map(|k| {
                    let cell = |x: f64| ((x - bounds[k].0) / h).max(0.0);
                    let from = (cell(w[k].0).floor() as usize / side) * side;
                    let to = (cell(w[k].1).ceil() as usize).div_ceil(side) * side;
                    let from = from.min(global[k] - 1);
                    (from, to.min(global[k]).max(from + 1) - from)
                })
                .unzip(),
        };
        let cells = counts
            .iter()
            .try_fold(1usize, |acc, &c| acc.checked_mul(c))
            .filter(|&c| c <= MAX_CELLS)
            .ok_or_else(|| {
                Error::parameter_error(
                    "classes",
                    format!(
                        "are too small for the box: the smallest radius, {smallest}, needs \
                         more than {MAX_CELLS} cells"
                    ),
                )
            })?;
        Ok(Self {
            dim: bounds.len(),
            h,
            lo: bounds.iter().map(|b| b.0).collect(),
            hi: bounds.iter().map(|b| b.1).collect(),
            counts,
            offset,
            global,
            cell: std::iter::repeat_with(|| AtomicU32::new(EMPTY))
                .take(cells)
                .collect(),
            wrap: (0..bounds.len())
                .map(|k| wrap.get(k).copied().unwrap_or(false))
                .collect(),
        })
    }

    /// Whether the grid is the whole box's.
    pub(super) fn whole(&self) -> bool {
        self.counts == self.global
    }

    /// The whole box's linear index of local cell `at` (axis 0 fastest): what the hashes
    /// of a cell are drawn from, the same in a window as in the whole box.
    pub(super) fn global_index(&self, at: &[usize]) -> u64 {
        let mut c = 0u64;
        for k in (0..self.dim).rev() {
            c = c * self.global[k] as u64 + (at[k] + self.offset[k]) as u64;
        }
        c
    }

    /// The cell's coordinates of linear index `c`.
    pub(super) fn coords(&self, mut c: usize, out: &mut [usize]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = c % self.counts[k];
            c /= self.counts[k];
        }
    }
}

/// The grid cut into tiles of `side` cells an axis (at least the widest reach), numbered
/// as the whole box's tiles from `offset` (a window's first tile) an axis. On an axis that
/// wraps, the last tile takes the cells left over (from `side` to `2 side - 1` of them), so
/// that no tile is narrower than a reach across the seam.
pub(super) struct Tiles {
    pub(super) side: usize,
    pub(super) counts: Vec<usize>,
    pub(super) offset: Vec<usize>,
    pub(super) total: usize,
    wrap: Vec<bool>,
}

/// The side of a tile for a widest reach of `reach` cells.
pub(super) fn tile_side(reach: usize) -> usize {
    reach.max(16)
}

impl Tiles {
    pub(super) fn new(grid: &Grid, reach: usize) -> Self {
        let side = tile_side(reach);
        let counts: Vec<usize> = grid
            .counts
            .iter()
            .zip(&grid.wrap)
            .map(|(&c, &wrap)| {
                if wrap {
                    (c / side).max(1)
                } else {
                    c.div_ceil(side)
                }
            })
            .collect();
        Self {
            side,
            total: counts.iter().product(),
            offset: grid.offset.iter().map(|&o| o / side).collect(),
            counts,
            wrap: grid.wrap.clone(),
        }
    }

    /// The tile's colour: its parity an axis in the whole box's tiles, a digit an axis in
    /// base 3 (axis 0 the lowest), the last tile of an odd count of them on an axis that
    /// wraps being 2 (it lies beside tile 0). Tiles of one colour never lie side by side;
    /// without the 2s the colours' order is that of the parities as bits.
    pub(super) fn colour(&self, mut t: usize) -> usize {
        let (mut colour, mut place) = (0, 1);
        for (k, &n) in self.counts.iter().enumerate() {
            let i = t % n;
            let digit = if self.wrap[k] && n > 1 && n % 2 == 1 && i == n - 1 {
                2
            } else {
                (i + self.offset[k]) % 2
            };
            colour += digit * place;
            place *= 3;
            t /= n;
        }
        colour
    }

    /// The linear indices of tile `t`'s cells, axis 0 fastest.
    pub(super) fn cells(&self, mut t: usize, grid: &[usize]) -> Vec<usize> {
        let dim = grid.len();
        let mut lo = vec![0; dim];
        let mut hi = vec![0; dim];
        for k in 0..dim {
            let i = t % self.counts[k];
            t /= self.counts[k];
            lo[k] = i * self.side;
            hi[k] = if self.wrap[k] && i + 1 == self.counts[k] {
                grid[k]
            } else {
                ((i + 1) * self.side).min(grid[k])
            };
        }
        let mut out = Vec::new();
        let mut idx = lo.clone();
        loop {
            let mut c = 0;
            for k in (0..dim).rev() {
                c = c * grid[k] + idx[k];
            }
            out.push(c);
            let mut k = 0;
            loop {
                if k == dim {
                    return out;
                }
                if idx[k] + 1 < hi[k] {
                    idx[k] += 1;
                    break;
                }
                idx[k] = lo[k];
                k += 1;
            }
        }
    }
}

/// A cell no sample holds yet.
pub(super) const EMPTY: u32 = u32::MAX;

/// A cell no sample can take: all of it lies within every radius of a kept sample.
pub(super) const DEAD: u32 = u32::MAX - 1;

/// The mark of a sample kept in the deciding thread's buffer (its index in the low bits).
pub(super) const LOCAL: u32 = 1 << 31;

/// Marks the empty cells wholly within `radius` of `p` (in cell `at`) dead.
pub(super) fn bury(grid: &Grid, p: &[f64], at: &[usize], radius: f64) {
    let dim = grid.dim;
    let m = (radius / grid.h).floor() as usize;
    let lo: Vec<usize> = at.iter().map(|&a| a.saturating_sub(m)).collect();
    let hi: Vec<usize> = at
        .iter()
        .zip(&grid.counts)
        .map(|(&a, &n)| (a + m).min(n - 1))
        .collect();
    let mut idx = lo.clone();
    loop {
        let mut far = 0.0;
        let mut c = 0;
        for k in (0..dim).rev() {
            let (a, b) = (
                grid.lo[k] + (idx[k] + grid.offset[k]) as f64 * grid.h,
                grid.lo[k] + (idx[k] + grid.offset[k] + 1) as f64 * grid.h,
            );
            let e = (p[k] - a).abs().max((b - p[k]).abs());
            far += e * e;
            c = c * grid.counts[k] + idx[k];
        }
        if far < radius * radius && grid.cell[c].load(Relaxed) == EMPTY {
            grid.cell[c].store(DEAD, Relaxed);
        }
        let mut k = 0;
        loop {
            if k == dim {
                return;
            }
            if idx[k] < hi[k] {
                idx[k] += 1;
                break;
            }
            idx[k] = lo[k];
            k += 1;
        }
    }
}

/// The cells a sample may conflict with, as offsets from its own cell: those whose nearest
/// point can lie within `reach` cell sides, nearest first (a conflict is found soonest).
pub(super) struct Block {
    pub(super) dim: usize,
    /// Cells an axis it reaches.
    pub(super) reach: usize,
    pub(super) offsets: Vec<i64>,
    /// The offsets as steps of the grid's linear index (axis 0 fastest), for cells whose
    /// block lies inside the grid.
    pub(super) linear: Vec<isize>,
}

impl Block {
    /// The block of `reach` cell sides on a grid of `counts` cells an axis.
    pub(super) fn new(dim: usize, reach: f64, counts: &[usize]) -> Self {
        let m = reach.ceil() as i64;
        let side = (2 * m + 1) as usize;
        let total = side.pow(dim as u32);
        let mut cells: Vec<(i64, Vec<i64>)> = Vec::with_capacity(total);
        for mut k in 0..total {
            let mut off = Vec::with_capacity(dim);
            for _ in 0..dim {
                off.push((k % side) as i64 - m);
                k /= side;
            }
            // The nearest two points of the cells are |o| - 1 sides apart an axis.
            let gap: i64 = off.iter().map(|&o| (o.abs() - 1).max(0).pow(2)).sum();
            if (gap as f64) < reach * reach {
                cells.push((gap, off));
            }
        }
        cells.sort();
        let linear = cells
            .iter()
            .map(|(_, off)| {
                let mut step = 0isize;
                for k in (0..dim).rev() {
                    step = step * counts[k] as isize + off[k] as isize;
                }
                step
            })
            .collect();
        Self {
            dim,
            reach: m as usize,
            offsets: cells.into_iter().flat_map(|(_, o)| o).collect(),
            linear,
        }
    }
}

/// Whether a kept sample (of the merged set `kept[0]`, or marked [`LOCAL`] of the thread's
/// `kept[1]`) lies nearer to `p` (class `class`, scale `s`, in cell `at`) than their
/// radius, over the cells of `block`; within `wide`'s reach of the seam of an axis that
/// wraps, over the cells of `wide` across it.
pub(super) fn conflicts(
    grid: &Grid,
    kept: [Kept<'_>; 2],
    m: &RMatrix,
    (p, at): (&[f64], &[usize]),
    (class, s): (usize, f64),
    (block, wide): (&Block, Option<&Block>),
) -> bool {
    let dim = grid.dim;
    let by_seam = wide.filter(|w| {
        (0..dim).any(|k| grid.wrap[k] && (at[k] < w.reach || at[k] + w.reach >= grid.counts[k]))
    });
    if let Some(wide) = by_seam {
        // The cells of `wide` (a reach of `sqrt(dim)` cells more, for the seam's last cell,
        // which the box may cut short), wrapped, each distance the nearest image's (the radii
        // are under half a period, so one image at most lies within one).
        return any_cell(grid, at, wide, |c| {
            let q = grid.cell[c].load(Relaxed);
            q < DEAD && {
                let out = kept[usize::from(q & LOCAL != 0)];
                too_near(grid, m, (p, class, s), out, (q & !LOCAL) as usize)
            }
        });
    }
    // `too_near` without its test of each axis for a wrap: away from a seam no distance
    // wraps, and this is the sampler's hottest loop.
    let near = |q: u32| -> bool {
        let out = kept[usize::from(q & LOCAL != 0)];
        let q = (q & !LOCAL) as usize;
        let r = m.get(class, out.class[q] as usize) * s.max(out.scale[q]);
        let d2: f64 = (0..dim)
            .map(|k| {
                let e = p[k] - out.coords[q * dim + k];
                e * e
            })
            .sum();
        d2 < r * r
    };
    let inside = (0..dim).all(|k| at[k] >= block.reach && at[k] + block.reach < grid.counts[k]);
    if inside {
        // The whole block in the grid: its cells by linear steps, no bounds an axis.
        let mut c0 = 0usize;
        for k in (0..dim).rev() {
            c0 = c0 * grid.counts[k] + at[k];
        }
        return block.linear.iter().any(|&step| {
            let q = grid.cell[c0.wrapping_add_signed(step)].load(Relaxed);
            q < DEAD && near(q)
        });
    }
    any_cell(grid, at, block, |c| {
        let q = grid.cell[c].load(Relaxed);
        q < DEAD && near(q)
    })
}

/// Whether `f` holds for a cell of `block` around cell `at`: its indices wrapped on the axes
/// that wrap, those off the grid on the others left out.
fn any_cell(grid: &Grid, at: &[usize], block: &Block, mut f: impl FnMut(usize) -> bool) -> bool {
    let dim = grid.dim;
    'cells: for off in block.offsets.chunks_exact(block.dim) {
        let mut c = 0usize;
        for k in (0..dim).rev() {
            let n = grid.counts[k] as i64;
            let mut i = at[k] as i64 + off[k];
            if grid.wrap[k] {
                i = i.rem_euclid(n);
            } else if i < 0 || i >= n {
                continue 'cells;
            }
            c = c * grid.counts[k] + i as usize;
        }
        if f(c) {
            return true;
        }
    }
    false
}

/// Whether sample `q` of `out` lies nearer to `p` (of `class` and scale `s`) than their
/// radius, by nearest images where an axis wraps.
fn too_near(
    grid: &Grid,
    m: &RMatrix,
    (p, class, s): (&[f64], usize, f64),
    out: Kept<'_>,
    q: usize,
) -> bool {
    let dim = grid.dim;
    let r = m.get(class, out.class[q] as usize) * s.max(out.scale[q]);
    let d2: f64 = (0..dim)
        .map(|k| {
            let e = nearest_image(grid, k, p[k] - out.coords[q * dim + k]);
            e * e
        })
        .sum();
    d2 < r * r
}

/// The points placed before a run, by cell: each its cell's linear index and its index in
/// the merged set (they lead it), sorted. A cell may hold several; none is in
/// [`Grid::cell`], whose cells they lie in are dead.
pub(super) struct PlacedCells(pub(super) Vec<(usize, u32)>);

/// Whether a placed point (of the merged set `kept`) lies nearer to `p` (class `class`,
/// scale `s`, in cell `at`) than their radius, over the cells of `block`.
pub(super) fn near_placed(
    grid: &Grid,
    placed: &PlacedCells,
    (kept, m): (Kept<'_>, &RMatrix),
    (p, at): (&[f64], &[usize]),
    (class, s): (usize, f64),
    block: &Block,
) -> bool {
    any_cell(grid, at, block, |c| {
        let from = placed.0.partition_point(|e| e.0 < c);
        placed.0[from..]
            .iter()
            .take_while(|e| e.0 == c)
            .any(|&(_, q)| too_near(grid, m, (p, class, s), kept, q as usize))
    })
}

/// The difference `e` of two coordinates on axis `k`, of its nearest image where the axis
/// wraps.
pub(super) fn nearest_image(grid: &Grid, k: usize, e: f64) -> f64 {
    if !grid.wrap[k] {
        return e;
    }
    let period = grid.hi[k] - grid.lo[k];
    if e > 0.5 * period {
        e - period
    } else if e < -0.5 * period {
        e + period
    } else {
        e
    }
}
