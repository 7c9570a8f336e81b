//! A point set of a dimension known only at run time, stored flat.

use crate::error::{Error, Result};

/// Points of a runtime dimension, stored flat.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PointSet {
    /// Coordinates per point.
    pub dim: usize,
    /// `len() * dim` coordinates, point after point.
    pub coords: Vec<f64>,
}

impl PointSet {
    /// A set from flat coordinates.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] when the length is not a multiple of `dim`, and
    /// [`Error::InvalidDimension`] for `dim == 0`.
    pub fn new(dim: usize, coords: Vec<f64>) -> Result<Self> {
        if dim == 0 {
            return Err(Error::InvalidDimension {
                got: 0,
                max: usize::MAX,
            });
        }
        if !coords.len().is_multiple_of(dim) {
            return Err(Error::DimensionMismatch {
                what: "coordinates",
                expected: dim,
                got: coords.len() % dim,
            });
        }
        Ok(Self { dim, coords })
    }

    /// From const-generic points.
    #[must_use]
    pub fn from_points<const N: usize>(points: &[[f64; N]]) -> Self {
        Self {
            dim: N,
            coords: points.iter().flatten().copied().collect(),
        }
    }

    /// Number of points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.coords.len().checked_div(self.dim).unwrap_or(0)
    }

    /// Whether there are no points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.coords.is_empty()
    }

    /// The `i`-th point, if there is one.
    #[must_use]
    pub fn point(&self, i: usize) -> Option<&[f64]> {
        self.coords.get(i * self.dim..(i + 1) * self.dim)
    }

    /// The smallest box holding every point, per axis (see [`crate::packing::bounding_box`]).
    #[must_use]
    pub fn bounding_box(&self) -> Vec<(f64, f64)> {
        crate::packing::bounding_box(&self.coords, self.dim)
    }

    /// Iterates over the points.
    pub fn iter(&self) -> impl Iterator<Item = &[f64]> {
        self.coords.chunks_exact(self.dim.max(1))
    }
}
