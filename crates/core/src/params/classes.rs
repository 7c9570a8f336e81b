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
