//! The kind of run a sampler makes, decided once ([`plan`]) and matched by every entry point:
//! `generate`, `stream`, `tile_counts`, the lazy run (`iter`) and `run_kind`.

use super::radius_field::FieldSpec;
use super::{Algorithm, Sampler, tiling};
use crate::phases::PhasePlan;
use poisson_geom::domain::Aabb;
use poisson_geom::error::Result;

/// The kind of run a [`Sampler`] makes ([`Sampler::run_kind`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RunKind {
    /// A count, a progressive order or per-axis radii: whole runs, wrapped; the result
    /// reports the spacing achieved ([`Sampler::generate_counted`]).
    Counted,
    /// A large count alone ([`STREAM_COUNT_FROM`](crate::limits::STREAM_COUNT_FROM) samples up, no
    /// other wrapping): the radius searched on tiled runs that only count, then a tiled run
    /// streamed, each tile trimming its share of the surplus (`counted/streamed.rs`).
    CountStream,
    /// A radius field ([`Sampler::with_radius_field`]) on one grid of levels, on one thread:
    /// a small domain, or initial points.
    Field,
    /// A radius field in tiles measured in its `r_max`, each its own small level grids, on
    /// every thread, streamed as they finish.
    FieldTiled,
    /// Tiles, each its own small grid, on every thread, streamed as they finish.
    Tiled,
    /// One grid over the whole domain: a small domain, a short periodic axis, or initial
    /// points.
    OneGrid,
    /// [`Algorithm::Phases`]: its own lattice and grid, every colour of cells on every
    /// thread (or on a GPU, with the same output).
    Phases,
}

/// A run's plan: its kind, with what the kind needs.
pub(super) enum RunPlan<'a, const N: usize> {
    /// See [`RunKind::Counted`].
    Counted,
    /// See [`RunKind::CountStream`]: the count.
    CountStream(usize),
    /// See [`RunKind::Field`].
    Field(&'a FieldSpec<N>),
    /// See [`RunKind::FieldTiled`]: the field and the tiling.
    FieldTiled(&'a FieldSpec<N>, tiling::Plan<N>),
    /// See [`RunKind::Tiled`]: the domain's bounds and the tiling.
    Tiled(Aabb<N>, tiling::Plan<N>),
    /// See [`RunKind::OneGrid`].
    OneGrid,
    /// See [`RunKind::Phases`]: the lattice and grid (boxed: the plan holds both lattices).
    Phases(Box<PhasePlan>),
}

impl<const N: usize> RunPlan<'_, N> {
    /// The plan's kind.
    pub(super) fn kind(&self) -> RunKind {
        match self {
            Self::Counted => RunKind::Counted,
            Self::CountStream(_) => RunKind::CountStream,
            Self::Field(_) => RunKind::Field,
            Self::FieldTiled(..) => RunKind::FieldTiled,
            Self::Tiled(..) => RunKind::Tiled,
            Self::OneGrid => RunKind::OneGrid,
            Self::Phases(_) => RunKind::Phases,
        }
    }
}

