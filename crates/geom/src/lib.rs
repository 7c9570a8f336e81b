//! # poisson-geom: the geometry a sampler works in, with no sampler in it
//!
//! What `poisson-core`'s samplers and `poisson-noise`'s masks stand on, and nothing that
//! samples: the domains ([`domain`]: `Aabb`, `Ball`, `Shape` and the `Domain` trait), exact
//! polygons with holes ([`polygon`]: containment and edges by exact orientation predicates),
//! triangle meshes with their closest points ([`mesh`]), the error type whose every variant
//! names its parameter ([`error`]), radius fields, the minimum distance as a function of
//! position ([`field`]: pictures' luminance, gradients, closures), the random stream ([`rng`]: xoshiro256++, Lemire's
//! bounded integers), point sets ([`pointset`]) and the densest packings ([`packing`]), the
//! cells that index polygons and meshes ([`cells`]) and the range of scales a distance test
//! keeps exact ([`scale`]), and short pen paths through a set ([`tour`]). `poisson-core` re-exports each at its root, so `poisson_core::Aabb`
//! and `poisson_geom::domain::Aabb` are one type.
//!
//! ```
//! use poisson_geom::domain::{Aabb, Domain};
//! let b = Aabb::new([0.0, 0.0], [2.0, 1.0]);
//! assert_eq!(b.volume(), 2.0);
//! assert!(b.contains(&[1.5, 0.5]));
//! ```

pub mod cells;
pub mod domain;
pub mod error;
pub mod field;
pub mod mesh;
pub mod packing;
pub mod pointset;
pub mod polygon;
pub mod rng;
pub mod scale;
pub mod tour;

pub use error::{Error, Result};
