//! The sampler: Bridson's algorithm, the surface variant and dart throwing over one grid.

use crate::domain::{Aabb, Ball, Domain, Shape, unit_ball_volume};
use crate::grid::{CellMap, Cells, Geom, Offsets, ulp};
use crate::metrics::packing_density;
use crate::rng::Rng;
use crate::{Error, Result};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Default number of candidates per active sample (Bridson 2007).
pub const DEFAULT_K: usize = 30;
/// Default memory budget for one run: 4 GiB.
pub const DEFAULT_MEMORY_BUDGET: u64 = 4 << 30;
/// The surface variant places candidates at `r * (1 + SURFACE_EPS)` (Roberts 2019).
pub const SURFACE_EPS: f64 = 1e-7;
/// Dart throwing stops after `DART_FAILS_PER_K * k` consecutive rejected darts.
pub const DART_FAILS_PER_K: usize = 64;
/// The slot grid serves dimensions up to this one; the bucket grid those above.
const MAX_SLOT_DIM: usize = 3;
/// In 2D from this k up, a parent's neighbourhood is gathered once and its k candidates are
/// tested against that short list, [`GROUP`] at a time; below it (and in other dimensions)
/// each candidate walks the grid itself. The gather pays off once enough candidates share
/// it: from k = 12 for the shell (its 3r window holds about 86 cells), from k = 6 for the
/// surface variant (2r, about 46 cells), measured with `K=k ALGO=.. cargo run --release -p
/// poisson-core --example probe`. Gathering in 3D reads some 1400 cells per parent and was
/// measured twice as slow as the walk at k = 30.
fn gather_min_k(algorithm: Algorithm) -> usize {
    if algorithm == Algorithm::Surface {
        6
    } else {
        12
    }
}
/// Up to this dimension shell offsets come from rejection in the cube, drawn ahead in a
/// buffer (acceptance 0.29 in 4D, 0.16 in 5D); above it from a direction and the inverse CDF.
const MAX_SHELL_DIM: usize = 4;
/// Draws per refill of the shell buffer.
const SHELL_BATCH: usize = 64;
/// Candidates tested together against a parent's gathered neighbours.
const GROUP: usize = 8;
/// The largest dimension [`Algorithm::Maximal`] runs in. A gap cube is only dropped once one
/// sample covers it, which needs ever smaller cubes as d grows: the cost over Bridson's time
/// is about 4x in 2D, 28x in 3D and 130x in 4D (`poisson-lab bench --dim D --algorithm
/// maximal`), so 5D and up are refused.
pub const MAXIMAL_MAX_DIM: usize = 4;

mod fill;
use fill::Fill;

/// How candidates are proposed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Algorithm {
    /// Bridson 2007: k candidates uniform over the volume of the shell r..2r around a random
    /// active sample.
    #[default]
    Bridson,
    /// M. Roberts 2019: k candidates on the sphere of radius r(1 + eps), evenly spaced in angle
    /// in 2D (random directions elsewhere). Denser and faster than the classic shell.
    Surface,
    /// Plain dart throwing over the bounding box: the baseline. Stops after
    /// `DART_FAILS_PER_K * k` consecutive rejections.
    Dart,
    /// Bridson, then every remaining gap found and filled (after Ebeida et al. 2011): the
    /// uncovered grid cells are subdivided until no point of the domain is farther than r from
    /// a sample. Dimensions 1 to [`MAXIMAL_MAX_DIM`].
    Maximal,
}

impl Algorithm {
    /// Every algorithm, in a stable order.
    pub const ALL: [Self; 4] = [Self::Bridson, Self::Surface, Self::Dart, Self::Maximal];

    /// The name used on the command line.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Bridson => "bridson",
            Self::Surface => "surface",
            Self::Dart => "dart",
            Self::Maximal => "maximal",
        }
    }
}

impl core::str::FromStr for Algorithm {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| {
                Error::Parse(format!(
                    "algorithm must be one of bridson, surface, dart, maximal, got {s:?}"
                ))
            })
    }
}

impl core::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// Progress of a running generation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Samples accepted so far.
    pub samples: usize,
    /// Samples still active.
    pub active: usize,
    /// Candidates tested so far.
    pub candidates: u64,
}

/// A Poisson-disk sampler in `N` dimensions, configured with consuming `with_*` methods.
///
/// ```
/// use poisson_core::{Sampler, min_distance};
/// let pts = Sampler::<2>::new(0.05).with_seed(1).generate().unwrap();
/// assert!(pts.len() > 200);
/// let flat: Vec<f64> = pts.iter().flatten().copied().collect();
/// assert!(min_distance(&flat, 2, None).unwrap() >= 0.05);
/// ```
#[derive(Debug, Clone)]
pub struct Sampler<const N: usize> {
    shape: Shape<N>,
    periodic: [bool; N],
    radius: f64,
    k: usize,
    seed: u64,
    algorithm: Algorithm,
    budget: u64,
}

impl<const N: usize> Sampler<N> {
    /// A sampler of the unit box `[0, 1)^N` with minimum distance `radius`, k = 30, seed 0.
    #[must_use]
    pub fn new(radius: f64) -> Self {
        Self {
            shape: Shape::Box(Aabb::UNIT),
            periodic: [false; N],
            radius,
            k: DEFAULT_K,
            seed: 0,
            algorithm: Algorithm::Bridson,
            budget: DEFAULT_MEMORY_BUDGET,
        }
    }

