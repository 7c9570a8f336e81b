//! `phases`: an exact, maximal Poisson-disk sampler made for a compute shader, and its CPU
//! twin. After Wei 2008 (phase groups: cells coloured so that two cells of one colour can
//! never hold conflicting samples) and Ebeida et al. 2012 (darts per cell, then the cells'
//! uncovered parts, until the set is maximal).
//!
//! **The lattice.** Every sample sits on an integer lattice of step `unit`, a power of two, so
//! that its f64 coordinates `(origin + g) * unit` are exact. The background grid's cells are
//! `width` lattice steps wide (between 4096 and 8191 where the coordinates allow, never
//! under [`MIN_WIDTH`]), as wide as the coverage radius allows: `dim * width^2 <= cover`, so a
//! cell holding a sample is covered by it. Two samples conflict when their squared lattice
//! distance is under `conflict`, an integer just above `(radius / unit)^2`: the decision is
//! made in `u32` arithmetic alone (no float decides a conflict), and the bounds below keep
//! every sum under `2^31`. The margins (1/256 of a step on each side of `radius / unit`) absorb
//! the rounding of the f64 checks made afterwards on the written coordinates (`stats`), so
//! they agree with the integers.
//!
//! **The passes.** Cell `c` has colour `c mod 3` on each axis (a periodic axis whose cell
//! count is not a multiple of 3 gives its last one or two cells colours of their own), so two
//! cells of one colour are at least 3 cells apart on some axis, farther than `radius`, and no
//! cell of the colour reads a cell another of the colour writes: a colour's cells run in any
//! order, on any number of threads or GPU lanes, with the same result. Each of `passes` passes
//! runs every colour, in an order drawn from the seed, and every empty cell of the colour throws
//! one dart uniform over the cell and keeps it if it is free. A last round over the colours
//! *settles* each empty cell: it searches the cell, depth first through halvings, for a free
//! lattice point, dropping any part covered by one sample (every corner within `cover`), until
//! it finds one or has shown the cell covered. A cell settled empty stays covered (samples
//! only come), so the set is maximal on the lattice: every point of the domain lies within
//! `radius * (1 + 1/width)` of a sample (the extra is one lattice step, the lattice's
//! resolution). Where a box of one step was left undecided the cell is *open*; the finish
//! (on the host, after the CPU's passes or the GPU's) searches the open cells on a lattice
//! [`MAX_FINE_BITS`] halvings finer, so the set is maximal up to one fine step, about
//! `2^-31` of the radius.
//!
//! **The random stream** is a counter-based hash of `(seed, cell, stream)` ([`draw`]): no
//! shared state, so the GPU (`poisson_gpu::phases`, `shaders/phases.wgsl`) makes the same
//! darts as [`PhasePlan::run`] and writes the same grid, bit for bit.

mod finish;
mod run;

pub use finish::{Fine, Grid, MAX_FINE_BITS};

use poisson_geom::error::{Error, Result};
use poisson_geom::pointset::PointSet;

/// The most dimensions the phases sampler runs in: 3 cells between two cells of one colour
/// must be wider than the radius, `2 * width >= radius / unit`, which holds up to 3D.
pub const MAX_DIM: usize = 3;
/// The narrowest cell, in lattice steps: coordinates far from the origin for the radius (where
/// f64 cannot place samples finer than this) are an error.
pub const MIN_WIDTH: u32 = 16;
/// A grid slot without a sample.
pub const EMPTY: u32 = u32::MAX;
/// Dart passes before the settling round (`--passes`).
pub const DEFAULT_PASSES: u32 = 8;
/// The most dart passes.
pub const MAX_PASSES: u32 = 1 << 20;
/// The pass number of the settling round in a [`Step`].
pub const SETTLE: u32 = u32::MAX;
/// The first stream of the settling round's darts (each try takes 4).
pub const SETTLE_STREAM: u32 = 0x8000_0000;
/// Cells searched around a cell on each side (`2 * width` reaches past `radius`).
pub const REACH: i32 = 2;
/// The most cells a grid may have: indices fit a `u32`, and GPU grids an `i32` too.
pub const MAX_CELLS: u64 = (1 << 31) - 1;
/// The widest cell aimed for: `width < 2^13` keeps every squared distance the shader sums
/// under `2^31` in 3D.
const WIDTH_BITS: i32 = 12;

