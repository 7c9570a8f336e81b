//! What a mask is made from: its kind, size, sigmas and seed.

use crate::error::{NoiseError, Result};
use crate::shape::Shape;

/// Which mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Void-and-cluster over every axis: a 1D, 2D or 3D blue-noise mask (in 3D, blue as a
    /// volume; its slices are not each a 2D mask).
    VoidCluster,
    /// A spatiotemporal mask (3 axes: x, y, time): each slice a 2D blue-noise mask, each
    /// pixel's values over time a blue sequence.
    Stbn,
}

impl Kind {
    /// The kind's name as the command line spells it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::VoidCluster => "void-cluster",
            Self::Stbn => "stbn",
        }
    }
}

/// Everything a mask is made from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    pub(crate) shape: Shape,
    pub(crate) kind: Kind,
    pub(crate) sigma: f64,
    pub(crate) time_sigma: f64,
    pub(crate) seed: u64,
}

fn check_sigma(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 && value <= super::MAX_SIGMA {
        Ok(value)
    } else {
        Err(NoiseError::Sigma {
            name,
            value,
            max: super::MAX_SIGMA,
        })
    }
}

impl Settings {
    /// A mask of `size` pixels, sigma 1.5 in space and time, seed 0.
    ///
    /// # Errors
    /// As [`Shape::new`]; [`NoiseError::NeedsTime`] for [`Kind::Stbn`] without three axes.
    pub fn new(size: &[usize], kind: Kind) -> Result<Self> {
        let shape = Shape::new(size)?;
        if kind == Kind::Stbn && shape.axes() != 3 {
            return Err(NoiseError::NeedsTime(shape.to_string()));
        }
        Ok(Self {
            shape,
            kind,
            sigma: super::DEFAULT_SIGMA,
            time_sigma: super::DEFAULT_SIGMA,
            seed: 0,
        })
    }

    /// The spatial sigma of the energy kernel, in pixels.
    ///
    /// # Errors
    /// [`NoiseError::Sigma`] outside (0, [`MAX_SIGMA`](super::MAX_SIGMA)].
    pub fn with_sigma(mut self, sigma: f64) -> Result<Self> {
        self.sigma = check_sigma("sigma", sigma)?;
        Ok(self)
    }

    /// The temporal sigma of a spatiotemporal mask, in slices.
    ///
    /// # Errors
    /// [`NoiseError::Sigma`] outside (0, [`MAX_SIGMA`](super::MAX_SIGMA)].
    pub fn with_time_sigma(mut self, sigma: f64) -> Result<Self> {
        self.time_sigma = check_sigma("time_sigma", sigma)?;
        Ok(self)
    }

    /// The seed.
    #[must_use]
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// The seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The shape.
    #[must_use]
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// The kind.
    #[must_use]
    pub fn kind(&self) -> Kind {
        self.kind
    }
}
