//! The one error type of the blue-noise library.

use thiserror::Error;

/// Everything that can go wrong making or using a mask. Each variant names the parameter, the
/// value it got and what is allowed, so its message can be shown to a user as it is.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NoiseError {
    /// The size has no axes, more than three, or an axis of length 0.
    #[error("size must have 1 to 3 axes, each at least 1 pixel, got {0}")]
    Size(String),
    /// The size holds more pixels than a mask may (its working set must fit in memory).
    #[error("size {size} holds {pixels} pixels; a mask holds at most {max} (2^24)")]
    TooLarge {
        /// The size, as `WxH[xD]`.
        size: String,
        /// Its pixel count.
        pixels: u128,
        /// The most pixels a mask may hold.
        max: usize,
    },
    /// A sigma is NaN, infinite, not positive or beyond the largest kernel.
    #[error("{name} must be a finite number > 0 and at most {max}, got {value}")]
    Sigma {
        /// Which sigma (`sigma` or `time-sigma`).
        name: &'static str,
        /// The value given.
        value: f64,
        /// The largest allowed.
        max: f64,
    },
    /// A spatiotemporal mask without a time axis.
    #[error("kind stbn needs a size WxHxDEPTH (two space axes and time), got {0}")]
    NeedsTime(String),
    /// A mask or picture whose size does not fit the operation.
    #[error("{what}: {detail}")]
    Mismatch {
        /// What did not fit (for example `mask`).
        what: &'static str,
        /// What was wrong and what is allowed.
        detail: String,
    },
    /// A level count outside 2..=256.
    #[error("levels must be between 2 and 256, got {0}")]
    Levels(u32),
}

impl NoiseError {
    /// The parameter the error is about, as the library names it (a front end spells it as
    /// its own flag or argument).
    #[must_use]
    pub fn parameter(&self) -> Option<&'static str> {
        Some(match self {
            Self::Size(_) | Self::TooLarge { .. } => "size",
            Self::Sigma { name, .. } => name,
            Self::NeedsTime(_) => "kind",
            Self::Mismatch { what, .. } => what,
            Self::Levels(_) => "levels",
        })
    }
}

/// The library's result type.
pub type Result<T> = std::result::Result<T, NoiseError>;
