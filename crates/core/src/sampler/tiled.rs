//! Tiled runs: every core, bounded memory, and a set that depends on the seed alone.
//!
//! The domain's bounding box is cut into tiles of about [`Sampler::with_tile_size`] expected
//! samples (and at least [`MIN_TILE_R`](super::tiling::MIN_TILE_R) radii a side). Tiles are processed row by row along
//! the last axis; inside a row they fall into 2^(d-1) phases by the parity of their other
//! coordinates, and the tiles of one phase are at least a tile apart, so they cannot
//! interact and run in parallel (after Wei, "Parallel Poisson disk sampling", SIGGRAPH
//! 2008, whose phase groups use every axis; rows along one axis keep only two rows of
//! samples alive, which is what streaming needs). The phase order of each row is shuffled
//! from the seed, so no order shows in the set.
//!
//! A tile runs Bridson (or the surface variant, or darts) in its own small grid that also
//! holds every finished sample within r of it (its *halo*; across a periodic seam shifted by
//! the period), draws from a generator seeded by (seed, tile index), and restarts its growth
//! from darts until [`TILE_RESEED_FAILS`] darts in a row fail, so every part of the tile's
//! domain is reached. A tile's samples depend only on the seed and on the tiles finished
//! before it in this fixed order, never on the thread count or the scheduling, and the
//! output is the tiles' samples in that order. In maximal mode each tile fills the gaps of
//! its own box once its growth ends (Ebeida et al.'s cubes, `fill.rs`), against its halo:
//! every point of the box is then within r of a sample, and the later tiles only add
//! samples, so the union is maximal and streams like any tiled run.
//!
//! Initial points are output first; each tile holds those in it as its first samples (active
//! parents, in its finished set for the later tiles' halos but not output again) and those in
//! its later neighbours as blockers, so no sample comes within r of any of them.

use super::drive::drive;
use super::schedule::{Job, Schedule, TileOut, TileOutput, WINDOW_ROWS};
use super::tiling::{Plan, Region, tile_seed};
use super::{Progress, Sampler, Samples};
use poisson_geom::domain::{Aabb, Shape};
use poisson_geom::error::{Error, Result};
use std::sync::atomic::{AtomicBool, Ordering};

/// A run's initial points by the tile that holds them.
#[derive(Default)]
pub(super) struct Given<const N: usize> {
    by_tile: std::collections::HashMap<[usize; N], Vec<[f64; N]>>,
}

impl<const N: usize> Given<N> {
    pub(super) fn new(plan: &Plan<N>, points: &[[f64; N]]) -> Self {
        let mut by_tile: std::collections::HashMap<[usize; N], Vec<[f64; N]>> = Default::default();
        for p in points {
            by_tile.entry(plan.tile_of(p)).or_default().push(*p);
        }
        Self { by_tile }
    }

    fn in_tile(&self, c: &[usize; N]) -> &[[f64; N]] {
        self.by_tile.get(c).map_or(&[], Vec::as_slice)
    }

    /// The initial points of the later neighbours of tile `c` that lie in `grid`: blockers
    /// for its run (the earlier neighbours' come with their finished samples).
    fn later_around(
        &self,
        plan: &Plan<N>,
        c: &[usize; N],
        later_or_own: &[bool],
        grid: &Aabb<N>,
        out: &mut Vec<([f64; N], bool)>,
    ) {
        if self.by_tile.is_empty() {
            return;
        }
        for (code, &later) in later_or_own.iter().enumerate() {
            let mut nc = *c;
            let mut rem = code;
            let mut own = true;
            let mut inside = true;
            for i in 0..N {
                let digit = rem % 3;
                rem /= 3;
                own &= digit == 1;
                match (digit, c[i]) {
                    (0, 0) => inside = false,
                    (0, k) => nc[i] = k - 1,
                    (2, k) if k + 1 >= plan.n[i] => inside = false,
                    (2, k) => nc[i] = k + 1,
                    _ => {}
                }
            }
            if later && !own && inside {
                out.extend(
                    self.in_tile(&nc)
                        .iter()
                        .filter(|p| grid.contains(p))
                        .map(|p| (*p, false)),
                );
            }
        }
    }
}

