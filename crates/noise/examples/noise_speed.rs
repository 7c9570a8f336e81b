//! Times masks of the sizes issue 27 names, `THREADS` threads (default 1), median of `RUNS`.
//!
//! `cargo run --release -p poisson-noise --example noise_speed -- [64x64 256x256 ...]`

use poisson_noise::{Kind, Settings, generate};
use std::time::Instant;

fn main() {
    let threads: usize = std::env::var("THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let runs: usize = std::env::var("RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3);
    let mut sizes: Vec<String> = std::env::args().skip(1).collect();
    if sizes.is_empty() {
        sizes = ["64x64", "256x256", "1024x1024", "stbn:128x128x32"]
            .map(String::from)
            .to_vec();
    }
    for arg in sizes {
        let (kind, size) = match arg.strip_prefix("stbn:") {
            Some(s) => (Kind::Stbn, s),
            None => (Kind::VoidCluster, arg.as_str()),
        };
        let dims: Vec<usize> = size
            .split('x')
            .map(|v| v.parse().expect("a size"))
            .collect();
        let settings = Settings::new(&dims, kind).expect("a valid size");
        let mut times = Vec::new();
        let mut hash = 0u64;
        for _ in 0..runs {
            let t = Instant::now();
            let mask = generate(&settings, threads).expect("a mask");
            times.push(t.elapsed().as_secs_f64());
            hash = mask.ranks().iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &r| {
                (h ^ u64::from(r)).wrapping_mul(0x0100_0000_01b3)
            });
        }
        times.sort_by(f64::total_cmp);
        println!(
            "{} {size}: median {:.3} s of {runs} (min {:.3}), {threads} thread(s), hash {hash:016x}",
            kind.name(),
            times[runs / 2],
            times[0]
        );
    }
}
