//! # poisson-relax: blue noise past Poisson disk, by relaxing a set on the cell grid
//!
//! Gaussian blue noise (Ahmed, Ren and Wonka, ACM TOG 41(6), 2022) with the kernel cut at
//! 4.5 sigmas, so an iteration reads each point's neighbouring cells only and costs O(N);
//! periodic and walled axes (a wall is a mirror, so a box neither piles up nor empties along
//! its walls); any dimension; the same bytes on any thread count; and a **spacing
//! guarantee**: with a radius to keep, pairs nearer than it are pushed apart after the run
//! until none is, by the exact f64 test every other set passes. Its one step is
//! [`gbn::gbn_step`], the CPU twin of the compute shader's entry point of that name: both
//! run on the fixed-point [`Plan`], so the GPU gives the CPU's bytes.
//!
//! ```
//! use poisson_relax::{Bounds, Relax, relax};
//! // A jittered 16x16 grid on the unit torus, relaxed.
//! let mut pts: Vec<f64> = (0..256)
//!     .flat_map(|i| {
//!         let (x, y) = ((i % 16) as f64, (i / 16) as f64);
//!         [(x + 0.3 + 0.4 * ((i * 7 % 5) as f64 / 5.0)) / 16.0, (y + 0.5) / 16.0]
//!     })
//!     .collect();
//! let bounds = Bounds::unit(2, true);
//! let done = relax(&mut pts, &bounds, &Relax::new().with_iterations(20).with_keep_radius(Some(0.04)), &mut |_, _| {}).unwrap();
//! assert_eq!(poisson_relax::pairs_nearer(&pts, &bounds, 0.04), 0);
//! assert!(done.energy.last() < done.energy.first());
//! ```

mod adaptive;
mod bounds;
pub mod gbn;
mod grid;
mod keep;
mod lloyd;
mod options;
pub mod plan;
mod session;
pub mod stipple;

pub use adaptive::relax_field;
pub use bounds::{Bounds, MAX_DIM};
pub use keep::{Field, pairs_nearer};
pub use options::{
    DEFAULT_ITERATIONS, DEFAULT_SIGMA, DEFAULT_STEP, KEEP_ROUNDS, MAX_ITERATIONS, MAX_STEP, Method,
    Relax, Relaxed,
};
use options::{check, lloyd_dims, resolve};
pub use plan::{GPU_MAX_DIM, Plan};
use poisson_geom::error::Result;
pub use session::Session;

/// The iterations of a run on the lattice: given the plan, the positions (moved in place),
/// the number of iterations and a progress callback, it returns the energy before each
/// iteration and after the last. [`iterate`] is the CPU's; `poisson-gpu` has the device's.
pub type Engine<'a> =
    dyn FnMut(&Plan, &mut Vec<i32>, usize, &mut dyn FnMut(usize, f64)) -> Result<Vec<f64>> + 'a;

/// `iterations` steps of [`gbn::gbn_step`] over `pos` on `threads` threads (0: every core),
/// calling `progress` with each finished iteration and its energy; returns the energy before
/// each iteration and after the last.
pub fn iterate(
    plan: &Plan,
    pos: &mut Vec<i32>,
    iterations: usize,
    threads: usize,
    progress: &mut dyn FnMut(usize, f64),
) -> Vec<f64> {
    let threads = resolve(threads);
    let mut energy = Vec::with_capacity(iterations + 1);
    // The positions a step before: none moved yet.
    let mut next = pos.clone();
    for it in 0..iterations {
        let e = plan.energy(gbn::gbn_step(plan, pos, &mut next, threads));
        energy.push(e);
        std::mem::swap(pos, &mut next);
        progress(it + 1, e);
    }
    // The energy after the last step, by one more pass whose positions are dropped.
    energy.push(plan.energy(gbn::gbn_step(plan, pos, &mut next, threads)));
    energy
}

/// Relaxes `points` (flat, `bounds.dim()` coordinates a point) in place on the CPU, calling
/// `progress` with each finished iteration and its energy.
///
/// # Errors
/// As [`relax_with`].
pub fn relax(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Relaxed> {
    let threads = options.threads;
    if options.method == Method::Lloyd {
        return relax_lloyd(points, bounds, options, progress);
    }
    relax_with(
        points,
        bounds,
        options,
        progress,
        &mut |plan, pos, its, progress| Ok(iterate(plan, pos, its, threads, progress)),
    )
}

/// [`Method::Lloyd`]'s run: checks, the steps, the kept radius.
fn relax_lloyd(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
) -> Result<Relaxed> {
    let n = check(points, bounds, options)?;
    let dim = bounds.dim();
    lloyd_dims(dim)?;
    let threads = resolve(options.threads);
    let mut energy = Vec::with_capacity(options.iterations + 1);
    let mut next = vec![0.0; points.len()];
    for it in 0..options.iterations {
        let e = lloyd::lloyd_step(points, bounds, threads, &mut next);
        energy.push(e);
        points.copy_from_slice(&next);
        progress(it + 1, e);
    }
    energy.push(lloyd::lloyd_step(points, bounds, threads, &mut next));
    let keep_rounds = match options.keep_radius {
        Some(r) => keep::keep_radius(points, bounds, r, KEEP_ROUNDS)?,
        None => 0,
    };
    Ok(Relaxed {
        energy,
        sigma: (bounds.volume() / n.max(1) as f64).powf(1.0 / dim as f64),
        keep_rounds,
    })
}

/// Relaxes `points` (flat, `bounds.dim()` coordinates a point) in place, the iterations run
/// by `engine`, calling `progress` with each finished iteration and its energy: checks the
/// options and the points, puts them on the lattice ([`Plan`]), runs the engine, brings them
/// back and keeps the radius. Every front end and device relaxes through here.
///
/// # Errors
/// [`poisson_geom::error::Error::Parameter`] for bad options (`iterations`, `sigma`, `step`, `keep_radius`), points
/// that are not whole, finite or inside `bounds` (`points`; a point on an upper bound is
/// taken), a radius the set cannot keep, and the engine's errors.
pub fn relax_with(
    points: &mut [f64],
    bounds: &Bounds,
    options: &Relax,
    progress: &mut dyn FnMut(usize, f64),
    engine: &mut Engine<'_>,
) -> Result<Relaxed> {
    let (plan, sigma) = gbn::plan_for(points, bounds, options)?;
    let mut pos = plan.to_lattice(points);
    let energy = engine(&plan, &mut pos, options.iterations, progress)?;
    plan.from_lattice(&pos, points);
    let keep_rounds = match options.keep_radius {
        Some(r) => keep::keep_radius(points, bounds, r, KEEP_ROUNDS)?,
        None => 0,
    };
    Ok(Relaxed {
        energy,
        sigma,
        keep_rounds,
    })
}
