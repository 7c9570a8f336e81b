//! # poisson-measure: every measure of a point set, exact distances to PSA's spectrum
//!
//! Every measure of a point set, for sets from `poisson-core` or read from a file: the exact
//! minimum distance, close pairs, rho and coverage in any dimension ([`min_distance`], ...), the
//! exact 2D covering radius in a box, a ball or a polygon ([`covering_radius_2d`]), the
//! `stats` summary ([`stats()`]) and its out-of-core twin over a `.npy` larger than memory
//! ([`stats_npy_file`]), the fidelity of a set to a radius field ([`FieldStats`]), the
//! marginal periodogram that detects tile seams ([`marginal_periodogram`]), PSA's spectral
//! analysis ([`psa`]) over the CPU periodogram ([`spectrum`], the twin of the shader that
//! `poisson-gpu` drives), and the reference sets blue noise is compared with ([`mod@reference`]:
//! random, jittered, Owen-scrambled Sobol). No GPU
//! dependency: a Python build or a CI job measures without wgpu.
//!
//! ```
//! use poisson_core::Sampler;
//! let pts = Sampler::<2>::new(0.05).with_seed(1).generate().unwrap();
//! let flat: Vec<f64> = pts.iter().flatten().copied().collect();
//! assert!(poisson_measure::min_distance(&flat, 2, None).unwrap() >= 0.05);
//! ```

mod bands;
mod classes;
mod cover;
mod field_stats;
pub mod mask;
mod mesh;
mod metrics;
mod patches;
pub mod psa;
pub mod reference;
mod seams;
pub mod spectrum;
mod stats;

pub use bands::{
    BandPart, BandWalk, band_edges, band_of, measure_band, merge_bands, stats_npy_file, wider_halo,
};
pub use classes::{ClassStats, class_stats};
pub use cover::{covering_radius_2d, covering_radius_polygon};
pub use field_stats::FieldStats;
pub use mesh::{MeshStats, mesh_stats};
pub use metrics::{Coverage, Periodic, count_close_pairs, coverage, median, min_distance, rho};
pub use patches::{PatchFit, inverse_square, patch_fit};
pub use seams::marginal_periodogram;
pub use stats::{Stats, stats};
