//! The CPU twin of `shaders/phases.wgsl`: the same steps, darts, searches and integers.

use super::{EMPTY, Lattice, PhasePlan, SETTLE, SETTLE_STREAM, Step, draw, scale};
use crate::parallel::{on_threads, resolve};

/// Below this many cells a step runs on the calling thread.
const THREADED_FROM: u64 = 4096;

/// Runs every step of `plan` over a fresh grid: the grid's words and the open cells' bits
/// ([`Grid::open`](super::Grid::open)).
pub(super) fn run(plan: &PhasePlan, threads: usize) -> (Vec<u32>, Vec<u32>) {
    let l = &plan.lattice;
    let mut grid = vec![EMPTY; plan.cell_count() * l.dim];
    let mut open = vec![0u32; plan.cell_count().div_ceil(32)];
    let threads = resolve(threads);
    for s in plan.steps() {
        let found = on_threads(threads, s.len(), THREADED_FROM, |a, b| {
            step(plan, &grid, &s, a, b)
        });
        // No cell of the colour reads another's slot, so writing after the step is the
        // same as writing as each finishes (what the GPU does).
        for f in found {
            match f {
                Found::Sample(id, p) => {
                    let at = id as usize * l.dim;
                    grid[at..at + l.dim].copy_from_slice(&p[..l.dim]);
                }
                Found::Open(id) => open[id as usize / 32] |= 1 << (id % 32),
            }
        }
    }
    (grid, open)
}

/// What a cell of a step gave.
enum Found {
    /// Its sample.
    Sample(u32, [u32; 3]),
    /// Settled empty with a part the lattice could not decide.
    Open(u32),
}

/// The shader's entry point `step` (`shaders/phases.wgsl`) on the CPU: what the `a..b`-th
/// cells of the dart or settling step `s` gave, the invocations of one dispatch.
fn step(plan: &PhasePlan, grid: &[u32], s: &Step, a: u64, b: u64) -> Vec<Found> {
    let l = &plan.lattice;
    let mut out = Vec::new();
    let mut near = Vec::with_capacity(125);
    for t in a..b {
        let j = [
            (t % u64::from(s.span[0])) as u32,
            ((t / u64::from(s.span[0])) % u64::from(s.span[1])) as u32,
            (t / (u64::from(s.span[0]) * u64::from(s.span[1]))) as u32,
        ];
        let c: [u32; 3] = core::array::from_fn(|i| l.cell_of(i, s.colour[i], j[i]));
        let id = l.index(c);
        if grid[id as usize * l.dim] != EMPTY {
            continue;
        }
        gather(l, grid, c, &mut near);
        let ext: [u32; 3] = core::array::from_fn(|i| l.cell_extent(i, c[i]));
        let got = if s.pass == SETTLE {
            settle(plan, id, ext, &near)
        } else {
            let p: [u32; 3] =
                core::array::from_fn(|i| scale(draw(plan.keys, id, s.pass * 4 + i as u32), ext[i]));
            free(l, p, &near).then_some(Found::Sample(id, p))
        };
        out.extend(got);
    }
    out
}

/// The samples of the cells within [`REACH`](super::REACH) of cell `c`, in steps from its corner (on a
/// periodic axis, the image on the side the neighbour was reached from).
fn gather(l: &Lattice, grid: &[u32], c: [u32; 3], near: &mut Vec<[i32; 3]>) {
    near.clear();
    l.neighbours(c, |n, wrap| {
        let at = l.index(n) as usize * l.dim;
        if grid[at] == EMPTY {
            return;
        }
        // Wrapping u32 sums, as the shader's: the true value is small. One period back or
        // on is the extent, not cells * width.
        near.push(core::array::from_fn(|i| {
            if i < l.dim {
                let shift = (wrap[i] as u32).wrapping_mul(l.extent[i]);
                l.corner(i, n[i])
                    .wrapping_add(grid[at + i])
                    .wrapping_add(shift)
                    .wrapping_sub(l.corner(i, c[i])) as i32
            } else {
                0
            }
        }));
    });
}

/// Whether `p` (steps from the cell's corner) is at least `radius` from every sample near.
fn free(l: &Lattice, p: [u32; 3], near: &[[i32; 3]]) -> bool {
    near.iter().all(|q| {
        let mut sum = 0u32;
        for i in 0..l.dim {
            let d = (p[i] as i32 - q[i]).unsigned_abs();
            let sq = d.saturating_mul(d);
            if sq >= l.conflict {
                return true;
            }
            sum += sq;
        }
        sum >= l.conflict
    })
}

