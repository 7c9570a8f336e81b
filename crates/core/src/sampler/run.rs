//! Starting a run (its checks in `checks.rs`, then the layout), the first sample, insertion and
//! dart throwing.

use super::checks::{Budget, budget, check_initial, validate};
use super::drive;
use super::query::gather_reach2;
use super::{
    Algorithm, Fill, Gathered, Layout, MAX_SLOT_DIM, Progress, RECENT, Recent, Rule, Sampler,
    Samples, ShellBuffer, State, TILE_FIRST_TRIES, TILE_RESEED_FAILS, gather_min_k,
};
use crate::domain::{Aabb, Shape};
use crate::error::Result;
use crate::grid::{CellMap, Cells, Geom, Offsets};
use crate::rng::Rng;

impl<const N: usize> Samples<N> {
    /// Starts a run: validate the parameters, check the memory budget, lay out the grid,
    /// then find the first sample.
    pub(super) fn start(s: &Sampler<N>) -> Result<Self> {
        let bounds = validate(s)?;
        let budget = budget(s, &bounds)?;
        let (geom, layout) = layout(s, &bounds, &budget)?;
        let mut run = Self::assemble(s, s.shape.clone(), geom, layout, s.seed);
        check_initial(s)?;
        let seeds = match &s.shape {
            Shape::Custom(d) if s.initial().is_empty() => d.seeds(),
            _ => Vec::new(),
        };
        if !seeds.is_empty() {
            // One start in every piece of the domain, unless another start is within r.
            for p in seeds {
                if run.shape.contains(&p) && !run.conflicts(&p) {
                    run.insert(p);
                }
            }
        }
        if run.points.len() > 1 {
            run.state = State::Running;
        } else if s.initial().is_empty() {
            let first = run.first_point()?;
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
        let (mut geom, layout) = tile_layout(s, grid);
        if s.periodic.iter().any(|&p| p) {
            // Across a seam the tile sees its neighbours' samples one period away, rounded
            // once more than the one-grid run's toroidal distance: a relative 2^-40 more
            // reach keeps every pair r apart however the distance is taken.
            let r = s.radius * (1.0 + 1.0 / (1u64 << 40) as f64);
            geom.r2 = r * r;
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
        let mut run = Self::assemble(s, shape, geom, layout, seed);
        // First samples and darts go into the tile itself.
        let lo: [f64; N] = core::array::from_fn(|i| tile.min[i].max(bounds.min[i]));
        let hi: [f64; N] = core::array::from_fn(|i| tile.max[i].min(bounds.max[i]));
        if (0..N).any(|i| hi[i] <= lo[i]) {
            return None;
        }
        let (lo, hi) = part.unwrap_or((lo, hi));
        let maximal = run.rule.algorithm == Algorithm::Maximal;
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
            let idx = run.place(p);
            if front && run.rule.algorithm != Algorithm::Dart && tile.contains(&p) {
                run.active.push(idx as u32);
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
        if !run.active.is_empty() || !own.is_empty() {
            run.state = State::Running;
            return Some(run);
        }
        for _ in 0..TILE_FIRST_TRIES {
            let p = run.uniform_in_bounds();
            if run.inside(&p) && !run.conflicts(&p) {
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
            if self.inside(&p) && !self.conflicts(&p) {
                return Some(p);
            }
        }
        None
    }

    /// The state of a fresh run over `geom` and `layout`, drawing from `seed`.
    fn assemble(
        s: &Sampler<N>,
        shape: Shape<N>,
        geom: Geom<N>,
        layout: Layout<N>,
        seed: u64,
    ) -> Self {
        let (sin, cos) = libm::sincos(core::f64::consts::TAU / s.k as f64);
        let mut rng = Rng::new(seed);
        let shell_rng = Rng::new(rng.next_u64());
        let (draw_lo, draw_extent) = (geom.lo, geom.extent);
        let fast = match &shape {
            Shape::Box(b) => *b,
            _ => Aabb::EMPTY,
        };
        let mut run = Self {
            shape,
            geom,
            layout,
            // Index 0 is a sentinel at infinity: slot value v reads points[v] unchecked.
            points: vec![[f64::INFINITY; N]],
            active: Vec::new(),
            rng,
            rule: Rule {
                k: s.k,
                r: s.radius,
                algorithm: s.algorithm,
                step: (cos, sin),
            },
            state: State::Done,
            fails: 0,
            candidates: 0,
            parent: None,
            fill: Fill::default(),
            gathered: Gathered {
                points: Vec::new(),
                len: 0,
                ids: Vec::new(),
                on: false,
            },
            shell: ShellBuffer::new(s.radius, shell_rng),
            recent: Recent {
                points: [[f64::INFINITY; N]; RECENT],
                next: 0,
            },
            area: Area {
                region: None,
                fast,
                draw_lo,
                draw_extent,
                halo: 0,
                reseed: 0,
                seeds: Vec::new(),
                fill_box: None,
            },
        };
        if let Layout::Slot { pick, .. } = &run.layout
            && !pick.offsets.is_empty()
        {
            run.gathered.on = s.k >= gather_min_k(s.algorithm);
            // One entry per cell of the window: a slot holds at most one sample.
            run.gathered.points = vec![[0.0; N]; pick.offsets.len()];
            run.gathered.ids = vec![0; pick.offsets.len()];
        }
        run
    }

    /// Finds the starting sample (not yet inserted).
    pub(super) fn first_point(&mut self) -> Result<[f64; N]> {
        let (lo, extent) = (&self.area.draw_lo, &self.area.draw_extent);
        let rng = &mut self.rng;
        let shape = &self.shape;
        drive::first_point(
            || core::array::from_fn(|i| lo[i] + extent[i] * rng.next_f64()),
            |p| shape.contains(p),
        )
    }

    /// Whether a candidate lies in the domain (and in the tile, for a tile's run).
    #[inline]
    pub(super) fn inside(&self, p: &[f64; N]) -> bool {
        // Most candidates land in `fast`, a box wholly inside: the domain's box, or a tile
        // of a box domain.
        self.area.fast.contains(p) || self.inside_slow(p)
    }

    #[inline(never)]
    pub(super) fn inside_slow(&self, p: &[f64; N]) -> bool {
        match &self.area.region {
            None => !matches!(self.shape, Shape::Box(_)) && self.shape.contains(p),
            Some(r) if r.tile.contains(p) => self.shape.contains(p),
            Some(r) => r.allows(p) && self.shape.contains(p),
        }
    }

    #[inline]
    pub(super) fn uniform_in_bounds(&mut self) -> [f64; N] {
        let (lo, extent) = (&self.area.draw_lo, &self.area.draw_extent);
        let rng = &mut self.rng;
        core::array::from_fn(|i| lo[i] + extent[i] * rng.next_f64())
    }

    /// Accepts one more sample; false once the run is over.
    pub fn advance(&mut self) -> bool {
        self.next_index().is_some()
    }

    /// For each sample accepted so far, whether it is outside the tile region's growing
    /// part (a tile's front); all false in a whole-domain run.
    pub(super) fn front(&self) -> Vec<bool> {
        self.points()
            .iter()
            .map(|p| self.area.region.as_ref().is_some_and(|r| !r.grows(p)))
            .collect()
    }

    /// Samples accepted so far, in order.
    #[must_use]
    pub fn points(&self) -> &[[f64; N]] {
        &self.points[1 + self.area.halo..]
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
            samples: self.points.len() - 1 - self.area.halo,
            active: self.active.len(),
            candidates: self.candidates,
        }
    }

    /// The samples accepted so far, ending the run.
    #[must_use]
    pub fn into_points(self) -> Vec<[f64; N]> {
        let mut points = self.points;
        points.drain(..1 + self.area.halo);
        points
    }

    pub(super) fn next_index(&mut self) -> Option<usize> {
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
        let Ok(found) = drive::step(self);
        if found.is_none() {
            self.state = State::Done;
            self.parent = None;
        }
        found
    }

    pub(super) fn insert(&mut self, p: [f64; N]) -> usize {
        let idx = self.place(p);
        if self.rule.algorithm != Algorithm::Dart
            && self.area.region.as_ref().is_none_or(|k| k.grows(&p))
        {
            self.active.push(idx as u32);
        }
        idx
    }

    /// Puts `p` in the grid and the point list, without making it active.
    fn place(&mut self, p: [f64; N]) -> usize {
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
        idx
    }

    /// Throws darts until one is accepted or `limit` in a row have failed.
    pub(super) fn darts(&mut self, limit: usize) -> Option<usize> {
        while self.fails < limit {
            let p = self.uniform_in_bounds();
            self.candidates += 1;
            if self.inside(&p) && !self.conflicts(&p) {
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
        self.next_index().map(|i| self.points[i + 1])
    }
}

/// The grid: slots of side r / sqrt(d) up to 3D, buckets of side r beyond (dense while they
/// fit the budget, hashed past it).
fn layout<const N: usize>(
    s: &Sampler<N>,
    bounds: &Aabb<N>,
    b: &Budget,
) -> Result<(Geom<N>, Layout<N>)> {
    let r = s.radius;
    let budget = b.bytes as f64;
    // A slot holds one sample: initial points closer than r may share one, so buckets.
    if N <= MAX_SLOT_DIM && s.initial.is_none() {
        let side = r / (N as f64).sqrt() * (1.0 - 1.0 / 256.0);
        let geom = Geom::new(bounds, s.periodic, r, side, false);
        let cells = geom.cell_count().map_or(f64::INFINITY, |c| c as f64);
        let needed = cells * 4.0 + b.est * b.per_point;
        if needed > budget {
            return Err(b.over(needed, "background grid and samples"));
        }
        let layout = slot_layout(s, &geom);
        return Ok((geom, layout));
    }
    let geom = Geom::new(bounds, s.periodic, r, r, true);
    let cells = geom.cell_count().map_or(f64::INFINITY, |c| c as f64);
    let points = b.est * b.per_point;
    let heads = if cells * 4.0 + points <= budget.min(budget * 0.5 + points) {
        Cells::dense(&geom, cells as usize)
    } else if s.algorithm == Algorithm::Maximal {
        // Gap filling walks every cell: it needs the dense grid.
        return Err(b.over(cells * 4.0 + points, "maximal mode's dense grid"));
    } else {
        let needed = points + b.est * 4.0 * (8 * N + 4) as f64;
        if needed > budget {
            return Err(b.over(needed, "sparse grid and samples"));
        }
        Cells::Sparse(CellMap::new())
    };
    Ok((
        geom,
        Layout::Bucket {
            heads,
            next: Vec::new(),
        },
    ))
}

/// A tile's grid: always dense (a tile is small), never periodic (the halo holds the
/// samples across a periodic seam, shifted by the period).
fn tile_layout<const N: usize>(s: &Sampler<N>, grid: &Aabb<N>) -> (Geom<N>, Layout<N>) {
    let r = s.radius;
    // Initial points closer than r may share a slot: buckets, as in one grid.
    if N <= MAX_SLOT_DIM && s.initial.is_none() {
        let side = r / (N as f64).sqrt() * (1.0 - 1.0 / 256.0);
        let geom = Geom::new(grid, [false; N], r, side, false);
        let layout = slot_layout(s, &geom);
        return (geom, layout);
    }
    let geom = Geom::new(grid, [false; N], r, r, true);
    let cells = geom.cell_count().map_or(usize::MAX, |c| c as usize);
    let heads = Cells::dense(&geom, cells);
    (
        geom,
        Layout::Bucket {
            heads,
            next: Vec::new(),
        },
    )
}

/// The slot layout over `geom`: dense slots, the conflict offsets and (2D) the gather window.
fn slot_layout<const N: usize>(s: &Sampler<N>, geom: &Geom<N>) -> Layout<N> {
    let cells = geom.cell_count().map_or(usize::MAX, |c| c as usize);
    let slots = Cells::dense(geom, cells);
    let strides = match &slots {
        Cells::Dense { strides, .. } => *strides,
        Cells::Sparse(_) => [0; N],
    };
    let offs = Offsets::new(geom, &strides);
    let pick = if N == 2 {
        Offsets::within(geom, &strides, gather_reach2(s.algorithm, geom), false)
    } else {
        Offsets::default()
    };
    Layout::Slot { slots, offs, pick }
}

/// Where a run places samples and draws darts.
pub(super) struct Area<const N: usize> {
    /// In a tile's run, where candidates may go: the tile and the near part of the
    /// neighbours that come later (see `tiled.rs`); `None` in a whole-domain run.
    pub(super) region: Option<super::tiling::Region<N>>,
    /// A box wholly inside the domain (and the tile's region), tested first.
    pub(super) fast: Aabb<N>,
    /// Where first points and darts are drawn: the grid's box in a whole-domain run, the
    /// tile's part of the domain's bounds in a tile.
    pub(super) draw_lo: [f64; N],
    pub(super) draw_extent: [f64; N],
    /// Samples of finished neighbouring tiles held in the grid ahead of this run's own
    /// (`points[1..=halo]`): they block candidates but are neither active nor output.
    pub(super) halo: usize,
    /// In a tile, growth that runs dry is restarted from a dart until this many darts in a
    /// row fail, so every part of the tile's domain is reached; 0 in a whole-domain run.
    pub(super) reseed: usize,
    /// In a tile, the domain's seeds inside it (one per polygon part there), tried once the
    /// darts fail, so a small island is reached however little of the tile it covers.
    pub(super) seeds: Vec<[f64; N]>,
    /// In a tile of maximal mode, the box whose gaps the tile fills (its part of the
    /// domain's bounds); `None`: the whole grid's.
    pub(super) fill_box: Option<Aabb<N>>,
}
