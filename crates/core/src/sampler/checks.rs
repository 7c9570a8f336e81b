//! The checks before a run: every parameter, the domain's scale, the initial points, and the
//! memory budget the expected sample count needs.

use super::{Algorithm, MAXIMAL_MAX_DIM, SCALE_MAX, Sampler, check_radius};
use poisson_geom::cells::ulp;
use poisson_geom::domain::{Aabb, Shape, unit_ball_volume};
use poisson_geom::error::{Error, Result};

/// What a run may hold: the expected number of samples and the memory budget.
pub(super) struct Budget {
    /// Expected samples at the densest known packing (an upper estimate), plus the sentinel.
    pub(super) est: f64,
    /// Bytes per sample: its coordinates, the active list and a grid link.
    pub(super) per_point: f64,
    /// The budget in bytes.
    pub(super) bytes: u64,
    radius: f64,
}

impl Budget {
    /// The error for a run that needs `needed` bytes for `what`.
    pub(super) fn over(&self, needed: f64, what: &'static str) -> Error {
        Error::OverBudget {
            radius: self.radius,
            needed_bytes: if needed.is_finite() {
                needed.ceil() as u128
            } else {
                u128::MAX
            },
            budget_bytes: self.bytes,
            what,
        }
    }
}

impl<const N: usize> Sampler<N> {
    /// Checks every parameter and returns the domain's bounding box.
    pub(super) fn validate(&self) -> Result<Aabb<N>> {
        check_radius(self.radius)?;
        if self.k == 0 {
            return Err(Error::InvalidK(0));
        }
        if self.tile_samples == 0 {
            return Err(Error::parameter_error(
                "tile_size",
                "must be at least 1 sample per tile, got 0",
            ));
        }
        if self.algorithm == Algorithm::Maximal && N > MAXIMAL_MAX_DIM {
            return Err(Error::AlgorithmDimension {
                algorithm: self.algorithm.name(),
                got: N,
                max: MAXIMAL_MAX_DIM,
            });
        }
        self.check_domain(self.radius)
    }

    /// Checks that every initial point is finite and inside the domain.
    pub(super) fn check_initial(&self) -> Result<()> {
        for (i, p) in self.initial().iter().enumerate() {
            if !p.iter().all(|x| x.is_finite()) || !self.shape.contains(p) {
                return Err(Error::parameter_error(
                    "initial",
                    format!(
                        "point {} at {p:?} lies outside the domain (initial points must be inside it)",
                        i + 1
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Checks the shape, its periodic axes and its scale against the smallest radius `r` a run
    /// uses; returns the bounds.
    pub(super) fn check_domain(&self, r: f64) -> Result<Aabb<N>> {
        match &self.shape {
            Shape::Box(b) => b.validate()?,
            Shape::Ball(b) => b.validate()?,
            Shape::Custom(d) => d.bounds().validate()?,
        }
        if self.periodic.iter().any(|&p| p) && !matches!(self.shape, Shape::Box(_)) {
            return Err(Error::PeriodicNeedsBox {
                shape: self.shape.name(),
            });
        }
        let bounds = self.shape.bounds();
        bounds.validate()?;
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
        Ok(bounds)
    }

    /// The expected sample count, checked against what u32 indices hold.
    pub(super) fn budget(&self, bounds: &Aabb<N>) -> Result<Budget> {
        let budget = self.unchecked_budget(bounds);
        if budget.est > f64::from(u32::MAX - 2) {
            return Err(budget.over(
                budget.est * budget.per_point,
                "more samples than u32 indices hold",
            ));
        }
        Ok(budget)
    }

    /// The expected sample count (an upper estimate) and the budget, unchecked: a tiled run
    /// checks what it holds at once instead.
    pub(super) fn unchecked_budget(&self, bounds: &Aabb<N>) -> Budget {
        let r = self.radius;
        // Expected samples at the densest known packing: an upper estimate for the budget.
        // The domain's volume in units of r^N, computed axis by axis so that it neither
        // underflows nor overflows at extreme scales (a volume of 1e-476 rounds to 0 and would
        // wave any run past the budget).
        let extent = bounds.extent();
        // An axis thinner than r still holds one layer of samples: it counts as 1, not less.
        let box_cells: f64 = (0..N).map(|i| (extent[i] / r).max(1.0)).product();
        let volume_r = match &self.shape {
            Shape::Box(_) => box_cells,
            Shape::Ball(b) => unit_ball_volume(N) * libm::pow(b.radius / r, N as f64),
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
        let density = super::tiling::samples_per_r_volume(N);
        Budget {
            est: (volume_r * density).max(1.0) + 1.0,
            per_point: (8 * N + 12) as f64,
            bytes: self.budget,
            radius: r,
        }
    }
}
