//! A multi-class run's description ([`Classes`]), one part of a run's
//! [`Params`](crate::Params): the classes' radii, how their cross radii follow, an exact count
//! and a density per class.

use super::matrix::{ClassRule, RMatrix};
use super::options::{DEFAULT_PER_CELL, DEFAULT_ROUNDS, MAX_CLASSES, Placed};
use poisson_geom::error::{Error, Result};
use poisson_geom::field::Density;
use std::sync::Arc;

/// How the cross radii `r_ij` are given.
#[derive(Debug, Clone, PartialEq)]
pub enum Cross {
    /// By one of Wei's rules from the classes' radii.
    Rule(ClassRule),
    /// A whole symmetric matrix, whose diagonal is the classes' radii.
    Matrix(RMatrix),
}

/// The classes of a multi-class run: built by [`Classes::new`], checked part by part.
#[derive(Debug, Clone, PartialEq)]
pub struct Classes {
    radii: Vec<f64>,
    cross: Cross,
    counts: Option<Vec<usize>>,
    densities: Vec<Option<Density>>,
    rounds: usize,
    per_cell: usize,
    initial: Option<Arc<Placed>>,
}

impl Classes {
    /// Classes of `radii` (class `i`'s own radius `r_ii`), their cross radii by `cross`.
    ///
    /// ```
    /// use poisson_core::classes::{ClassRule, Classes, Cross};
    /// let c = Classes::new(vec![0.02, 0.01], Cross::Rule(ClassRule::Optimal)).unwrap();
    /// assert_eq!(c.len(), 2);
    /// assert!(Classes::new(vec![0.02, -1.0], Cross::Rule(ClassRule::Uniform)).is_err());
    /// ```
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `classes` (no class, more than [`MAX_CLASSES`], a radius
    /// not finite and > 0) or `class_rule` (a matrix of another size, or whose diagonal is
    /// not `radii`).
    pub fn new(radii: Vec<f64>, cross: Cross) -> Result<Self> {
        // The rule's checks of the radii, in any dimension.
        RMatrix::from_rule(1, &radii, ClassRule::Uniform)?;
        if radii.len() > MAX_CLASSES {
            return Err(Error::parameter_error(
                "classes",
                format!("must be at most {MAX_CLASSES}, got {}", radii.len()),
            ));
        }
        if let Cross::Matrix(m) = &cross {
            if m.classes() != radii.len() {
                return Err(Error::parameter_error(
                    "class_rule",
                    format!(
                        "the matrix has {} classes but {} radii were given",
                        m.classes(),
                        radii.len()
                    ),
                ));
            }
            if let Some(i) = (0..radii.len()).find(|&i| m.get(i, i) != radii[i]) {
                return Err(Error::parameter_error(
                    "class_rule",
                    format!(
                        "the matrix's diagonal is each class's radius: r[{i}][{i}] = {} but \
                         class {i} has radius {}",
                        m.get(i, i),
                        radii[i]
                    ),
                ));
            }
        }
        Ok(Self {
            radii,
            cross,
            counts: None,
            densities: Vec::new(),
            rounds: DEFAULT_ROUNDS,
            per_cell: DEFAULT_PER_CELL,
            initial: None,
        })
    }

    /// Exactly `counts[i]` samples of class `i`: the radii are searched (their ratios and the
    /// rule kept, or the matrix scaled as one), the values given being the first guess.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `class_count`: not one a class, or a count of 0.
    pub fn with_counts(mut self, counts: Vec<usize>) -> Result<Self> {
        self.one_a_class("class_count", "count", counts.len())?;
        if let Some(i) = counts.iter().position(|&n| n == 0) {
            return Err(Error::parameter_error(
                "class_count",
                format!("each count must be at least 1, got 0 for class {i}"),
            ));
        }
        self.counts = Some(counts);
        Ok(self)
    }

    /// A density per class (`None`: uniform): the map of each gives the scale of the class's
    /// radii at a point, in `(0, 1]` (`r_min` the scale where the value is 0, `r_max` 1).
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `class_density`: not one a class, or a map whose scales
    /// leave `(0, 1]`.
    pub fn with_densities(mut self, densities: Vec<Option<Density>>) -> Result<Self> {
        self.one_a_class("class_density", "density", densities.len())?;
        for (i, d) in densities.iter().enumerate() {
            let Some(d) = d else { continue };
            let (lo, hi) = (d.map.r_min.min(d.map.r_max), d.map.r_min.max(d.map.r_max));
            if !(lo > 0.0 && hi <= 1.0 && d.map.gamma.is_finite() && d.map.gamma > 0.0) {
                return Err(Error::parameter_error(
                    "class_density",
                    format!(
                        "class {i}: the scales must lie in (0, 1] and gamma be > 0, got \
                         {}..{} and gamma {}",
                        d.map.r_min, d.map.r_max, d.map.gamma
                    ),
                ));
            }
        }
        self.densities = if densities.iter().all(Option::is_none) {
            Vec::new()
        } else {
            densities
        };
        Ok(self)
    }

    /// With `rounds` rounds of candidates and `per_cell` candidates an empty cell a round.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `rounds` or `per_cell` for 0, or more than 64 and 255.
    pub fn with_rounds(mut self, rounds: usize, per_cell: usize) -> Result<Self> {
        if !(1..=64).contains(&rounds) {
            return Err(Error::parameter_error(
                "rounds",
                format!("must be 1 to 64, got {rounds}"),
            ));
        }
        if !(1..=255).contains(&per_cell) {
            return Err(Error::parameter_error(
                "per_cell",
                format!("must be 1 to 255, got {per_cell}"),
            ));
        }
        self.rounds = rounds;
        self.per_cell = per_cell;
        Ok(self)
    }

    /// [`Error::Parameter`] naming `name` unless `got` (of `what`) is one a class.
    fn one_a_class(&self, name: &'static str, what: &str, got: usize) -> Result<()> {
        if got == self.radii.len() {
            return Ok(());
        }
        Err(Error::parameter_error(
            name,
            format!(
                "must be one {what} a class ({} classes), got {got}",
                self.radii.len()
            ),
        ))
    }

    /// Classes.
    #[must_use]
    pub fn len(&self) -> usize {
        self.radii.len()
    }

    /// Whether there is no class (never: [`Classes::new`] refuses none).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.radii.is_empty()
    }

