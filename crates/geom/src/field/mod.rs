//! Radius fields: the minimum distance as a function of position, for variable density
//! (poisson-core's `Sampler::with_radius_field` samples them). Like the rest of this crate
//! they need no sampler.
//!
//! A field is anything that implements [`RadiusField`], closures included. The built-ins map
//! a value `v` in `[0, 1]` to a radius through a [`RadiusMap`]:
//! `r = r_min + (r_max - r_min) * v^gamma` (`1 - v` when inverted), so 0 (black) is the
//! densest. [`ImageField`] takes `v` from a picture's luminance, [`LinearGradient`] from the
//! position along a segment; [`Density`] names either for a dimension known only at run time.

use crate::domain::Aabb;
use crate::error::{Error, Result};
use std::sync::Arc;

mod luma;

/// The exponent of a [`RadiusMap`] unless one is given: 1, linear.
pub const DEFAULT_GAMMA: f64 = 1.0;
pub use luma::{Luma, REC709};

/// The minimum distance wanted at each point of the domain.
///
/// Samples `p` and `q` conflict when `|p - q| < max(r(p), r(q))`: each sample keeps every
/// other out of the ball of its own radius (the "bigger disks" rule of Mitchell, Rand, Ebeida
/// and Bajaj, "Variable radii Poisson-disk sampling", CCCG 2012). Any
/// `Fn(&[f64; N]) -> f64 + Send + Sync` is a field.
///
/// ```
/// use poisson_geom::field::RadiusField;
/// // Finer towards x = 0.
/// fn at(f: &impl RadiusField<2>, p: [f64; 2]) -> f64 {
///     f.radius(&p)
/// }
/// let ramp = |p: &[f64; 2]| 0.01 + 0.04 * p[0];
/// assert_eq!((at(&ramp, [0.0, 0.3]), at(&ramp, [1.0, 0.3])), (0.01, 0.05));
/// ```
pub trait RadiusField<const N: usize>: Send + Sync {
    /// The radius at `p`; it must be finite and within the `r_min..=r_max` the sampler was
    /// given.
    fn radius(&self, p: &[f64; N]) -> f64;
}

impl<const N: usize, F> RadiusField<N> for F
where
    F: Fn(&[f64; N]) -> f64 + Send + Sync,
{
    fn radius(&self, p: &[f64; N]) -> f64 {
        self(p)
    }
}

/// How a value `v` in `[0, 1]` becomes a radius:
/// `r = r_min + (r_max - r_min) * v^gamma`, with `1 - v` in place of `v` when `invert` is set.
/// Values outside `[0, 1]` are clamped first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadiusMap {
    /// The radius at `v = 0` (black: the densest).
    pub r_min: f64,
    /// The radius at `v = 1` (white).
    pub r_max: f64,
    /// The exponent on `v`, finite and `> 0`; 1 is linear.
    pub gamma: f64,
    /// Use `1 - v`: white is dense.
    pub invert: bool,
}

impl RadiusMap {
    /// A linear map from `r_min` to `r_max`.
    #[must_use]
    pub fn new(r_min: f64, r_max: f64) -> Self {
        Self {
            r_min,
            r_max,
            gamma: DEFAULT_GAMMA,
            invert: false,
        }
    }

    /// Checks the radii (see [`check_radii`]) and the gamma.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `r_min`, `r_max` or `gamma`.
    pub fn validate(&self) -> Result<()> {
        check_radii(self.r_min, self.r_max)?;
        if !(self.gamma.is_finite() && self.gamma > 0.0) {
            return Err(Error::parameter_error(
                "gamma",
                format!("must be a finite number > 0, got {}", self.gamma),
            ));
        }
        Ok(())
    }

    /// The radius for the value `v`.
    #[inline]
    #[must_use]
    pub fn radius(&self, v: f64) -> f64 {
        let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
        let v = if self.invert { 1.0 - v } else { v };
        let w = if self.gamma == 1.0 {
            v
        } else {
            libm::pow(v, self.gamma)
        };
        // Rounding can step just past the ends: keep within them.
        (self.r_min + (self.r_max - self.r_min) * w).clamp(self.r_min, self.r_max)
    }
}

