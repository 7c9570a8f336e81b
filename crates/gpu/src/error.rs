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
        /// ` matching "NAME"` when `--adapter` was given.
        wanted: String,
        /// The adapters seen, or "none".
        found: String,
    },
    /// The device could not be created.
    #[error("could not open the GPU device: {0}")]
    Device(String),
    /// The output size is zero or larger than the device allows.
    #[error("--size must be between 1x1 and {max}x{max} on this adapter, got {width}x{height}")]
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
    /// Bad options (axes out of range, a set that is not 2D, ...).
    #[error("{0}")]
    Invalid(String),
    /// Reading results back failed.
    #[error("GPU readback failed: {0}")]
    Readback(String),
}

/// `Result` with [`GpuError`].
pub type Result<T> = core::result::Result<T, GpuError>;