    /// Each class's own radius.
    #[must_use]
    pub fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// How the cross radii are given.
    #[must_use]
    pub fn cross(&self) -> &Cross {
        &self.cross
    }

    /// The exact counts asked for, if any.
    #[must_use]
    pub fn counts(&self) -> Option<&[usize]> {
        self.counts.as_deref()
    }

    /// The densities, one a class (empty: none).
    #[must_use]
    pub fn densities(&self) -> &[Option<Density>] {
        &self.densities
    }

    /// Points already placed, each of its class: first in the output, unchanged, kept at
    /// their radii from every new sample (their own close pairs are theirs), and counted in
    /// their class's count.
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `initial`: not one class a point, or a class past the
    /// classes.
    pub fn with_initial(mut self, placed: Placed) -> Result<Self> {
        if placed.class.len() != placed.set.len() {
            return Err(Error::parameter_error(
                "initial",
                format!(
                    "needs one class a point: {} points, {} classes",
                    placed.set.len(),
                    placed.class.len()
                ),
            ));
        }
        if let Some(&c) = placed
            .class
            .iter()
            .find(|&&c| c as usize >= self.radii.len())
        {
            return Err(Error::parameter_error(
                "initial",
                format!(
                    "holds class {c}, but there are {} classes",
                    self.radii.len()
                ),
            ));
        }
        self.initial = Some(Arc::new(placed));
        Ok(self)
    }

    /// The points already placed, if any.
    #[must_use]
    pub fn initial(&self) -> Option<&Arc<Placed>> {
        self.initial.as_ref()
    }

    /// Rounds of candidates and candidates an empty cell a round.
    #[must_use]
    pub fn rounds(&self) -> (usize, usize) {
        (self.rounds, self.per_cell)
    }

    /// The least scale any density gives (1 without densities).
    #[must_use]
    pub fn least_scale(&self) -> f64 {
        self.densities
            .iter()
            .flatten()
            .map(|d| d.map.r_min.min(d.map.r_max))
            .fold(1.0, f64::min)
    }

    /// The matrix in `dim` dimensions for the classes' radii scaled, class by class, by
    /// `scale` (all 1: the radii given). A given matrix is scaled by `scale[0]` as one.
    ///
    /// # Errors
    /// [`RMatrix::from_rule`]'s and [`RMatrix::from_rows`]'s.
    pub fn matrix(&self, dim: usize, scale: &[f64]) -> Result<RMatrix> {
        match &self.cross {
            Cross::Rule(rule) => {
                let radii: Vec<f64> = self.radii.iter().zip(scale).map(|(r, s)| r * s).collect();
                RMatrix::from_rule(dim, &radii, *rule)
            }
            Cross::Matrix(m) => {
                let n = m.classes();
                let rows: Vec<Vec<f64>> = (0..n)
                    .map(|i| (0..n).map(|j| m.get(i, j) * scale[0]).collect())
                    .collect();
                RMatrix::from_rows(&rows)
            }
        }
    }
}