/// Checks the radius range of a field: both finite, `0 < r_min <= r_max`, within
/// [`SCALE_MIN`](crate::scale::SCALE_MIN)..=[`SCALE_MAX`](crate::scale::SCALE_MAX).
///
/// # Errors
/// [`Error::Parameter`] naming `r_min` or `r_max`, with the value and what is allowed.
pub fn check_radii(r_min: f64, r_max: f64) -> Result<()> {
    for (name, r) in [("r_min", r_min), ("r_max", r_max)] {
        if !(r.is_finite() && r > 0.0) {
            return Err(Error::parameter_error(
                name,
                format!("must be a finite number > 0, got {r}"),
            ));
        }
        if !(crate::scale::SCALE_MIN..=crate::scale::SCALE_MAX).contains(&r) {
            return Err(Error::parameter_error(
                name,
                format!(
                    "must be between {:e} and {:e}, got {r:e}",
                    crate::scale::SCALE_MIN,
                    crate::scale::SCALE_MAX
                ),
            ));
        }
    }
    if r_min > r_max {
        return Err(Error::parameter_error(
            "r_min",
            format!("must be at most r_max ({r_max}), got {r_min}"),
        ));
    }
    Ok(())
}

/// A 2D field from a picture stretched over a box: `v` is the picture's value there
/// ([`Luma::sample`], row 0 at the top, that is at `max[1]`), mapped by a [`RadiusMap`].
#[derive(Debug, Clone, PartialEq)]
pub struct ImageField {
    luma: Arc<Luma>,
    bounds: Aabb<2>,
    map: RadiusMap,
}

impl ImageField {
    /// The picture `luma` stretched over `bounds`, mapped by `map`.
    ///
    /// # Errors
    /// [`RadiusMap::validate`]'s, and [`Error::InvalidBounds`].
    pub fn new(luma: Arc<Luma>, bounds: Aabb<2>, map: RadiusMap) -> Result<Self> {
        map.validate()?;
        bounds.validate()?;
        Ok(Self { luma, bounds, map })
    }

    /// The picture's value at `p`.
    #[must_use]
    pub fn value(&self, p: &[f64; 2]) -> f64 {
        let e = self.bounds.extent();
        self.luma.sample(
            (p[0] - self.bounds.min[0]) / e[0],
            (p[1] - self.bounds.min[1]) / e[1],
        )
    }

    /// The map from value to radius.
    #[must_use]
    pub fn map(&self) -> RadiusMap {
        self.map
    }
}

impl RadiusField<2> for ImageField {
    fn radius(&self, p: &[f64; 2]) -> f64 {
        self.map.radius(self.value(p))
    }
}

/// A linear ramp: `v` goes from 0 at `from` to 1 at `to` along the segment between them
/// (constant across it, clamped beyond the ends), mapped by a [`RadiusMap`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearGradient<const N: usize> {
    from: [f64; N],
    dir: [f64; N],
    map: RadiusMap,
}

impl<const N: usize> LinearGradient<N> {
    /// A ramp from `from` (`v = 0`, radius `map.r_min` unless inverted) to `to` (`v = 1`).
    ///
    /// # Errors
    /// [`RadiusMap::validate`]'s, and [`Error::Parameter`] (`gradient`) when the ends are
    /// not finite or coincide.
    pub fn new(from: [f64; N], to: [f64; N], map: RadiusMap) -> Result<Self> {
        map.validate()?;
        let d: [f64; N] = core::array::from_fn(|i| to[i] - from[i]);
        let len2: f64 = d.iter().map(|x| x * x).sum();
        if !(len2.is_finite() && len2 > 0.0) || from.iter().any(|x| !x.is_finite()) {
            return Err(Error::parameter_error(
                "gradient",
                "must run between two distinct finite points",
            ));
        }
        Ok(Self {
            from,
            dir: core::array::from_fn(|i| d[i] / len2),
            map,
        })
    }

