//! Seconds an iteration of `relax`: `cargo run --release -p poisson-relax --example speed --
//! N ITERATIONS THREADS [METHOD [DIM]]` (defaults 1e6, 10, every core, gbn, 2; `lloyd` for
//! Lloyd's) on a periodic Poisson set of N points (the core's, exact count); prints the median
//! of three runs.

use poisson_core::{Params, Spacing};
use poisson_relax::{Bounds, Method, Relax, relax};
use std::time::Instant;

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let n = args.first().copied().unwrap_or(1_000_000);
    let iterations = args.get(1).copied().unwrap_or(10);
    let threads = args.get(2).copied().unwrap_or(0);
    let method: Method = std::env::args()
        .nth(4)
        .map_or(Ok(Method::Gbn), |m| m.parse())
        .expect("METHOD is gbn or lloyd");
    let dim = args.get(3).copied().unwrap_or(2);
    let start = Params::new(dim, Spacing::Count(n))
        .with_periodic(true)
        .with_seed(1)
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .expect("a Poisson set")
        .coords;
    let bounds = Bounds::unit(dim, true);
    let options = Relax::new()
        .with_method(method)
        .with_iterations(iterations)
        .with_threads(threads);
    let mut times = Vec::new();
    for _ in 0..3 {
        let mut pts = start.clone();
        let t = Instant::now();
        relax(&mut pts, &bounds, &options, &mut |_, _| {}).expect("it relaxes");
        times.push(t.elapsed().as_secs_f64() / iterations as f64);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "N = {n}, {dim}D, {} {iterations} iterations, threads {threads}: {:.4} s an iteration (median of \
         3)",
        method.name(),
        times[1]
    );
}
