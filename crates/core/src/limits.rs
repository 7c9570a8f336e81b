//! The sampler's limits and defaults: the numbers a front end shows or checks against (k, the
//! memory budget, the tile size, the largest dimensions, the range of a radius).

use poisson_geom::error::{Error, Result};

/// The largest dimension [`Params::build`](crate::Params::build) serves.
pub const MAX_DIM: usize = 12;
/// Default number of candidates per active sample (Bridson 2007).
pub const DEFAULT_K: usize = 30;
/// Darts per sample placed at which a run on a mesh's surface stops unless told otherwise
/// (its `k`, [`Params::surface`](crate::Params::surface)). On a sphere of 1e5 triangles at
/// 9e4 samples (`cargo run --release -p poisson-core --example mesh`), 10 gives rho 0.695 and
/// a largest gap of 1.41 r in 0.17-0.32 s on one thread; 30 gives rho 0.732 and 1.23 r in
/// 0.52-1.1 s (two runs). Ten clears rho 0.65 with room, at a third of the cost.
pub const DEFAULT_DARTS_PER_SAMPLE: usize = 10;
/// The exponent a radius field's value is raised to unless another is given
/// ([`RadiusMap`](crate::field::RadiusMap): `r = r_min + (r_max - r_min) * v^gamma`).
pub use poisson_geom::field::DEFAULT_GAMMA;
/// Default memory budget for one run: 4 GiB.
pub const DEFAULT_MEMORY_BUDGET: u64 = 4 << 30;
/// The surface variant places candidates at `r * (1 + SURFACE_EPS)` (Roberts 2019).
pub const SURFACE_EPS: f64 = 1e-7;
/// Dart throwing stops after `DART_FAILS_PER_K * k` consecutive rejected darts.
pub const DART_FAILS_PER_K: usize = 64;
/// Default expected samples per tile of a tiled run ([`Sampler::with_tile_size`](crate::Sampler::with_tile_size)).
pub const DEFAULT_TILE_SAMPLES: usize = 4096;

/// The largest dimension [`Algorithm::Maximal`](crate::Algorithm::Maximal) runs in. A gap cube is only dropped once one
/// sample covers it, which needs ever smaller cubes as d grows: the cost over Bridson's time
/// is about 4x in 2D, 28x in 3D and 130x in 4D (`poisson-lab bench --dim D --algorithm
/// maximal`), so 5D and up are refused.
pub const MAXIMAL_MAX_DIM: usize = 4;

/// Counts from this many samples up stream ([`RunKind::CountStream`](crate::RunKind)):
/// the radius is searched on tiled runs that only count, and each tile of the final run
/// trims its share of the surplus; smaller counts are searched on whole runs and trimmed as
/// a whole ([`Sampler::with_count`](crate::Sampler::with_count)).
pub const STREAM_COUNT_FROM: usize = 1 << 21;

pub use poisson_geom::scale::{SCALE_MAX, SCALE_MIN};

/// Checks a radius: finite, positive, and within [`SCALE_MIN`]..=[`SCALE_MAX`].
///
/// # Errors
/// [`Error::InvalidRadius`] and [`Error::OutOfRange`].
pub fn check_radius(r: f64) -> Result<()> {
    if !(r.is_finite() && r > 0.0) {
        return Err(Error::InvalidRadius(r));
    }
    if !(SCALE_MIN..=SCALE_MAX).contains(&r) {
        return Err(Error::OutOfRange {
            what: "radius",
            value: r,
            min: SCALE_MIN,
            max: SCALE_MAX,
        });
    }
    Ok(())
}
