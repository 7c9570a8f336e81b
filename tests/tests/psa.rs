//! The spectrum analysis (`poisson_measure::psa`, `poisson-lab spectrum`): against a direct sum
//! independent of both twins, GPU against CPU on windowed crops, and the shapes that tell the
//! truth: white noise flat at 1, a periodic Bridson set blue with its peak, a disk's set blue
//! although its domain has an edge.

use poisson_core::{Rng, Sampler};
use poisson_gpu::spectrum::analyse;
use poisson_gpu::spectrum::periodogram_weighted_gpu;
use poisson_measure::psa::{Domain, Request};
use poisson_measure::spectrum::{Weighted, periodogram_weighted, to_fixed};
use poisson_tests::gpu;

fn white(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = Rng::new(seed);
    (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect()
}

fn domain(disk: bool, periodic: bool) -> Domain {
    Domain {
        bounds: [(0.0, 1.0), (0.0, 1.0)],
        disk,
        periodic,
    }
}

/// `|sum_j w_j exp(-2 pi i k.x_j)|^2 / sum w^2` by the definition, in f64 from the same
/// fixed-point positions: no recurrence, no shader.
fn direct(set: &Weighted, kx: i64, ky: i64) -> f64 {
    let (mut re, mut im, mut norm) = (0.0f64, 0.0f64, 0.0f64);
    for (p, &w) in set.points.iter().zip(&set.weights) {
        let (x, y) = (
            f64::from(p[0]) / 4_294_967_296.0,
            f64::from(p[1]) / 4_294_967_296.0,
        );
        let a = core::f64::consts::TAU * (kx as f64 * x + ky as f64 * y);
        let w = f64::from(w);
        re += w * a.cos();
        im -= w * a.sin();
        norm += w * w;
    }
    (re * re + im * im) / norm
}

fn hann_set(n: usize, seed: u64) -> Weighted {
    let pts = white(n, seed);
    let weights = pts
        .iter()
        .map(|p| {
            let (a, b) = (
                (core::f64::consts::PI * p[0]).sin(),
                (core::f64::consts::PI * p[1]).sin(),
            );
            (a * a * b * b) as f32
        })
        .collect();
    Weighted {
        points: to_fixed(&pts, [(0.0, 1.0), (0.0, 1.0)]),
        weights,
    }
}

#[test]
fn both_twins_match_the_direct_sum() {
    let set = hann_set(300, 4);
    let k = 32;
    let cpu = periodogram_weighted(std::slice::from_ref(&set), k).unwrap();
    let mut worst_cpu: f64 = 0.0;
    let mut worst_gpu: f64 = 0.0;
    let g = gpu().map(|g| periodogram_weighted_gpu(&g, std::slice::from_ref(&set), k).unwrap());
    for ky in -16..16 {
        for kx in -16..16 {
            let d = direct(&set, kx, ky);
            worst_cpu = worst_cpu.max((cpu.at(kx, ky) - d).abs() / (1.0 + d));
            if let Some(g) = &g {
                worst_gpu = worst_gpu.max((g.at(kx, ky) - d).abs() / (1.0 + d));
            }
        }
    }
    assert!(
        worst_cpu < 1e-9,
        "CPU twin against the direct sum: {worst_cpu}"
    );
    assert!(worst_gpu < 2e-3, "GPU against the direct sum: {worst_gpu}");
}

#[test]
fn gpu_and_cpu_give_the_same_analysis() {
    let Some(g) = gpu() else { return };
    let set = Sampler::<2>::new(0.01)
        .with_ball([0.5, 0.5], 0.5)
        .with_seed(3)
        .generate()
        .unwrap();
    let req = Request {
        domain: domain(true, false),
        radius: Some(0.01),
        frequencies: Some(96),
    };
    let c = analyse(std::slice::from_ref(&set), &req, None).unwrap();
    let a = analyse(&[set], &req, Some(&g)).unwrap();
    assert_eq!(a.frequencies, c.frequencies);
    let worst = a
        .radial
        .iter()
        .zip(&c.radial)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "radial power differs by {worst}");
}

