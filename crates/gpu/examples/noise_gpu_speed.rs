//! Void-and-cluster on the device against the CPU: `cargo run --release -p poisson-gpu
//! --example noise_gpu_speed -- [SIZE ...]` (sizes as 64x64 or 16x16x8, default 64x64
//! 128x128); `RUNS` (default 3) alternated runs a size, the median printed. Checks that both
//! give the same ranks.

use poisson_noise::{Kind, Settings, generate};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let gpu = poisson_gpu::Gpu::new(None).unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(1);
    });
    println!("adapter: {}", poisson_gpu::adapter_summary(&gpu.info));
    let runs: usize = std::env::var("RUNS")
        .ok()
        .and_then(|r| r.parse().ok())
        .unwrap_or(3);
    let mut sizes: Vec<String> = std::env::args().skip(1).collect();
    if sizes.is_empty() {
        sizes = vec!["64x64".into(), "128x128".into()];
    }
    println!("| mask | CPU, 1 thread (s) | GPU (s) | GPU / CPU | dispatches |");
    println!("|---|---|---|---|---|");
    for size in sizes {
        let dims: Vec<usize> = size
            .split('x')
            .map(|d| d.parse().expect("a size like 64x64"))
            .collect();
        let sigma: f64 = std::env::var("SIGMA")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(1.5);
        let s = Settings::new(&dims, Kind::VoidCluster)
            .expect("a size")
            .with_sigma(sigma)
            .expect("a sigma")
            .with_seed(
                std::env::var("SEED")
                    .ok()
                    .and_then(|v| v.parse().ok())
                    .unwrap_or(0),
            );
        let (mut cpu, mut dev) = (Vec::new(), Vec::new());
        let mut dispatches = 0;
        for _ in 0..runs {
            let t = Instant::now();
            let a = generate(&s, 1).expect("a mask");
            cpu.push(t.elapsed().as_secs_f64());
            let t = Instant::now();
            let (b, counts) =
                poisson_gpu::noise::generate_channels(&gpu, &s, 1).expect("a mask on the device");
            dev.push(t.elapsed().as_secs_f64());
            dispatches = counts.dispatches;
            assert_eq!(a, b[0], "the device's ranks differ from the CPU's");
        }
        let (c, d) = (median(cpu), median(dev));
        println!(
            "| {size} | {c:.4} | {d:.4} | {:.1}x | {dispatches} |",
            d / c
        );
    }
}
