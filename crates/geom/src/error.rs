//! The one error type of the sampling core.

use thiserror::Error;

/// Everything that can go wrong in `poisson-core`. Each variant names the parameter, the value
/// it got and what is allowed, so a message can be shown to a user as it is.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// The radius is NaN, infinite, zero or negative.
    #[error("radius must be a finite number > 0, got {0}")]
    InvalidRadius(f64),
    /// `k` (candidates per active sample) is zero.
    #[error("k must be at least 1, got {0}")]
    InvalidK(usize),
    /// A lower or upper bound is not finite, or an axis has `min >= max`.
    #[error("bounds on axis {axis} must be finite with min < max, got {min}:{max}")]
    InvalidBounds {
        /// The axis (0-based).
        axis: usize,
        /// The lower bound given.
        min: f64,
        /// The upper bound given.
        max: f64,
    },
    /// A ball's centre or radius is not finite, or the radius is not positive.
    #[error("ball must have a finite centre and a finite radius > 0, got radius {radius}")]
    InvalidBall {
        /// The ball radius given.
        radius: f64,
    },
    /// The number of coordinates does not match the dimension.
    #[error("dimension mismatch: {what} has {got} values, expected {expected}")]
    DimensionMismatch {
        /// What had the wrong length (for example "bounds").
        what: &'static str,
        /// The expected length (the dimension).
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The runtime dimension is outside what is compiled in.
    #[error("dimension must be between 1 and {max}, got {got}")]
    InvalidDimension {
        /// The dimension given.
        got: usize,
        /// The largest supported dimension.
        max: usize,
    },
    /// The algorithm does not support this dimension.
    #[error("algorithm {algorithm} supports dimensions 1 to {max}, got {got}")]
    AlgorithmDimension {
        /// The algorithm's name.
        algorithm: &'static str,
        /// The dimension given.
        got: usize,
        /// The largest dimension the algorithm supports.
        max: usize,
    },
    /// A value is finite but outside the range where squared distances stay normal f64
    /// numbers (below about 1e-154 they underflow, above about 1e154 they overflow).
    #[error(
        "{what} must be between {min:e} and {max:e} so that squared distances stay exact in \
         f64, got {value:e}"
    )]
    OutOfRange {
        /// What was out of range ("radius" or "bounds").
        what: &'static str,
        /// The value given (for bounds, the largest coordinate magnitude).
        value: f64,
        /// The smallest allowed.
        min: f64,
        /// The largest allowed.
        max: f64,
    },
    /// The operation does not support this input.
    #[error("{what} is not supported")]
    Unsupported {
        /// What was asked for.
        what: &'static str,
    },
    /// Periodic boundaries were asked for on a domain that is not a box.
    #[error("periodic boundaries need a box domain, got {shape}")]
    PeriodicNeedsBox {
        /// The shape given.
        shape: &'static str,
    },
    /// The run would need more memory than the budget allows.
    #[error(
        "radius {radius:e} is too small for this domain: the run needs {} ({what}), over the \
         memory budget of {} (memory_budget; raise it, or give a larger radius)",
        needs(*.needed_bytes),
        bytes(u128::from(*.budget_bytes))
    )]
    OverBudget {
        /// The radius given.
        radius: f64,
        /// Estimated bytes needed.
        needed_bytes: u128,
        /// The budget in bytes.
        budget_bytes: u64,
        /// What the memory is for.
        what: &'static str,
    },
    /// The coordinates are so large that f64 cannot resolve the radius there.
    #[error(
        "radius {radius:e} cannot be resolved at coordinates of magnitude {magnitude:e}: f64 \
         spacing there is {ulp:e}; the radius must be at least {min_radius:e} (4096 ulps)"
    )]
    Unresolvable {
        /// The radius given.
        radius: f64,
        /// The largest coordinate magnitude of the domain.
        magnitude: f64,
        /// The spacing of f64 values at that magnitude.
        ulp: f64,
        /// The smallest radius that can be used there.
        min_radius: f64,
    },
    /// No starting point inside the domain could be found.
    #[error("no point inside the domain was found in {tries} random tries: is the domain empty?")]
    EmptyDomain {
        /// How many random points were tried.
        tries: usize,
    },
    /// The run was cancelled through its cancellation flag.
    #[error("cancelled")]
    Cancelled,
    /// A point file could not be parsed.
    #[error("{0}")]
    Parse(String),
    /// A named parameter has a value that is not allowed (an unknown name, an empty list).
    #[error("{name} {message}")]
    Parameter {
        /// The parameter, as the library names it (see [`Error::parameter`]).
        name: &'static str,
        /// What is wrong, with the value and what is allowed; it follows the name.
        message: String,
    },
}

