//! Variable-radius sampling ([`Sampler::with_radius_field`]): Bridson, the surface variant and
//! dart throwing under the "bigger disks" rule, over the level grids of `levels.rs`.
//!
//! Bridson's growth is the uniform one with the parent's own radius: a random active sample
//! `p` proposes k candidates uniform in the shell `[r(p), 2 r(p))`, and the first one that
//! conflicts with no sample (`|p - q| < max(r(p), r(q))`) is taken. A candidate's radius is
//! read from the field where it lands. When growth runs dry, darts restart it until
//! [`RESEED_FAILS`] in a row fail, so islands of a mask are reached.
//!
//! A large domain is tiled as a uniform run is (`tiled.rs`), with distances measured in the
//! field's `r_max`: no two samples conflict farther apart than the larger radius, and a
//! candidate lands within `2 r(p) <= 2 r_max` of its parent, so a tile's halo and the reach
//! of its candidates into its later neighbours are those of a uniform run at `r_max`. Each
//! tile has its own level grids, draws from its own generator, and reads each halo sample's
//! radius from the field again, so the set depends on the seed alone, never on the threads.
//! A small domain, or one with initial points, is one grid on one thread.

use super::drive::{self, Grow, drive, step};
use super::levels::{self, Levels, Near};
use super::shell::{ShellBuffer, direction};
use super::tiling::WORK_BINS;
use super::{Algorithm, Progress, SURFACE_EPS, Sampler};
use poisson_geom::domain::Aabb;
use poisson_geom::error::{Error, Result};
use poisson_geom::field::{RadiusField, check_radii};
use poisson_geom::rng::Rng;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use tile::TileArea;
pub(super) use tile::TileStart;

mod tile;

/// Growth that runs dry restarts from darts until this many in a row fail.
const RESEED_FAILS: usize = 32;
/// Field probes for the expected sample count.
const PROBES: usize = 4096;
/// A parent's neighbourhood is gathered once for its k candidates; those of radius up to
/// `GATHER_RHO` times its radius are tested against that short list (larger ones, where the
/// field rises fast, walk the levels themselves). The result is the same either way: both
/// tests are exact.
const GATHER_RHO: f64 = 1.25;

/// A radius field with the range it promises.
#[derive(Clone)]
pub(crate) struct FieldSpec<const N: usize> {
    pub(crate) field: Arc<dyn RadiusField<N>>,
    pub(crate) r_min: f64,
    pub(crate) r_max: f64,
}

impl<const N: usize> core::fmt::Debug for FieldSpec<N> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("FieldSpec")
            .field("r_min", &self.r_min)
            .field("r_max", &self.r_max)
            .finish_non_exhaustive()
    }
}

impl<const N: usize> FieldSpec<N> {
    /// The field's radius at `p`, checked against its range.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`radius_field`) naming the point and the value.
    #[inline]
    pub(crate) fn at(&self, p: &[f64; N]) -> Result<f64> {
        let r = self.field.radius(p);
        if r >= self.r_min && r <= self.r_max {
            return Ok(r);
        }
        Err(Error::parameter_error(
            "radius_field",
            format!(
                "must give a finite radius between r_min = {} and r_max = {}, got {r} at {}",
                self.r_min,
                self.r_max,
                fmt_point(p)
            ),
        ))
    }
}

fn fmt_point(p: &[f64]) -> String {
    let parts: Vec<String> = p.iter().map(|x| format!("{x}")).collect();
    format!("({})", parts.join(", "))
}

impl<const N: usize> Sampler<N> {
    /// Checks a field run's parameters; returns the domain's bounds.
    pub(super) fn validate_field(&self, spec: &FieldSpec<N>) -> Result<Aabb<N>> {
        check_radii(spec.r_min, spec.r_max)?;
        if self.k == 0 {
            return Err(Error::InvalidK(0));
        }
        if self.algorithm == Algorithm::Maximal {
            return Err(Error::Unsupported {
                what: "maximal mode with a radius field",
            });
        }
        self.check_domain(spec.r_min)
    }

    /// The expected number of samples: the domain's volume times the mean of `r^-N` over
    /// probes of the field, at the densest known packing (an upper estimate, as for a uniform
    /// run). Probes where the field is out of range fail the run as a candidate there would.
    fn expected_field_samples(&self, spec: &FieldSpec<N>, bounds: &Aabb<N>) -> Result<f64> {
        Ok(self.probe_field(spec, bounds)?.0)
    }

