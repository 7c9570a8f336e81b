//! A multi-class run from a run's description: the classes part of [`Params`] and the one
//! place it becomes a [`scatter`](crate::classes::scatter).

use super::{Params, ShapeKind};
use crate::classes::{
    ClassRule, Classes, Cross, Inside, Placed, RMatrix, ScaleField, Scatter, Scattered, scatter,
    scatter_counts,
};
use crate::spacing::Spacing;
use poisson_geom::error::{Error, Result};
use poisson_geom::field::Density;
use std::borrow::Cow;
use std::sync::Arc;

impl Params {
    /// These parameters with several classes at once (Wei's multi-class blue noise): the
    /// run makes a [`Scattered`] set ([`Params::scatter`]) and its spacing is unused.
    ///
    /// ```
    /// use poisson_core::classes::{ClassRule, Classes, Cross};
    /// use poisson_core::{Params, Spacing};
    /// let classes = Classes::new(vec![0.04, 0.02], Cross::Rule(ClassRule::Optimal)).unwrap();
    /// let p = Params::new(2, Spacing::Radius(0.02)).with_classes(classes);
    /// let (set, matrix) = p.scatter().unwrap();
    /// assert_eq!(poisson_core::classes::violations(&set, &matrix), 0);
    /// assert!(set.class.iter().any(|&c| c == 0) && set.class.iter().any(|&c| c == 1));
    /// ```
    #[must_use]
    pub fn with_classes(mut self, classes: Classes) -> Self {
        self.classes = Some(Arc::new(classes));
        self
    }

    /// The classes of a multi-class run, if these parameters ask for one.
    #[must_use]
    pub fn classes(&self) -> Option<&Classes> {
        self.classes.as_deref()
    }

    /// These parameters made locally stable (`stable`), or not: one class by the
    /// multi-class sampler ([`Params::scatter`]), so that a sample's existence depends only
    /// on the input within a few radii of it (an edit of the density or the domain changes
    /// the set only near the edit). It takes the spacing's radius, density and count; the
    /// algorithm and `k` are unused. It costs speed against the default algorithm, not
    /// exactness.
    ///
    /// ```
    /// use poisson_core::{Params, Spacing};
    /// let p = Params::new(2, Spacing::Radius(0.03)).with_seed(4).with_stable(true);
    /// let (set, matrix) = p.scatter().unwrap();
    /// assert!(set.class.iter().all(|&c| c == 0));
    /// assert_eq!(poisson_core::classes::violations(&set, &matrix), 0);
    /// ```
    #[must_use]
    pub fn with_stable(mut self, stable: bool) -> Self {
        self.stable = stable;
        self
    }

