//! The box a relaxation runs in: bounds per axis, each axis periodic (a torus) or walled.

use poisson_geom::error::{Error, Result};

/// The most axes a relaxation takes (as the core's runs).
pub const MAX_DIM: usize = 12;

/// Bounds `(lo, hi)` per axis and which axes wrap.
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    lo: Vec<f64>,
    hi: Vec<f64>,
    periodic: Vec<bool>,
}

impl Bounds {
    /// The box of `bounds` with `periodic` axes (one flag per axis).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`bounds`, `periodic`) for an empty or inverted axis, a
    /// non-finite bound, or flags that are not one per axis.
    pub fn new(bounds: &[(f64, f64)], periodic: &[bool]) -> Result<Self> {
        if bounds.is_empty() {
            return Err(Error::parameter_error("bounds", "need at least one axis"));
        }
        if periodic.len() != bounds.len() {
            return Err(Error::parameter_error(
                "periodic",
                format!(
                    "needs one flag per axis: {} for {} axes",
                    periodic.len(),
                    bounds.len()
                ),
            ));
        }
        for (k, &(lo, hi)) in bounds.iter().enumerate() {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(Error::parameter_error(
                    "bounds",
                    format!("axis {k} must be finite with min < max, got {lo}:{hi}"),
                ));
            }
        }
        Ok(Self {
            lo: bounds.iter().map(|b| b.0).collect(),
            hi: bounds.iter().map(|b| b.1).collect(),
            periodic: periodic.to_vec(),
        })
    }

    /// The unit box `[0, 1)^dim`, every axis periodic or none (a `dim` of 0 gives no axis:
    /// [`Bounds::new`] and [`relax`](crate::relax) refuse it).
    #[must_use]
    pub fn unit(dim: usize, periodic: bool) -> Self {
        Self {
            lo: vec![0.0; dim],
            hi: vec![1.0; dim],
            periodic: vec![periodic; dim],
        }
    }

    /// The number of axes.
    #[must_use]
    pub fn dim(&self) -> usize {
        self.lo.len()
    }

    /// The lower bound of axis `k`.
    #[must_use]
    pub fn lo(&self, k: usize) -> f64 {
        self.lo[k]
    }

    /// The upper bound of axis `k`.
    #[must_use]
    pub fn hi(&self, k: usize) -> f64 {
        self.hi[k]
    }

    /// The width of axis `k`.
    #[must_use]
    pub fn extent(&self, k: usize) -> f64 {
        self.hi[k] - self.lo[k]
    }

    /// Whether axis `k` wraps.
    #[must_use]
    pub fn periodic(&self, k: usize) -> bool {
        self.periodic[k]
    }

    /// The volume.
    #[must_use]
    pub fn volume(&self) -> f64 {
        (0..self.dim()).map(|k| self.extent(k)).product()
    }

    /// `x - y` on axis `k`: the nearest image on a periodic axis.
    #[inline]
    pub(crate) fn delta(&self, k: usize, x: f64, y: f64) -> f64 {
        let d = x - y;
        if self.periodic[k] {
            // Both inside the axis, so |d| < extent: one wrap at most.
            let e = self.extent(k);
            if d > 0.5 * e {
                d - e
            } else if d < -0.5 * e {
                d + e
            } else {
                d
            }
        } else {
            d
        }
    }

    /// `x` brought into axis `k`: wrapped on a periodic axis, held inside the walls otherwise
    /// (the half-open `[lo, hi)` either way).
    #[inline]
    pub(crate) fn inside(&self, k: usize, x: f64) -> f64 {
        let (lo, hi) = (self.lo[k], self.hi[k]);
        let y = if self.periodic[k] {
            lo + (x - lo).rem_euclid(hi - lo)
        } else {
            x.max(lo)
        };
        if y >= hi { hi.next_down() } else { y }
    }

    /// Whether `p` lies inside or on the bounds (every coordinate finite and in `[lo, hi]`:
    /// a set written in a closed box is taken, its points on an upper bound moved to the
    /// last lattice unit, or wrapped to the lower one on a periodic axis).
    pub(crate) fn contains(&self, p: &[f64]) -> bool {
        p.iter()
            .enumerate()
            .all(|(k, &x)| x.is_finite() && x >= self.lo[k] && x <= self.hi[k])
    }
}
