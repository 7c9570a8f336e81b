//! Exact counts against Bridson at the same count: time and rho, one thread.
//!
//! `cargo run --release -p poisson-core --example count -- [N] [DIM] [REPS]` (defaults
//! 100000, 2, 5; `ALGO=surface` for the surface variant) prints the median time of each and their ratio, the radius the count
//! achieved, rho of both sets, and rho of the first quarter of a progressive order.

use poisson_core::{Algorithm, Sampler};
use poisson_measure::{min_distance, rho};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn rho_of<const N: usize>(pts: &[[f64; N]]) -> f64 {
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let d = min_distance(&flat, N, None).unwrap_or(0.0);
    rho(d, pts.len(), 1.0, N).unwrap_or(0.0)
}

fn run<const N: usize>(n: usize, reps: usize) {
    let algo = std::env::var("ALGO")
        .ok()
        .and_then(|a| a.parse::<Algorithm>().ok())
        .unwrap_or(Algorithm::Bridson);
    let counted = Sampler::<N>::new(0.1)
        .with_count(n)
        .with_threads(1)
        .with_algorithm(algo);
    let first = counted.generate_counted(|_| {}, None).expect("count");
    // Bridson at the radius that gives about the same count (its own counted radius).
    let bridson_r = Sampler::<N>::new(0.1)
        .with_count(n)
        .with_threads(1)
        .generate_counted(|_| {}, None)
        .expect("count")
        .achieved
        .radius;
    let plain = Sampler::<N>::new(bridson_r * libm::pow(1.03, 1.0 / N as f64)).with_threads(1);
    let (mut tc, mut tb) = (Vec::new(), Vec::new());
    let mut nb = 0;
    for _ in 0..reps {
        let t = Instant::now();
        let c = counted.generate_counted(|_| {}, None).expect("count");
        tc.push(t.elapsed().as_secs_f64());
        assert_eq!(c.points.len(), n);
        let t = Instant::now();
        nb = plain.generate().expect("bridson").len();
        tb.push(t.elapsed().as_secs_f64());
    }
    let (mc, mb) = (median(tc), median(tb));
    let bridson = plain.generate().expect("bridson");
    let prog = counted
        .clone()
        .with_progressive(true)
        .generate()
        .expect("progressive");
    println!(
        "{N}D count {n} ({algo}): {mc:.4} s, {} runs, r = {:.6}, rho {:.3}; bridson {nb}: {mb:.4} s, rho {:.3}; per-sample ratio {:.2}; progressive first quarter rho {:.3}, whole {:.3}",
        first.achieved.runs,
        first.achieved.radius,
        rho_of(&first.points),
        rho_of(&bridson),
        (mc / n as f64) / (mb / nb as f64),
        rho_of(&prog[..n / 4]),
        rho_of(&prog),
    );
}

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let n = a.first().and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let d = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(2);
    let reps = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(5);
    match d {
        1 => run::<1>(n, reps),
        2 => run::<2>(n, reps),
        3 => run::<3>(n, reps),
        4 => run::<4>(n, reps),
        5 => run::<5>(n, reps),
        6 => run::<6>(n, reps),
        _ => eprintln!("dimensions 1 to 6"),
    }
}
