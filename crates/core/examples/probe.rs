//! Timing probe for development: median time per sample, candidates per sample and the
//! sample count of the classic sampler, `cargo run --release -p poisson-core --example probe
//! -- DIM R [REPS]` (defaults 2, 0.0025, 9; `K=..` sets k, `ALGO=..` the algorithm).
//! `FRONT=1` prints the size of the active list instead. Without `THREADS` it times the
//! one-grid run (`Sampler::iter`, as older commits did); `THREADS=n` times
//! `Sampler::generate` on n threads (0: every core), tiled where the set is large enough, and
//! `TILE=..` sets the tile size. A first run (seed 0) warms up untimed, as the thinks driver's
//! does; `WARMUP=0` skips it and `PER_RUN=1` prints each timed run's ns/sample. `HASH=1`
//! prints each tiled run's count and an FNV-1a hash of its coordinates to stderr, to check
//! that a change keeps the stream.
mod common;

use poisson_core::Sampler;
use std::time::Instant;

fn main() {
    let arg = |i: usize| std::env::args().nth(i);
    let dim: usize = arg(1).and_then(|s| s.parse().ok()).unwrap_or(2);
    let r: f64 = arg(2).and_then(|s| s.parse().ok()).unwrap_or(0.0025);
    let reps: u64 = arg(3).and_then(|s| s.parse().ok()).unwrap_or(9).max(1);
    if std::env::var_os("FRONT").is_some() {
        front(r);
        return;
    }
    let time = |seed: u64| match dim {
        1 => run::<1>(r, seed),
        2 => run::<2>(r, seed),
        3 => run::<3>(r, seed),
        4 => run::<4>(r, seed),
        _ => {
            eprintln!("probe: DIM must be 1 to 4, got {dim}");
            std::process::exit(2);
        }
    };
    // The first run is a warm-up, not timed (as thinks' driver does): it pays for the
    // allocator's first pages, which later runs reuse.
    if std::env::var("WARMUP").map_or(true, |v| v != "0") {
        time(0);
    }
    let mut per_sample = Vec::new();
    let mut per_candidate = 0.0;
    let mut samples = 0;
    for seed in 0..reps {
        let (n, candidates, secs) = time(seed);
        per_sample.push(secs * 1e9 / n as f64);
        per_candidate = candidates as f64 / n as f64;
        samples = n;
    }
    if std::env::var_os("PER_RUN").is_some() {
        let runs: Vec<String> = per_sample.iter().map(|v| format!("{v:.0}")).collect();
        println!("runs ns/sample: {}", runs.join(" "));
    }
    per_sample.sort_by(f64::total_cmp);
    println!(
        "{dim}D r {r}: median ns/sample {:.0} (min {:.0}), candidates/sample {per_candidate:.2}, samples {samples}",
        per_sample[per_sample.len() / 2],
        per_sample[0]
    );
}

fn run<const N: usize>(r: f64, seed: u64) -> (usize, u64, f64) {
    let k = std::env::var("K")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(poisson_core::limits::DEFAULT_K);
    let env = |name: &str| {
        std::env::var(name)
            .ok()
            .and_then(|s| s.parse::<usize>().ok())
    };
    let t = Instant::now();
    let sampler = Sampler::<N>::new(r)
        .with_seed(seed)
        .with_k(k)
        .with_algorithm(
            std::env::var("ALGO")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or_default(),
        )
        .with_tile_size(env("TILE").unwrap_or(poisson_core::limits::DEFAULT_TILE_SAMPLES));
    if let Some(threads) = env("THREADS") {
        let mut candidates = 0;
        let pts = sampler
            .with_threads(threads)
            .generate_with(|p| candidates = p.candidates, None)
            .expect("valid parameters");
        let secs = t.elapsed().as_secs_f64();
        if std::env::var_os("HASH").is_some() {
            eprintln!(
                "seed {seed}: {} samples, hash {:016x}",
                pts.len(),
                common::hash(&pts)
            );
        }
        return (pts.len().max(1), candidates, secs);
    }
    let mut it = sampler.iter().expect("valid parameters");
    while it.advance() {}
    let secs = t.elapsed().as_secs_f64();
    (it.points().len().max(1), it.candidates(), secs)
}

/// The active list over a 2D run: its largest and mean size.
fn front(r: f64) {
    let mut it = Sampler::<2>::new(r)
        .with_seed(1)
        .iter()
        .expect("valid parameters");
    let (mut largest, mut sum, mut steps) = (0, 0u64, 0u64);
    while it.advance() {
        let a = it.active().len();
        largest = largest.max(a);
        sum += a as u64;
        steps += 1;
    }
    println!(
        "r {r}: {} samples, active list at most {largest}, mean {:.0}",
        it.points().len(),
        sum as f64 / steps.max(1) as f64
    );
}
