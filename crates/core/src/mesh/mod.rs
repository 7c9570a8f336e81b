//! Triangle meshes as sampling domains: Poisson-disk sets on a surface in 3D, with the
//! Euclidean rule `|p - q| >= r` exactly (so both sides of a thin fold keep their distance),
//! each sample carrying its triangle and barycentric coordinates. The mesh itself
//! ([`Mesh`]) is `poisson_geom::mesh::Mesh`; this module samples it.
//!
//! ```
//! use poisson_core::{Params, Spacing, mesh::{Mesh, MeshSampler}};
//! // A unit square made of two triangles.
//! let mesh = Mesh::new(
//!     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
//!     vec![[0, 1, 2], [0, 2, 3]],
//! )
//! .unwrap();
//! let params = Params::surface(Spacing::Radius(0.05)).with_seed(7);
//! let set = MeshSampler::new(&mesh, &params).unwrap().generate().unwrap();
//! assert!(set.points.len() > 200);
//! assert_eq!(set.faces.len(), set.points.len());
//! ```

mod cells;
mod count;
mod density;
mod maximal;
mod reroll;
mod rule;
mod sample;
mod seed;
mod set;

pub use density::{MAX_WEIGHT_RATIO, curvature_radii, face_radii, picture_radii};
pub use sample::{DEFAULT_DARTS_PER_SAMPLE, MeshSampler, MeshSamples, SurfaceFn};

pub use poisson_geom::mesh::Mesh;