/// A byte count as people read it: `512 bytes`, `4 GiB`, `1.5 TiB`; past an exbibyte, "over
/// an EiB" (the estimate saturates there).
fn bytes(n: u128) -> String {
    const UNITS: [&str; 6] = ["KiB", "MiB", "GiB", "TiB", "PiB", "EiB"];
    if n < 1024 {
        return format!("{n} bytes");
    }
    let mut v = n as f64 / 1024.0;
    let mut unit = 0;
    while v >= 1024.0 && unit < UNITS.len() - 1 {
        v /= 1024.0;
        unit += 1;
    }
    if v >= 1024.0 {
        return "more than 1024 EiB".to_string();
    }
    let digits = usize::from(v < 10.0 && v.fract() != 0.0);
    format!("{v:.digits$} {}", UNITS[unit])
}

impl Error {
    /// The parameter this error is about, as the library names it: `radius`, `k`,
    /// `bounds`, `ball`, `dim`, `algorithm`, `periodic`, `domain` (the shape and its bounds
    /// together), `memory_budget`, `coordinates`, or the `name` of [`Error::Parameter`].
    /// `None` for errors that no one parameter causes (a cancelled run, a bad file).
    ///
    /// Front ends map these names to their own spelling (the CLI to its flags); when the
    /// message starts with the name, the name can be replaced by that spelling.
    #[must_use]
    pub fn parameter(&self) -> Option<&'static str> {
        Some(match self {
            Self::InvalidRadius(_) | Self::OverBudget { .. } | Self::Unresolvable { .. } => {
                "radius"
            }
            Self::InvalidK(_) => "k",
            Self::InvalidBounds { .. } => "bounds",
            Self::InvalidBall { .. } => "ball",
            Self::DimensionMismatch { what, .. } | Self::OutOfRange { what, .. } => what,
            Self::InvalidDimension { .. } => "dim",
            Self::AlgorithmDimension { .. } => "algorithm",
            Self::PeriodicNeedsBox { .. } => "periodic",
            Self::EmptyDomain { .. } => "domain",
            Self::Parameter { name, .. } => name,
            Self::Unsupported { .. } | Self::Cancelled | Self::Parse(_) => return None,
        })
    }

    /// An [`Error::Parameter`].
    #[must_use]
    pub fn parameter_error(name: &'static str, message: impl Into<String>) -> Self {
        Self::Parameter {
            name,
            message: message.into(),
        }
    }
}

/// `Result` with the core's [`Error`](enum@Error).
pub type Result<T> = core::result::Result<T, Error>;

/// A step that cannot fail (the uniform run's) is a step that fails with an [`Error`](enum@Error).
impl From<core::convert::Infallible> for Error {
    fn from(never: core::convert::Infallible) -> Self {
        match never {}
    }
}

/// An estimate of bytes needed: `about 6 TiB`, or `more than 1024 EiB` where it saturates.
fn needs(n: u128) -> String {
    let b = bytes(n);
    if b.starts_with("more") {
        b
    } else {
        format!("about {b}")
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn byte_counts_read_as_people_read_them() {
        assert_eq!(super::bytes(512), "512 bytes");
        assert_eq!(super::bytes(4 << 30), "4 GiB");
        assert_eq!(super::bytes(3 << 29), "1.5 GiB");
        assert_eq!(super::bytes(u128::MAX), "more than 1024 EiB");
        let e = super::Error::OverBudget {
            radius: 1e-9,
            needed_bytes: 6 << 40,
            budget_bytes: 4 << 30,
            what: "the grid",
        };
        assert_eq!(
            e.to_string(),
            "radius 1e-9 is too small for this domain: the run needs about 6 TiB (the grid), over \
             the memory budget of 4 GiB (memory_budget; raise it, or give a larger radius)"
        );
    }
}