    /// [`Sampler::expected_field_samples`], and per axis the probes' share of that work in
    /// each of [`WORK_BINS`] equal slices of the bounds (where the tiles' edges go).
    fn probe_field(
        &self,
        spec: &FieldSpec<N>,
        bounds: &Aabb<N>,
    ) -> Result<(f64, [[f64; WORK_BINS]; N])> {
        let mut rng = Rng::new(self.seed ^ 0x6a09_e667_f3bc_c908);
        let extent = bounds.extent();
        let (mut inside, mut sum) = (0usize, 0.0f64);
        let mut work = [[0.0f64; WORK_BINS]; N];
        for _ in 0..PROBES {
            let u: [f64; N] = core::array::from_fn(|_| rng.next_f64());
            let p: [f64; N] = core::array::from_fn(|i| bounds.min[i] + extent[i] * u[i]);
            if !self.shape.contains(&p) {
                continue;
            }
            inside += 1;
            let r = spec.at(&p)?;
            // The volume in units of r^N, axis by axis (no overflow at extreme scales).
            let w = (0..N).map(|i| (extent[i] / r).max(1.0)).product::<f64>();
            sum += w;
            for (bins, &x) in work.iter_mut().zip(&u) {
                bins[((x * WORK_BINS as f64) as usize).min(WORK_BINS - 1)] += w;
            }
        }
        let mean = sum / PROBES as f64;
        let density = super::tiling::samples_per_r_volume(N);
        Ok((if inside == 0 { 1.0 } else { mean * density }, work))
    }

    /// The tiling of a field run: as many tiles as its expected samples fill at the run's
    /// tile size, cut where each holds about the same share of the work, never narrower than
    /// a tiling at `r_max` allows; `None` for a run of about one tile or bad parameters.
    pub(super) fn field_tiling(&self, spec: &FieldSpec<N>) -> Option<super::tiling::Plan<N>> {
        let bounds = self.validate_field(spec).ok()?;
        let (est, work) = self.probe_field(spec, &bounds).ok()?;
        super::tiling::Plan::by_work(self, &bounds, spec.r_max, est, &work)
    }

    /// Runs a field sampler to completion.
    pub(super) fn generate_field(
        &self,
        spec: &FieldSpec<N>,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<Vec<[f64; N]>> {
        let bounds = self.validate_field(spec)?;
        let budget = self.budget as f64;
        let est = self.expected_field_samples(spec, &bounds)?;
        // Dense cells while they take at most a quarter of the budget; hashed beyond.
        let cells = levels::cell_count(&bounds, self.periodic, spec.r_min, spec.r_max);
        let dense_cells = budget * 0.25 / 8.0;
        let lv = Levels::new(&bounds, self.periodic, spec.r_min, spec.r_max, dense_cells);
        let per_sample = lv.bytes_per_sample();
        let grid_bytes = 8.0 * cells.min(dense_cells);
        let needed = grid_bytes + est * per_sample;
        if needed > budget || est > f64::from(u32::MAX - 2) {
            return Err(self.field_over(
                spec,
                needed,
                "level grids and the samples the field asks for",
            ));
        }
        let max_samples =
            ((budget - grid_bytes) / (per_sample + 16.0)).min(f64::from(u32::MAX - 2));
        let mut run = Run {
            s: self,
            spec,
            bounds,
            lv,
            shell: ShellBuffer::new(1.0, Rng::new(Rng::new(self.seed).next_u64())),
            rng: Rng::new(self.seed),
            active: Vec::new(),
            candidates: 0,
            near: Near::default(),
            gather: !self.periodic.iter().any(|&p| p),
            max_samples,
            per_sample,
            grid_bytes,
            tile: None,
        };
        self.check_initial()?;
        if self.initial().is_empty() {
            let first = run.first_point()?;
            let r = spec.at(&first)?;
            run.insert(first, r);
        }
        for p in self.initial() {
            let r = spec.at(p)?;
            run.insert(*p, r);
        }
        drive(&mut run, Some(progress), cancel)?;
        Ok(run.lv.into_points())
    }
}

/// The state of one field run.
struct Run<'a, const N: usize> {
    s: &'a Sampler<N>,
    spec: &'a FieldSpec<N>,
    bounds: Aabb<N>,
    lv: Levels<N>,
    /// Offsets in the unit shell `[1, 2)` (up to 4D), scaled by each parent's radius.
    shell: ShellBuffer<N>,
    rng: Rng,
    active: Vec<u32>,
    candidates: u64,
    /// The current parent's gathered neighbourhood.
    near: Near<N>,
    /// Whether parents' neighbourhoods are gathered (not on periodic axes).
    gather: bool,
    /// The most samples the budget holds, the bytes each takes and the level grids' bytes.
    max_samples: f64,
    per_sample: f64,
    grid_bytes: f64,
    /// In a tile of a tiled run, where candidates may go; `None` in a one-grid run.
    tile: Option<TileArea<'a, N>>,
}

