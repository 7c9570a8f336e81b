//! The fixed-point form of a relaxation, shared word for word by the CPU twin
//! ([`gbn_step`](crate::gbn::gbn_step)) and `shaders/gbn.wgsl`: positions as integers on a
//! lattice (the longest axis [`2^UNIT_BITS`](UNIT_BITS) units), the Gaussian tabulated, and
//! every sum an integer sum, so the result does not depend on the order pairs are met in:
//! neither on the thread count nor on the GPU's atomics.
//!
//! The scale of each quantity (all sums are i32 and wrap, the same on both sides):
//! - a pair's offset, shifted right by the plan's `shift` bits (to nearest, so `-d` gives `-ds`),
//!   is under `2^DIFF_BITS` on every axis within the reach;
//! - the kernel `exp(-d^2 / (2 sigma^2))` is tabulated at `2^WEIGHT_BITS` for its peak over
//!   `d^2 >> tb`, and read by linear interpolation;
//! - a point's force is `sum ds * w` (under `2^29` a pair, summed in 64 bits and held
//!   within `2^30`), its move
//!   `tau * force * 2^(shift - WEIGHT_BITS)` units, rounded toward 0 at `2^-FINE_BITS` of
//!   a shifted unit, held within the reach.

use crate::bounds::{Bounds, MAX_DIM};
use poisson_geom::error::{Error, Result};

/// A point's share of the energy sums each pair's weight shifted right by this, so that a
/// u32 holds the shares of 2^20 neighbours.
pub const ENERGY_SHIFT: u32 = 4;
/// The longest axis is `2^UNIT_BITS` lattice units: differences and sums of two positions fit
/// an i32.
pub const UNIT_BITS: u32 = 30;
/// A shifted offset within the reach is under `2^DIFF_BITS`.
pub const DIFF_BITS: u32 = 14;
/// The kernel's peak, `2^WEIGHT_BITS`.
pub const WEIGHT_BITS: u32 = 15;
/// The step `tau` is held as `tau * 2^TAU_BITS`.
pub const TAU_BITS: u32 = 10;
/// A move is rounded at `2^-FINE_BITS` of a shifted unit.
pub const FINE_BITS: u32 = 8;
/// The move's last shift after the 16 bits of the split product.
pub const MOVE_SHIFT: u32 = TAU_BITS + WEIGHT_BITS - FINE_BITS - 16;
/// The table has about this many entries.
const TABLE: i64 = 4096;
/// The most axes the GPU takes (its parameter block holds 8).
pub const GPU_MAX_DIM: usize = 6;

/// A relaxation's fixed-point lattice and kernel.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    dim: usize,
    n: usize,
    lo: Vec<f64>,
    hi: Vec<f64>,
    unit: f64,
    len: [i32; MAX_DIM],
    periodic: [bool; MAX_DIM],
    shift: u32,
    reach2: i32,
    grid_reach: i32,
    tb: u32,
    table: Vec<i32>,
    tau_q: i32,
    max_fine: i32,
    grid: Layout,
}

/// The cell grid's shape: cells per axis, each at least `grid_reach / span` wide, so a
/// point's neighbours lie in the `(2 span + 1)^d` cells around its own.
#[derive(Debug, Clone, PartialEq)]
struct Layout {
    span: u32,
    cells: [u32; MAX_DIM],
    width: [i32; MAX_DIM],
}

