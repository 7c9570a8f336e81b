//! Timing probe for development: `cargo run --release -p poisson-core --example probe -- 2 0.0025`.
use poisson_core::{Algorithm, Sampler};
use std::time::Instant;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let r: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(0.0025);
    for algo in [Algorithm::Bridson, Algorithm::Surface] {
        let mut best = f64::INFINITY;
        let mut n = 0;
        for seed in 0..7 {
            let t = Instant::now();
            n = Sampler::<2>::new(r)
                .with_seed(seed)
                .with_algorithm(algo)
                .generate()
                .expect("valid parameters")
                .len();
            best = best.min(t.elapsed().as_secs_f64());
        }
        println!(
            "2D {algo}: {n} samples, best {best:.4} s, {:.3e}/s",
            n as f64 / best
        );
    }
}
