//! Blue-noise textures: void-and-cluster masks (Ulichney 1993) in 1D, 2D and 3D, and
//! spatiotemporal masks (Wolfe et al. 2022), toroidal so they tile, as exact rank
//! permutations; and ordered dithering with a mask.
//!
//! ```
//! use poisson_noise::{Kind, Settings, generate};
//! let settings = Settings::new(&[16, 16], Kind::VoidCluster)?.with_seed(3);
//! let mask = generate(&settings, 1)?;
//! let mut seen = vec![false; 256];
//! for &r in mask.ranks() {
//!     assert!(!seen[r as usize]);
//!     seen[r as usize] = true;
//! }
//! # Ok::<(), poisson_noise::NoiseError>(())
//! ```

mod dither;
mod error;
mod field;
mod kernel;
mod make;
mod mask;
mod plan;
mod rank;
mod settings;
mod shape;
mod vector;

pub use dither::{Grey, Thresholds, check_dither, dither, dither_pixel};
pub use error::{NoiseError, Result};
pub use make::{generate, generate_channels};
pub use mask::Mask;
pub use plan::{Plan, Reach, Tap};
pub use settings::{Kind, Settings};
pub use shape::Shape;
pub use vector::{DEFAULT_SWEEPS, VectorMask, generate_vectors, vector_energy};

/// The most pixels a mask holds (the tie-break priority takes 24 bits of a key).
pub const MAX_PIXELS: usize = 1 << field::PRIO_BITS;

/// The largest sigma, spatial or temporal (a kernel of 97 pixels a side).
pub const MAX_SIGMA: f64 = 16.0;

/// Ulichney's sigma, the default: 1.5 pixels.
pub const DEFAULT_SIGMA: f64 = 1.5;
