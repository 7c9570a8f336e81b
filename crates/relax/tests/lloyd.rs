//! Lloyd's relaxation through the public API: the same bytes on any thread count, an energy
//! that never rises, what it does to spacing and spectrum (printed with `--nocapture`), and
//! the dimensions it refuses.

mod common;

use common::{hex, low_band, poisson};
use poisson_relax::{Bounds, Method, Relax, pairs_nearer, relax};

/// `n` uniform points in the unit box of `dim` axes (SplitMix64: Steele, Lea and Flood 2014).
fn white(dim: usize, n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..dim * n)
        .map(|_| {
            s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

fn lloyd(iterations: usize) -> Relax {
    Relax::new()
        .with_method(Method::Lloyd)
        .with_iterations(iterations)
}

/// The smallest distance between two points (nearest images on a torus), by brute force.
fn closest(points: &[f64], dim: usize, periodic: bool) -> f64 {
    let mut best = f64::INFINITY;
    for (i, p) in points.chunks_exact(dim).enumerate() {
        for q in points.chunks_exact(dim).skip(i + 1) {
            let d2: f64 = p
                .iter()
                .zip(q)
                .map(|(a, b)| {
                    let d = (a - b).abs();
                    let d = if periodic { d.min(1.0 - d) } else { d };
                    d * d
                })
                .sum();
            best = best.min(d2);
        }
    }
    best.sqrt()
}

#[test]
fn any_thread_count_gives_the_same_bytes() {
    for (dim, periodic) in [(2, true), (2, false), (3, false), (3, true)] {
        let start = poisson(dim, 2000, periodic, 5);
        let bounds = Bounds::unit(dim, periodic);
        let runs: Vec<Vec<u64>> = [1, 2, 3]
            .iter()
            .map(|&t| {
                let mut pts = start.clone();
                relax(&mut pts, &bounds, &lloyd(4).with_threads(t), &mut |_, _| {})
                    .expect("it relaxes");
                pts.iter().map(|x| x.to_bits()).collect()
            })
            .collect();
        assert_eq!(
            runs[0], runs[1],
            "{dim}D periodic {periodic}: 1 and 2 threads"
        );
        assert_eq!(
            runs[0], runs[2],
            "{dim}D periodic {periodic}: 1 and 3 threads"
        );
    }
}

#[test]
fn the_energy_never_rises_and_white_noise_spreads() {
    for (dim, periodic, n) in [
        (2, true, 4096),
        (2, false, 4096),
        (3, true, 4000),
        (3, false, 4000),
    ] {
        let start = white(dim, n, 2);
        let bounds = Bounds::unit(dim, periodic);
        let mut pts = start.clone();
        let done = relax(&mut pts, &bounds, &lloyd(30), &mut |_, _| {}).expect("it relaxes");
        for w in done.energy.windows(2) {
            assert!(
                w[1] <= w[0] * (1.0 + 1e-12),
                "{dim}D: the energy rose, {w:?}"
            );
        }
        let spacing = (1.0 / n as f64).powf(1.0 / dim as f64);
        let (before, after) = (
            closest(&start, dim, periodic) / spacing,
            closest(&pts, dim, periodic) / spacing,
        );
        println!(
            "{dim}D periodic {periodic}, N = {n}, 30 Lloyd iterations: energy {:.4e} -> {:.4e}, \
             closest pair {before:.3} -> {after:.3} mean spacings",
            done.energy[0], done.energy[30]
        );
        assert!(after > before, "{dim}D: the closest pair came nearer");
        if periodic {
            let (lb0, lb1) = (low_band(&start, dim), low_band(&pts, dim));
            println!("  low band {lb0:.4e} -> {lb1:.4e}");
            assert!(lb1 < lb0, "{dim}D: the low band rose");
        }
        if dim == 2 {
            let rho = closest(&pts, 2, periodic) / hex(n);
            println!("  rho {rho:.3}");
        }
    }
}

#[test]
fn it_keeps_a_radius_when_asked() {
    let start = poisson(2, 2000, false, 9);
    let bounds = Bounds::unit(2, false);
    let r = 0.8 * hex(2000);
    let mut pts = start;
    relax(
        &mut pts,
        &bounds,
        &lloyd(10).with_keep_radius(Some(r)),
        &mut |_, _| {},
    )
    .expect("it relaxes");
    assert_eq!(pairs_nearer(&pts, &bounds, r), 0);
}

#[test]
fn two_and_three_axes_only_and_the_cpu_only() {
    for dim in [1, 4] {
        let mut pts = vec![0.5; dim * 3];
        pts[0] = 0.1;
        pts[dim] = 0.3;
        let e = relax(
            &mut pts,
            &Bounds::unit(dim, false),
            &lloyd(2),
            &mut |_, _| {},
        )
        .expect_err("refused");
        assert_eq!(e.parameter(), Some("method"), "{e}");
        assert!(e.to_string().contains("2 or 3 axes"), "{e}");
    }
    let mut pts = poisson(2, 100, true, 1);
    let e = poisson_relax::relax_with(
        &mut pts,
        &Bounds::unit(2, true),
        &lloyd(2),
        &mut |_, _| {},
        &mut |_, _, _, _| Ok(Vec::new()),
    )
    .expect_err("an engine relaxes by gbn only");
    assert_eq!(e.parameter(), Some("method"), "{e}");
}
