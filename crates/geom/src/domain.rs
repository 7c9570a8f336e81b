//! Sampling domains: boxes, balls and any shape a user plugs in through [`Domain`].

use crate::error::{Error, Result};
use std::sync::Arc;

/// An axis-aligned box `[min, max)` on every axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb<const N: usize> {
    /// Lower corner (inclusive).
    pub min: [f64; N],
    /// Upper corner (exclusive).
    pub max: [f64; N],
}

impl<const N: usize> Aabb<N> {
    /// The empty box: it contains no point.
    pub const EMPTY: Self = Self {
        min: [f64::INFINITY; N],
        max: [f64::NEG_INFINITY; N],
    };

    /// The unit box `[0, 1)^N`.
    pub const UNIT: Self = Self {
        min: [0.0; N],
        max: [1.0; N],
    };

    /// A box from its corners; checked by [`Aabb::validate`] when sampling starts.
    #[must_use]
    pub const fn new(min: [f64; N], max: [f64; N]) -> Self {
        Self { min, max }
    }

    /// Checks that every bound is finite and `min < max` on every axis.
    ///
    /// # Errors
    /// [`Error::InvalidBounds`] naming the first bad axis.
    pub fn validate(&self) -> Result<()> {
        for axis in 0..N {
            let (min, max) = (self.min[axis], self.max[axis]);
            if !(min.is_finite() && max.is_finite() && min < max) {
                return Err(Error::InvalidBounds { axis, min, max });
            }
        }
        Ok(())
    }

    /// Extent `max - min` on each axis.
    #[must_use]
    pub fn extent(&self) -> [f64; N] {
        core::array::from_fn(|i| self.max[i] - self.min[i])
    }

    /// The box's volume.
    #[must_use]
    pub fn volume(&self) -> f64 {
        self.extent().iter().product()
    }

    /// Whether `p` lies in `[min, max)` on every axis.
    #[inline]
    #[must_use]
    pub fn contains(&self, p: &[f64; N]) -> bool {
        (0..N).all(|i| p[i] >= self.min[i] && p[i] < self.max[i])
    }

    /// The largest coordinate magnitude in the box.
    #[must_use]
    pub fn magnitude(&self) -> f64 {
        (0..N).fold(0.0f64, |m, i| {
            m.max(self.min[i].abs()).max(self.max[i].abs())
        })
    }
}

/// A ball: the points at distance less than `radius` from `center`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ball<const N: usize> {
    /// The centre.
    pub center: [f64; N],
    /// The radius.
    pub radius: f64,
}

impl<const N: usize> Ball<N> {
    /// The ball inscribed in a box: centred in it, radius half its smallest extent.
    #[must_use]
    pub fn inscribed(aabb: &Aabb<N>) -> Self {
        let center = core::array::from_fn(|i| 0.5 * (aabb.min[i] + aabb.max[i]));
        let radius = aabb.extent().iter().fold(f64::INFINITY, |m, &e| m.min(e)) * 0.5;
        Self { center, radius }
    }

    /// Checks that the centre is finite and the radius finite and positive.
    ///
    /// # Errors
    /// [`Error::InvalidBall`].
    pub fn validate(&self) -> Result<()> {
        if self.center.iter().all(|c| c.is_finite()) && self.radius.is_finite() && self.radius > 0.0
        {
            Ok(())
        } else {
            Err(Error::InvalidBall {
                radius: self.radius,
            })
        }
    }

    /// Whether `p` lies strictly inside.
    #[inline]
    #[must_use]
    pub fn contains(&self, p: &[f64; N]) -> bool {
        let d2: f64 = (0..N)
            .map(|i| (p[i] - self.center[i]) * (p[i] - self.center[i]))
            .sum();
        d2 < self.radius * self.radius
    }

    /// The bounding box.
    #[must_use]
    pub fn bounds(&self) -> Aabb<N> {
        Aabb {
            min: core::array::from_fn(|i| self.center[i] - self.radius),
            max: core::array::from_fn(|i| self.center[i] + self.radius),
        }
    }

    /// The ball's volume `V_N * radius^N`.
    #[must_use]
    pub fn volume(&self) -> f64 {
        unit_ball_volume(N) * libm::pow(self.radius, N as f64)
    }
}