    /// Along `axis` of `bounds`, from its lower face to its upper one.
    ///
    /// ```
    /// use poisson_geom::domain::Aabb;
    /// use poisson_geom::field::{LinearGradient, RadiusField, RadiusMap};
    /// // r from 0.002 at x = 0 to 0.02 at x = 1 (the example of docs/density.md)
    /// let ramp = LinearGradient::along(0, &Aabb::UNIT, RadiusMap::new(0.002, 0.02))?;
    /// assert_eq!(ramp.radius(&[0.0, 0.7]), 0.002);
    /// assert!((ramp.radius(&[1.0, 0.2]) - 0.02).abs() < 1e-12);
    /// # Ok::<(), poisson_geom::error::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`LinearGradient::new`], and [`Error::Parameter`] (`axis`) past the dimension.
    pub fn along(axis: usize, bounds: &Aabb<N>, map: RadiusMap) -> Result<Self> {
        if axis >= N {
            return Err(Error::parameter_error(
                "axis",
                format!("must be below the dimension {N}, got {axis}"),
            ));
        }
        let mut to = bounds.min;
        to[axis] = bounds.max[axis];
        Self::new(bounds.min, to, map)
    }

    /// The ramp's value at `p`, in [0, 1].
    #[must_use]
    pub fn value(&self, p: &[f64; N]) -> f64 {
        let t: f64 = (0..N).map(|i| (p[i] - self.from[i]) * self.dir[i]).sum();
        t.clamp(0.0, 1.0)
    }
}

impl<const N: usize> RadiusField<N> for LinearGradient<N> {
    fn radius(&self, p: &[f64; N]) -> f64 {
        self.map.radius(self.value(p))
    }
}

/// Where a [`Density`] takes its value from.
#[derive(Debug, Clone, PartialEq)]
pub enum DensitySource {
    /// A picture stretched over the domain's bounds (2D only).
    Image(Arc<Luma>),
    /// A ramp along one axis of the bounds, 0 at the lower face.
    Gradient {
        /// The axis (0-based).
        axis: usize,
    },
}

/// A built-in field for a dimension known only at run time (the CLI, the viewer, Python):
/// a source of values mapped to radii.
#[derive(Debug, Clone, PartialEq)]
pub struct Density {
    /// Where the values come from.
    pub source: DensitySource,
    /// How values become radii.
    pub map: RadiusMap,
}

impl Density {
    /// The field over `bounds` in `N` dimensions.
    ///
    /// # Errors
    /// [`RadiusMap::validate`]'s; [`Error::DimensionMismatch`] for a picture outside 2D;
    /// [`LinearGradient::along`]'s.
    pub fn field<const N: usize>(&self, bounds: &Aabb<N>) -> Result<Arc<dyn RadiusField<N>>> {
        self.map.validate()?;
        match &self.source {
            DensitySource::Image(luma) => {
                if N != 2 {
                    return Err(Error::DimensionMismatch {
                        what: "a density image",
                        expected: 2,
                        got: N,
                    });
                }
                let b = Aabb::new(
                    [bounds.min[0], bounds.min[1]],
                    [bounds.max[0], bounds.max[1]],
                );
                let f = ImageField::new(luma.clone(), b, self.map)?;
                Ok(Arc::new(move |p: &[f64; N]| f.radius(&[p[0], p[1]])))
            }
            DensitySource::Gradient { axis } => {
                let axis = *axis;
                if axis >= N {
                    return Err(Error::parameter_error(
                        "axis",
                        format!("must be below the dimension {N}, got {axis}"),
                    ));
                }
                // The same arithmetic as `radius_at`, so a set and its check agree bit for bit.
                let (lo, hi, map) = (bounds.min[axis], bounds.max[axis], self.map);
                Ok(Arc::new(move |p: &[f64; N]| {
                    map.radius(ramp(p[axis], lo, hi))
                }))
            }
        }
    }

    /// The radius at `p` (runtime dimension) over `bounds` (`(min, max)` per axis), as the
    /// field of [`Density::field`] gives it; `None` when the dimensions disagree (a picture
    /// outside 2D, a gradient axis past the dimension).
    #[must_use]
    pub fn radius_at(&self, p: &[f64], bounds: &[(f64, f64)]) -> Option<f64> {
        if p.len() != bounds.len() {
            return None;
        }
        let v = match &self.source {
            DensitySource::Image(luma) => {
                if p.len() != 2 {
                    return None;
                }
                let u = (p[0] - bounds[0].0) / (bounds[0].1 - bounds[0].0);
                let v = (p[1] - bounds[1].0) / (bounds[1].1 - bounds[1].0);
                luma.sample(u, v)
            }
            DensitySource::Gradient { axis } => {
                let (lo, hi) = *bounds.get(*axis)?;
                ramp(p[*axis], lo, hi)
            }
        };
        Some(self.map.radius(v))
    }
}

