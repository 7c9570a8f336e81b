//! What the relaxation tests share: the core's Poisson sets, a periodogram written here (not
//! the project's `spectrum`) and the hexagonal spacing.
#![allow(dead_code, reason = "each test file uses some of these")]

use poisson_core::{Params, Spacing};

/// A Poisson set of exactly `n` points on the unit torus (or box) of `dim` axes.
pub fn poisson(dim: usize, n: usize, periodic: bool, seed: u64) -> Vec<f64> {
    let p = Params::new(dim, Spacing::Count(n))
        .with_periodic(periodic)
        .with_seed(seed);
    p.build()
        .expect("a description")
        .generate(&mut |_| {}, None)
        .expect("a Poisson set")
        .coords
}

/// The periodogram's mean over the integer wave vectors with 0 < |k| < 0.4 N^(1/d).
pub fn low_band(points: &[f64], dim: usize) -> f64 {
    let n = points.len() / dim;
    let top = 0.4 * (n as f64).powf(1.0 / dim as f64);
    let m = top.ceil() as i64;
    let mut ks: Vec<Vec<i64>> = vec![vec![]];
    for _ in 0..dim {
        ks = ks
            .into_iter()
            .flat_map(|k| (-m..=m).map(move |c| [k.clone(), vec![c]].concat()))
            .collect();
    }
    let (mut sum, mut count) = (0.0, 0usize);
    for k in ks {
        let k2: i64 = k.iter().map(|c| c * c).sum();
        if k2 == 0 || (k2 as f64) >= top * top {
            continue;
        }
        let (mut re, mut im) = (0.0f64, 0.0f64);
        for p in points.chunks_exact(dim) {
            let phase: f64 =
                std::f64::consts::TAU * k.iter().zip(p).map(|(&c, x)| c as f64 * x).sum::<f64>();
            re += phase.cos();
            im += phase.sin();
        }
        sum += (re * re + im * im) / n as f64;
        count += 1;
    }
    sum / count as f64
}

/// The hexagonal spacing of `n` points in the unit square.
pub fn hex(n: usize) -> f64 {
    (2.0 / (3f64.sqrt() * n as f64)).sqrt()
}
