//! How far apart a run's samples are: the one type for every way a spacing is given (one
//! radius, a radius per axis, a radius field, a radius per mesh vertex, or an exact count over
//! any of them, whose scale is searched), with the defaults each implies decided here rather
//! than in each front end.

use crate::achieved::Achieved;
use crate::sampler::Algorithm;
use poisson_geom::field::Density;

/// The spacing of a run, as a front end is given it: one field of a run's description
/// ([`Params::new`](crate::Params::new)), never unpacked into placeholders.
#[derive(Debug, Clone, PartialEq)]
pub enum Spacing {
    /// One minimum distance on every axis.
    Radius(f64),
    /// One minimum distance per axis ([`Sampler::with_axis_radii`](crate::Sampler::with_axis_radii)).
    AxisRadii(Vec<f64>),
    /// A radius field ([`Sampler::with_radius_field`](crate::Sampler::with_radius_field)),
    /// stretched over the bounds.
    Field(Density),
    /// A radius per vertex of a mesh, interpolated over each triangle with the barycentric
    /// coordinates (surfaces only: [`MeshSampler`](crate::mesh::MeshSampler)).
    VertexRadii(Vec<f64>),
    /// Exactly this many samples at one radius, which the run searches
    /// ([`Sampler::with_count`](crate::Sampler::with_count)).
    Count(usize),
    /// Exactly this many samples in the form of the inner spacing (per-axis radii keep their
    /// ratios, a field its form), its scale searched. Built by [`Spacing::counted`], which
    /// keeps the one-radius case [`Spacing::Count`].
    CountOf(usize, Box<Spacing>),
}

impl Spacing {
    /// Exactly `n` samples in this spacing's form: [`Spacing::Count`] for one radius (the
    /// radius is searched, so the one given is dropped), [`Spacing::CountOf`] otherwise.
    ///
    /// ```
    /// use poisson_core::Spacing;
    /// assert_eq!(Spacing::Radius(0.1).counted(50), Spacing::Count(50));
    /// let axes = Spacing::AxisRadii(vec![0.1, 0.2]).counted(50);
    /// assert_eq!(axes.count(), Some(50));
    /// assert_eq!(axes.axis_radii(), &[0.1, 0.2]);
    /// ```
    #[must_use]
    pub fn counted(self, n: usize) -> Self {
        match self {
            Self::Radius(_) | Self::Count(_) => Self::Count(n),
            Self::CountOf(_, form) => Self::CountOf(n, form).normal(),
            form => Self::CountOf(n, Box::new(form)),
        }
    }

    /// `CountOf(n, Radius)` and nested counts folded to one level.
    fn normal(self) -> Self {
        match self {
            Self::CountOf(n, form) => match *form {
                Self::Radius(_) | Self::Count(_) => Self::Count(n),
                Self::CountOf(_, inner) => Self::CountOf(n, inner).normal(),
                form => Self::CountOf(n, Box::new(form)),
            },
            other => other,
        }
    }

    /// The exact count asked for, if any.
    #[must_use]
    pub fn count(&self) -> Option<usize> {
        match self {
            Self::Count(n) | Self::CountOf(n, _) => Some(*n),
            _ => None,
        }
    }

    /// The spacing without its count: the inner form of [`Spacing::CountOf`], itself otherwise
    /// ([`Spacing::Count`] included: one radius, not known yet).
    #[must_use]
    pub fn form(&self) -> &Self {
        match self {
            Self::CountOf(_, form) => form,
            other => other,
        }
    }

    /// The per-axis radii of the form (their ratios under a count); empty for any other.
    #[must_use]
    pub fn axis_radii(&self) -> &[f64] {
        match self.form() {
            Self::AxisRadii(v) => v,
            _ => &[],
        }
    }

    /// The radius field of the form (its form under a count), if any.
    #[must_use]
    pub fn density(&self) -> Option<&Density> {
        match self.form() {
            Self::Field(d) => Some(d),
            _ => None,
        }
    }

    /// The radius per mesh vertex, if that is the form.
    #[must_use]
    pub fn vertex_radii(&self) -> Option<&[f64]> {
        match self.form() {
            Self::VertexRadii(v) => Some(v),
            _ => None,
        }
    }

