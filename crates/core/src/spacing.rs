//! How far apart a run's samples are: the one type for the four ways a spacing is given (one
//! radius, a radius per axis, a radius field, a count whose radius is searched), with the
//! defaults each implies decided here rather than in each front end.

use crate::field::Density;
use crate::sampler::Algorithm;

/// The spacing of a run, as a front end is given it.
#[derive(Debug, Clone, PartialEq)]
pub enum Spacing {
    /// One minimum distance on every axis.
    Radius(f64),
    /// One minimum distance per axis ([`Sampler::with_axis_radii`](crate::Sampler::with_axis_radii)).
    AxisRadii(Vec<f64>),
    /// A radius field ([`Sampler::with_radius_field`](crate::Sampler::with_radius_field)),
    /// stretched over the bounds.
    Field(Density),
    /// Exactly this many samples; the radius is searched
    /// ([`Sampler::with_count`](crate::Sampler::with_count)).
    Count(usize),
}

impl Spacing {
    /// The algorithm a run with this spacing uses unless one is asked for: the surface variant
    /// for a count (its search reruns the sampler, and the surface variant is the faster and
    /// denser one), Bridson's otherwise.
    #[must_use]
    pub fn default_algorithm(&self) -> Algorithm {
        match self {
            Self::Count(_) => Algorithm::Surface,
            _ => Algorithm::Bridson,
        }
    }

    /// The smallest distance this spacing asks for, known before a run: the radius, the
    /// smallest per-axis radius or the field's `r_min`; `None` for a count, whose radius only
    /// the run finds ([`Params::achieved`](crate::Params::achieved)).
    #[must_use]
    pub fn min_radius(&self) -> Option<f64> {
        match self {
            Self::Radius(r) => Some(*r),
            Self::AxisRadii(v) => Some(v.iter().copied().fold(f64::INFINITY, f64::min)),
            Self::Field(d) => Some(d.map.r_min),
            Self::Count(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::{DensitySource, RadiusMap};

    #[test]
    fn a_count_defaults_to_the_surface_variant_and_has_no_radius_yet() {
        assert_eq!(Spacing::Count(5).default_algorithm(), Algorithm::Surface);
        assert_eq!(Spacing::Count(5).min_radius(), None);
        assert_eq!(Spacing::Radius(0.1).default_algorithm(), Algorithm::Bridson);
        assert_eq!(Spacing::AxisRadii(vec![0.2, 0.05]).min_radius(), Some(0.05));
        let d = Density {
            source: DensitySource::Gradient { axis: 0 },
            map: RadiusMap::new(0.01, 0.1),
        };
        assert_eq!(Spacing::Field(d).min_radius(), Some(0.01));
    }
}