/// The lattice and the background grid of a run ([`PhasePlan::lattice`]); unused axes have
/// one cell of one step.
#[derive(Debug, Clone, PartialEq)]
pub struct Lattice {
    /// Dimensions, 1 to [`MAX_DIM`].
    pub dim: usize,
    /// The lattice step, a power of two.
    pub unit: f64,
    /// The lattice coordinate of the first cell's corner on each axis.
    pub origin: [i64; 3],
    /// The domain's length in steps on each axis (the period, on a periodic axis).
    pub extent: [u32; 3],
    /// Cells on each axis.
    pub cells: [u32; 3],
    /// The widest cell, in steps.
    pub width: u32,
    /// Each axis's base cell width: `width` on a bounded axis (its last cell may be
    /// narrower), `floor(extent / cells)` on a periodic one, whose first `rem` cells are one
    /// step wider, so that no cell there is narrow.
    pub base: [u32; 3],
    /// Cells one step wider than `base` at the start of a periodic axis.
    pub rem: [u32; 3],
    /// The smallest free squared lattice distance: `>= (radius / unit)^2`.
    pub conflict: u32,
    /// The largest squared lattice distance counted as covered: `< (radius / unit)^2`.
    pub cover: u32,
    /// The halvings from the root box (`2^levels >= width`) to one lattice point.
    pub levels: u32,
    /// The periodic axes.
    pub periodic: [bool; 3],
    /// Colours on each axis: 3, or 4 or 5 on a periodic axis whose cell count is not a
    /// multiple of 3.
    pub colours: [u32; 3],
}

/// One dispatch: every cell of one colour, in a dart pass or the settling round.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Step {
    /// The pass, or [`SETTLE`].
    pub pass: u32,
    /// The colour on each axis.
    pub colour: [u32; 3],
    /// How many cells of the colour on each axis.
    pub span: [u32; 3],
}

impl Step {
    /// The cells of the step.
    #[must_use]
    pub fn len(&self) -> u64 {
        self.span.iter().map(|&s| u64::from(s)).product()
    }