    /// Samples the box `[min, max)`.
    #[must_use]
    pub fn with_box(mut self, min: [f64; N], max: [f64; N]) -> Self {
        self.shape = Shape::Box(Aabb::new(min, max));
        self
    }

    /// Samples the open ball of `radius` around `center`.
    #[must_use]
    pub fn with_ball(mut self, center: [f64; N], radius: f64) -> Self {
        self.shape = Shape::Ball(Ball { center, radius });
        self
    }

    /// Samples a shape.
    #[must_use]
    pub fn with_shape(mut self, shape: Shape<N>) -> Self {
        self.shape = shape;
        self
    }

    /// Samples a user domain.
    #[must_use]
    pub fn with_domain(mut self, domain: impl Domain<N> + 'static) -> Self {
        self.shape = Shape::Custom(Arc::new(domain));
        self
    }

    /// Makes every axis periodic (toroidal), or none. Boxes only.
    #[must_use]
    pub fn with_periodic(mut self, periodic: bool) -> Self {
        self.periodic = [periodic; N];
        self
    }

    /// Chooses periodic axes one by one. Boxes only.
    #[must_use]
    pub fn with_periodic_axes(mut self, periodic: [bool; N]) -> Self {
        self.periodic = periodic;
        self
    }

    /// Candidates per active sample (Bridson's k), at least 1.
    #[must_use]
    pub fn with_k(mut self, k: usize) -> Self {
        self.k = k;
        self
    }

    /// The seed: the same parameters and seed give bit-identical points everywhere.
    #[must_use]
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// The candidate scheme.
    #[must_use]
    pub fn with_algorithm(mut self, algorithm: Algorithm) -> Self {
        self.algorithm = algorithm;
        self
    }

    /// The most memory a run may use, in bytes (default 4 GiB).
    #[must_use]
    pub fn with_memory_budget(mut self, bytes: u64) -> Self {
        self.budget = bytes;
        self
    }

    /// The minimum distance.
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The shape sampled.
    #[must_use]
    pub fn shape(&self) -> &Shape<N> {
        &self.shape
    }

    /// The periodic axes.
    #[must_use]
    pub fn periodic(&self) -> [bool; N] {
        self.periodic
    }

    /// Starts a lazy run: the iterator yields each sample as it is accepted.
    ///
    /// # Errors
    /// Any invalid parameter ([`Error::InvalidRadius`], [`Error::InvalidK`],
    /// [`Error::InvalidBounds`], [`Error::InvalidBall`], [`Error::PeriodicNeedsBox`]),
    /// [`Error::Unresolvable`] when f64 cannot resolve the radius at the domain's coordinates,
    /// [`Error::OverBudget`] when the run would not fit the memory budget, and
    /// [`Error::EmptyDomain`] when no starting point is found.
    pub fn iter(&self) -> Result<Samples<N>> {
        Samples::start(self)
    }

    /// Runs to completion and returns the samples in the order they were accepted.
    ///
    /// # Errors
    /// As [`Sampler::iter`].
    pub fn generate(&self) -> Result<Vec<[f64; N]>> {
        self.generate_with(|_| {}, None)
    }

    /// Runs to completion, calling `progress` every 4096 samples and stopping with
    /// [`Error::Cancelled`] soon after `cancel` becomes true.
    ///
    /// # Errors
    /// As [`Sampler::iter`], and [`Error::Cancelled`].
    pub fn generate_with(
        &self,
        mut progress: impl FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<Vec<[f64; N]>> {
        let mut run = self.iter()?;
        let mut steps = 0u32;
        while run.advance() {
            steps = steps.wrapping_add(1);
            if steps.is_multiple_of(4096) {
                progress(&run.progress());
            }
            if steps.is_multiple_of(256) && cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(Error::Cancelled);
            }
        }
        progress(&run.progress());
        Ok(run.into_points())
    }
}

enum Layout<const N: usize> {
    /// `offs` reaches r around a candidate; `pick` reaches [`gather_reach2`] around a parent
    /// (2D only, empty otherwise), which holds every sample that can conflict with any of its
    /// candidates.
    Slot {
        slots: Cells<N>,
        offs: Offsets<N>,
        pick: Offsets<N>,
    },
    Bucket {
        heads: Cells<N>,
        next: Vec<u32>,
    },
}

enum State<const N: usize> {
    Fresh([f64; N]),
    Running,
    Done,
}

