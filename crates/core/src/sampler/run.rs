//! A run over one grid ([`Samples`]): starting it (its checks in `checks.rs`, then the
//! store), the first sample, insertion, dart throwing and what a caller sees of it. Its parts
//! own their state: the samples and their grid (`query.rs`), where samples may go
//! (`area.rs`), Bridson's growth (`candidates.rs`) and maximal mode's gap filling (`fill.rs`).

use super::area::Area;
use super::candidates::Growth;
use super::drive;
use super::fill::Fill;
use super::query::Store;
use super::{Algorithm, Progress, Sampler};
use poisson_geom::domain::{Aabb, Shape};
use poisson_geom::error::Result;

/// A tile's first sample: darts tried before the tile counts as outside the domain.
pub(super) const TILE_FIRST_TRIES: usize = 256;
/// A tile's growth restarts from darts until this many in a row fail.
const TILE_RESEED_FAILS: usize = 32;

/// Where a run stands.
enum State<const N: usize> {
    /// The first sample is found and not yet placed.
    Fresh([f64; N]),
    Running,
    Done,
}

/// A run in progress; an iterator over the samples as they are accepted.
pub struct Samples<const N: usize> {
    /// The accepted samples in their background grid.
    pub(super) store: Store<N>,
    /// Where samples may go and darts are drawn.
    pub(super) area: Area<N>,
    /// Bridson's growth: the active list, the parent and how candidates are proposed.
    pub(super) growth: Growth<N>,
    /// The gap-filling phase of [`Algorithm::Maximal`].
    pub(super) fill: Fill<N>,
    state: State<N>,
    /// Darts failed in a row.
    fails: usize,
}

impl<const N: usize> core::fmt::Debug for Samples<N> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Samples")
            .field("samples", &self.progress().samples)
            .field("active", &self.growth.active.len())
            .finish_non_exhaustive()
    }
}

impl<const N: usize> Samples<N> {
    /// Starts a run: validate the parameters, check the memory budget, lay out the grid,
    /// then find the first sample.
    pub(super) fn start(s: &Sampler<N>) -> Result<Self> {
        let bounds = s.validate()?;
        let budget = s.budget(&bounds)?;
        let store = Store::new(s, &bounds, &budget)?;
        let mut run = Self::assemble(s, s.shape.clone(), store, s.seed);
        s.check_initial()?;
        let seeds = match &s.shape {
            Shape::Custom(d) if s.initial().is_empty() => d.seeds(),
            _ => Vec::new(),
        };
        if !seeds.is_empty() {
            // One start in every piece of the domain, unless another start is within r.
            for p in seeds {
                if run.area.shape.contains(&p) && !run.store.conflicts(&p) {
                    run.insert(p);
                }
            }
        }
        if run.store.points.len() > 1 {
            run.state = State::Running;
        } else if s.initial().is_empty() {
            let first = run.area.first_point(&mut run.growth.rng)?;
            run.state = State::Fresh(first);
        } else {
            // Points already placed come first and are parents; growth starts from them.
            for p in s.initial() {
                run.insert(*p);
            }
            run.state = State::Running;
        }
        Ok(run)
    }

