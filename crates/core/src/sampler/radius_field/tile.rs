//! One tile of a tiled field run (`RunKind::FieldTiled`, see the module above and
//! `tiled.rs`): its level grids over the tile and its halo, the region its candidates may
//! reach, and the checks of what a tiled field run holds at once.

use super::{FieldSpec, Run};
use crate::sampler::drive::drive;
use crate::sampler::levels::{Levels, Near};
use crate::sampler::run::TILE_FIRST_TRIES;
use crate::sampler::schedule::WINDOW_ROWS;
use crate::sampler::shell::ShellBuffer;
use crate::sampler::tiling::{Plan, Region};
use crate::sampler::{Algorithm, Sampler};
use poisson_geom::domain::Aabb;
use poisson_geom::error::Result;
use poisson_geom::rng::Rng;
use std::sync::atomic::AtomicBool;

/// A tile's part of a tiled field run: the tiling, the tile's region and the halo's size.
pub(super) struct TileArea<'a, const N: usize> {
    pub(super) plan: &'a Plan<N>,
    pub(super) region: Region<N>,
    /// Entries of the finished neighbours, ahead of the tile's own in the level grids.
    pub(super) halo: usize,
}

/// Level cells a tile keeps dense at most (hashed past them).
const TILE_DENSE_CELLS: f64 = (1u64 << 21) as f64;

/// Where one tile of a tiled field run starts (built by `tiled.rs`): the tiling, the tile's
/// region, the box of its level grids, the finished samples around it (in the grid's
/// coordinates, with whether each is a front sample) and its generator's seed.
pub(in crate::sampler) struct TileStart<'a, const N: usize> {
    pub(in crate::sampler) plan: &'a Plan<N>,
    pub(in crate::sampler) region: Region<N>,
    pub(in crate::sampler) grid: Aabb<N>,
    pub(in crate::sampler) halo: Vec<([f64; N], bool)>,
    pub(in crate::sampler) seed: u64,
}

impl<const N: usize> Sampler<N> {
    /// What a tiled field run holds at once: with `plan`, streamed, the rows in flight and the
    /// two around them; without, the whole set in memory ([`Sampler::generate`]).
    ///
    /// # Errors
    /// The field's parameter errors, and `r_min` named where that is over the budget.
    pub(in crate::sampler) fn check_field_tiled(
        &self,
        spec: &FieldSpec<N>,
        plan: Option<&Plan<N>>,
    ) -> Result<()> {
        let est = self.expected_field_samples(spec, &self.validate_field(spec)?)?;
        let (held, what) = match plan {
            Some(p) => (
                est / p.n[N - 1] as f64 * (WINDOW_ROWS + 2) as f64 * (16 * N + 64) as f64,
                "rows of tiles held while streaming",
            ),
            None => (
                est * (8 * N) as f64,
                "samples held in memory (stream them instead)",
            ),
        };
        if held > self.budget as f64 {
            return Err(self.field_over(spec, held, what));
        }
        Ok(())
    }

    /// Runs one tile of a tiled field run; returns its samples (the halo's left out), which of
    /// them are its front, and the candidates tested.
    ///
    /// # Errors
    /// The field's errors (a radius out of its range) and [`crate::Error::Cancelled`].
    pub(in crate::sampler) fn run_field_tile(
        &self,
        spec: &FieldSpec<N>,
        start: TileStart<'_, N>,
        cancel: Option<&AtomicBool>,
    ) -> Result<(Vec<[f64; N]>, Vec<bool>, u64)> {
        let TileStart {
            plan,
            region,
            grid,
            halo,
            seed,
        } = start;
        let tile = region.tile;
        let b = &plan.bounds;
        // First samples and darts go into the tile's part of the bounds.
        let draw = Aabb {
            min: core::array::from_fn(|i| tile.min[i].max(b.min[i])),
            max: core::array::from_fn(|i| tile.max[i].min(b.max[i])),
        };
        let lv = Levels::new(&grid, [false; N], spec.r_min, spec.r_max, TILE_DENSE_CELLS);
        let mut run = Run {
            s: self,
            spec,
            bounds: draw,
            per_sample: lv.bytes_per_sample(),
            lv,
            shell: ShellBuffer::new(1.0, Rng::new(Rng::new(seed).next_u64())),
            rng: Rng::new(seed),
            active: Vec::new(),
            candidates: 0,
            near: Near::default(),
            gather: true,
            max_samples: f64::INFINITY,
            grid_bytes: 0.0,
            tile: Some(TileArea {
                plan,
                region,
                halo: halo.len(),
            }),
        };
        // The earlier tiles' fronts in this tile grow on into it.
        for (p, front) in &halo {
            let r = spec.at(&run.image(p))?;
            let idx = run.lv.insert(*p, r);
            if *front && self.algorithm != Algorithm::Dart && tile.contains(p) {
                run.active.push(idx as u32);
            }
        }
        // A tile no front reaches starts from a dart, if one finds room.
        let mut started = !run.active.is_empty();
        let mut tries = 0;
        while !started && tries < TILE_FIRST_TRIES {
            let p = run.uniform_in_bounds();
            started = run.try_place(p, None)?.is_some();
            tries += 1;
        }
        if started {
            drive(&mut run, None, cancel)?;
        }
        let region = run.tile.as_ref().map(|t| &t.region);
        let (points, front) = run.lv.entries[halo.len()..]
            .iter()
            .map(|(p, _)| (*p, region.is_some_and(|r| !r.grows(p))))
            .unzip();
        Ok((points, front, run.candidates))
    }
}
