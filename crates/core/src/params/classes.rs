//! A multi-class run from a run's description: the classes part of [`Params`] and the one
//! place it becomes a [`scatter`](crate::classes::scatter).

use super::{Params, ShapeKind};
use crate::classes::{
    Classes, Inside, RMatrix, ScaleField, Scatter, Scattered, scatter, scatter_counts,
};
use poisson_geom::error::{Error, Result};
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

    /// The multi-class set of these parameters, and the matrix of radii it keeps (under
    /// counts, the one the search found): on the box, ball or polygon of the description,
    /// with each class's density, its count, the seed.
    ///
    /// # Errors
    /// [`Params::validate`]'s; [`Error::Parameter`] naming `classes` (none asked for),
    /// `periodic` (not with classes), and the scatter's and the count search's errors.
    pub fn scatter(&self) -> Result<(Scattered, RMatrix)> {
        self.validate()?;
        let Some(classes) = self.classes() else {
            return Err(Error::parameter_error(
                "classes",
                "none were asked for (Params::with_classes)",
            ));
        };
        if !self.periodic.is_empty() {
            return Err(Error::parameter_error(
                "periodic",
                "periodic axes are not supported with classes yet",
            ));
        }
        let bounds = self.bounds();
        let (rounds, per_cell) = classes.rounds();
        let mut base =
            Scatter::new(classes.matrix(self.dim, &vec![1.0; classes.len()])?).with_seed(self.seed);
        base.rounds = rounds;
        base.per_cell = per_cell;
        base.threads = self.resources.threads;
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
}