/// A run in progress; an iterator over the samples as they are accepted.
pub struct Samples<const N: usize> {
    shape: Shape<N>,
    geom: Geom<N>,
    layout: Layout<N>,
    points: Vec<[f64; N]>,
    active: Vec<u32>,
    rng: Rng,
    k: usize,
    r: f64,
    algorithm: Algorithm,
    state: State<N>,
    fails: usize,
    candidates: u64,
    parent: Option<usize>,
    /// cos and sin of the surface variant's angle step 2 pi / k.
    step: (f64, f64),
    /// The gap-filling phase of [`Algorithm::Maximal`].
    fill: Fill<N>,
    /// The samples within [`gather_reach2`] of the current parent (2D only): the first
    /// `near_len` entries are valid; the buffer holds one per offset of the parent's window.
    near: Vec<[f64; N]>,
    near_len: usize,
    /// The occupied cells of the parent's window, the first pass of [`Self::gather`].
    near_ids: Vec<u32>,
    /// Shell offsets drawn ahead in a batch: `shell[shell_pos..shell_len]` are unused.
    shell: Vec<[f64; N]>,
    shell_pos: usize,
    shell_len: usize,
    /// The generator of the shell offsets, seeded by the first draw of `rng`.
    shell_rng: Rng,
    /// Whether each parent's neighbourhood is gathered and its candidates tested in groups
    /// (2D, k >= [`gather_min_k`]); the result is the same either way.
    use_gather: bool,
}

impl<const N: usize> core::fmt::Debug for Samples<N> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Samples")
            .field("samples", &(self.points.len() - 1))
            .field("active", &self.active.len())
            .finish_non_exhaustive()
    }
}

/// Radii and coordinates are kept within `[SCALE_MIN, SCALE_MAX]` so that their squares are
/// normal f64 numbers: r^2 for r < 1e-154 underflows to a subnormal or to 0, and distances
/// squared above 1e308 overflow, either of which would break the conflict test.
pub const SCALE_MIN: f64 = 1e-150;
/// See [`SCALE_MIN`].
pub const SCALE_MAX: f64 = 1e150;

/// The squared reach of a parent's gathered neighbourhood: a candidate lies less than 2r
/// from its parent (r(1 + eps) for the surface variant), so every sample that can conflict
/// with it lies within 3r (or r(2 + eps)); `reach2` carries the rounding margin.
fn gather_reach2<const N: usize>(algorithm: Algorithm, g: &Geom<N>) -> f64 {
    let factor = if algorithm == Algorithm::Surface {
        2.0 + SURFACE_EPS
    } else {
        3.0
    };
    factor * factor * g.reach2
}

/// Squared Euclidean distance, for sets with no periodic axis (else [`Geom::dist2`]).
#[inline]
fn euclid2<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    (0..N).map(|i| (a[i] - b[i]) * (a[i] - b[i])).sum()
}

/// Checks a radius.
pub(crate) fn check_radius(r: f64) -> Result<()> {
    if !(r.is_finite() && r > 0.0) {
        return Err(Error::InvalidRadius(r));
    }
    if !(SCALE_MIN..=SCALE_MAX).contains(&r) {
        return Err(Error::OutOfRange {
            what: "radius",
            value: r,
            min: SCALE_MIN,
            max: SCALE_MAX,
        });
    }
    Ok(())
}