    /// Whether the colour has no cell.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A phases run, planned: the lattice, the seed's keys and the passes. [`PhasePlan::run`] is
/// the CPU twin; `poisson_gpu::phases` runs the same plan on a device.
#[derive(Debug, Clone, PartialEq)]
pub struct PhasePlan {
    /// The lattice and grid.
    pub lattice: Lattice,
    /// The finish's finer lattice.
    pub fine: Fine,
    /// The seed as two hash keys.
    pub keys: [u32; 2],
    /// Dart passes before the settling round.
    pub passes: u32,
}

/// Lowbias32 (C. Wellons, "Prospecting for hash functions", 2018): a 32-bit integer mix.
#[must_use]
pub fn mix(mut x: u32) -> u32 {
    x ^= x >> 16;
    x = x.wrapping_mul(0x7feb_352d);
    x ^= x >> 15;
    x = x.wrapping_mul(0x846c_a68b);
    x ^= x >> 16;
    x
}

/// The random word of `stream` at `cell`: a pure function of the keys, the cell and the
/// stream, the same in `shaders/phases.wgsl`.
#[must_use]
pub fn draw(keys: [u32; 2], cell: u32, stream: u32) -> u32 {
    mix(mix(mix(cell ^ keys[0]).wrapping_add(stream)) ^ keys[1])
}

/// `floor(h * n / 2^32)`: a word scaled to `[0, n)` (Lemire's multiply-shift).
#[must_use]
pub fn scale(h: u32, n: u32) -> u32 {
    ((u64::from(h) * u64::from(n)) >> 32) as u32
}

/// The largest `w` with `w * w <= v`.
fn isqrt(v: u64) -> u64 {
    let mut w = (v as f64).sqrt() as u64;
    while w * w > v {
        w -= 1;
    }
    while (w + 1) * (w + 1) <= v {
        w += 1;
    }
    w
}

impl PhasePlan {
    /// Plans a run over the box `[lo, hi)` with minimum distance `radius`.
    ///
    /// # Errors
    /// [`Error::AlgorithmDimension`] over [`MAX_DIM`]; [`Error::InvalidRadius`];
    /// [`Error::Parameter`] naming `radius` (not finite and
    /// positive, or so small the grid would pass [`MAX_CELLS`]), `bounds` (not finite, empty,
    /// or so far from the origin that f64 cannot hold a cell of [`MIN_WIDTH`] steps),
    /// `periodic` (a periodic axis shorter than 5 cells) or `passes`.
    pub fn new<const N: usize>(
        lo: [f64; N],
        hi: [f64; N],
        radius: f64,
        periodic: [bool; N],
        seed: u64,
        passes: u32,
    ) -> Result<Self> {
        check_inputs(&lo, &hi, radius, passes)?;
        let mut lattice = Lattice::scaled(&lo, &hi, radius, &periodic)?;
        let mut total: u64 = 1;
        for i in 0..N {
            lattice.axis(i, lo[i], hi[i], periodic[i], radius)?;
            total = total.saturating_mul(u64::from(lattice.cells[i]));
        }
        if total > MAX_CELLS {
            return Err(too_fine(radius));
        }
        Ok(Self {
            fine: Fine::new(&lattice, radius, &lo, &hi),
            lattice,
            keys: [seed as u32, (seed >> 32) as u32],
            passes,
        })
    }

    /// Cells in the grid.
    #[must_use]
    pub fn cell_count(&self) -> usize {
        self.lattice.cells.iter().map(|&c| c as usize).product()
    }

    /// The dispatches, in order: each pass's colours in an order drawn from the seed, then
    /// the settling round's.
    #[must_use]
    pub fn steps(&self) -> Vec<Step> {
        let l = &self.lattice;
        let mut colours = Vec::new();
        for c2 in 0..l.colours[2] {
            for c1 in 0..l.colours[1] {
                for c0 in 0..l.colours[0] {
                    colours.push([c0, c1, c2]);
                }
            }
        }
        let mut out = Vec::with_capacity(colours.len() * (self.passes as usize + 1));
        for pass in (0..self.passes).chain([SETTLE]) {
            let mut order = colours.clone();
            // Fisher-Yates with the pass's own stream of the shuffle cell (u32::MAX).
            for i in (1..order.len()).rev() {
                let h = draw(
                    self.keys,
                    u32::MAX,
                    pass.wrapping_mul(64).wrapping_add(i as u32),
                );
                order.swap(i, scale(h, i as u32 + 1) as usize);
            }
            out.extend(order.into_iter().map(|colour| Step {
                pass,
                colour,
                span: core::array::from_fn(|i| l.span(i, colour[i])),
            }));
        }
        out
    }

    /// Runs the plan on `threads` threads (0: every core): the lattice's passes and settling
    /// round, then [`PhasePlan::finish`]. The same grid on any thread count, and from
    /// `poisson_gpu::phases`.
    #[must_use]
    pub fn run(&self, threads: usize) -> Grid {
        let (words, open) = run::run(self, threads);
        self.finish(words, open, threads)
    }