/// Whether any part of the domain can lie in `tile`.
fn may_meet<const N: usize>(shape: &Shape<N>, tile: &Aabb<N>) -> bool {
    match shape {
        Shape::Box(_) => true,
        Shape::Ball(b) => {
            let d2: f64 = (0..N)
                .map(|i| {
                    let d = b.center[i] - b.center[i].clamp(tile.min[i], tile.max[i]);
                    d * d
                })
                .sum();
            d2 < b.radius * b.radius
        }
        Shape::Custom(_) => true,
    }
}

impl<const N: usize> Sampler<N> {
    /// Runs a tiled generation, handing each finished tile's samples to `sink` in the fixed
    /// order; returns the number of samples. Tiles start as soon as their earlier neighbours
    /// have finished (no barrier between phases or rows), on `threads` workers, while this
    /// thread schedules and hands over.
    pub(super) fn run_tiled(
        &self,
        plan: &Plan<N>,
        sink: &mut dyn FnMut(&[[f64; N]]) -> Result<()>,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<usize> {
        match &self.field {
            Some(spec) => self.check_field_tiled(spec, Some(plan))?,
            None => self.check_memory(plan)?,
        }
        self.check_initial()?;
        let given = Given::new(plan, self.initial());
        let threads = crate::parallel::resolve(self.threads);
        // The initial points come first, once.
        let mut tally = Tally {
            total: self.emit_initial(sink)?,
            candidates: 0,
        };
        let mut schedule = Schedule::new(plan.clone(), self.seed);
        let rows = plan.n[N - 1];
        let stop = AtomicBool::new(false);
        let stopped =
            || stop.load(Ordering::Relaxed) || cancel.is_some_and(|c| c.load(Ordering::Relaxed));
        let (job_tx, job_rx) = std::sync::mpsc::channel::<Job<N>>();
        let job_rx = std::sync::Mutex::new(job_rx);
        let (out_tx, out_rx) = std::sync::mpsc::channel::<Result<TileOut<N>>>();
        let result = std::thread::scope(|scope| -> Result<()> {
            if threads > 1 {
                for _ in 0..threads {
                    let (out_tx, job_rx, stopped, given) =
                        (out_tx.clone(), &job_rx, &stopped, &given);
                    scope.spawn(move || {
                        self.tile_worker(plan, given, job_rx, &out_tx, stopped, cancel)
                    });
                }
            }
            let mut in_flight = 0usize;
            let mut queue: std::collections::VecDeque<Job<N>> = Default::default();
            let mut outcome = Ok(());
            loop {
                while schedule.entered < rows
                    && schedule.entered < schedule.first_open_row() + WINDOW_ROWS
                {
                    queue.extend(schedule.enter_row());
                }
                while outcome.is_ok()
                    && let Some(job) = queue.pop_front()
                {
                    if threads > 1 {
                        in_flight += 1;
                        if job_tx.send(job).is_err() {
                            in_flight -= 1;
                        }
                        continue;
                    }
                    // One thread: run each job here, in order, then schedule its release.
                    let out = if stopped() {
                        Err(Error::Cancelled)
                    } else {
                        self.run_tile(plan, &given, job, cancel)
                    };
                    match out {
                        Ok(out) => queue.extend(tally.finish(&mut schedule, out)),
                        Err(e) => outcome = Err(e),
                    }
                }
                if threads > 1 && in_flight > 0 {
                    let out = out_rx.recv().map_err(|_| Error::Cancelled)?;
                    in_flight -= 1;
                    match out {
                        Ok(out) if outcome.is_ok() => {
                            queue.extend(tally.finish(&mut schedule, out))
                        }
                        Ok(_) => {}
                        Err(e) => {
                            stop.store(true, Ordering::Relaxed);
                            if outcome.is_ok() {
                                outcome = Err(e);
                            }
                        }
                    }
                }
                if outcome.is_ok() {
                    let (moved, handed) = hand_over(&mut schedule, sink);
                    if let Err(e) = handed {
                        stop.store(true, Ordering::Relaxed);
                        outcome = Err(e);
                    }
                    if moved {
                        progress(&tally.progress());
                    }
                }
                let idle = in_flight == 0 && (queue.is_empty() || outcome.is_err());
                if idle && (outcome.is_err() || schedule.entered == rows) {
                    break;
                }
            }
            drop(job_tx);
            outcome
        });
        result?;
        if stopped() {
            return Err(Error::Cancelled);
        }
        Ok(tally.total)
    }

    /// Hands the run's initial points to `sink` (where there are any); returns how many.
    fn emit_initial(&self, sink: &mut dyn FnMut(&[[f64; N]]) -> Result<()>) -> Result<usize> {
        if !self.initial().is_empty() {
            sink(self.initial())?;
        }
        Ok(self.initial().len())
    }
}

/// Hands the tiles finished in order over to `sink`. Returns whether any was handed over,
/// and the first error of `sink`.
fn hand_over<const N: usize>(
    schedule: &mut Schedule<N>,
    sink: &mut dyn FnMut(&[[f64; N]]) -> Result<()>,
) -> (bool, Result<()>) {
    let before = schedule.next.0;
    let handed = schedule.hand_over(&mut |done| {
        let points = &done.points[done.given..];
        if points.is_empty() {
            Ok(())
        } else {
            sink(points)
        }
    });
    (schedule.next.0 > before, handed)
}

impl<const N: usize> Sampler<N> {
    /// What a tiled run holds at once: the rows in flight and the two around them, each tile
    /// small enough for u32 indices.
    pub(super) fn check_memory(&self, plan: &Plan<N>) -> Result<()> {
        let bounds = self.validate()?;
        let budget = self.unchecked_budget(&bounds);
        let tiles: f64 = plan.n.iter().map(|&n| n as f64).product();
        let per_row = budget.est / plan.n[N - 1] as f64;
        let held = per_row * (WINDOW_ROWS + 2) as f64 * budget.per_point;
        if held > budget.bytes as f64 {
            return Err(budget.over(held, "rows of tiles held while streaming"));
        }
        if budget.est / tiles > f64::from(u32::MAX / 4) {
            return Err(budget.over(held, "samples in one tile past u32 indices"));
        }
        Ok(())
    }

