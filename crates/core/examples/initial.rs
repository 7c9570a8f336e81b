//! Issue 30's initial-points figure: `N` initial points (default 100,000) scattered over the
//! unit square, then Bridson at r = 0.0008 around them (about 1.1M samples in all), on 1 and
//! on 2 threads, alternated, medians of `REPS` runs; the sets' FNV-1a hashes must agree.
//!
//! `cargo run --release -p poisson-core --example initial [REPS] [N]` (defaults 3, 100000).

use poisson_core::{Rng, Sampler};

mod common;
use common::{Timed, arg};

fn main() {
    let (reps, n) = (arg(1, 3usize), arg(2, 100_000usize));
    let mut rng = Rng::new(5);
    let init: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let s = Sampler::<2>::new(0.0008).with_initial(init);
    let timed = Timed::of(reps, |threads| {
        s.clone().with_threads(threads).generate().expect("run")
    });
    println!("{n} initial points, r=0.0008: {}", timed.line());
}