    /// The finish of a lattice run (its grid's `words` and `open` bits, from
    /// [`PhasePlan::run`]'s passes or a device's): the open cells, and the cells along a lower
    /// face off the lattice, searched on the [`Fine`] lattice a colour at a time on `threads`
    /// threads (0: every core; the same grid on any count), so the set is maximal up to one
    /// fine step.
    ///
    /// # Panics
    /// When `words` is shorter than the plan's grid (`dim` words a cell); missing `open`
    /// words count as cells not open.
    #[must_use]
    pub fn finish(&self, words: Vec<u32>, open: Vec<u32>, threads: usize) -> Grid {
        finish::finish(self, words, open, threads)
    }

    /// The samples of a grid as exact f64 coordinates: the lattice's cell by cell (axis 0
    /// fastest), then the finish's in the order found.
    #[must_use]
    pub fn points<const N: usize>(&self, grid: &Grid) -> Vec<[f64; N]> {
        debug_assert_eq!(N, self.lattice.dim);
        self.coords(grid)
            .chunks_exact(N)
            .map(|p| core::array::from_fn(|i| p[i]))
            .collect()
    }

    /// [`PhasePlan::points`] as a [`PointSet`], for any dimension.
    #[must_use]
    pub fn set(&self, grid: &Grid) -> PointSet {
        PointSet {
            dim: self.lattice.dim,
            coords: self.coords(grid),
        }
    }

    /// The samples' coordinates, `dim` a sample.
    fn coords(&self, grid: &Grid) -> Vec<f64> {
        let l = &self.lattice;
        let d = l.dim;
        let mut out = Vec::new();
        for (id, cell) in grid.words.chunks_exact(d).enumerate() {
            if cell[0] == EMPTY {
                continue;
            }
            let c = l.coords(id as u32);
            out.extend((0..d).map(|i| {
                let g = l.origin[i] + i64::from(l.corner(i, c[i])) + i64::from(cell[i]);
                g as f64 * l.unit
            }));
        }
        let fine = libm::ldexp(l.unit, -(self.fine.bits as i32));
        for p in &grid.fine {
            out.extend(p[..d].iter().map(|&g| g as f64 * fine));
        }
        out
    }
}

/// The checks of [`PhasePlan::new`] before any arithmetic.
fn check_inputs(lo: &[f64], hi: &[f64], radius: f64, passes: u32) -> Result<()> {
    let n = lo.len();
    if n == 0 || n > MAX_DIM {
        return Err(Error::AlgorithmDimension {
            algorithm: "phases",
            got: n,
            max: MAX_DIM,
        });
    }
    if !(radius.is_finite() && radius > 0.0) {
        return Err(Error::InvalidRadius(radius));
    }
    if passes > MAX_PASSES {
        return Err(Error::parameter_error(
            "passes",
            format!("must be at most {MAX_PASSES}, got {passes}"),
        ));
    }
    for i in 0..n {
        if !(lo[i].is_finite() && hi[i].is_finite() && lo[i] < hi[i]) {
            return Err(Error::parameter_error(
                "bounds",
                format!(
                    "axis {i} must be finite with min < max, got [{}, {})",
                    lo[i], hi[i]
                ),
            ));
        }
    }
    Ok(())
}

/// The margin of every distance decision, in steps (of the lattice or the finish's): a
/// conflict needs the squared distance at least `(radius / step + MARGIN)^2`, a cover at
/// most `(radius / step - MARGIN)^2`.
const MARGIN: f64 = 1.0 / 256.0;

/// The finest power-of-two exponent `e` of a step over the box `[lo, hi)` that f64 still
/// holds exactly: every coordinate a multiple of `2^e` with `|x| / 2^e` under `2^52`, or
/// `2^44` on a periodic axis (whose f64 wrap `P - |dx|` must round by less than
/// [`MARGIN`]). The lattice's step and the finish's are both at least this fine.
fn finest_exact(lo: &[f64], hi: &[f64], periodic: &[bool]) -> i32 {
    (0..lo.len())
        .map(|i| {
            let far = lo[i].abs().max(hi[i].abs());
            let bits = if periodic[i] { 44 } else { 52 };
            (libm::ceil(libm::log2(far)) as i32).saturating_sub(bits)
        })
        .max()
        .unwrap_or(i32::MIN)
}

fn too_fine(radius: f64) -> Error {
    Error::parameter_error(
        "radius",
        format!(
            "{radius} is too small for the domain: the phases grid would have more than \
             {MAX_CELLS} cells"
        ),
    )
}

impl Lattice {
    /// The step, the bounds and the cell width for `radius` over the box, its axes not yet
    /// laid out ([`Lattice::axis`]).
    fn scaled(lo: &[f64], hi: &[f64], radius: f64, periodic: &[bool]) -> Result<Self> {
        let n = lo.len();
        // The step: a power of two making the cell about 2^12 steps wide ...
        let side = radius / (n as f64).sqrt();
        let mut exp = libm::floor(libm::log2(side)) as i32 - WIDTH_BITS;
        // ... or coarser, so that every coordinate is an exact multiple of it.
        exp = exp.max(finest_exact(lo, hi, periodic));
        let unit = libm::ldexp(1.0, exp);
        let q = radius / unit;
        let conflict = libm::ceil((q + MARGIN) * (q + MARGIN));
        let cover = libm::floor((q - MARGIN) * (q - MARGIN)).max(0.0);
        let width = isqrt(cover as u64 / n as u64);
        if width < u64::from(MIN_WIDTH) || conflict > f64::from(1u32 << 30) {
            return Err(Error::parameter_error(
                "bounds",
                format!(
                    "are too far from the origin for radius {radius}: f64 cannot place \
                     samples on a lattice of {MIN_WIDTH} steps a cell there (the cell would \
                     be {width} steps wide)"
                ),
            ));
        }
        let (conflict, cover, width) = (conflict as u32, cover as u32, width as u32);
        debug_assert!((2 * width + 1) * (2 * width + 1) >= conflict);
        Ok(Self {
            dim: n,
            unit,
            origin: [0; 3],
            extent: [1; 3],
            cells: [1; 3],
            width,
            base: [1; 3],
            rem: [0; 3],
            conflict,
            cover,
            levels: u32::BITS - (width - 1).leading_zeros(),
            periodic: [false; 3],
            colours: [1; 3],
        })
    }