impl<const N: usize> Samples<N> {
    fn start(s: &Sampler<N>) -> Result<Self> {
        check_radius(s.radius)?;
        if s.k == 0 {
            return Err(Error::InvalidK(0));
        }
        match &s.shape {
            Shape::Box(b) => b.validate()?,
            Shape::Ball(b) => b.validate()?,
            Shape::Custom(d) => d.bounds().validate()?,
        }
        if s.algorithm == Algorithm::Maximal && N > MAXIMAL_MAX_DIM {
            return Err(Error::AlgorithmDimension {
                algorithm: s.algorithm.name(),
                got: N,
                max: MAXIMAL_MAX_DIM,
            });
        }
        if s.periodic.iter().any(|&p| p) && !matches!(s.shape, Shape::Box(_)) {
            return Err(Error::PeriodicNeedsBox {
                shape: s.shape.name(),
            });
        }
        let bounds = s.shape.bounds();
        bounds.validate()?;
        let r = s.radius;
        let magnitude = bounds.magnitude();
        let widest = bounds.extent().iter().fold(0.0f64, |m, &e| m.max(e));
        if magnitude.max(widest) > SCALE_MAX {
            return Err(Error::OutOfRange {
                what: "bounds",
                value: magnitude.max(widest),
                min: 0.0,
                max: SCALE_MAX,
            });
        }
        let min_radius = 4096.0 * ulp(magnitude);
        if r < min_radius {
            return Err(Error::Unresolvable {
                radius: r,
                magnitude,
                ulp: ulp(magnitude),
                min_radius,
            });
        }

        // Expected samples at the densest known packing: an upper estimate for the budget.
        // The domain's volume in units of r^N, computed axis by axis so that it neither
        // underflows nor overflows at extreme scales (a volume of 1e-476 rounds to 0 and would
        // wave any run past the budget).
        let extent = bounds.extent();
        // An axis thinner than r still holds one layer of samples: it counts as 1, not less.
        let box_cells: f64 = (0..N).map(|i| (extent[i] / r).max(1.0)).product();
        let volume_r = match &s.shape {
            Shape::Box(_) => box_cells,
            Shape::Ball(b) => unit_ball_volume(N) * (b.radius / r).powi(N as i32),
            Shape::Custom(d) => {
                let fill = d.volume().map_or(1.0, |v| v / bounds.volume());
                box_cells
                    * if fill.is_finite() {
                        fill.clamp(0.0, 1.0)
                    } else {
                        1.0
                    }
            }
        };
        let density = packing_density(N).unwrap_or(1.0) * 2f64.powi(N as i32) / unit_ball_volume(N);
        let est = (volume_r * density).max(1.0) + 1.0;
        let per_point = (8 * N + 12) as f64;
        let over = |needed: f64, what| Error::OverBudget {
            radius: r,
            needed_bytes: if needed.is_finite() {
                needed.ceil() as u128
            } else {
                u128::MAX
            },
            budget_bytes: s.budget,
            what,
        };
        if est > f64::from(u32::MAX - 2) {
            return Err(over(est * per_point, "more samples than u32 indices hold"));
        }
        let budget = s.budget as f64;
        let layout = if N <= MAX_SLOT_DIM {
            let side = r / (N as f64).sqrt() * (1.0 - 1.0 / 256.0);
            let geom = Geom::new(&bounds, s.periodic, r, side, false);
            let cells = geom.cell_count().map_or(f64::INFINITY, |c| c as f64);
            let needed = cells * 4.0 + est * per_point;
            if needed > budget {
                return Err(over(needed, "background grid and samples"));
            }
            let slots = Cells::dense(&geom, cells as usize);
            let strides = match &slots {
                Cells::Dense { strides, .. } => *strides,
                Cells::Sparse(_) => [0; N],
            };
            let offs = Offsets::new(&geom, &strides);
            let pick = if N == 2 {
                Offsets::within(&geom, &strides, gather_reach2(s.algorithm, &geom), false)
            } else {
                Offsets::default()
            };
            (geom, Layout::Slot { slots, offs, pick })
        } else {
            let geom = Geom::new(&bounds, s.periodic, r, r, true);
            let cells = geom.cell_count().map_or(f64::INFINITY, |c| c as f64);
            let points = est * per_point;
            let heads = if cells * 4.0 + points <= budget.min(budget * 0.5 + points) {
                Cells::dense(&geom, cells as usize)
            } else if s.algorithm == Algorithm::Maximal {
                // Gap filling walks every cell: it needs the dense grid.
                return Err(over(cells * 4.0 + points, "maximal mode's dense grid"));
            } else {
                let needed = points + est * 4.0 * (8 * N + 4) as f64;
                if needed > budget {
                    return Err(over(needed, "sparse grid and samples"));
                }
                Cells::Sparse(CellMap::new())
            };
            (
                geom,
                Layout::Bucket {
                    heads,
                    next: Vec::new(),
                },
            )
        };
        let (geom, layout) = layout;
        let (sin, cos) = libm::sincos(core::f64::consts::TAU / s.k as f64);
        let mut rng = Rng::new(s.seed);
        let shell_rng = Rng::new(rng.next_u64());
        let mut run = Self {
            shape: s.shape.clone(),
            geom,
            layout,
            // Index 0 is a sentinel at infinity: slot value v reads points[v] unchecked.
            points: vec![[f64::INFINITY; N]],
            active: Vec::new(),
            rng,
            k: s.k,
            r,
            algorithm: s.algorithm,
            state: State::Done,
            fails: 0,
            candidates: 0,
            parent: None,
            step: (cos, sin),
            fill: Fill::default(),
            near: Vec::new(),
            near_len: 0,
            near_ids: Vec::new(),
            shell: Vec::new(),
            shell_pos: 0,
            shell_len: 0,
            shell_rng,
            use_gather: false,
        };
        if let Layout::Slot { pick, .. } = &run.layout
            && !pick.offsets.is_empty()
        {
            run.use_gather = s.k >= gather_min_k(s.algorithm);
            // One entry per cell of the window: a slot holds at most one sample.
            run.near = vec![[0.0; N]; pick.offsets.len()];
            run.near_ids = vec![0; pick.offsets.len()];
        }
        let first = run.first_point()?;
        run.state = State::Fresh(first);
        Ok(run)
    }

    /// Finds the starting sample (not yet inserted).
    fn first_point(&mut self) -> Result<[f64; N]> {
        const TRIES: usize = 1_000_000;
        for _ in 0..TRIES {
            let p = self.uniform_in_bounds();
            if self.shape.contains(&p) {
                return Ok(p);
            }
        }
        Err(Error::EmptyDomain { tries: TRIES })
    }

    #[inline]
    fn uniform_in_bounds(&mut self) -> [f64; N] {
        let g = &self.geom;
        let rng = &mut self.rng;
        core::array::from_fn(|i| g.lo[i] + g.extent[i] * rng.next_f64())
    }

    /// Accepts one more sample; false once the run is over.
    pub fn advance(&mut self) -> bool {
        self.next_index().is_some()
    }

    /// Samples accepted so far, in order.
    #[must_use]
    pub fn points(&self) -> &[[f64; N]] {
        &self.points[1..]
    }

    /// Indices (into [`Samples::points`]) of the samples still active.
    #[must_use]
    pub fn active(&self) -> &[u32] {
        &self.active
    }

    /// The active sample whose candidates were tested last, if any.
    #[must_use]
    pub fn parent(&self) -> Option<usize> {
        self.parent
    }

    /// Candidates tested so far (the first sample counts as one).
    #[must_use]
    pub fn candidates(&self) -> u64 {
        self.candidates
    }