impl<const N: usize> Sampler<N> {
    /// The error of a field run over its budget: named after r_min, the radius that sets the
    /// size of a field run.
    fn field_over(&self, spec: &FieldSpec<N>, needed: f64, what: &str) -> Error {
        Error::parameter_error(
            "r_min",
            format!(
                "{:e} is too small for this domain and field: the run needs about {:.3e} bytes \
             ({what}), over the memory budget of {} bytes",
                spec.r_min, needed, self.budget
            ),
        )
    }
}

/// The field run under the one growth driver: growth that runs dry restarts from darts
/// until [`RESEED_FAILS`] in a row fail; every sample placed is checked against the budget.
impl<const N: usize> Grow for Run<'_, N> {
    type Error = Error;

    fn algorithm(&self) -> Algorithm {
        self.s.algorithm
    }

    fn k(&self) -> usize {
        self.s.k
    }

    fn parent_turn(&mut self) -> Result<Option<usize>> {
        self.grow()
    }

    fn throw_darts(&mut self, limit: usize) -> Result<Option<usize>> {
        Ok(self.darts(limit)?.then_some(self.lv.count()))
    }

    fn reseed_fails(&self) -> usize {
        RESEED_FAILS
    }

    fn fill_gap(&mut self) -> Result<Option<usize>> {
        // Maximal mode is refused with a field (`validate`).
        Ok(None)
    }

    fn progress(&self) -> Progress {
        Run::progress(self)
    }

    fn advance(&mut self) -> Result<bool> {
        let placed = step(self)?.is_some();
        if placed && self.lv.count() as f64 > self.max_samples {
            return Err(self.s.field_over(
                self.spec,
                self.lv.count() as f64 * (self.per_sample + 16.0) + self.grid_bytes,
                "the samples the field asks for",
            ));
        }
        Ok(placed)
    }
}

