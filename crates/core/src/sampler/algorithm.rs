//! The algorithms that propose candidates, by name.

use poisson_geom::error::{Error, Result};

/// How candidates are proposed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Algorithm {
    /// Bridson 2007: k candidates uniform over the volume of the shell r..2r around a random
    /// active sample.
    #[default]
    Bridson,
    /// M. Roberts 2019: k candidates on the sphere of radius r(1 + eps), evenly spaced in angle
    /// in 2D (random directions elsewhere). Denser and faster than the classic shell.
    Surface,
    /// Plain dart throwing over the bounding box: the baseline. Stops after
    /// `DART_FAILS_PER_K * k` consecutive rejections.
    Dart,
    /// Bridson, then every remaining gap found and filled (after Ebeida et al. 2011): the
    /// uncovered grid cells are subdivided until no point of the domain is farther than r from
    /// a sample. Dimensions 1 to [`MAXIMAL_MAX_DIM`](crate::limits::MAXIMAL_MAX_DIM).
    Maximal,
    /// Exact and maximal by phase groups on an integer lattice, made for compute shaders
    /// ([`phases`](crate::phases), Wei 2008 and Ebeida et al. 2012); its twin runs on the GPU
    /// with the same output. Boxes (periodic axes too) in 1 to 3 dimensions; `k` is unused.
    Phases,
}

impl Algorithm {
    /// Every algorithm, in a stable order.
    pub const ALL: [Self; 5] = [
        Self::Bridson,
        Self::Surface,
        Self::Dart,
        Self::Maximal,
        Self::Phases,
    ];

    /// The algorithms grown by Bridson's machinery, which take every option (shapes, fields,
    /// counts, initial points) in any dimension ([`Algorithm::Maximal`] up to
    /// [`MAXIMAL_MAX_DIM`](crate::limits::MAXIMAL_MAX_DIM)).
    pub const GROWTH: [Self; 4] = [Self::Bridson, Self::Surface, Self::Dart, Self::Maximal];

    /// The name used on the command line.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Bridson => "bridson",
            Self::Surface => "surface",
            Self::Dart => "dart",
            Self::Maximal => "maximal",
            Self::Phases => "phases",
        }
    }
}

impl core::str::FromStr for Algorithm {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| {
                Error::parameter_error(
                    "algorithm",
                    format!("must be one of bridson, surface, dart, maximal, phases, got {s:?}"),
                )
            })
    }
}

impl core::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}