    /// Whether the run has ended.
    #[must_use]
    pub fn is_done(&self) -> bool {
        matches!(self.state, State::Done)
    }

    /// The current progress.
    #[must_use]
    pub fn progress(&self) -> Progress {
        Progress {
            samples: self.points.len() - 1,
            active: self.active.len(),
            candidates: self.candidates,
        }
    }

    /// The samples accepted so far, ending the run.
    #[must_use]
    pub fn into_points(self) -> Vec<[f64; N]> {
        let mut points = self.points;
        points.remove(0);
        points
    }

    fn next_index(&mut self) -> Option<usize> {
        match core::mem::replace(&mut self.state, State::Running) {
            State::Fresh(p) => {
                self.candidates += 1;
                return Some(self.insert(p));
            }
            State::Done => {
                self.state = State::Done;
                return None;
            }
            State::Running => {}
        }
        let found = match self.algorithm {
            Algorithm::Dart => self.dart(),
            Algorithm::Bridson | Algorithm::Surface => self.grow(),
            // Gap filling hands each new sample to Bridson's growth, which fills around it.
            Algorithm::Maximal => self.grow().or_else(|| self.fill()),
        };
        if found.is_none() {
            self.state = State::Done;
            self.parent = None;
        }
        found
    }

    fn insert(&mut self, p: [f64; N]) -> usize {
        let idx = self.points.len() - 1;
        let c = self.geom.cell_of(&p);
        match &mut self.layout {
            Layout::Slot { slots, .. } => slots.set(&c, idx as u32 + 1),
            Layout::Bucket { heads, next } => {
                next.push(heads.get(&c));
                heads.set(&c, idx as u32 + 1);
            }
        }
        self.points.push(p);
        if self.algorithm != Algorithm::Dart {
            self.active.push(idx as u32);
        }
        idx
    }

    fn dart(&mut self) -> Option<usize> {
        let limit = DART_FAILS_PER_K.saturating_mul(self.k);
        while self.fails < limit {
            let p = self.uniform_in_bounds();
            self.candidates += 1;
            if self.shape.contains(&p) && !self.conflicts(&p) {
                self.fails = 0;
                return Some(self.insert(p));
            }
            self.fails += 1;
        }
        None
    }

    fn grow(&mut self) -> Option<usize> {
        while !self.active.is_empty() {
            let slot = self.rng.below(self.active.len());
            let parent_idx = self.active[slot] as usize;
            self.parent = Some(parent_idx);
            let parent = self.points[parent_idx + 1];
            let surface = self.algorithm == Algorithm::Surface;
            // Direction for the 2D surface variant, rotated by 2 pi / k per candidate.
            let (mut c, mut s) = if surface && N == 2 {
                let (s, c) = libm::sincos(core::f64::consts::TAU * self.rng.next_f64());
                (c, s)
            } else {
                (1.0, 0.0)
            };
            if self.use_gather && self.gather(&parent) {
                if let Some(i) = self.grow_grouped(&parent, surface.then_some((c, s))) {
                    return Some(i);
                }
                self.active.swap_remove(slot);
                continue;
            }
            for _ in 0..self.k {
                let mut p = parent;
                if surface {
                    let rad = self.r * (1.0 + SURFACE_EPS);
                    if N == 2 {
                        p[0] += rad * c;
                        p[1] += rad * s;
                        let (sc, ss) = self.step;
                        (c, s) = (c * sc - s * ss, c * ss + s * sc);
                    } else {
                        let d = self.direction();
                        for i in 0..N {
                            p[i] += rad * d[i];
                        }
                    }
                } else {
                    let v = self.shell_offset();
                    for i in 0..N {
                        p[i] += v[i];
                    }
                }
                self.candidates += 1;
                self.geom.wrap(&mut p);
                if self.shape.contains(&p) && !self.conflicts(&p) {
                    return Some(self.insert(p));
                }
            }
            self.active.swap_remove(slot);
        }
        None
    }

