//! The GPU layer's error type.

use thiserror::Error;

/// Everything that can go wrong in `poisson-gpu`.
#[derive(Debug, Error)]
pub enum GpuError {
    /// No adapter could be used; the message lists what was found and how to get one.
    #[error(
        "no usable GPU adapter{wanted}; found: {found}. For software rendering install Mesa's \
         Vulkan driver (Debian/Ubuntu: apt-get install mesa-vulkan-drivers libvulkan1), or set \
         WGPU_BACKEND=vulkan|gl"
    )]
    NoAdapter {
        /// ` matching "NAME"` when an adapter was asked for by name.
        wanted: String,
        /// The adapters seen, or "none".
        found: String,
    },
    /// The device could not be created.
    #[error("could not open the GPU device: {0}")]
    Device(String),
    /// The output size is zero or larger than the device allows.
    #[error("size must be between 1x1 and {max}x{max} on this adapter, got {width}x{height}")]
    InvalidSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// Largest side the adapter allows.
        max: u32,
    },
    /// The device rejected a command (a validation error).
    #[error("GPU validation error: {0}")]
    Validation(String),
    /// A named parameter has a value that is not allowed.
    #[error("{name} {message}")]
    Parameter {
        /// The parameter, as the library names it: `frequencies`, `axes`, `spp`, ...
        name: &'static str,
        /// What is wrong, with the value and what is allowed; it follows the name.
        message: String,
    },
    /// Bad input to a measure, as the core and `poisson-measure` report it (a frequency
    /// count, an empty set, bounds that do not hold the points).
    #[error(transparent)]
    Input(#[from] poisson_core::Error),
    /// Reading results back failed.
    #[error("GPU readback failed: {0}")]
    Readback(String),
}

impl GpuError {
    /// The parameter this error is about, as the library names it (`size`, `adapter`, or
    /// the `name` of [`GpuError::Parameter`]); `None` when no one parameter causes it.
    #[must_use]
    pub fn parameter(&self) -> Option<&'static str> {
        match self {
            Self::InvalidSize { .. } => Some("size"),
            Self::NoAdapter { wanted, .. } if !wanted.is_empty() => Some("adapter"),
            Self::Parameter { name, .. } => Some(name),
            Self::Input(e) => e.parameter(),
            _ => None,
        }
    }

    /// A [`GpuError::Parameter`].
    #[must_use]
    pub fn parameter_error(name: &'static str, message: impl Into<String>) -> Self {
        Self::Parameter {
            name,
            message: message.into(),
        }
    }
}

/// `Result` with [`GpuError`].
pub type Result<T> = core::result::Result<T, GpuError>;