/// A region to sample, given by an inside test and a bounding box. Implement it for image
/// masks, polygons or anything else.
///
/// ```
/// use poisson_geom::domain::{Aabb, Domain};
/// /// The annulus 0.25 < |p - c| < 0.5 around c = (0.5, 0.5).
/// struct Ring;
/// impl Domain<2> for Ring {
///     fn contains(&self, p: &[f64; 2]) -> bool {
///         let d2 = (p[0] - 0.5) * (p[0] - 0.5) + (p[1] - 0.5) * (p[1] - 0.5);
///         (0.0625..0.25).contains(&d2)
///     }
///     fn bounds(&self) -> Aabb<2> {
///         Aabb::UNIT
///     }
/// }
/// assert!(Ring.contains(&[0.5, 0.85]) && !Ring.contains(&[0.5, 0.5]));
/// // `poisson_core::Sampler::with_domain(Ring)` samples it.
/// ```
pub trait Domain<const N: usize>: Send + Sync {
    /// Whether `p` belongs to the domain.
    fn contains(&self, p: &[f64; N]) -> bool;
    /// A box that holds the whole domain.
    fn bounds(&self) -> Aabb<N>;
    /// The domain's volume, where it is known (used for `rho` and the memory estimate).
    /// `None` makes the memory estimate assume the whole bounding box, and leaves `rho` to
    /// the caller (the viewer's masks count their pixels).
    fn volume(&self) -> Option<f64> {
        None
    }
    /// Points inside the domain that a run starts from, one per piece that growth from a
    /// single start may not reach (a polygon's parts); empty: one random start.
    fn seeds(&self) -> Vec<[f64; N]> {
        Vec::new()
    }
    /// Points inside the domain and the box `[lo, hi)` that a tile of a tiled run of radius
    /// `r` starts from once its darts fail, so that each piece of the domain in the tile is
    /// reached; by default the [`Domain::seeds`] in the box.
    fn seeds_in_box(&self, lo: &[f64; N], hi: &[f64; N], r: f64) -> Vec<[f64; N]> {
        let _ = r;
        let b = Aabb::new(*lo, *hi);
        self.seeds().into_iter().filter(|p| b.contains(p)).collect()
    }
    /// Points whose convex hull holds the domain's part of the box `[lo, hi]` (its vertices
    /// there, for a polygon), empty when the domain misses the box; `None` where the domain
    /// cannot tell, and maximal mode then judges small boxes by their corners.
    fn hull_in_box(&self, lo: &[f64; N], hi: &[f64; N]) -> Option<Vec<[f64; N]>> {
        let _ = (lo, hi);
        None
    }
}

impl<const N: usize> Domain<N> for Aabb<N> {
    fn contains(&self, p: &[f64; N]) -> bool {
        Aabb::contains(self, p)
    }
    fn bounds(&self) -> Aabb<N> {
        *self
    }
    fn volume(&self) -> Option<f64> {
        Some(Aabb::volume(self))
    }
}

impl<const N: usize> Domain<N> for Ball<N> {
    fn contains(&self, p: &[f64; N]) -> bool {
        Ball::contains(self, p)
    }
    fn bounds(&self) -> Aabb<N> {
        Ball::bounds(self)
    }
    fn volume(&self) -> Option<f64> {
        Some(Ball::volume(self))
    }
}

/// The shape a sampler fills: the built-in shapes are dispatched without a virtual call.
#[derive(Clone)]
pub enum Shape<const N: usize> {
    /// An axis-aligned box, optionally periodic per axis.
    Box(Aabb<N>),
    /// A ball.
    Ball(Ball<N>),
    /// A user domain.
    Custom(Arc<dyn Domain<N>>),
}

impl<const N: usize> core::fmt::Debug for Shape<N> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::Box(b) => f.debug_tuple("Box").field(b).finish(),
            Self::Ball(b) => f.debug_tuple("Ball").field(b).finish(),
            Self::Custom(d) => f.debug_tuple("Custom").field(&d.bounds()).finish(),
        }
    }
}

impl<const N: usize> Shape<N> {
    /// Whether `p` is inside.
    #[inline]
    #[must_use]
    pub fn contains(&self, p: &[f64; N]) -> bool {
        match self {
            Self::Box(b) => b.contains(p),
            Self::Ball(b) => b.contains(p),
            Self::Custom(d) => d.contains(p),
        }
    }

    /// The bounding box.
    #[must_use]
    pub fn bounds(&self) -> Aabb<N> {
        match self {
            Self::Box(b) => *b,
            Self::Ball(b) => b.bounds(),
            Self::Custom(d) => d.bounds(),
        }
    }

    /// The volume where it is known.
    #[must_use]
    pub fn volume(&self) -> Option<f64> {
        match self {
            Self::Box(b) => Some(b.volume()),
            Self::Ball(b) => Some(b.volume()),
            Self::Custom(d) => d.volume(),
        }
    }

    /// A short name for messages.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Box(_) => "box",
            Self::Ball(_) => "ball",
            Self::Custom(_) => "custom domain",
        }
    }
}

/// The volume of the unit ball in `d` dimensions, `pi^(d/2) / Gamma(d/2 + 1)`, by the
/// recurrence `V_d = V_(d-2) * 2 pi / d`.
#[must_use]
pub fn unit_ball_volume(d: usize) -> f64 {
    let (mut v, start) = if d.is_multiple_of(2) {
        (1.0, 2)
    } else {
        (2.0, 3)
    };
    let mut i = start;
    while i <= d {
        v *= core::f64::consts::TAU / i as f64;
        i += 2;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn unit_ball_volumes() {
        let want = [
            1.0,
            2.0,
            PI,
            4.0 * PI / 3.0,
            PI * PI / 2.0,
            8.0 * PI * PI / 15.0,
        ];
        for (d, w) in want.iter().enumerate() {
            assert!((unit_ball_volume(d) - w).abs() < 1e-12, "d = {d}");
        }
        assert!((unit_ball_volume(10) - libm::pow(PI, 5.0) / 120.0).abs() < 1e-12);
    }

    #[test]
    fn bounds_validation_names_axis() {
        let bad = Aabb::new([0.0, 1.0], [1.0, 1.0]);
        assert_eq!(
            bad.validate(),
            Err(Error::InvalidBounds {
                axis: 1,
                min: 1.0,
                max: 1.0
            })
        );
        assert!(Aabb::new([0.0], [f64::NAN]).validate().is_err());
    }

    #[test]
    fn inscribed_ball() {
        let b = Ball::inscribed(&Aabb::new([-2.0, 0.0], [2.0, 1.0]));
        assert_eq!(b.center, [0.0, 0.5]);
        assert_eq!(b.radius, 0.5);
    }
}
