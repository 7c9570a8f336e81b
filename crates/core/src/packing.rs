//! Packing: the densest known packing of equal balls, the largest radius a count of points can
//! have in a volume (the sampler's first guess for a count, and the denominator of rho), and a
//! set's bounding box; they live in `poisson_geom::packing`, re-exported here.

pub use poisson_geom::packing::{bounding_box, packing_density, r_max};
