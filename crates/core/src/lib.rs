//! # poisson-core: Poisson-disk sampling in any dimension, its domains, fields, counts, tiles
//!
//! Poisson-disk sampling after Robert Bridson, "Fast Poisson Disk Sampling in Arbitrary
//! Dimensions" (SIGGRAPH 2007 sketches): a background grid, an active list and `k` candidates
//! around a random active sample, O(N) in any dimension. Exact (no two samples closer than
//! the radius, checked with the same f64 arithmetic that accepted them), reproducible (the
//! same parameters and seed give bit-identical points on every platform), and free of GPU and
//! UI dependencies.
//!
//! ## The random stream
//!
//! A run draws from two xoshiro256++ generators ([`Rng`]), both fixed by the seed:
//! the main one (`Rng::new(seed)`) chooses the first sample, every parent (Lemire's
//! multiply-shift of one 64-bit draw), the surface variant's angles, the darts of dart
//! throwing and of gap filling; its first draw seeds the second, which gives the shell
//! offsets (up to 4D: 32 bits per coordinate, rejection from the cube in batches of 64
//! draws). Transcendental functions come from `libm` (std's are refused by clippy's
//! `disallowed-methods` in this crate). No hash-ordered container is iterated (the metrics
//! look cells up in a hash map but walk them in key order), so
//! the same parameters and seed give the same bits on every platform; the golden hashes in
//! `tests/properties.rs` change only with a deliberate change of the stream, noted in the
//! changelog.
//!
//! ```
//! use poisson_core::{Algorithm, Sampler};
//! let points: Vec<[f64; 3]> = Sampler::<3>::new(0.1)
//!     .with_box([-1.0, 0.0, 0.0], [1.0, 1.0, 0.5])
//!     .with_algorithm(Algorithm::Surface)
//!     .with_seed(42)
//!     .generate()
//!     .unwrap();
//! assert!(!points.is_empty());
//! ```

mod achieved;
pub mod classes;
mod dispatch;
mod eliminate;
mod grid;
pub mod limits;
pub mod mesh;
pub mod mri;
pub mod packing;
mod parallel;
mod params;
pub mod phases;
mod runtime;
mod sampler;
mod spacing;
pub mod tiles;

/// Radius fields (in poisson-geom: they need no sampler), at the path they have always had.
pub use poisson_geom::field;
/// Short pen paths through a set (in poisson-geom: they need no sampler).
pub use poisson_geom::tour;

pub use achieved::Achieved;
pub use dispatch::{WithDim, with_dim};
pub use params::{Params, Resources, ShapeKind};
pub use poisson_geom::cells::ulp;
pub use poisson_geom::domain::{Aabb, Ball, Domain, Shape, unit_ball_volume};
pub use poisson_geom::error::{Error, Result};
pub use poisson_geom::pointset::PointSet;
pub use poisson_geom::polygon::Polygon;
pub use poisson_geom::rng::Rng;
pub use runtime::{AnySampler, FieldGrid, FlatSamples};
pub use sampler::{Algorithm, Counted, Levels, Progress, RunKind, Sampler, Samples};
pub use spacing::Spacing;