    /// The classes a run scatters: those asked for, or under [`Params::with_stable`] the one
    /// class of the spacing.
    fn scattered_classes(&self) -> Result<Cow<'_, Classes>> {
        if let Some(c) = self.classes() {
            return Ok(Cow::Borrowed(c));
        }
        if !self.stable {
            return Err(Error::parameter_error(
                "classes",
                "none were asked for (Params::with_classes or Params::with_stable)",
            ));
        }
        if self.progressive {
            return Err(Error::parameter_error(
                "stable",
                "a stable set has no progressive order (drop one of them)",
            ));
        }
        let unsupported = |what: &str| {
            Error::parameter_error(
                "stable",
                format!("takes one radius, a density or a count, not {what}"),
            )
        };
        let (count, form) = match &self.spacing {
            Spacing::Count(n) => (Some(*n), None),
            Spacing::CountOf(n, form) => (Some(*n), Some(&**form)),
            form => (None, Some(form)),
        };
        let (radius, density) = match form {
            // A count's radius is searched: any first radius serves.
            None => (1.0, None),
            Some(Spacing::Radius(r)) => (*r, None),
            Some(Spacing::Field(d)) => {
                let top = d.map.r_min.max(d.map.r_max);
                let mut map = d.map;
                map.r_min /= top;
                map.r_max /= top;
                let scaled = Density {
                    source: d.source.clone(),
                    map,
                };
                (top, Some(scaled))
            }
            Some(Spacing::AxisRadii(_)) => return Err(unsupported("per-axis radii")),
            Some(_) => return Err(unsupported("vertex radii")),
        };
        let mut classes = Classes::new(vec![radius], Cross::Rule(ClassRule::Uniform))?;
        if let Some(d) = density {
            classes = classes.with_densities(vec![Some(d)])?;
        }
        if let Some(n) = count {
            classes = classes.with_counts(vec![n])?;
        }
        if let Some(init) = &self.initial {
            let class = vec![0; init.len()];
            classes = classes.with_initial(Placed {
                set: init.clone(),
                class,
            })?;
        }
        Ok(Cow::Owned(classes))
    }

    /// The multi-class set of these parameters, and the matrix of radii it keeps (under
    /// counts, the one the search found): on the box, ball or polygon of the description,
    /// with each class's density, its count, the seed; under [`Params::with_stable`], the
    /// one class of the spacing.
    ///
    /// # Errors
    /// [`Params::validate`]'s; [`Error::Parameter`] naming `classes` (neither classes nor a
    /// stable set asked for), `stable` (a spacing or order it does not take) and `initial`
    /// (points without classes with several classes); [`Error::PeriodicNeedsBox`]; the
    /// scatter's (a period under twice a radius, placed points outside the box) and the
    /// count search's errors.
    pub fn scatter(&self) -> Result<(Scattered, RMatrix)> {
        self.validate()?;
        let classes = self.scattered_classes()?;
        let classes = &*classes;
        if self.initial.is_some() && classes.initial().is_none() {
            return Err(Error::parameter_error(
                "initial",
                "with classes, give each point's class (Classes::with_initial)",
            ));
        }
        if !self.periodic.is_empty() && self.shape != ShapeKind::Box {
            return Err(Error::PeriodicNeedsBox {
                shape: self.shape.name(),
            });
        }
        let bounds = self.bounds();
        let (rounds, per_cell) = classes.rounds();
        let mut base =
            Scatter::new(classes.matrix(self.dim, &vec![1.0; classes.len()])?).with_seed(self.seed);
        base.rounds = rounds;
        base.per_cell = per_cell;
        base.threads = self.resources.threads;
        base.periodic = self.periodic.clone();
        base.initial = classes.initial().cloned();
        if self.shape != ShapeKind::Box {
            // The shape's errors (a polygon outside 2D, none given) before the run.
            self.shape_check()?;
            let me = self.clone();
            let inside: Inside = Arc::new(move |p: &[f64]| me.contains(p));
            base = base.with_inside(inside);
        }
        if !classes.densities().is_empty() {
            let densities = classes.densities().to_vec();
            let b = bounds.clone();
            let field: ScaleField = Arc::new(move |p: &[f64], c: usize| {
                densities[c]
                    .as_ref()
                    .and_then(|d| d.radius_at(p, &b))
                    .unwrap_or(1.0)
            });
            base = base.with_field(field, classes.least_scale());
        }
        match classes.counts() {
            Some(counts) => scatter_counts(&bounds, &base, classes, counts, self.volume()),
            None => {
                let m = base.matrix.clone();
                Ok((scatter(&bounds, &base)?, m))
            }
        }
    }

    /// The shape's own checks, in the runtime dimension.
    fn shape_check(&self) -> Result<()> {
        if self.shape == ShapeKind::Polygon {
            if self.polygon.is_none() {
                return Err(Error::parameter_error(
                    "polygon",
                    "is required by the polygon shape (a GeoJSON file)",
                ));
            }
            if self.dim != 2 {
                return Err(Error::parameter_error(
                    "polygon",
                    format!("is a 2D shape, got {} dimensions", self.dim),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Params, ShapeKind};
    use crate::classes::{ClassRule, Classes, Cross, RMatrix, violations};
    use crate::spacing::Spacing;
    use std::sync::Arc;

    /// Exactly the counts asked for, each class, with every radius kept, by rule and by a
    /// given matrix.
    #[test]
    fn counts_are_exact_per_class() {
        let counts = vec![300, 800, 2000];
        for cross in [
            Cross::Rule(ClassRule::Optimal),
            Cross::Rule(ClassRule::Geometric),
            Cross::Matrix(RMatrix::from_rule(2, &[0.04, 0.03, 0.02], ClassRule::Uniform).unwrap()),
        ] {
            let classes = Classes::new(vec![0.04, 0.03, 0.02], cross.clone())
                .unwrap()
                .with_counts(counts.clone())
                .unwrap();
            let p = Params::new(2, Spacing::Radius(0.02))
                .with_seed(5)
                .with_classes(classes);
            let (s, m) = p.scatter().unwrap();
            for (c, &want) in counts.iter().enumerate() {
                let got = s.class.iter().filter(|&&k| k as usize == c).count();
                assert_eq!(got, want, "{cross:?} class {c}");
            }
            assert_eq!(violations(&s, &m), 0, "{cross:?}");
            assert_eq!(p.scatter().unwrap().0, s, "the same set again");
        }
    }

    /// A ball and a polygon hold every sample; a class's density thins it where the picture is
    /// light and the bigger-disks rule holds across classes.
    #[test]
    fn domains_and_class_densities() {
        use poisson_geom::field::{Density, DensitySource, RadiusMap};
        let classes = || Classes::new(vec![0.03, 0.02], Cross::Rule(ClassRule::Optimal)).unwrap();
        let ball = Params::new(2, Spacing::Radius(0.02))
            .with_shape(ShapeKind::Ball)
            .with_classes(classes());
        let (s, m) = ball.scatter().unwrap();
        assert!(s.set.len() > 500 && violations(&s, &m) == 0);
        assert!(s.set.iter().all(|p| ball.contains(p)));
        let tri = poisson_geom::polygon::Polygon::new(vec![vec![vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [0.0, 1.0],
        ]]])
        .unwrap();
        let poly = Params::new(2, Spacing::Radius(0.02))
            .with_shape(ShapeKind::Polygon)
            .with_polygon(Some(Arc::new(tri)))
            .with_classes(classes());
        let (s, m) = poly.scatter().unwrap();
        assert!(s.set.len() > 300 && violations(&s, &m) == 0);
        assert!(s.set.iter().all(|p| p[0] + p[1] < 1.0));
        // Class 1 ramps from scale 0.4 at x = 0 to 1 at x = 1: denser on the left.
        let ramp = Density {
            source: DensitySource::Gradient { axis: 0 },
            map: RadiusMap::new(0.4, 1.0),
        };
        let dense = Params::new(2, Spacing::Radius(0.02))
            .with_classes(classes().with_densities(vec![None, Some(ramp)]).unwrap());
        let (s, m) = dense.scatter().unwrap();
        assert_eq!(violations(&s, &m), 0);
        let side = |left: bool| {
            s.set
                .iter()
                .zip(&s.class)
                .filter(|(p, c)| **c == 1 && (p[0] < 0.5) == left)
                .count()
        };
        assert!(
            side(true) * 2 > side(false) * 3,
            "{} vs {}",
            side(true),
            side(false)
        );
        let bad = classes().with_densities(vec![None]).unwrap_err();
        assert_eq!(bad.parameter(), Some("class_density"));
        let bad = classes().with_counts(vec![10, 0]).unwrap_err();
        assert_eq!(bad.parameter(), Some("class_count"));
    }

    /// A stable set is one exact class, of the count asked for; under a density picture
    /// edited in a disc of 5% of the box, the samples farther than 4 r_max from the disc
    /// stay (at least 99% of them bit for bit); the spacings and orders it does not take are
    /// refused by name.
    #[test]
    fn a_stable_set_is_exact_counted_and_local() {
        use poisson_geom::field::{Density, DensitySource, Luma, RadiusMap};
        let plain = Params::new(2, Spacing::Radius(0.02))
            .with_seed(3)
            .with_stable(true);
        let (s, m) = plain.scatter().unwrap();
        assert!(s.set.len() > 1000 && s.class.iter().all(|&c| c == 0));
        assert_eq!((violations(&s, &m), m.min()), (0, 0.02));
        let counted = Params::new(2, Spacing::Count(1500)).with_stable(true);
        assert_eq!(counted.scatter().unwrap().0.set.len(), 1500);
        let disc = libm::sqrt(0.05 / std::f64::consts::PI);
        let picture = |edited: bool| {
            let values = (0..64 * 64)
                .map(|i| {
                    let (x, y) = ((i % 64) as f64 + 0.5, (i / 64) as f64 + 0.5);
                    let inside = libm::hypot(x / 64.0 - 0.5, y / 64.0 - 0.5) < disc;
                    if edited && inside { 0.0 } else { 0.6 }
                })
                .collect();
            Density {
                source: DensitySource::Image(Arc::new(Luma::new(64, 64, values).unwrap())),
                map: RadiusMap::new(0.006, 0.012),
            }
        };
        let run = |edited: bool| {
            Params::new(2, Spacing::Field(picture(edited)))
                .with_seed(8)
                .with_stable(true)
                .scatter()
                .unwrap()
        };
        let ((a, ma), (b, mb)) = (run(false), run(true));
        assert_eq!((violations(&a, &ma), violations(&b, &mb)), (0, 0));
        let far = |s: &crate::classes::Scattered| -> std::collections::BTreeSet<(u64, u64)> {
            s.set
                .coords
                .chunks_exact(2)
                .filter(|p| libm::hypot(p[0] - 0.5, p[1] - 0.5) > disc + 4.0 * 0.012)
                .map(|p| (p[0].to_bits(), p[1].to_bits()))
                .collect()
        };
        let (fa, fb) = (far(&a), far(&b));
        let same = fa.intersection(&fb).count() as f64 / fa.len() as f64;
        assert!(same >= 0.99 && fa.len() > 1000, "{same} of {}", fa.len());
        assert!(b.set.len() > a.set.len(), "the edit made the disc denser");
        for bad in [
            Params::new(2, Spacing::AxisRadii(vec![0.02, 0.03])).with_stable(true),
            Params::new(2, Spacing::Radius(0.02))
                .with_progressive(true)
                .with_stable(true),
        ] {
            assert_eq!(bad.scatter().unwrap_err().parameter(), Some("stable"));
        }
        let init = poisson_geom::pointset::PointSet {
            dim: 2,
            coords: vec![0.5, 0.5],
        };
        // Points already placed lead the set, unchanged, and count in its count.
        let started = Params::new(2, Spacing::Count(400))
            .with_initial(Some(init.clone()))
            .with_stable(true);
        let (s, m) = started.scatter().unwrap();
        assert_eq!((&s.set.coords[..2], s.set.len()), (&[0.5, 0.5][..], 400));
        assert_eq!(violations(&s, &m), 0);
        let several = Params::new(2, Spacing::Radius(0.02))
            .with_initial(Some(init))
            .with_classes(Classes::new(vec![0.03, 0.02], Cross::Rule(ClassRule::Optimal)).unwrap());
        assert_eq!(several.scatter().unwrap_err().parameter(), Some("initial"));
    }
}
