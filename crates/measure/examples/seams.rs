//! Seams of tiled runs, against one grid and a planted union: `cargo run --release -p
//! poisson-measure --example seams -- DIM R [SETS]` (defaults 2, 0.0008, 3; DIM 2 or 3).
//!
//! Prints per set kind the marginal periodogram (mean over axes, [`marginal_periodogram`]),
//! rho, and the density in bands of width r centred on the tile edges over the density
//! elsewhere in the interior (1 means no seam). "one grid" is the same sampler with tiling
//! off; "union" glues 4 pieces per axis generated independently, the seams a tiling must not
//! leave. `FIELD=RATIO` takes a radius field instead, r(p) = R (1 + (RATIO - 1) p_0) (a
//! gradient from R to RATIO R along the first axis, tiled in its r_max; the union's pieces
//! take the same field).

use poisson_core::Sampler;
use poisson_measure::{marginal_periodogram, rho};

fn main() {
    let arg = |i: usize| std::env::args().nth(i);
    let dim: usize = arg(1).and_then(|s| s.parse().ok()).unwrap_or(2);
    let r: f64 = arg(2).and_then(|s| s.parse().ok()).unwrap_or(0.0008);
    let sets: u64 = arg(3).and_then(|s| s.parse().ok()).unwrap_or(3).max(1);
    match dim {
        2 => report::<2>(r, sets),
        3 => report::<3>(r, sets),
        _ => {
            eprintln!("seams: DIM must be 2 or 3, got {dim}");
            std::process::exit(2);
        }
    }
}

/// The sampler of every kind: uniform at `r`, or the `FIELD` gradient from `r`.
fn sampler<const N: usize>(r: f64) -> Sampler<N> {
    let ratio: f64 = std::env::var("FIELD")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.0);
    let s = Sampler::<N>::new(r);
    if ratio > 1.0 {
        s.with_radius_field(
            move |p: &[f64; N]| r * (1.0 + (ratio - 1.0) * p[0]),
            r,
            r * ratio,
        )
    } else {
        s
    }
}

fn report<const N: usize>(r: f64, sets: u64) {
    let tiled = sampler::<N>(r);
    let Some(n) = tiled.tile_counts() else {
        eprintln!("seams: r = {r} is one tile; take a smaller radius");
        std::process::exit(2);
    };
    println!(
        "{N}D r {r}: tiles {n:?}, {sets} sets each, {:?}",
        tiled.run_kind().expect("valid parameters")
    );
    println!("kind      periodogram  rho     edge-band density / interior");
    for kind in ["one grid", "tiled", "union"] {
        let (mut p, mut q, mut band) = (Vec::new(), Vec::new(), Vec::new());
        for seed in 0..sets {
            let pts = match kind {
                "one grid" => tiled
                    .clone()
                    .with_tile_size(usize::MAX)
                    .with_seed(seed)
                    .generate(),
                "tiled" => tiled.clone().with_seed(seed).generate(),
                _ => Ok(union::<N>(r, seed)),
            }
            .expect("valid parameters");
            let flat: Vec<f64> = pts.iter().flatten().copied().collect();
            let m: f64 = (0..N)
                .map(|a| marginal_periodogram(&flat, N, a, r, (0.0, 1.0)).unwrap_or(f64::NAN))
                .sum::<f64>()
                / N as f64;
            p.push(m);
            q.push(rho(r, pts.len(), 1.0, N).unwrap_or(f64::NAN));
            band.push(edge_band(&pts, r, &n));
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        println!(
            "{kind:<9} {:<12.4} {:<7.4} {:.4}",
            mean(&p),
            mean(&q),
            mean(&band)
        );
    }
}

/// Four independently generated pieces per axis.
fn union<const N: usize>(r: f64, seed: u64) -> Vec<[f64; N]> {
    let mut out = Vec::new();
    for code in 0..4usize.pow(N as u32) {
        let c: [usize; N] = core::array::from_fn(|i| (code / 4usize.pow(i as u32)) % 4);
        let lo: [f64; N] = core::array::from_fn(|i| c[i] as f64 / 4.0);
        let hi: [f64; N] = core::array::from_fn(|i| lo[i] + 0.25);
        out.extend(
            sampler::<N>(r)
                .with_box(lo, hi)
                .with_seed(seed * 1000 + code as u64)
                .generate()
                .expect("valid parameters"),
        );
    }
    out
}

/// Density within r/2 of an inner tile edge over the density elsewhere, both inside the
/// interior (2r from the box's faces).
fn edge_band<const N: usize>(pts: &[[f64; N]], r: f64, n: &[usize; N]) -> f64 {
    let near_edge = |p: &[f64; N]| {
        (0..N).any(|a| (1..n[a]).any(|k| (p[a] - k as f64 / n[a] as f64).abs() < 0.5 * r))
    };
    let interior = |p: &[f64; N]| p.iter().all(|&x| x >= 2.0 * r && x < 1.0 - 2.0 * r);
    // The band's share of the interior's volume: along axis a the inner edges take
    // (n_a - 1) r of its 1 - 4r, and a point is in the band when it is on any axis.
    let len = 1.0 - 4.0 * r;
    let share = 1.0
        - (0..N)
            .map(|a| 1.0 - (n[a] - 1) as f64 * r / len)
            .product::<f64>();
    let (mut band, mut rest) = (0.0, 0.0);
    for p in pts.iter().filter(|p| interior(p)) {
        if near_edge(p) {
            band += 1.0;
        } else {
            rest += 1.0;
        }
    }
    (band / share) / (rest / (1.0 - share))
}