    /// A run over one tile of a tiled run: candidates must lie in `region` (the tile and
    /// the near part of its later neighbours) and in the domain; the grid covers `grid`,
    /// which holds `halo`, the finished samples around it. The earlier tiles' front samples
    /// inside this tile start as active parents, and so do `own`, the run's initial points in
    /// the tile; a tile without any starts from a dart. `None` when nothing can start.
    pub(super) fn start_tile(
        s: &Sampler<N>,
        region: super::tiling::Region<N>,
        grid: &Aabb<N>,
        halo: &[([f64; N], bool)],
        own: &[[f64; N]],
        seed: u64,
    ) -> Option<Self> {
        let tile = region.tile;
        // A domain that knows its part of the tile (a polygon): none, nothing to start (and
        // no grid to allocate); else darts go into that part's box, so a sliver across a big
        // tile is found.
        let mut part = None;
        if let Shape::Custom(d) = &s.shape {
            let b = d.bounds();
            let lo: [f64; N] = core::array::from_fn(|i| tile.min[i].max(b.min[i]));
            let hi: [f64; N] = core::array::from_fn(|i| tile.max[i].min(b.max[i]));
            if let Some(hull) = d.hull_in_box(&lo, &hi) {
                if hull.is_empty() {
                    return None;
                }
                part = Some(hull.iter().fold((hi, lo), |(a, c), p| {
                    (
                        core::array::from_fn(|i| a[i].min(p[i])),
                        core::array::from_fn(|i| c[i].max(p[i])),
                    )
                }));
            }
        }
        let mut store = Store::for_tile(s, grid, halo.len());
        if s.periodic.iter().any(|&p| p) {
            // Across a seam the tile sees its neighbours' samples one period away, rounded
            // once more than the one-grid run's toroidal distance: a relative 2^-40 more
            // reach keeps every pair r apart however the distance is taken.
            let r = s.radius * (1.0 + 1.0 / (1u64 << 40) as f64);
            store.geom.r2 = r * r;
        }
        // A periodic axis has no wall: the region may cross the seam (the halo is shifted).
        let shape = match &s.shape {
            Shape::Box(b) => Shape::Box(Aabb {
                min: core::array::from_fn(|i| {
                    if s.periodic[i] {
                        f64::NEG_INFINITY
                    } else {
                        b.min[i]
                    }
                }),
                max: core::array::from_fn(|i| {
                    if s.periodic[i] {
                        f64::INFINITY
                    } else {
                        b.max[i]
                    }
                }),
            }),
            other => other.clone(),
        };
        let bounds = s.shape.bounds();
        let mut run = Self::assemble(s, shape, store, seed);
        // First samples and darts go into the tile itself.
        let lo: [f64; N] = core::array::from_fn(|i| tile.min[i].max(bounds.min[i]));
        let hi: [f64; N] = core::array::from_fn(|i| tile.max[i].min(bounds.max[i]));
        if (0..N).any(|i| hi[i] <= lo[i]) {
            return None;
        }
        let (lo, hi) = part.unwrap_or((lo, hi));
        let maximal = s.algorithm == Algorithm::Maximal;
        if maximal {
            // Maximal mode fills the gaps of the tile's part of the domain once its growth
            // ends, before any later tile runs (`fill.rs`).
            run.area.fill_box = Some(Aabb { min: lo, max: hi });
        }
        run.area.draw_lo = lo;
        run.area.draw_extent = core::array::from_fn(|i| hi[i] - lo[i]);
        if matches!(s.shape, Shape::Box(_)) {
            run.area.fast = region.tile;
        }
        run.area.region = Some(region);
        // The earlier tiles' fronts in this tile grow on into it, as they would in one grid:
        // the tile resumes where they stopped.
        for &(p, front) in halo {
            let idx = run.store.place(p);
            if front && s.algorithm != Algorithm::Dart && tile.contains(&p) {
                run.growth.active.push(idx as u32);
            }
        }
        run.area.halo = halo.len();
        run.area.reseed = TILE_RESEED_FAILS;
        // The run's initial points in this tile come first, parents as in one grid.
        for p in own {
            run.insert(*p);
        }
        if let Shape::Custom(d) = &s.shape {
            run.area.seeds = d
                .seeds_in_box(&tile.min, &tile.max, s.radius)
                .into_iter()
                .filter(|p| tile.contains(p))
                .collect();
            run.area.seeds.reverse();
        }
        if !run.growth.active.is_empty() || !own.is_empty() {
            run.state = State::Running;
            return Some(run);
        }
        for _ in 0..TILE_FIRST_TRIES {
            let p = run.area.dart(&mut run.growth.rng);
            if run.area.inside(&p) && !run.store.conflicts(&p) {
                run.state = State::Fresh(p);
                return Some(run);
            }
        }
        match run.free_seed() {
            Some(p) => run.state = State::Fresh(p),
            // No dart found the domain's part of the tile: gap filling still searches it.
            None if maximal => run.state = State::Running,
            None => return None,
        }
        Some(run)
    }