/// Where `x` lies between `lo` (0) and `hi` (1), clamped.
fn ramp(x: f64, lo: f64, hi: f64) -> f64 {
    ((x - lo) / (hi - lo)).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_follows_the_formula() {
        let m = RadiusMap {
            r_min: 0.01,
            r_max: 0.05,
            gamma: 2.0,
            invert: false,
        };
        assert_eq!(m.radius(0.0), 0.01);
        assert_eq!(m.radius(1.0), 0.05);
        assert!((m.radius(0.5) - (0.01 + 0.04 * 0.25)).abs() < 1e-15);
        let inv = RadiusMap { invert: true, ..m };
        assert!((inv.radius(0.25) - (0.01 + 0.04 * 0.5625)).abs() < 1e-15);
        assert_eq!(m.radius(-3.0), 0.01);
        assert_eq!(m.radius(f64::NAN), 0.01);
    }

    #[test]
    fn pictures_are_sampled_between_pixel_centres_with_row_zero_on_top() {
        // 2x2: top row 0, 1; bottom row 0.5, 0.25.
        let l = Luma::new(2, 2, vec![0.0, 1.0, 0.5, 0.25]).unwrap();
        // Centres of the pixels, v = 1 at the top.
        assert_eq!(l.sample(0.25, 0.75), 0.0);
        assert_eq!(l.sample(0.75, 0.75), 1.0);
        assert_eq!(l.sample(0.25, 0.25), 0.5);
        assert_eq!(l.sample(0.75, 0.25), 0.25);
        // Halfway between the top centres, and clamped beyond the outer ones.
        assert!((l.sample(0.5, 0.75) - 0.5).abs() < 1e-15);
        assert_eq!(l.sample(0.0, 1.0), 0.0);
        assert_eq!(l.sample(1.0, 0.0), 0.25);
        let mid = l.sample(0.5, 0.5);
        assert!((mid - (0.0 + 1.0 + 0.5 + 0.25) / 4.0).abs() < 1e-15);
    }

    #[test]
    fn rgb_goes_through_rec709() {
        let l = Luma::from_rgb8(1, 1, &[255, 0, 0]).unwrap();
        assert!((l.pixel(0, 0) - 0.2126).abs() < 1e-12);
        let g = Luma::from_grey8(1, 1, &[51]).unwrap();
        assert!((g.pixel(0, 0) - 0.2).abs() < 1e-15);
    }

    #[test]
    fn bad_pictures_and_maps_are_refused() {
        assert!(Luma::new(0, 3, vec![]).is_err());
        assert!(Luma::new(2, 2, vec![0.0; 3]).is_err());
        assert!(Luma::new(1, 1, vec![f64::NAN]).is_err());
        assert!(Luma::from_rgb8(1, 1, &[0, 0]).is_err());
        for (a, b) in [
            (0.0, 1.0),
            (-1.0, 1.0),
            (0.2, 0.1),
            (f64::NAN, 1.0),
            (0.1, f64::INFINITY),
        ] {
            let e = RadiusMap::new(a, b).validate().unwrap_err();
            assert!(matches!(e.parameter(), Some("r_min" | "r_max")), "{e}");
        }
        let g = RadiusMap {
            gamma: 0.0,
            ..RadiusMap::new(0.1, 0.2)
        };
        assert_eq!(g.validate().unwrap_err().parameter(), Some("gamma"));
    }

    #[test]
    fn gradients_ramp_along_their_segment() {
        let b = Aabb::new([0.0, 0.0], [2.0, 1.0]);
        let g = LinearGradient::along(0, &b, RadiusMap::new(0.1, 0.3)).unwrap();
        assert_eq!(g.radius(&[0.0, 0.7]), 0.1);
        assert!((g.radius(&[1.0, 0.2]) - 0.2).abs() < 1e-15);
        assert_eq!(g.radius(&[5.0, 0.0]), 0.3);
        let d = Density {
            source: DensitySource::Gradient { axis: 0 },
            map: RadiusMap::new(0.1, 0.3),
        };
        assert_eq!(
            d.radius_at(&[1.0, 0.2], &[(0.0, 2.0), (0.0, 1.0)]),
            Some(g.radius(&[1.0, 0.2]))
        );
        assert!(LinearGradient::new([0.0; 2], [0.0; 2], RadiusMap::new(0.1, 0.2)).is_err());
    }
}