#[test]
fn white_noise_averages_one() {
    let sets: Vec<Vec<[f64; 2]>> = (0..6).map(|s| white(8000, 100 + s)).collect();
    for d in [
        domain(false, false),
        domain(true, false),
        domain(false, true),
    ] {
        let req = Request {
            domain: d,
            radius: Some(0.01),
            frequencies: Some(64),
        };
        let a = analyse(&sets, &req, None).unwrap();
        let band = a.band_mean(0.0, f64::INFINITY);
        assert!((band - 1.0).abs() < 0.05, "{d:?}: white noise gives {band}");
    }
}

/// `m` periodic Bridson sets at `r` and the request that analyses them whole.
fn periodic_bridson(r: f64, m: u64) -> (Vec<Vec<[f64; 2]>>, Request) {
    let sets = (0..m)
        .map(|s| {
            Sampler::<2>::new(r)
                .with_periodic(true)
                .with_seed(s)
                .generate()
                .expect("valid")
        })
        .collect();
    let req = Request {
        domain: domain(false, true),
        radius: Some(r),
        frequencies: None,
    };
    (sets, req)
}

#[test]
fn periodic_bridson_has_a_low_band_and_a_peak() {
    let r = 0.02;
    let (sets, req) = periodic_bridson(r, 4);
    let a = analyse(&sets, &req, None).unwrap();
    assert!(!a.windowed, "a small periodic box is analysed whole");
    // The default range reaches 2 / r.
    assert!(*a.frequencies.last().unwrap() >= 1.9 / r);
    let low = a.band_mean(0.03 / r, 0.3 / r);
    let peak = a.radial.iter().copied().fold(0.0, f64::max);
    assert!(low < 0.1, "low band {low}");
    assert!(peak > 1.2, "peak {peak}");
    assert!(a.effective_nyquist > 0.3 / r, "{}", a.effective_nyquist);
    assert!(
        a.oscillation > 0.2 && a.oscillation < 1.5,
        "{}",
        a.oscillation
    );
}

#[test]
fn a_disks_set_shows_the_blue_noise_hole() {
    // The naive periodogram of the whole disk averages about 0.5 in this band (the disk's own
    // window); Hann-windowed crops inside it see the set, not the domain.
    let r = 0.01;
    let set = Sampler::<2>::new(r)
        .with_ball([0.5, 0.5], 0.5)
        .with_seed(1)
        .generate()
        .unwrap();
    let req = Request {
        domain: domain(true, false),
        radius: Some(r),
        frequencies: None,
    };
    let a = analyse(&[set], &req, None).unwrap();
    assert!(a.windowed);
    let low = a.band_mean(0.03 / r, 0.3 / r);
    assert!(low < 0.2, "low band {low}");
}

#[test]
fn the_cost_is_bounded_whatever_n() {
    // 100k points: at most 4 crops of about 4096 points, K from the radius.
    let set = white(100_000, 9);
    let req = Request {
        domain: domain(false, false),
        radius: Some(0.002),
        frequencies: None,
    };
    let a = analyse(&[set], &req, None).unwrap();
    assert!(a.squares <= poisson_measure::psa::MAX_CROPS);
    assert!(a.spectrum.size <= poisson_measure::psa::MAX_AUTO_FREQUENCIES);
    // Each crop holds about CROP_POINTS points: the work does not grow with N.
    let per_crop = a.side * a.side * 100_000.0;
    assert!(
        (per_crop / poisson_measure::psa::CROP_POINTS - 1.0).abs() < 0.01,
        "{per_crop}"
    );
}

#[test]
fn labelled_radial_chart_golden() {
    // A periodic Bridson set analysed on the GPU, drawn as the chart `spectrum --out` writes.
    let Some(g) = gpu() else { return };
    let r = 0.03;
    let (sets, req) = periodic_bridson(r, 2);
    let a = analyse(&sets, &req, Some(&g)).unwrap();
    let chart = poisson_plot::chart::spectrum_chart(
        &a.frequencies,
        &a.radial,
        a.effective_nyquist,
        r,
        "periodic Bridson, r = 0.03, 2 sets",
    );
    let img = image::DynamicImage::ImageRgb8(chart.render(720, 400)).to_rgba8();
    poisson_tests::check_snapshot("psa_radial_chart", &img);
}
