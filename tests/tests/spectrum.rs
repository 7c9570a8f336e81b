//! The periodogram: GPU against its CPU twin, exact phases at high frequency, and known
//! spectral shapes (white noise, jittered grid, Poisson disk).

use poisson_core::{Rng, Sampler};
use poisson_gpu::spectrum::periodogram_gpu;
use poisson_measure::spectrum::{Spectrum, periodogram, to_fixed};
use poisson_tests::gpu;

const UNIT: [(f64, f64); 2] = [(0.0, 1.0), (0.0, 1.0)];

fn white(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = Rng::new(seed);
    (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect()
}

fn max_rel(a: &Spectrum, b: &Spectrum) -> f64 {
    a.power
        .iter()
        .zip(&b.power)
        .map(|(x, y)| (x - y).abs() / (1.0 + y.abs()))
        .fold(0.0, f64::max)
}

#[test]
fn gpu_matches_cpu_twin() {
    let Some(gpu) = gpu() else { return };
    let sets: Vec<_> = (0..3).map(|s| to_fixed(&white(3000, s), UNIT)).collect();
    let cpu = periodogram(&sets, 64).unwrap();
    let g = periodogram_gpu(&gpu, &sets, 64).unwrap();
    let e = max_rel(&g, &cpu);
    assert!(e < 2e-3, "max relative error {e}");
}

#[test]
fn phases_stay_exact_at_high_frequency() {
    // Two points: P(k) = 1 + cos(2 pi k.(x1 - x2)) exactly. A float k * x loses log2|k| bits
    // of phase; the fixed-point phase holds at |k| = 1024.
    let Some(gpu) = gpu() else { return };
    let pts = [[0.123_456_789, 0.987_654_321], [0.777_777_7, 0.314_159_26]];
    let set = vec![to_fixed(&pts, UNIT)];
    let k = 2048;
    let g = periodogram_gpu(&gpu, &set, k).unwrap();
    let c = periodogram(&set, k).unwrap();
    let fx: Vec<f64> = set[0]
        .iter()
        .map(|p| f64::from(p[0]) / 4_294_967_296.0)
        .collect();
    let fy: Vec<f64> = set[0]
        .iter()
        .map(|p| f64::from(p[1]) / 4_294_967_296.0)
        .collect();
    let mut worst: f64 = 0.0;
    for &(kx, ky) in &[
        (1023i64, 1023i64),
        (-1024, 1000),
        (999, -1024),
        (517, 3),
        (-1, -1024),
    ] {
        let phase =
            (kx as f64 * (fx[0] - fx[1]) + ky as f64 * (fy[0] - fy[1])) * core::f64::consts::TAU;
        let exact = 1.0 + phase.cos();
        worst = worst
            .max((g.at(kx, ky) - exact).abs())
            .max((c.at(kx, ky) - exact).abs());
    }
    assert!(worst < 1e-4, "worst error {worst}");
}

#[test]
fn white_noise_is_flat_and_poisson_disk_has_a_hole() {
    let Some(gpu) = gpu() else { return };
    let k = 128;
    let white_sets: Vec<_> = (0..4)
        .map(|s| to_fixed(&white(4000, s + 10), UNIT))
        .collect();
    let w = periodogram_gpu(&gpu, &white_sets, k).unwrap().radial_mean();
    let mean: f64 = w[5..].iter().sum::<f64>() / (w.len() - 5) as f64;
    assert!((mean - 1.0).abs() < 0.05, "white noise mean power {mean}");

    let r = 0.02;
    let pd: Vec<_> = (0..4)
        .map(|s| {
            to_fixed(
                &Sampler::<2>::new(r)
                    .with_periodic(true)
                    .with_seed(s)
                    .generate()
                    .unwrap(),
                UNIT,
            )
        })
        .collect();
    let p = periodogram_gpu(&gpu, &pd, k).unwrap().radial_mean();
    // The hole: well below the peak frequency ~ 1/r, power is a small fraction of white.
    let low: f64 = p[2..15].iter().sum::<f64>() / 13.0;
    assert!(low < 0.15, "Poisson-disk low-frequency power {low}");
    // And the peak near |k| ~ 0.9 / r rises above white noise.
    let peak = p[35..55].iter().copied().fold(0.0, f64::max);
    assert!(peak > 1.1, "peak {peak}");
}

#[test]
fn jittered_grid_has_low_frequency_hole() {
    // One point per cell of a 64x64 grid: P(k) ~ 1 - sinc^2 terms vanish near 0.
    let mut rng = Rng::new(3);
    let m = 64;
    let pts: Vec<[f64; 2]> = (0..m * m)
        .map(|i| {
            [
                ((i % m) as f64 + rng.next_f64()) / m as f64,
                ((i / m) as f64 + rng.next_f64()) / m as f64,
            ]
        })
        .collect();
    let s = periodogram(&[to_fixed(&pts, UNIT)], 64).unwrap();
    let rad = s.radial_mean();
    // Jittered sampling: E P(k) = 1 - sinc^2(kx/m) sinc^2(ky/m); at |k| = 4 that is ~0.05.
    assert!(rad[4] < 0.2, "{}", rad[4]);
    assert!(rad[30] > 0.4, "{}", rad[30]);
}

#[test]
fn bad_sizes_are_errors() {
    let set = vec![to_fixed(&white(10, 1), UNIT)];
    assert!(periodogram(&set, 3).is_err());
    assert!(periodogram(&set, 0).is_err());
    assert!(periodogram(&[], 8).is_err());
}