    /// The next of the tile's seeds that is inside and free, if any is left.
    fn free_seed(&mut self) -> Option<[f64; N]> {
        while let Some(p) = self.area.seeds.pop() {
            if self.area.inside(&p) && !self.store.conflicts(&p) {
                return Some(p);
            }
        }
        None
    }

    /// The state of a fresh run of `s` over `shape` and `store`, drawing from `seed`.
    fn assemble(s: &Sampler<N>, shape: Shape<N>, store: Store<N>, seed: u64) -> Self {
        Self {
            area: Area::new(shape, &store.geom),
            growth: Growth::new(s, &store, seed),
            store,
            fill: Fill::default(),
            state: State::Done,
            fails: 0,
        }
    }

    /// Accepts one more sample; false once the run is over.
    pub fn advance(&mut self) -> bool {
        self.next_index().is_some()
    }

    /// For each sample accepted so far, whether it is outside the tile region's growing
    /// part (a tile's front); all false in a whole-domain run.
    pub(super) fn front(&self) -> Vec<bool> {
        self.points().iter().map(|p| !self.area.grows(p)).collect()
    }

    /// Samples accepted so far, in order.
    #[must_use]
    pub fn points(&self) -> &[[f64; N]] {
        &self.store.points[1 + self.area.halo..]
    }

    /// Indices (into [`Samples::points`]) of the samples still active.
    #[must_use]
    pub fn active(&self) -> &[u32] {
        &self.growth.active
    }

    /// The active sample whose candidates were tested last, if any.
    #[must_use]
    pub fn parent(&self) -> Option<usize> {
        self.growth.parent
    }

    /// Candidates tested so far (the first sample counts as one).
    #[must_use]
    pub fn candidates(&self) -> u64 {
        self.growth.candidates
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
            samples: self.store.points.len() - 1 - self.area.halo,
            active: self.growth.active.len(),
            candidates: self.growth.candidates,
        }
    }

    /// The samples accepted so far, ending the run.
    #[must_use]
    pub fn into_points(self) -> Vec<[f64; N]> {
        let mut points = self.store.points;
        points.drain(..1 + self.area.halo);
        points
    }

    pub(super) fn next_index(&mut self) -> Option<usize> {
        match core::mem::replace(&mut self.state, State::Running) {
            State::Fresh(p) => {
                self.growth.candidates += 1;
                return Some(self.insert(p));
            }
            State::Done => {
                self.state = State::Done;
                return None;
            }
            State::Running => {}
        }
        let Ok(found) = drive::step(self);
        if found.is_none() {
            self.state = State::Done;
            self.growth.parent = None;
        }
        found
    }

    /// Places `p` and makes it a parent where it may grow ([`Area::grows`]; never for
    /// dart throwing).
    pub(super) fn insert(&mut self, p: [f64; N]) -> usize {
        let idx = self.store.place(p);
        if self.growth.rule.algorithm != Algorithm::Dart && self.area.grows(&p) {
            self.growth.active.push(idx as u32);
        }
        idx
    }

    /// Throws darts until one is accepted or `limit` in a row have failed.
    pub(super) fn darts(&mut self, limit: usize) -> Option<usize> {
        while self.fails < limit {
            let p = self.area.dart(&mut self.growth.rng);
            self.growth.candidates += 1;
            if self.area.inside(&p) && !self.store.conflicts(&p) {
                self.fails = 0;
                return Some(self.insert(p));
            }
            self.fails += 1;
        }
        // Then the seeds of the parts that the darts may have missed; each starts afresh.
        let p = self.free_seed()?;
        self.fails = 0;
        Some(self.insert(p))
    }
}

impl<const N: usize> Iterator for Samples<N> {
    type Item = [f64; N];

    fn next(&mut self) -> Option<[f64; N]> {
        self.next_index().map(|i| self.store.points[i + 1])
    }
}
