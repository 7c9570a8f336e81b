//! [`Algorithm::Phases`](super::Algorithm::Phases) behind the [`Sampler`]: which options it
//! takes, the memory its grid needs, and its run ([`crate::phases`]).

use super::Sampler;
use crate::phases::{DEFAULT_PASSES, PhasePlan};
use poisson_geom::domain::Shape;
use poisson_geom::error::{Error, Result};

impl<const N: usize> Sampler<N> {
    /// The plan of a phases run, after the checks of what it cannot take.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `algorithm` for a shape other than a box;
    /// [`Error::Unsupported`] for a radius field, a count, a
    /// progressive order, per-axis radii or initial points; [`Error::OverBudget`] for a grid
    /// past the memory budget; and [`PhasePlan::new`]'s.
    pub(super) fn plan_phases(&self) -> Result<PhasePlan> {
        let unsupported = |what| Err(Error::Unsupported { what });
        let Shape::Box(b) = &self.shape else {
            return Err(Error::parameter_error(
                "algorithm",
                format!(
                    "phases samples boxes (periodic axes too), got a {}",
                    self.shape.name()
                ),
            ));
        };
        if self.field.is_some() {
            return unsupported("the phases algorithm with a radius field");
        }
        if self.has_terms() {
            return unsupported(
                "the phases algorithm with a count, a progressive order or per-axis radii",
            );
        }
        if self.initial.is_some() {
            return unsupported("the phases algorithm with initial points");
        }
        let plan = PhasePlan::new(
            b.min,
            b.max,
            self.radius,
            self.periodic,
            self.seed,
            DEFAULT_PASSES,
        )?;
        // The grid's words and the samples' coordinates (at most one a cell).
        let needed = plan.cell_count() as u128 * (4 * N as u128 + 8 * N as u128);
        if needed > u128::from(self.budget) {
            return Err(Error::OverBudget {
                radius: self.radius,
                needed_bytes: needed,
                budget_bytes: self.budget,
                what: "the phases grid and its samples",
            });
        }
        Ok(plan)
    }

    /// The samples of a planned phases run on the sampler's threads.
    pub(super) fn generate_phases(&self, plan: &PhasePlan) -> Vec<[f64; N]> {
        plan.points(&plan.run(self.threads))
    }
}