    /// A worker thread: runs the jobs it receives until the channel closes.
    fn tile_worker(
        &self,
        plan: &Plan<N>,
        given: &Given<N>,
        jobs: &std::sync::Mutex<std::sync::mpsc::Receiver<Job<N>>>,
        out: &std::sync::mpsc::Sender<Result<TileOut<N>>>,
        stopped: &dyn Fn() -> bool,
        cancel: Option<&AtomicBool>,
    ) {
        loop {
            let job = match jobs.lock() {
                Ok(rx) => rx.recv(),
                Err(_) => break,
            };
            let Ok(job) = job else { break };
            let done = if stopped() {
                Err(Error::Cancelled)
            } else {
                self.run_tile(plan, given, job, cancel)
            };
            if out.send(done).is_err() {
                break;
            }
        }
    }
}

/// The samples and candidates of the tiles finished so far.
#[derive(Default)]
struct Tally {
    total: usize,
    candidates: u64,
}

impl Tally {
    /// Counts a finished tile and hands it to the schedule; returns the jobs it releases.
    fn finish<const N: usize>(
        &mut self,
        schedule: &mut Schedule<N>,
        out: TileOut<N>,
    ) -> Vec<Job<N>> {
        self.total += out.done.points.len() - out.done.given;
        self.candidates += out.candidates;
        schedule.finish(out)
    }

