//! Issue 30's maximal-mode figure: a maximal set of the unit square at r (default 0.0008,
//! about 1.2M samples), tiled, on 1 and on 2 threads, alternated, medians of `REPS` runs;
//! the sets' FNV-1a hashes must agree, and the exact covering radius of the last set must
//! not exceed r.
//!
//! `cargo run --release -p poisson-core --example maximal [REPS] [R]` (defaults 3, 0.0008).

use poisson_core::{Aabb, Algorithm, Sampler, Shape};

mod common;
use common::{Timed, arg};

fn main() {
    let (reps, r) = (arg(1, 3usize), arg(2, 0.0008f64));
    let s = Sampler::<2>::new(r)
        .with_seed(1)
        .with_algorithm(Algorithm::Maximal);
    let timed = Timed::of(reps, |threads| {
        s.clone().with_threads(threads).generate().expect("run")
    });
    let flat: Vec<f64> = timed.sets[1].iter().flatten().copied().collect();
    let cover = poisson_measure::covering_radius_2d(&flat, &Shape::Box(Aabb::UNIT), [false; 2])
        .expect("cover");
    println!(
        "maximal, r={r}, tiles {:?}: {}; covering radius / r = {:.9}",
        s.tile_counts(),
        timed.line(),
        cover / r
    );
}