    /// Bridson's k candidates around `parent`, `GROUP` at a time against the gathered
    /// neighbours: the same result as testing them one by one (the first candidate that is
    /// inside the domain and free of conflicts is taken, and the offsets after it stay
    /// unused), with no branch per candidate or per neighbour.
    ///
    /// `surface` is the 2D surface variant's first direction (cos, sin); without it the
    /// offsets come from the shell buffer.
    fn grow_grouped(&mut self, parent: &[f64; N], surface: Option<(f64, f64)>) -> Option<usize> {
        let mut left = self.k;
        let mut dir = surface.unwrap_or((1.0, 0.0));
        let rad = self.r * (1.0 + SURFACE_EPS);
        while left > 0 {
            let m = left.min(GROUP);
            let mut offs = [[0.0; N]; GROUP];
            if surface.is_some() {
                let (sc, ss) = self.step;
                for v in &mut offs[..m] {
                    let (c, s) = dir;
                    v[0] = rad * c;
                    v[1] = rad * s;
                    dir = (c * sc - s * ss, c * ss + s * sc);
                }
            } else {
                if self.shell_len - self.shell_pos < m {
                    self.refill_shell();
                }
                offs[..m].copy_from_slice(&self.shell[self.shell_pos..self.shell_pos + m]);
            }
            let g = &self.geom;
            let mut cand = [*parent; GROUP];
            let mut inside = 0u32;
            for (j, v) in offs[..m].iter().enumerate() {
                let p = &mut cand[j];
                for i in 0..N {
                    p[i] += v[i];
                }
                g.wrap(p);
                inside |= u32::from(self.shape.contains(p)) << j;
            }
            let r2 = g.r2;
            let mut blocked = [false; GROUP];
            let near = &self.near[..self.near_len];
            if g.any_periodic {
                for q in near {
                    for j in 0..GROUP {
                        blocked[j] |= g.dist2(&cand[j], q) < r2;
                    }
                }
            } else {
                for q in near {
                    for j in 0..GROUP {
                        blocked[j] |= euclid2(&cand[j], q) < r2;
                    }
                }
            }
            let mut free = inside;
            for j in 0..m {
                free &= !(u32::from(blocked[j]) << j);
            }
            if free != 0 {
                let j = free.trailing_zeros() as usize;
                if surface.is_none() {
                    self.shell_pos += j + 1;
                }
                self.candidates += j as u64 + 1;
                return Some(self.insert(cand[j]));
            }
            if surface.is_none() {
                self.shell_pos += m;
            }
            self.candidates += m as u64;
            left -= m;
        }
        None
    }

    /// A uniform random unit vector: rejection from the cube up to 4D, Gaussian beyond.
    fn direction(&mut self) -> [f64; N] {
        loop {
            let v: [f64; N] = if N <= 4 {
                core::array::from_fn(|_| 2.0 * self.rng.next_f64() - 1.0)
            } else {
                core::array::from_fn(|_| self.rng.normal())
            };
            let n2: f64 = v.iter().map(|x| x * x).sum();
            if (N > 4 || n2 <= 1.0) && n2 > 1e-12 {
                let inv = 1.0 / n2.sqrt();
                return v.map(|x| x * inv);
            }
        }
    }

    /// An offset uniform over the volume of the shell r <= |v| < 2r.
    fn shell_offset(&mut self) -> [f64; N] {
        let r = self.r;
        if N <= MAX_SHELL_DIM {
            if self.shell_pos == self.shell_len {
                self.refill_shell();
            }
            let v = self.shell[self.shell_pos];
            self.shell_pos += 1;
            return v;
        }
        // Radius by the inverse CDF of the shell's volume: F(t) = (t^N - r^N) / ((2r)^N - r^N).
        let d = self.direction();
        let u = self.rng.next_f64();
        let n = N as f64;
        let t = r * libm::pow(1.0 + u * (libm::pow(2.0, n) - 1.0), 1.0 / n);
        d.map(|x| x * t)
    }

    /// Collects into `near` every sample within [`gather_reach2`] of `parent`: a superset of
    /// the samples that can conflict with any of its candidates (triangle inequality; the
    /// margin in `reach2` covers rounding). False when the layout has no window (bucket grid).
    fn gather(&mut self, parent: &[f64; N]) -> bool {
        let Layout::Slot {
            slots: Cells::Dense { slots, strides },
            pick,
            ..
        } = &self.layout
        else {
            return false;
        };
        let g = &self.geom;
        let lim = gather_reach2(self.algorithm, g);
        let c = g.cell_of(parent);
        let ids: &mut [u32] = &mut self.near_ids;
        let slots: &[u32] = slots;
        // Two passes without a data-dependent branch: the occupied cells of the window
        // (occupancy is a coin flip a branch would mispredict), then the samples among them
        // within reach of the parent.
        let mut n = 0;
        if pick.fits(&c, &g.dims) {
            let base: u64 = (0..N).map(|i| c[i] * strides[i]).sum();
            let base = base as isize;
            for &d in &pick.deltas {
                let v = slots[(base + d) as usize];
                ids[n] = v;
                n += usize::from(v != 0);
            }
        } else {
            for o in &pick.offsets {
                let Some(cell) = g.neighbour(&c, o) else {
                    continue;
                };
                let idx: u64 = (0..N).map(|i| cell[i] * strides[i]).sum();
                let v = slots[idx as usize];
                ids[n] = v;
                n += usize::from(v != 0);
            }
        }
        let near: &mut [[f64; N]] = &mut self.near;
        let points: &[[f64; N]] = &self.points;
        let mut m = 0;
        if g.any_periodic {
            for &v in &ids[..n] {
                let q = points[v as usize];
                near[m] = q;
                m += usize::from(g.dist2(parent, &q) < lim);
            }
        } else {
            for &v in &ids[..n] {
                let q = points[v as usize];
                near[m] = q;
                m += usize::from(euclid2(parent, &q) < lim);
            }
        }
        self.near_len = m;
        true
    }