/// Whether one sample near covers the whole box `[lo, hi]`: its farthest corner within
/// `cover`.
fn covered(l: &Lattice, lo: [u32; 3], hi: [u32; 3], near: &[[i32; 3]]) -> bool {
    near.iter().any(|q| {
        let mut sum = 0u32;
        for i in 0..l.dim {
            let d = (lo[i] as i32 - q[i])
                .unsigned_abs()
                .max((hi[i] as i32 - q[i]).unsigned_abs());
            let sq = d.saturating_mul(d);
            if sq > l.cover {
                return false;
            }
            sum += sq;
        }
        sum <= l.cover
    })
}

/// Where a settling search stands: the next box to visit (its corner, in steps from the
/// cell's, and its halvings left) and the darts thrown so far. The search is a depth-first
/// walk of the boxes in preorder, children in the order of their corner bits (axis 0 the
/// lowest), held without a stack: the next box follows from the current one. So a GPU lane
/// can stop after any number of visits and go on in a later dispatch (lavapipe ends a
/// lane's loops after 65,535 iterations in all).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Search {
    /// The next box's corner.
    pub(crate) x: [u32; 3],
    /// The next box's halvings left.
    pub(crate) j: u32,
    /// Darts thrown.
    pub(crate) tries: u32,
    /// Whether a point's box was left neither covered nor holding a free point: the part
    /// of the cell the lattice cannot decide, left to the finish.
    pub(crate) open: bool,
}

/// What one visit of a box gave.
pub(crate) enum Visit {
    /// A free lattice point: the cell's sample.
    Found([u32; 3]),
    /// The walk goes on.
    Next,
    /// Every box has been visited: the cell is covered (up to the lattice).
    End,
}

impl Search {
    /// The walk's start: the root box `[0, 2^levels)`.
    pub(crate) fn new(levels: u32) -> Self {
        Self {
            x: [0; 3],
            j: levels,
            tries: 0,
            open: false,
        }
    }

    /// Visits the next box of cell `id` (extent `ext`): skipped when outside the cell or
    /// covered by one sample near; otherwise one dart, kept when free, and the walk goes
    /// into the box's first child (a point's box has none).
    pub(crate) fn visit(
        &mut self,
        plan: &PhasePlan,
        id: u32,
        ext: [u32; 3],
        near: &[[i32; 3]],
    ) -> Visit {
        let l = &plan.lattice;
        let d = l.dim;
        let x = self.x;
        let j = self.j;
        if (0..d).all(|i| x[i] < ext[i]) {
            let hi: [u32; 3] = core::array::from_fn(|i| {
                if i < d {
                    (x[i] + (1 << j)).min(ext[i])
                } else {
                    0
                }
            });
            if !covered(l, x, hi, near) {
                let stream = SETTLE_STREAM.wrapping_add(self.tries.wrapping_mul(4));
                self.tries = self.tries.wrapping_add(1);
                let p: [u32; 3] = core::array::from_fn(|i| {
                    if i < d {
                        x[i] + scale(
                            draw(plan.keys, id, stream.wrapping_add(i as u32)),
                            hi[i] - x[i],
                        )
                    } else {
                        0
                    }
                });
                if free(l, p, near) {
                    return Visit::Found(p);
                }
                if j > 0 {
                    self.j = j - 1;
                    return Visit::Next;
                }
                self.open = true;
            }
        }
        if self.advance(l.levels, d) {
            Visit::Next
        } else {
            Visit::End
        }
    }

    /// Moves to the box after the current one's subtree: its next sibling, or its nearest
    /// ancestor's; false past the root.
    fn advance(&mut self, levels: u32, d: usize) -> bool {
        while self.j < levels {
            let j = self.j;
            let b: u32 = (0..d).map(|i| ((self.x[i] >> j) & 1) << i).sum();
            let parent = !((2u32 << j) - 1);
            for i in 0..d {
                self.x[i] &= parent;
            }
            if b + 1 < 1 << d {
                for i in 0..d {
                    self.x[i] += (((b + 1) >> i) & 1) << j;
                }
                return true;
            }
            self.j = j + 1;
        }
        false
    }
}

/// The settling search of an empty cell `id` of extent `ext`, to its end: a free lattice
/// point; or, when every part of the cell is covered or a single point in conflict, nothing
/// or (where some point's box was not shown covered) the cell as open.
fn settle(plan: &PhasePlan, id: u32, ext: [u32; 3], near: &[[i32; 3]]) -> Option<Found> {
    let mut search = Search::new(plan.lattice.levels);
    loop {
        match search.visit(plan, id, ext, near) {
            Visit::Found(p) => return Some(Found::Sample(id, p)),
            Visit::Next => {}
            Visit::End => return search.open.then_some(Found::Open(id)),
        }
    }
}
