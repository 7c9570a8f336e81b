//! The multi-class sampler: candidates drawn from a hash of their place, chosen greedily by
//! priority, so that a sample's fate depends only on what lies near it.
//!
//! The box is cut into cells of side `h = r_min s_min / sqrt(d)` (`r_min` the matrix's
//! smallest entry, `s_min` the field's least scale), so a cell holds at most one sample. Each
//! round gives every empty cell `per_cell` candidates. A candidate's position in its cell,
//! its class (by the classes' weights) and its priority come from SplitMix64 hashes of
//! `(seed, round, cell, slot)` alone (Steele, Lea and Flood, "Fast splittable pseudorandom
//! number generators", OOPSLA 2014). The round's candidates are taken in priority order:
//! sparser classes first (Wei's priority groups, classes of one radius together), then by
//! the hash. A candidate is kept unless a sample already kept lies nearer than `r_ij`
//! scaled by the larger of the two scales (the bigger-disks rule); the test is the same f64
//! arithmetic for every pair, so the set is exact.
//!
//! Locality: a candidate is decided by the samples of earlier rounds within its reach and by
//! the candidates of its round that conflict with it and come before it. An edit (a field
//! changed in a region) changes only candidates joined to the region by such chains, which
//! end within a few radii (each link of a round's chain has a higher priority than the last,
//! so a chain of length `L` needs `L` candidates in decreasing order among conflicting
//! neighbours: its chance falls as `1/L!`).

use super::decide::{self, Shared};
use super::grid::{Block, Grid, Tiles, tile_side};
use super::matrix::RMatrix;
use poisson_geom::error::{Error, Result};
use poisson_geom::pointset::PointSet;
use std::sync::Arc;

/// The scale of a class's radii at a point (the point, the class), in `[s_min, 1]`.
pub type ScaleField = Arc<dyn Fn(&[f64], usize) -> f64 + Send + Sync>;

/// Whether a point lies in the domain (a ball, a polygon) inside the box.
pub type Inside = Arc<dyn Fn(&[f64]) -> bool + Send + Sync>;

/// What a multi-class run is asked.
#[derive(Clone)]
pub struct Scatter {
    /// The radii between classes.
    pub matrix: RMatrix,
    /// The seed of every hash.
    pub seed: u64,
    /// Rounds of candidates.
    pub rounds: usize,
    /// Candidates an empty cell a round.
    pub per_cell: usize,
    /// Each class's share of the candidates; `None`: `r_ii^-d`, the share of a class of its
    /// own density.
    pub weights: Option<Vec<f64>>,
    /// Scales each class's radii at a point (`None`: 1), with its least value.
    pub field: Option<(ScaleField, f64)>,
    /// The domain inside the box (`None`: the whole box).
    pub inside: Option<Inside>,
    /// Only the whole tiles of the box's grid that meet this box (one `(min, max)` an axis):
    /// their samples are those a run over the whole box gives there, but for chains of
    /// decisions from outside, which end within a few radii of the window's edge
    /// ([`super::respliced`] keeps its middle).
    pub window: Option<Vec<(f64, f64)>>,
    /// Threads (0: every core); the set does not depend on it.
    pub threads: usize,
}

impl core::fmt::Debug for Scatter {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Scatter")
            .field("matrix", &self.matrix)
            .field("seed", &self.seed)
            .field("rounds", &self.rounds)
            .field("per_cell", &self.per_cell)
            .field("weights", &self.weights)
            .field("field", &self.field.as_ref().map(|f| f.1))
            .field("inside", &self.inside.is_some())
            .field("window", &self.window)
            .field("threads", &self.threads)
            .finish()
    }
}

/// Rounds by default.
pub const DEFAULT_ROUNDS: usize = 6;
/// Candidates an empty cell a round by default.
pub const DEFAULT_PER_CELL: usize = 2;
/// Classes at most.
pub const MAX_CLASSES: usize = 256;

impl Scatter {
    /// The classes of `matrix`, seed 0, the default rounds and candidates.
    #[must_use]
    pub fn new(matrix: RMatrix) -> Self {
        Self {
            matrix,
            seed: 0,
            rounds: DEFAULT_ROUNDS,
            per_cell: DEFAULT_PER_CELL,
            weights: None,
            field: None,
            inside: None,
            window: None,
            threads: 0,
        }
    }

    /// With `seed`.
    #[must_use]
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// With a field scaling every radius, at least `min` > 0 and at most 1 everywhere.
    #[must_use]
    pub fn with_field(mut self, field: ScaleField, min: f64) -> Self {
        self.field = Some((field, min));
        self
    }

    /// Only in the part of the box where `inside` holds.
    #[must_use]
    pub fn with_inside(mut self, inside: Inside) -> Self {
        self.inside = Some(inside);
        self
    }
}

/// A multi-class set: the samples and each one's class.
#[derive(Debug, Clone, PartialEq)]
pub struct Scattered {
    /// The samples, in the order they were kept.
    pub set: PointSet,
    /// Each sample's class.
    pub class: Vec<u32>,
    /// Each sample's scale of the radii (1 without a field).
    pub scale: Vec<f64>,
}