    /// Refills the shell buffer (d <= [`MAX_SHELL_DIM`]): `SHELL_BATCH` draws from the cube
    /// [-2r, 2r)^d, of which those in the shell are kept in draw order (3 pi / 16 of them in
    /// 2D, about 59%; 0.29 in 4D). Each coordinate takes 32 bits of a 64-bit draw (the offset
    /// is resolved to 4r / 2^32, far below anything the distance test sees). The loop has no
    /// data-dependent branch: a rejection test per draw is a coin flip that the CPU would
    /// mispredict 4 times in 10.
    ///
    /// The offsets come from their own generator, so the stream of offsets does not depend
    /// on when the buffer is refilled; offsets not yet used move to the front.
    #[cold]
    fn refill_shell(&mut self) {
        let r = self.r;
        let (lo2, hi2) = (r * r, 4.0 * r * r);
        let scale = 4.0 * r / 4_294_967_296.0;
        if self.shell.len() < SHELL_BATCH + GROUP {
            self.shell = vec![[0.0; N]; SHELL_BATCH + GROUP];
        }
        self.shell.copy_within(self.shell_pos..self.shell_len, 0);
        let mut n = self.shell_len - self.shell_pos;
        for _ in 0..SHELL_BATCH {
            let mut words = [0u64; MAX_SHELL_DIM.div_ceil(2)];
            for w in &mut words[..N.div_ceil(2)] {
                *w = self.shell_rng.next_u64();
            }
            let v: [f64; N] = core::array::from_fn(|i| {
                let half = (words[i / 2] >> (32 * (i % 2))) as u32;
                f64::from(half) * scale - 2.0 * r
            });
            let n2: f64 = v.iter().map(|x| x * x).sum();
            self.shell[n] = v;
            n += usize::from((n2 >= lo2) & (n2 < hi2));
        }
        self.shell_pos = 0;
        self.shell_len = n;
    }

    /// Whether some accepted sample is closer than r to `p`.
    #[inline]
    fn conflicts(&self, p: &[f64; N]) -> bool {
        let g = &self.geom;
        let c = g.cell_of(p);
        match &self.layout {
            Layout::Slot { slots, offs, .. } => {
                if let Cells::Dense { slots: s, strides } = slots
                    && offs.fits(&c, &g.dims)
                {
                    let base: u64 = (0..N).map(|i| c[i] * strides[i]).sum();
                    // An occupied own cell is a conflict without a distance: its
                    // diagonal is shorter than r.
                    if s[base as usize] != 0 {
                        return true;
                    }
                    let base = base as isize;
                    // An empty slot reads the sentinel at infinity, so the only branch
                    // is the (rarely taken) conflict exit: occupancy itself is a coin
                    // flip that a branch would mispredict.
                    for &d in &offs.deltas {
                        let v = s[(base + d) as usize];
                        if g.dist2(p, &self.points[v as usize]) < g.r2 {
                            return true;
                        }
                    }
                    return false;
                }
                let r2 = g.r2;
                self.near_any(p, |q| g.dist2(p, q) < r2)
            }
            Layout::Bucket { heads, next } => {
                let (lists, lens) = self.bucket_lists(p, &c);
                let r2 = g.r2;
                if let Cells::Dense { slots, strides } = heads {
                    return self.walk_dense(slots, strides, next, &lists, &lens, p);
                }
                let mut cur = [0u64; N];
                let mut hit = |q: &[f64; N]| g.dist2(p, q) < r2;
                self.visit(heads, next, &lists, &lens, 0, 0.0, &mut cur, &mut hit)
            }
        }
    }

    /// The conflict walk of the dense bucket grid: depth first over the axes, as
    /// [`Self::visit`], without recursion and with the linear cell index built as it goes.
    fn walk_dense(
        &self,
        heads: &[u32],
        strides: &[u64; N],
        next: &[u32],
        lists: &[[(u64, f64); 3]; N],
        lens: &[usize; N],
        p: &[f64; N],
    ) -> bool {
        let g = &self.geom;
        let (r2, reach2) = (g.r2, g.reach2);
        let mut pos = [0usize; N];
        let mut acc = [0.0f64; N];
        let mut lin = [0u64; N];
        let mut axis = 0;
        loop {
            if pos[axis] < lens[axis] {
                let (cell, gap2) = lists[axis][pos[axis]];
                pos[axis] += 1;
                let (acc0, lin0) = if axis == 0 {
                    (0.0, 0)
                } else {
                    (acc[axis - 1], lin[axis - 1])
                };
                let sum = acc0 + gap2;
                if sum < reach2 {
                    let at = lin0 + cell * strides[axis];
                    if axis + 1 == N {
                        let mut v = heads[at as usize];
                        while v != 0 {
                            if g.dist2(p, &self.points[v as usize]) < r2 {
                                return true;
                            }
                            v = next[v as usize - 1];
                        }
                    } else {
                        acc[axis] = sum;
                        lin[axis] = at;
                        axis += 1;
                        pos[axis] = 0;
                    }
                }
            } else if axis == 0 {
                return false;
            } else {
                axis -= 1;
            }
        }
    }

    /// Whether `pred` holds for some accepted sample that can be within r of `p` (every
    /// sample closer than r is offered; farther ones may be).
    fn near_any(&self, p: &[f64; N], mut pred: impl FnMut(&[f64; N]) -> bool) -> bool {
        let g = &self.geom;
        let c = g.cell_of(p);
        match &self.layout {
            Layout::Slot { slots, offs, .. } => {
                for o in &offs.offsets {
                    let Some(n) = g.neighbour(&c, o) else {
                        continue;
                    };
                    let v = slots.get(&n);
                    if v != 0 && pred(&self.points[v as usize]) {
                        return true;
                    }
                }
                false
            }
            Layout::Bucket { heads, next } => {
                let (lists, lens) = self.bucket_lists(p, &c);
                let mut cur = [0u64; N];
                self.visit(heads, next, &lists, &lens, 0, 0.0, &mut cur, &mut pred)
            }
        }
    }

