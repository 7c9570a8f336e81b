//! The `dither` shader against its CPU twin on a SIDE x SIDE gradient (default 4096) with a
//! 64x64 mask, median of `RUNS` (default 5) each, alternated; the GPU time includes the
//! upload and the readback.
//!
//! `cargo run --release -p poisson-gpu --example dither_speed [-- SIDE]`

use poisson_noise::{Grey, Kind, Settings, dither, generate};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let side: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(4096);
    let runs: usize = std::env::var("RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let gpu = poisson_gpu::Gpu::new(None).expect("an adapter");
    let settings = Settings::new(&[64, 64], Kind::VoidCluster).expect("size");
    let mask = generate(&settings, 1)
        .expect("a mask")
        .thresholds()
        .expect("2D");
    let image = Grey {
        width: side,
        height: side,
        values: (0..side * side)
            .map(|i| ((i % side) * 255 / (side - 1)) as u8)
            .collect(),
    };
    let _ = poisson_gpu::dither::dither(&gpu, &image, &mask, 2).expect("a warm-up");
    let (mut cpu, mut dev) = (Vec::new(), Vec::new());
    for _ in 0..runs {
        let t = Instant::now();
        let a = dither(&image, &mask, 2).expect("CPU");
        cpu.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let b = poisson_gpu::dither::dither(&gpu, &image, &mask, 2).expect("GPU");
        dev.push(t.elapsed().as_secs_f64());
        assert_eq!(a, b, "the shader and its twin agree");
    }
    let (c, g) = (median(cpu), median(dev));
    println!(
        "{side}x{side}: CPU {c:.4} s, GPU ({}) {g:.4} s, CPU / GPU {:.2}x, bytes equal",
        poisson_gpu::adapter_summary(&gpu.info),
        c / g
    );
}