/// SplitMix64's finaliser of `z`.
pub(super) fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform f64 in `[0, 1)` from a hash.
pub(super) fn unit(h: u64) -> f64 {
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Scatters the classes of `opts` over the box `bounds` (one `(min, max)` an axis).
///
/// # Errors
/// [`Error::Parameter`] naming `bounds` (no axis, not finite, min >= max), `weights` (not
/// one a class, negative, all 0), `field` (its least scale not in `(0, 1]`), `classes` (more
/// than [`MAX_CLASSES`], or radii so small against the box that the grid would pass
/// [`MAX_CELLS`](super::MAX_CELLS)).
pub fn scatter(bounds: &[(f64, f64)], opts: &Scatter) -> Result<Scattered> {
    let dim = bounds.len();
    if dim == 0
        || bounds
            .iter()
            .any(|&(a, b)| !(a.is_finite() && b.is_finite() && a < b))
    {
        return Err(Error::parameter_error(
            "bounds",
            format!("need one finite (min, max) with min < max an axis, got {bounds:?}"),
        ));
    }
    let m = &opts.matrix;
    let n = m.classes();
    if n > MAX_CLASSES {
        return Err(Error::parameter_error(
            "classes",
            format!("must be at most {MAX_CLASSES}, got {n}"),
        ));
    }
    let weights = class_weights(dim, opts)?;
    let s_min = match &opts.field {
        Some((_, s)) if !(s.is_finite() && *s > 0.0 && *s <= 1.0) => {
            return Err(Error::parameter_error(
                "field",
                format!("its least scale must be in (0, 1], got {s}"),
            ));
        }
        Some((_, s)) => *s,
        None => 1.0,
    };
    let h = m.min() * s_min / (dim as f64).sqrt();
    // A block reaches no farther than the box: its cells an axis at most the box's.
    let widest = bounds
        .iter()
        .map(|&(a, b)| ((b - a) / h).ceil())
        .fold(1.0, f64::max);
    let reach_of = |c: usize| (m.reach(c) / h).min(widest);
    let reach = (0..n)
        .map(|c| reach_of(c).ceil() as usize)
        .max()
        .unwrap_or(1);
    let window = opts.window.as_deref();
    if window.is_some_and(|w| w.len() != dim) {
        return Err(Error::parameter_error(
            "window",
            format!("needs one (min, max) an axis ({dim}), got {window:?}"),
        ));
    }
    let grid = Grid::new(bounds, h, m.min() * s_min, window, tile_side(reach))?;
    let blocks: Vec<Block> = (0..n)
        .map(|c| Block::new(dim, reach_of(c), &grid.counts))
        .collect();
    let group = groups(m);
    // The least radius from each class to any: the cells within it of a sample are dead.
    let nearest: Vec<f64> = (0..n)
        .map(|c| (0..n).map(|j| m.get(c, j)).fold(f64::INFINITY, f64::min))
        .collect();
    let tiles = Tiles::new(&grid, reach);
    let whole = grid.whole();
    let shared = Shared {
        grid,
        opts,
        weights,
        group,
        nearest,
        blocks,
        s_min,
        whole,
    };
    let threads = match opts.threads {
        0 => std::thread::available_parallelism().map_or(1, usize::from),
        t => t,
    };
    Ok(decide::run(&shared, &tiles, threads))
}

/// Wei's priority groups: the sparser classes first, one radius one group.
fn groups(m: &RMatrix) -> Vec<u64> {
    let n = m.classes();
    let mut by_radius: Vec<usize> = (0..n).collect();
    by_radius.sort_by(|&a, &b| m.get(b, b).total_cmp(&m.get(a, a)).then(a.cmp(&b)));
    let mut group = vec![0u64; n];
    for w in 1..n {
        let (prev, this) = (by_radius[w - 1], by_radius[w]);
        group[this] = group[prev] + u64::from(m.get(this, this) != m.get(prev, prev));
    }
    group
}

/// The classes' shares of the candidates, summing to 1.
fn class_weights(dim: usize, opts: &Scatter) -> Result<Vec<f64>> {
    let m = &opts.matrix;
    let n = m.classes();
    let w: Vec<f64> = match &opts.weights {
        Some(w) if w.len() != n => {
            return Err(Error::parameter_error(
                "weights",
                format!("need one a class ({n}), got {}", w.len()),
            ));
        }
        Some(w) => w.clone(),
        None => (0..n)
            .map(|c| libm::pow(m.get(c, c), -(dim as f64)))
            .collect(),
    };
    let total: f64 = w.iter().sum();
    if w.iter().any(|&x| !(x.is_finite() && x >= 0.0)) || !(total > 0.0) {
        return Err(Error::parameter_error(
            "weights",
            format!("must be finite, >= 0 and not all 0, got {w:?}"),
        ));
    }
    Ok(w.iter().map(|x| x / total).collect())
}

/// The class whose share holds `u` in `[0, 1)`.
pub(super) fn pick(weights: &[f64], u: f64) -> usize {
    let mut acc = 0.0;
    for (c, &w) in weights.iter().enumerate() {
        acc += w;
        if u < acc {
            return c;
        }
    }
    weights.iter().rposition(|&w| w > 0.0).unwrap_or(0)
}
