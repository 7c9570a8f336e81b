//! What a multi-class run is asked ([`Scatter`]) and what it makes ([`Scattered`]), and the
//! hashes every candidate is drawn from.

use super::matrix::RMatrix;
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
    /// The periodic axes (toroidal: a sample near one face keeps its radii from those near
    /// the other), each under twice every radius wide; none by default.
    pub periodic: Vec<usize>,
    /// Points already placed, each of its class: first in the output, unchanged, and kept at
    /// their radii from every new sample.
    pub initial: Option<Arc<Placed>>,
}

/// Points already placed, each with its class.
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    /// The points.
    pub set: PointSet,
    /// Each point's class.
    pub class: Vec<u32>,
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
            .field("periodic", &self.periodic)
            .field("initial", &self.initial.as_ref().map(|p| p.class.len()))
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
            periodic: Vec::new(),
            initial: None,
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

    /// With these axes periodic.
    #[must_use]
    pub fn with_periodic(mut self, axes: Vec<usize>) -> Self {
        self.periodic = axes;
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