impl Plan {
    /// The plan of `n` points in `bounds` under a kernel of width `sigma` (bounds' units) cut
    /// at `reach`, moving by `tau` times the gradient times sigma^2.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`bounds`) when an axis is under `2^-UNIT_BITS` of the longest;
    /// (`step`) for a `tau` the lattice cannot hold.
    pub(crate) fn new(bounds: &Bounds, n: usize, sigma: f64, reach: f64, tau: f64) -> Result<Self> {
        let dim = bounds.dim();
        let longest = (0..dim).map(|k| bounds.extent(k)).fold(0.0, f64::max);
        let unit = longest / f64::from(1u32 << UNIT_BITS);
        let mut len = [0i32; MAX_DIM];
        let mut periodic = [false; MAX_DIM];
        for k in 0..dim {
            let l = (bounds.extent(k) / unit)
                .floor()
                .min(f64::from(1u32 << UNIT_BITS));
            if l < 16.0 {
                return Err(Error::parameter_error(
                    "bounds",
                    format!(
                        "axis {k} is {} wide, too narrow beside the longest ({longest}): axes \
                         may differ by at most 2^26 times",
                        bounds.extent(k)
                    ),
                ));
            }
            len[k] = l as i32;
            periodic[k] = bounds.periodic(k);
        }
        let r_units = (reach / unit)
            .floor()
            .clamp(1.0, f64::from(1u32 << UNIT_BITS)) as i64;
        let mut shift = 0;
        while (r_units >> shift) >= 1 << DIFF_BITS {
            shift += 1;
        }
        let scale = f64::from(1u32 << shift);
        let r_s = r_units as f64 / scale;
        let reach2 = ((r_s * r_s).floor() as i64).clamp(1, (1 << (2 * DIFF_BITS)) - 1);
        let mut tb = 0;
        while (reach2 >> tb) > TABLE {
            tb += 1;
        }
        let sigma_s = sigma / unit / scale;
        let inv = 0.5 / (sigma_s * sigma_s);
        let peak = f64::from(1u32 << WEIGHT_BITS);
        let table = (0..(reach2 >> tb) + 2)
            .map(|i| (peak * (-((i << tb) as f64) * inv).exp()).round() as i32)
            .collect();
        let tau_q = (tau * f64::from(1u32 << TAU_BITS)).round();
        if !(1.0..f64::from(1u32 << 16)).contains(&tau_q) {
            return Err(Error::parameter_error(
                "step",
                format!("{tau} (scaled to this dimension) is outside what the lattice holds"),
            ));
        }
        let grid_reach = r_units + (1 << shift);
        let span: u32 = if dim <= 3 { 2 } else { 1 };
        let mut cells = [1u32; MAX_DIM];
        let mut width = [0i32; MAX_DIM];
        for k in 0..dim {
            let g = (i64::from(span) * i64::from(len[k]) / (grid_reach + i64::from(span)))
                .clamp(1, 1 << 12);
            cells[k] = g as u32;
            width[k] = (i64::from(len[k]) / g) as i32;
        }
        let max_fine = if shift >= FINE_BITS {
            r_units >> (shift - FINE_BITS)
        } else {
            r_units << (FINE_BITS - shift)
        };
        Ok(Self {
            dim,
            n,
            lo: (0..dim).map(|k| bounds.lo(k)).collect(),
            hi: (0..dim).map(|k| bounds.hi(k)).collect(),
            unit,
            len,
            periodic,
            shift,
            reach2: reach2 as i32,
            grid_reach: grid_reach as i32,
            tb,
            table,
            tau_q: tau_q as i32,
            max_fine: max_fine as i32,
            grid: Layout { span, cells, width },
        })
    }

    /// The number of axes.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The number of points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the plan has no point.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Whether some axis is walled (not periodic).
    #[must_use]
    pub fn walled(&self) -> bool {
        self.periodic[..self.dim].iter().any(|&p| !p)
    }

    /// The kernel table (`table_len` words, see [`Plan::words`]).
    #[must_use]
    pub fn table(&self) -> &[i32] {
        &self.table
    }

    /// The cells of the grid, all axes together.
    #[must_use]
    pub fn cell_count(&self) -> usize {
        self.grid.cells[..self.dim]
            .iter()
            .map(|&c| c as usize)
            .product()
    }

    /// The parameter block of `shaders/gbn.wgsl` (its `Params`, 44 words): `dim, n, shift,
    /// reach2, grid_reach, tb, table_len, tau_q, span, max_fine, cells, 0`, then 8 words each
    /// of the axes' lengths, periodic flags, cell counts and cell widths.
    #[must_use]
    pub fn words(&self) -> [u32; 44] {
        let mut w = [0u32; 44];
        let head = [
            self.dim as u32,
            self.n as u32,
            self.shift,
            self.reach2 as u32,
            self.grid_reach as u32,
            self.tb,
            self.table.len() as u32,
            self.tau_q as u32,
            self.grid.span,
            self.max_fine as u32,
            self.cell_count() as u32,
            0,
        ];
        w[..12].copy_from_slice(&head);
        for k in 0..self.dim.min(8) {
            w[12 + k] = self.len[k] as u32;
            w[20 + k] = u32::from(self.periodic[k]);
            w[28 + k] = self.grid.cells[k];
            w[36 + k] = self.grid.width[k] as u32;
        }
        w
    }