    /// Lays out axis `i`: its first step, extent, cells and colours.
    fn axis(&mut self, i: usize, lo: f64, hi: f64, periodic: bool, radius: f64) -> Result<()> {
        let unit = self.unit;
        let first = libm::ceil(lo / unit);
        let extent = if periodic {
            libm::floor((hi - lo) / unit)
        } else {
            libm::ceil(hi / unit) - first
        };
        let cells = libm::ceil(extent / f64::from(self.width));
        if cells > MAX_CELLS as f64 || extent > f64::from(u32::MAX) {
            return Err(too_fine(radius));
        }
        let (extent, cells) = (extent as u32, cells as u32);
        let (base, rem) = if periodic {
            (extent / cells.max(1), extent % cells.max(1))
        } else {
            (self.width, 0)
        };
        // Two cells between two samples must part them (the search's reach and the
        // colours' separation): on a periodic axis, whose cells are `base` or `base + 1`
        // wide, at least 5 cells and wide enough ones.
        let parted = u64::from(2 * base + 1).pow(2) >= u64::from(self.conflict);
        if periodic && (cells < 5 || !parted) {
            let least = if self.dim == 3 { 8 } else { 5 };
            return Err(Error::parameter_error(
                "periodic",
                format!(
                    "axis {i} is periodic and {cells} cells long at radius {radius}; the \
                     phases algorithm needs at least {least} (a period of {} or more)",
                    f64::from(least) * f64::from(self.width) * unit
                ),
            ));
        }
        self.base[i] = base;
        self.rem[i] = rem;
        self.origin[i] = first as i64;
        self.extent[i] = extent;
        self.cells[i] = cells;
        self.periodic[i] = periodic;
        self.colours[i] = if periodic { 3 + cells % 3 } else { 3 };
        Ok(())
    }