    fn progress(&self) -> Progress {
        Progress {
            samples: self.total,
            active: 0,
            candidates: self.candidates,
        }
    }
}

impl<const N: usize> Sampler<N> {
    /// Runs one tile against the finished samples around it.
    pub(super) fn run_tile(
        &self,
        plan: &Plan<N>,
        given: &Given<N>,
        job: Job<N>,
        cancel: Option<&AtomicBool>,
    ) -> Result<TileOut<N>> {
        let c = &job.coords;
        let tile = plan.tile_box(c);
        let empty = TileOut {
            key: job.key,
            done: TileOutput::default(),
            candidates: 0,
        };
        if !may_meet(&self.shape, &tile) {
            return Ok(empty);
        }
        // Candidates may go into the tile and up to GROW_R radii into the neighbours that
        // come later, and samples up to ACTIVE_R radii into them grow on: the tile's front
        // passes its edge as one grid's would, with no wall to pack a layer of samples against,
        // and the later tile resumes growth from that front. Every sample placed is kept.
        // Distances are in the plan's radius: r, or a field's r_max (the bigger-disks rule never
        // reaches farther).
        let r = plan.radius;
        let region = Region::new(&tile, job.later_or_own.clone(), r);
        // The halo: every finished sample within r of a candidate, and the parents within 2r
        // of the tile that grow into it, plus a hair for rounding.
        // Per side: as far as candidates may go there, plus r; at least 2r for the parents.
        let reach = region.reach();
        let side = |ext: f64| (ext + r).max(2.0 * r) * (1.0 + 1.0 / 512.0);
        let lo: [f64; N] = core::array::from_fn(|i| tile.min[i] - side(reach[i][0]));
        let hi: [f64; N] = core::array::from_fn(|i| tile.max[i] + side(reach[i][1]));
        let grid = Aabb { min: lo, max: hi };
        // Samples are stored in the domain's coordinates; on a periodic axis the image within
        // the grid is taken (the grid is narrower than the period, so there is at most one).
        let extent = plan.bounds.extent();
        let mut halo = Vec::new();
        for done in &job.before {
            'point: for (p, &front) in done.points.iter().zip(&done.front) {
                let mut q = *p;
                for i in 0..N {
                    if !(q[i] >= lo[i] && q[i] < hi[i]) && plan.periodic[i] {
                        let up = q[i] + extent[i];
                        let down = q[i] - extent[i];
                        q[i] = if up >= lo[i] && up < hi[i] { up } else { down };
                    }
                    if !(q[i] >= lo[i] && q[i] < hi[i]) {
                        continue 'point;
                    }
                }
                halo.push((q, front));
            }
        }
        given.later_around(plan, c, &job.later_or_own, &grid, &mut halo);
        let own = given.in_tile(c);
        let index = (0..N)
            .rev()
            .fold(0u64, |t, i| t * plan.n[i] as u64 + c[i] as u64);
        let seed = tile_seed(self.seed, index);
        let (mut points, front, candidates) = if let Some(spec) = &self.field {
            let start = super::radius_field::TileStart {
                plan,
                region,
                grid,
                halo,
                seed,
            };
            self.run_field_tile(spec, start, cancel)?
        } else {
            let Some(mut run) = Samples::start_tile(self, region, &grid, &halo, own, seed) else {
                return Ok(empty);
            };
            drive(&mut run, None, cancel)?;
            let (candidates, front) = (run.candidates(), run.front());
            (run.into_points(), front, candidates)
        };
        // Back into the domain's coordinates across a periodic seam.
        for p in &mut points {
            plan.wrap(p);
        }
        Ok(TileOut {
            key: job.key,
            done: TileOutput {
                points,
                front,
                given: own.len(),
            },
            candidates,
        })
    }
}