    /// `points` (flat, in the bounds) on the lattice: `floor((x - lo) / unit)`, a point on
    /// the upper bound held on the last unit (wrapped to 0 on a periodic axis).
    #[must_use]
    pub fn to_lattice(&self, points: &[f64]) -> Vec<i32> {
        points
            .chunks_exact(self.dim)
            .flat_map(|p| {
                p.iter().enumerate().map(|(k, &x)| {
                    let q = ((x - self.lo[k]) / self.unit).floor();
                    let last = f64::from(self.len[k] - 1);
                    if q > last && self.periodic[k] {
                        0
                    } else {
                        q.clamp(0.0, last) as i32
                    }
                })
            })
            .collect()
    }

    /// Lattice positions back in the bounds' units, into `points`.
    pub fn from_lattice(&self, lattice: &[i32], points: &mut [f64]) {
        for (i, (x, &q)) in points.iter_mut().zip(lattice).enumerate() {
            let k = i % self.dim;
            let y = self.lo[k] + f64::from(q) * self.unit;
            *x = if y >= self.hi[k] {
                self.hi[k].next_down()
            } else {
                y
            };
        }
    }

    /// The energy of a step's summed shares (each pair's kernel counted from both ends).
    #[must_use]
    pub fn energy(&self, shares: u64) -> f64 {
        shares as f64 / f64::from(1u32 << (WEIGHT_BITS + 1 - ENERGY_SHIFT))
    }

    /// The kernel at squared shifted distance `d2 < reach2`, by linear interpolation.
    #[inline]
    pub(crate) fn weight(&self, d2: i32) -> i32 {
        let i = (d2 >> self.tb) as usize;
        let f = d2 & ((1 << self.tb) - 1);
        let (a, b) = (self.table[i], self.table[i + 1]);
        a + (((b - a) * f) >> self.tb)
    }

    /// The move of a force component, in lattice units (see the module's scales).
    #[inline]
    pub(crate) fn advance(&self, force: i64) -> i32 {
        let f = force.unsigned_abs().min(1 << 30) as u32;
        // floor(f * tau_q / 2^(TAU + WEIGHT - FINE)) by 16-bit halves: exact in 32 bits, as
        // the shader does it.
        let (fh, fl) = (f >> 16, f & 0xffff);
        let t = self.tau_q as u32;
        let fine = (((fh * t) + ((fl * t) >> 16)) >> MOVE_SHIFT) as i32;
        let fine = fine.min(self.max_fine);
        let units = if self.shift >= FINE_BITS {
            fine << (self.shift - FINE_BITS)
        } else {
            fine >> (FINE_BITS - self.shift)
        };
        if force < 0 { -units } else { units }
    }

    /// The largest move a step takes on an axis, in lattice units ([`Plan::advance`]'s cap).
    #[inline]
    pub(crate) fn max_move(&self) -> i32 {
        if self.shift >= FINE_BITS {
            self.max_fine << (self.shift - FINE_BITS)
        } else {
            self.max_fine >> (FINE_BITS - self.shift)
        }
    }

    /// Position `q` plus `by` on axis `k`: wrapped on a periodic axis, held inside otherwise.
    #[inline]
    pub(crate) fn moved(&self, k: usize, q: i32, by: i32) -> i32 {
        let l = self.len[k];
        let y = q + by;
        if self.periodic[k] {
            y.rem_euclid(l)
        } else {
            y.clamp(0, l - 1)
        }
    }

    pub(crate) fn shift(&self) -> u32 {
        self.shift
    }
    pub(crate) fn reach2(&self) -> i32 {
        self.reach2
    }
    /// How far (lattice units, per axis) a counted neighbour or wall can be.
    #[must_use]
    pub fn grid_reach(&self) -> i32 {
        self.grid_reach
    }
    /// Axis `k`'s length in lattice units.
    #[must_use]
    pub fn axis_len(&self, k: usize) -> i32 {
        self.len[k]
    }
    /// Whether axis `k` wraps.
    #[must_use]
    pub fn periodic(&self, k: usize) -> bool {
        self.periodic[k]
    }
    /// Cells a point's neighbours span on each side of its own, per axis.
    #[must_use]
    pub fn span(&self) -> u32 {
        self.grid.span
    }
    /// The grid's cells on axis `k`.
    #[must_use]
    pub fn cells(&self, k: usize) -> u32 {
        self.grid.cells[k]
    }
    /// The cell coordinate of lattice position `q` on axis `k`.
    #[inline]
    pub(crate) fn cell(&self, k: usize, q: i32) -> u32 {
        ((q / self.grid.width[k]) as u32).min(self.grid.cells[k] - 1)
    }
}
