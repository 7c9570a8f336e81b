//! The one dimension dispatch: a dimension known at run time becomes the const generic `N`.

use crate::limits::MAX_DIM;
use poisson_geom::error::{Error, Result};

/// Work that needs a runtime dimension as a constant: [`WithDim::run`] with `N = dim`, through
/// [`with_dim`].
pub trait WithDim {
    /// What the work returns.
    type Output;
    /// Does the work in `N` dimensions.
    fn run<const N: usize>(self) -> Self::Output;
}

/// The one dimension dispatch: runs `work` with `N = dim` (1..=[`MAX_DIM`]). Every runtime
/// dimension (the sampler's [`Params::build`](crate::Params::build), the measures of a field set) goes through it.
///
/// # Errors
/// [`Error::InvalidDimension`] outside 1..=[`MAX_DIM`].
pub fn with_dim<W: WithDim>(dim: usize, work: W) -> Result<W::Output> {
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match dim {
                $($n => Ok(work.run::<$n>()),)*
                got => Err(Error::InvalidDimension { got, max: MAX_DIM }),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12)
}