impl<const N: usize> Sampler<N> {
    /// The one place the kind of a run is decided. The phases algorithm has its own plan; a count, a progressive order or per-axis
    /// radii wrap whole runs (of any other kind) and come first, a large count alone streamed;
    /// then a field, tiled by its expected work unless the domain is small or has initial points; initial points
    /// with maximal mode or a periodic axis need one grid; anything else is tiled where the
    /// domain holds enough tiles (initial points too: each tile holds those in its reach).
    ///
    /// # Errors
    /// The parameter checks of a plain run ([`checks::validate`]); the other kinds check their
    /// own when they start.
    pub(super) fn run_plan(&self) -> Result<RunPlan<'_, N>> {
        if self.algorithm == Algorithm::Phases {
            return self.plan_phases().map(|p| RunPlan::Phases(Box::new(p)));
        }
        if self.has_terms() {
            return Ok(match self.count {
                Some(n) if self.count_streams() => RunPlan::CountStream(n),
                _ => RunPlan::Counted,
            });
        }
        if let Some(spec) = &self.field {
            // Tiled at r_max where the domain holds enough tiles; a field whose parameters are
            // bad runs as one grid, which reports them.
            let tiled = self
                .initial
                .is_none()
                .then(|| self.field_tiling(spec))
                .flatten();
            return Ok(match tiled {
                Some(p) => RunPlan::FieldTiled(spec, p),
                None => RunPlan::Field(spec),
            });
        }
        if self.initial.is_some()
            && (self.algorithm == Algorithm::Maximal || self.periodic.contains(&true))
        {
            return Ok(RunPlan::OneGrid);
        }
        let bounds = self.validate()?;
        Ok(match tiling::Plan::new(self, &bounds, self.radius) {
            Some(p) => RunPlan::Tiled(bounds, p),
            None => RunPlan::OneGrid,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::RunKind;
    use crate::sampler::{Algorithm, Sampler};
    use poisson_geom::domain::Aabb;
    use poisson_geom::field::{LinearGradient, RadiusMap};

    /// Every entry point sees the one plan: a tiled kind exactly when `tile_counts` has tiles,
    /// and the lazy run refused for the kinds it cannot follow.
    #[test]
    fn every_entry_point_matches_the_one_plan() {
        let big = Sampler::<2>::new(0.002).with_seed(1);
        let small = Sampler::<2>::new(0.1).with_seed(1);
        let gradient = LinearGradient::along(0, &Aabb::UNIT, RadiusMap::new(0.02, 0.05)).unwrap();
        let fine = LinearGradient::along(0, &Aabb::UNIT, RadiusMap::new(0.002, 0.005)).unwrap();
        let cases = [
            (big.clone(), RunKind::Tiled),
            (small.clone(), RunKind::OneGrid),
            (big.clone().with_initial(vec![[0.5, 0.5]]), RunKind::Tiled),
            (
                big.clone()
                    .with_initial(vec![[0.5, 0.5]])
                    .with_algorithm(Algorithm::Maximal),
                RunKind::OneGrid,
            ),
            (
                big.clone()
                    .with_initial(vec![[0.5, 0.5]])
                    .with_periodic_axes([true, false]),
                RunKind::OneGrid,
            ),
            (big.clone().with_count(100), RunKind::Counted),
            (
                big.clone().with_algorithm(Algorithm::Phases),
                RunKind::Phases,
            ),
            (small.clone().with_count(3_000_000), RunKind::CountStream),
            (
                small.clone().with_count(3_000_000).with_progressive(true),
                RunKind::Counted,
            ),
            (small.clone().with_progressive(true), RunKind::Counted),
            (small.clone().with_axis_radii([0.1, 0.2]), RunKind::Counted),
            (
                small.clone().with_radius_field(gradient, 0.02, 0.05),
                RunKind::Field,
            ),
            (
                big.clone().with_radius_field(fine, 0.002, 0.005),
                RunKind::FieldTiled,
            ),
            (
                big.clone()
                    .with_radius_field(fine, 0.002, 0.005)
                    .with_initial(vec![[0.5, 0.5]]),
                RunKind::Field,
            ),
        ];
        for (s, kind) in cases {
            assert_eq!(s.run_kind().unwrap(), kind, "{s:?}");
            let tiled = matches!(kind, RunKind::Tiled | RunKind::FieldTiled);
            assert_eq!(s.tile_counts().is_some(), tiled, "{s:?}");
            let lazy = s.iter();
            match kind {
                RunKind::Counted | RunKind::CountStream | RunKind::Field | RunKind::FieldTiled => {
                    assert!(lazy.is_err(), "{s:?}");
                }
                RunKind::Tiled | RunKind::OneGrid => assert!(lazy.is_ok(), "{s:?}"),
                RunKind::Phases => assert!(lazy.is_err(), "{s:?}"),
            }
        }
        // A plain run's parameters are checked once, by the plan.
        assert!(Sampler::<2>::new(-1.0).run_kind().is_err());
        assert!(Sampler::<2>::new(-1.0).tile_counts().is_none());
    }
}