    /// Calls `f` with each cell within [`REACH`] of cell `c` (axis 0 fastest) and, on each
    /// axis, -1, 0 or 1: whether it was reached a period back, in place or a period on.
    pub(crate) fn neighbours(&self, c: [u32; 3], mut f: impl FnMut([u32; 3], [i32; 3])) {
        let span = |i: usize| if i < self.dim { -REACH..=REACH } else { 0..=0 };
        for o2 in span(2) {
            for o1 in span(1) {
                'cell: for o0 in span(0) {
                    let o = [o0, o1, o2];
                    let mut n = [0u32; 3];
                    let mut wrap = [0i32; 3];
                    for i in 0..3 {
                        let cells = self.cells[i] as i32;
                        let mut v = c[i] as i32 + o[i];
                        if v < 0 || v >= cells {
                            if !self.periodic[i] {
                                continue 'cell;
                            }
                            wrap[i] = if v < 0 { -1 } else { 1 };
                            v -= wrap[i] * cells;
                        }
                        n[i] = v as u32;
                    }
                    f(n, wrap);
                }
            }
        }
    }

    /// The colour of cell `c`, as an index over every axis's colours (axis 0 fastest).
    #[must_use]
    pub fn colour_index(&self, c: [u32; 3]) -> u32 {
        let mut k = 0;
        for i in (0..3).rev() {
            let regular = self.regular(i);
            let colour = if c[i] < regular {
                c[i] % 3
            } else {
                3 + c[i] - regular
            };
            k = k * self.colours[i] + if i < self.dim { colour } else { 0 };
        }
        k
    }

    /// Cells of colour `colour` on axis `i`.
    #[must_use]
    pub fn span(&self, i: usize, colour: u32) -> u32 {
        let n = self.cells[i];
        if i >= self.dim {
            return u32::from(colour == 0);
        }
        let regular = self.regular(i);
        if colour < 3 {
            if colour < regular {
                (regular - colour).div_ceil(3)
            } else {
                0
            }
        } else {
            u32::from(regular + colour - 3 < n)
        }
    }

    /// The cell index on axis `i` of the `j`-th cell of colour `colour`.
    #[must_use]
    pub fn cell_of(&self, i: usize, colour: u32, j: u32) -> u32 {
        if colour < 3 {
            colour + 3 * j
        } else {
            self.regular(i) + colour - 3
        }
    }

    /// The cells of axis `i` coloured 0, 1, 2 in turn: all of a bounded axis, and on a
    /// periodic one all but its last `cells % 3`, which take colours of their own (3 on).
    fn regular(&self, i: usize) -> u32 {
        let n = self.cells[i];
        if self.periodic[i] { n - n % 3 } else { n }
    }

    /// A cell's coordinates from its index (axis 0 fastest).
    #[must_use]
    pub fn coords(&self, id: u32) -> [u32; 3] {
        let [n0, n1, _] = self.cells;
        [id % n0, (id / n0) % n1, id / (n0 * n1)]
    }

    /// A cell's index from its coordinates.
    #[must_use]
    pub fn index(&self, c: [u32; 3]) -> u32 {
        c[0] + self.cells[0] * (c[1] + self.cells[1] * c[2])
    }

    /// The first step of cell `c` on axis `i`.
    #[must_use]
    pub fn corner(&self, i: usize, c: u32) -> u32 {
        c * self.base[i] + c.min(self.rem[i])
    }

    /// The cell's width in steps on axis `i`.
    #[must_use]
    pub fn cell_extent(&self, i: usize, c: u32) -> u32 {
        if i >= self.dim {
            return 1;
        }
        let wide = self.base[i] + u32::from(c < self.rem[i]);
        (self.extent[i] - self.corner(i, c)).min(wide)
    }
}

#[cfg(test)]
mod tests;
