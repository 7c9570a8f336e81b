//! The viewer's errors: what a run, a file or a panel's computation can fail with. Each reads
//! as the message the viewer shows.

/// What the viewer's work can fail with.
#[derive(Debug, thiserror::Error)]
pub enum ViewerError {
    /// The sampler's or a measure's error (a bad parameter, cancellation, ...).
    #[error(transparent)]
    Core(#[from] poisson_core::Error),
    /// The GPU's error (the spectrum panel on the GPU).
    #[error(transparent)]
    Gpu(#[from] poisson_gpu::GpuError),
    /// A blue-noise mask's settings.
    #[error(transparent)]
    Noise(#[from] poisson_noise::NoiseError),
    /// A file that could not be read: what it was for, its path and why.
    #[error("{what} {path:?}: {source}")]
    Read {
        /// What the file was for (`mask`, `picture`, `polygon`, `initial points`).
        what: &'static str,
        /// The path as given.
        path: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A file that was read but holds no valid content for its use.
    #[error("{prefix}{path:?}: {source}")]
    Content {
        /// Printed before the path (`initial points `, or nothing).
        prefix: &'static str,
        /// The path as given.
        path: String,
        /// What is wrong with it.
        #[source]
        source: Box<ViewerError>,
    },
    /// A built-in asset that does not exist.
    #[error("no built-in {what} {name:?}")]
    NoBuiltin {
        /// `mask` or `picture`.
        what: &'static str,
        /// The name asked for.
        name: String,
    },
    /// A picture density on a mesh whose file gives no UVs.
    #[error(
        "a picture on a mesh follows its UVs, and this mesh has none (OBJ vt, PLY s/t, glTF \
         TEXCOORD_0): choose the curvature or a gradient"
    )]
    NoUvs,
    /// A mask whose format cannot be guessed.
    #[error("mask: {0}")]
    MaskFormat(#[source] std::io::Error),
    /// A mask that does not decode.
    #[error("mask is not a readable image: {0}")]
    MaskImage(#[source] image::ImageError),
    /// A mask of no pixels or too many.
    #[error("mask must be between 1x1 and {max}x{max} pixels, got {width}x{height}")]
    MaskSize {
        /// The largest side accepted ([`MAX_MASK_SIDE`](crate::mask::MAX_MASK_SIDE)).
        max: u32,
        /// Its width in pixels.
        width: u32,
        /// Its height in pixels.
        height: u32,
    },
    /// A mask with no inside pixel.
    #[error("mask has no dark pixels: nothing to sample (dark, opaque pixels are inside)")]
    MaskEmpty,
    /// "Generate on the GPU" where it cannot run: no device, or a shape it does not take.
    #[error("generate on the GPU: {0}")]
    OnGpu(&'static str),
}

/// The viewer's results.
pub type Result<T> = core::result::Result<T, ViewerError>;

impl From<poisson_run::RunError> for ViewerError {
    /// A run's error as the viewer shows it: the parameters' and the device's as they are.
    fn from(e: poisson_run::RunError) -> Self {
        use poisson_run::RunError;
        match e {
            RunError::Core(e) => Self::Core(e),
            RunError::Open { error, .. } | RunError::Limits(error) | RunError::Gpu(error) => {
                Self::Gpu(error)
            }
            RunError::GpuAlgorithm(_) => Self::OnGpu("the GPU runs the phases algorithm only"),
            RunError::NoGpu => Self::OnGpu("this build has no GPU support"),
        }
    }
}
