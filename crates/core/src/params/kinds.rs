//! The small parts of a run's description: the built-in shapes by name, and what a run may
//! use (memory, threads, tile size), none of which changes the set.

use crate::limits::{DEFAULT_MEMORY_BUDGET, DEFAULT_TILE_SAMPLES};
use poisson_geom::error::{Error, Result};

/// The built-in shapes, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum ShapeKind {
    /// The box given by the bounds.
    #[default]
    Box,
    /// The ball inscribed in the bounds.
    Ball,
    /// The polygon of [`Params::polygon`](crate::Params::polygon) (2D).
    Polygon,
}

impl ShapeKind {
    /// The shape's name, as `FromStr` reads it first: `box`, `ball` or `polygon`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Box => "box",
            Self::Ball => "ball",
            Self::Polygon => "polygon",
        }
    }
}

impl core::str::FromStr for ShapeKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "box" | "rectangle" | "rect" => Ok(Self::Box),
            "ball" | "circle" | "sphere" => Ok(Self::Ball),
            "polygon" => Ok(Self::Polygon),
            _ => Err(Error::parameter_error(
                "shape",
                format!("must be box, ball or polygon, got {s:?}"),
            )),
        }
    }
}

/// What a run may use; none of it changes the set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Resources {
    /// Memory budget in bytes.
    pub memory_budget: u64,
    /// Threads (0: every core); the set does not depend on it.
    pub threads: usize,
    /// Expected samples per tile of a tiled run ([`Sampler::with_tile_size`](crate::Sampler::with_tile_size)).
    pub tile_size: usize,
}

impl Default for Resources {
    /// [`DEFAULT_MEMORY_BUDGET`], every core, [`DEFAULT_TILE_SAMPLES`].
    fn default() -> Self {
        Self {
            memory_budget: DEFAULT_MEMORY_BUDGET,
            threads: 0,
            tile_size: DEFAULT_TILE_SAMPLES,
        }
    }
}
