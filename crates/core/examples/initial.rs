//! Issue 30's initial-points figure: `N` initial points (default 100,000) scattered over the
//! unit square, then Bridson at r = 0.0008 around them (about 1.1M samples in all), on 1 and
//! on 2 threads, alternated, medians of `REPS` runs; the sets' FNV-1a hashes must agree.
//!
//! `cargo run --release -p poisson-core --example initial [REPS] [N]` (defaults 3, 100000).

use poisson_core::{Rng, Sampler};
use std::time::Instant;

mod common;
use common::{hash, median};

fn main() {
    let arg = |i: usize, d: usize| {
        std::env::args()
            .nth(i)
            .and_then(|a| a.parse().ok())
            .unwrap_or(d)
    };
    let (reps, n) = (arg(1, 3), arg(2, 100_000));
    let mut rng = Rng::new(5);
    let init: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
    let s = Sampler::<2>::new(0.0008).with_initial(init);
    let mut times = [Vec::new(), Vec::new()];
    let mut hashes = [0u64; 2];
    let mut len = 0;
    for _ in 0..reps {
        for (k, threads) in [1usize, 2].into_iter().enumerate() {
            let t = Instant::now();
            let pts = s.clone().with_threads(threads).generate().expect("run");
            times[k].push(t.elapsed().as_secs_f64());
            hashes[k] = hash(&pts);
            len = pts.len();
        }
    }
    let (one, two) = (median(times[0].clone()), median(times[1].clone()));
    println!(
        "{n} initial points, r=0.0008: {len} samples; 1 thread {one:.3} s, 2 threads {two:.3} s, speed-up {:.2} (2 cores); hashes {:016x} {:016x} ({})",
        one / two,
        hashes[0],
        hashes[1],
        if hashes[0] == hashes[1] {
            "equal"
        } else {
            "DIFFER"
        }
    );
}