    /// Per axis of the bucket grid: the cell of `p` and each neighbour closer than r, with the
    /// squared gap to it.
    #[inline]
    fn bucket_lists(&self, p: &[f64; N], c: &[u64; N]) -> ([[(u64, f64); 3]; N], [usize; N]) {
        let g = &self.geom;
        let mut lists = [[(0u64, 0.0f64); 3]; N];
        let mut lens = [0usize; N];
        for i in 0..N {
            let cell_lo = g.lo[i] + c[i] as f64 * g.cell[i];
            let f = (p[i] - cell_lo).max(0.0);
            let (gl, gr) = (f * f, (g.cell[i] - f).max(0.0).powi(2));
            let dims = g.dims[i];
            lists[i][0] = (c[i], 0.0);
            let mut len = 1;
            let left = if c[i] > 0 {
                Some(c[i] - 1)
            } else if g.periodic[i] && dims > 1 {
                Some(dims - 1)
            } else {
                None
            };
            let right = if c[i] + 1 < dims {
                Some(c[i] + 1)
            } else if g.periodic[i] && dims > 1 {
                Some(0)
            } else {
                None
            };
            if let Some(l) = left.filter(|_| gl < g.reach2) {
                lists[i][len] = (l, gl);
                len += 1;
            }
            if let Some(rc) = right.filter(|_| gr < g.reach2) {
                if len == 2 && lists[i][1].0 == rc {
                    lists[i][1].1 = lists[i][1].1.min(gr);
                } else {
                    lists[i][len] = (rc, gr);
                    len += 1;
                }
            }
            lens[i] = len;
        }
        (lists, lens)
    }

    #[expect(clippy::too_many_arguments, reason = "a recursive walk over the axes")]
    fn visit(
        &self,
        heads: &Cells<N>,
        next: &[u32],
        lists: &[[(u64, f64); 3]; N],
        lens: &[usize; N],
        axis: usize,
        acc: f64,
        cur: &mut [u64; N],
        hit: &mut impl FnMut(&[f64; N]) -> bool,
    ) -> bool {
        let g = &self.geom;
        if axis == N {
            let mut v = heads.get(cur);
            while v != 0 {
                let i = v as usize - 1;
                if hit(&self.points[v as usize]) {
                    return true;
                }
                v = next[i];
            }
            return false;
        }
        for &(cell, gap2) in &lists[axis][..lens[axis]] {
            let acc2 = acc + gap2;
            if acc2 < g.reach2 {
                cur[axis] = cell;
                if self.visit(heads, next, lists, lens, axis + 1, acc2, cur, hit) {
                    return true;
                }
            }
        }
        false
    }
}

impl<const N: usize> Iterator for Samples<N> {
    type Item = [f64; N];

    fn next(&mut self) -> Option<[f64; N]> {
        self.next_index().map(|i| self.points[i + 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs a sampler with the gathered, grouped test on or off.
    fn run<const N: usize>(s: &Sampler<N>, gather: bool) -> (Vec<[f64; N]>, u64) {
        let mut run = Samples::start(s).expect("valid");
        run.use_gather = gather;
        while run.advance() {}
        let candidates = run.candidates();
        (run.into_points(), candidates)
    }

    #[test]
    fn grouped_candidates_match_one_by_one() {
        // The grouped path must take exactly the candidate the one-by-one walk takes, so the
        // same seed gives bit-identical points and candidate counts both ways.
        let cases: Vec<Sampler<2>> = vec![
            Sampler::new(0.02),
            Sampler::new(0.02).with_periodic(true),
            Sampler::new(0.03).with_ball([0.5, -0.25], 0.6),
            Sampler::new(0.02).with_algorithm(Algorithm::Surface),
            Sampler::new(0.02).with_algorithm(Algorithm::Maximal),
            Sampler::new(0.05).with_box([-3.0, 10.0], [2.0, 10.5]),
            Sampler::new(0.3).with_periodic(true),
            Sampler::new(0.01).with_box([0.0, 0.0], [1.0, 0.004]),
            Sampler::new(0.04).with_k(5),
            Sampler::new(0.04)
                .with_k(9)
                .with_periodic_axes([true, false]),
        ];
        for (i, s) in cases.iter().enumerate() {
            for seed in 0..3 {
                let s = s.clone().with_seed(seed);
                let (a, ca) = run(&s, true);
                let (b, cb) = run(&s, false);
                assert!(a.len() > 1, "case {i}: {} samples", a.len());
                assert_eq!(ca, cb, "case {i} seed {seed}: candidate counts differ");
                assert!(
                    a.iter()
                        .zip(&b)
                        .all(|(p, q)| p.map(f64::to_bits) == q.map(f64::to_bits))
                        && a.len() == b.len(),
                    "case {i} seed {seed}: points differ"
                );
            }
        }
    }
}