    /// The algorithm a run with this spacing uses unless one is asked for: the surface variant
    /// for a count (its search reruns the sampler, and the surface variant is the faster and
    /// denser one), Bridson's otherwise.
    #[must_use]
    pub fn default_algorithm(&self) -> Algorithm {
        match self.count() {
            Some(_) => Algorithm::Surface,
            None => Algorithm::Bridson,
        }
    }

    /// The smallest distance this spacing asks for, known before a run: the radius, the
    /// smallest per-axis or per-vertex radius, or the field's `r_min`; `None` under a count,
    /// whose scale only the run finds ([`Spacing::achieved`]).
    #[must_use]
    pub fn min_radius(&self) -> Option<f64> {
        let smallest = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        match self {
            Self::Radius(r) => Some(*r),
            Self::AxisRadii(v) | Self::VertexRadii(v) => Some(smallest(v)),
            Self::Field(d) => Some(d.map.r_min),
            Self::Count(_) | Self::CountOf(..) => None,
        }
    }

    /// The spacing a set made under this one keeps, from what its run achieved: a count at
    /// one radius becomes [`Spacing::Radius`] of the radius found, a count over per-axis radii
    /// their scaled values; a count over a field or vertex radii keeps its form (the run
    /// reports its scale in [`Achieved::radius`]); every other spacing is kept as it is.
    ///
    /// ```
    /// use poisson_core::{Params, Spacing};
    /// let p = Params::new(2, Spacing::Count(500));
    /// let (_, got) = p.build().unwrap().generate_counted(&mut |_| {}, None).unwrap();
    /// assert_eq!(p.spacing().achieved(&got), Spacing::Radius(got.radius));
    /// ```
    #[must_use]
    pub fn achieved(&self, got: &Achieved) -> Self {
        match self {
            Self::Count(_) => Self::Radius(got.radius),
            Self::CountOf(_, form) if matches!(**form, Self::AxisRadii(_)) => {
                Self::AxisRadii(got.axis_radii.clone())
            }
            Self::CountOf(_, form) => (**form).clone(),
            other => other.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use poisson_geom::field::{DensitySource, RadiusMap};

    fn field() -> Density {
        Density {
            source: DensitySource::Gradient { axis: 0 },
            map: RadiusMap::new(0.01, 0.1),
        }
    }

    #[test]
    fn a_count_defaults_to_the_surface_variant_and_has_no_radius_yet() {
        assert_eq!(Spacing::Count(5).default_algorithm(), Algorithm::Surface);
        assert_eq!(Spacing::Count(5).min_radius(), None);
        let of_field = Spacing::Field(field()).counted(5);
        assert_eq!(of_field.default_algorithm(), Algorithm::Surface);
        assert_eq!(of_field.min_radius(), None);
        assert_eq!(of_field.density(), Some(&field()));
        assert_eq!(Spacing::Radius(0.1).default_algorithm(), Algorithm::Bridson);
        assert_eq!(Spacing::AxisRadii(vec![0.2, 0.05]).min_radius(), Some(0.05));
        assert_eq!(
            Spacing::VertexRadii(vec![0.2, 0.03]).min_radius(),
            Some(0.03)
        );
        assert_eq!(Spacing::Field(field()).min_radius(), Some(0.01));
    }

    #[test]
    fn counting_twice_keeps_one_level_and_one_radius_folds_to_count() {
        let axes = Spacing::AxisRadii(vec![0.1, 0.3]);
        assert_eq!(
            axes.clone().counted(9).counted(7),
            Spacing::CountOf(7, Box::new(axes))
        );
        assert_eq!(Spacing::Count(3).counted(4), Spacing::Count(4));
        assert_eq!(
            Spacing::CountOf(2, Box::new(Spacing::Radius(0.5))).counted(4),
            Spacing::Count(4)
        );
    }

    #[test]
    fn what_a_count_achieved_is_the_spacing_its_set_keeps() {
        let got = Achieved {
            radius: 0.25,
            axis_radii: vec![0.25, 0.75],
            runs: 2,
        };
        assert_eq!(Spacing::Count(8).achieved(&got), Spacing::Radius(0.25));
        let axes = Spacing::AxisRadii(vec![1.0, 3.0]).counted(8);
        assert_eq!(axes.achieved(&got), Spacing::AxisRadii(vec![0.25, 0.75]));
        assert_eq!(
            Spacing::Field(field()).counted(8).achieved(&got),
            Spacing::Field(field())
        );
        assert_eq!(Spacing::Radius(0.1).achieved(&got), Spacing::Radius(0.1));
    }
}
