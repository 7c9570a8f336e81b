//! [`Algorithm::Phases`](super::Algorithm::Phases) behind the [`Sampler`]: which options it
//! takes, the memory its grid needs, and its run ([`crate::phases`]).

use super::Sampler;
use crate::phases::{DEFAULT_PASSES, PhasePlan};
use poisson_geom::domain::Shape;
use poisson_geom::error::{Error, Result};

/// The plan of a phases run, after the checks of what it cannot take.
///
/// # Errors
/// [`Error::Parameter`] naming `algorithm` for a shape other than a box;
/// [`Error::Unsupported`] for a radius field, a count, a
/// progressive order, per-axis radii or initial points; [`Error::OverBudget`] for a grid
/// past the memory budget; and [`PhasePlan::new`]'s.
pub(super) fn plan<const N: usize>(s: &Sampler<N>) -> Result<PhasePlan> {
    let unsupported = |what| Err(Error::Unsupported { what });
    let Shape::Box(b) = &s.shape else {
        return Err(Error::parameter_error(
            "algorithm",
            format!(
                "phases samples boxes (periodic axes too), got a {}",
                s.shape.name()
            ),
        ));
    };
    if s.field.is_some() {
        return unsupported("the phases algorithm with a radius field");
    }
    if super::counted::has_terms(s) {
        return unsupported(
            "the phases algorithm with a count, a progressive order or per-axis radii",
        );
    }
    if s.initial.is_some() {
        return unsupported("the phases algorithm with initial points");
    }
    let plan = PhasePlan::new(b.min, b.max, s.radius, s.periodic, s.seed, DEFAULT_PASSES)?;
    // The grid's words and the samples' coordinates (at most one a cell).
    let needed = plan.cell_count() as u128 * (4 * N as u128 + 8 * N as u128);
    if needed > u128::from(s.budget) {
        return Err(Error::OverBudget {
            radius: s.radius,
            needed_bytes: needed,
            budget_bytes: s.budget,
            what: "the phases grid and its samples",
        });
    }
    Ok(plan)
}

/// The samples of a planned phases run on the sampler's threads.
pub(super) fn generate<const N: usize>(s: &Sampler<N>, plan: &PhasePlan) -> Vec<[f64; N]> {
    plan.points(&plan.run(s.threads))
}