impl<const N: usize> Run<'_, N> {
    fn progress(&self) -> Progress {
        Progress {
            samples: self.lv.count() - self.tile.as_ref().map_or(0, |t| t.halo),
            active: self.active.len(),
            candidates: self.candidates,
        }
    }

    fn uniform_in_bounds(&mut self) -> [f64; N] {
        let (lo, hi) = (self.bounds.min, self.bounds.max);
        let rng = &mut self.rng;
        core::array::from_fn(|i| lo[i] + (hi[i] - lo[i]) * rng.next_f64())
    }

    fn first_point(&mut self) -> Result<[f64; N]> {
        let (lo, hi) = (self.bounds.min, self.bounds.max);
        let rng = &mut self.rng;
        let shape = &self.s.shape;
        drive::first_point(
            || core::array::from_fn(|i| lo[i] + (hi[i] - lo[i]) * rng.next_f64()),
            |p| shape.contains(p),
        )
    }

    fn insert(&mut self, p: [f64; N], r: f64) {
        let idx = self.lv.insert(p, r);
        if self.s.algorithm != Algorithm::Dart
            && self.tile.as_ref().is_none_or(|t| t.region.grows(&p))
        {
            self.active.push(idx as u32);
        }
    }

    /// `q` in the domain's coordinates: a tile's grid holds its halo across a periodic seam
    /// one period away, so the field and the domain are asked at the image in the bounds.
    #[inline]
    fn image(&self, q: &[f64; N]) -> [f64; N] {
        let mut p = *q;
        if let Some(t) = &self.tile {
            t.plan.wrap(&mut p);
        }
        p
    }

    /// Where a candidate at `q` (wrapped) lies in the domain and in the tile's region, its
    /// image in the domain ([`Run::image`], taken once for the domain and the field).
    #[inline]
    fn inside(&self, q: &[f64; N]) -> Option<[f64; N]> {
        if self.tile.as_ref().is_some_and(|t| !t.region.allows(q)) {
            return None;
        }
        let at = self.image(q);
        self.s.shape.contains(&at).then_some(at)
    }

    /// `q` wrapped onto the periodic axes (in a tile, whose grid is not periodic, as is).
    #[inline]
    fn wrap(&self, mut q: [f64; N]) -> [f64; N] {
        if self.tile.is_some() {
            return q;
        }
        for i in 0..N {
            if self.s.periodic[i] {
                let (lo, hi) = (self.bounds.min[i], self.bounds.max[i]);
                q[i] = crate::grid::wrap_coord(q[i], lo, hi, hi - lo);
            }
        }
        q
    }

    /// Tests `q` (wrapped onto periodic axes first); inserts it when it is inside and free.
    /// With `near`, candidates of radius up to `rho` are tested against it.
    #[inline]
    fn try_place(&mut self, q: [f64; N], near: Option<f64>) -> Result<Option<([f64; N], f64)>> {
        self.candidates += 1;
        let q = self.wrap(q);
        let Some(at) = self.inside(&q) else {
            return Ok(None);
        };
        // Inside a gathered sample's own disk is a conflict whatever the field says here:
        // most candidates end there, without asking the field.
        if near.is_some() && self.near.covered(&q) {
            return Ok(None);
        }
        let rq = self.spec.at(&at)?;
        let hit = match near {
            Some(rho) if rq <= rho => self.near.within(&q, rq),
            _ => self.lv.conflicts(&q, rq),
        };
        if hit {
            return Ok(None);
        }
        self.insert(q, rq);
        Ok(Some((q, rq)))
    }

    /// One parent's turn of Bridson's growth (or the surface variant's): a random active
    /// sample leaves the active list and proposes k candidates, and every one that fits is
    /// kept (as scipy's `PoissonDisk` does; the uniform run keeps the first and draws the
    /// parent again). Returns how many were kept, `None` once the active list is empty.
    fn grow(&mut self) -> Result<Option<usize>> {
        if self.active.is_empty() {
            return Ok(None);
        }
        let surface = self.s.algorithm == Algorithm::Surface;
        let step = core::f64::consts::TAU / self.s.k as f64;
        let slot = self.rng.below(self.active.len());
        let idx = self.active.swap_remove(slot) as usize;
        let (p, rp) = self.lv.entries[idx];
        let phase = if surface && N == 2 {
            core::f64::consts::TAU * self.rng.next_f64()
        } else {
            0.0
        };
        let near = self.gather.then(|| {
            let rho = GATHER_RHO * rp;
            self.lv.gather(&p, rp, rho, &mut self.near);
            rho
        });
        let mut kept = 0;
        for j in 0..self.s.k {
            let q = if surface {
                self.on_sphere(&p, rp, phase + step * j as f64)?
            } else {
                self.in_shell(&p, rp)
            };
            if let Some((q, rq)) = self.try_place(q, near)? {
                kept += 1;
                if near.is_some() {
                    // A child is within 2 r(p) of its parent: it joins the neighbourhood.
                    self.near.push(q, rq);
                }
            }
        }
        Ok(Some(kept))
    }

    /// A point uniform in the shell `[r, 2r)` around `p`: the unit shell's offsets drawn
    /// ahead (rejection from the cube, as the uniform run) up to 4D, a direction and the
    /// inverse CDF of the radius above.
    fn in_shell(&mut self, p: &[f64; N], r: f64) -> [f64; N] {
        if N <= super::shell::MAX_SHELL_DIM {
            let x = self.shell.next();
            return core::array::from_fn(|i| p[i] + r * x[i]);
        }
        let d = direction::<N>(&mut self.rng);
        let u = self.rng.next_f64();
        let n = N as f64;
        let t = libm::pow(1.0 + u * (libm::pow(2.0, n) - 1.0), 1.0 / n);
        core::array::from_fn(|i| p[i] + r * t * d[i])
    }

    /// The surface variant's candidate: at `r(p) (1 + eps)` from `p` (in 2D at angle
    /// `angle`), pushed out once to the field's radius where it lands when that is larger
    /// (never past `2 r(p)`), so growth climbs a rising field.
    fn on_sphere(&mut self, p: &[f64; N], rp: f64, angle: f64) -> Result<[f64; N]> {
        let d: [f64; N] = if N == 2 {
            let (s, c) = libm::sincos(angle);
            core::array::from_fn(|i| if i == 0 { c } else { s })
        } else {
            direction::<N>(&mut self.rng)
        };
        let at = |dist: f64| -> [f64; N] { core::array::from_fn(|i| p[i] + dist * d[i]) };
        let near = rp * (1.0 + SURFACE_EPS);
        let q = self.wrap(at(near));
        let Some(image) = self.inside(&q) else {
            return Ok(q);
        };
        let rq = self.spec.at(&image)?;
        Ok(if rq > near {
            at((rq * (1.0 + SURFACE_EPS)).min(2.0 * rp))
        } else {
            q
        })
    }

    /// Darts until one is accepted (true) or `limit` in a row fail (false).
    fn darts(&mut self, limit: usize) -> Result<bool> {
        let mut fails = 0;
        while fails < limit {
            let q = self.uniform_in_bounds();
            if self.try_place(q, None)?.is_some() {
                return Ok(true);
            }
            fails += 1;
        }
        Ok(false)
    }
}
