//! Fuzzes the sampler's public API: any radius, bounds, ball, k, seed, algorithm, periodic
//! setting, tile size and thread count, in 1D to 4D and 10D. A run may return an error, but
//! must not panic or hang, and every set it returns must lie in its domain with no pair
//! closer than r (and, for maximal mode in 2D, no point of the domain farther than r from a
//! sample); a tiled run must give the same bits on one thread as on several.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use poisson_core::{Aabb, Algorithm, Ball, PointSet, Sampler, Shape};
use poisson_measure::{count_close_pairs, covering_radius_2d};

#[derive(Debug, Arbitrary)]
struct Input {
    dim: u8,
    radius: f64,
    lo: [f64; 10],
    extent: [f64; 10],
    ball: bool,
    ball_radius: f64,
    periodic: u16,
    k: u16,
    seed: u64,
    algorithm: u8,
    /// Expected samples per tile: small values make tiny sets tiled.
    tile: u16,
    threads: u8,
}

/// A budget that keeps every run under a few tens of milliseconds.
const BUDGET: u64 = 1 << 20;
/// Candidates (about samples x k) beyond which an input is skipped as slow by design.
const WORK: f64 = 16_777_216.0;

fn run<const N: usize>(input: &Input) {
    let min: [f64; N] = core::array::from_fn(|i| input.lo[i]);
    let max: [f64; N] = core::array::from_fn(|i| input.lo[i] + input.extent[i]);
    let periodic: [bool; N] = core::array::from_fn(|i| input.periodic >> i & 1 == 1);
    let algorithm = Algorithm::GROWTH[usize::from(input.algorithm) % Algorithm::GROWTH.len()];
    let shape = if input.ball {
        Shape::Ball(Ball {
            center: min,
            radius: input.ball_radius,
        })
    } else {
        Shape::Box(Aabb::new(min, max))
    };
    // Maximal mode from 3D up is legitimately slow (about 130x Bridson in 4D): keep those runs
    // small so the fuzzer spends its time on inputs, not on one large set under ASan.
    // An axis thinner than r still holds one cell: counted by volume, a periodic strip 43,700 r
    // long and 5e-15 r wide looked like no work and ran 13 s under ASan at k = 626. A NaN ratio
    // fails `c < 1.0` and stays NaN, so such inputs still run and must be refused.
    let cells: f64 = if input.ball {
        (2.0 * input.ball_radius / input.radius)
            .abs()
            .powi(N as i32)
    } else {
        (0..N)
            .map(|i| {
                let c = (input.extent[i] / input.radius).abs();
                if c < 1.0 { 1.0 } else { c }
            })
            .product()
    };
    if algorithm == Algorithm::Maximal && N >= 3 && !(cells < 200.0) {
        return;
    }
    // Work grows as samples x k (dart throwing: 64 k failed darts per tile to stop), and k
    // goes to 1999: a 1D set of 65k samples at k = 626 takes 3 s in a release build (tiles
    // of one expected sample, dart) and over two minutes under ASan. Such runs are slow by
    // their parameters, not stuck; keep the fuzzer on many inputs instead of a few large ones
    // (a NaN estimate runs: such inputs must be refused with an error).
    let k = f64::from(input.k % 2000).max(1.0);
    if cells * k >= WORK {
        return;
    }
    let s = Sampler::<N>::new(input.radius)
        .with_shape(shape.clone())
        .with_periodic_axes(periodic)
        .with_k(usize::from(input.k % 2000))
        .with_seed(input.seed)
        .with_algorithm(algorithm)
        .with_memory_budget(BUDGET)
        .with_tile_size(usize::from(input.tile));
    let tile_counts = s.tile_counts();
    let tiles: f64 = tile_counts.map_or(1.0, |t| t.iter().map(|&n| n as f64).product());
    if algorithm == Algorithm::Dart && tiles * 64.0 * k >= WORK {
        return;
    }
    let Ok(points) = s
        .clone()
        .with_threads(1 + usize::from(input.threads % 4))
        .generate()
    else {
        return;
    };
    if tile_counts.is_some() {
        let one = s
            .clone()
            .with_threads(1)
            .generate()
            .expect("ran on several threads");
        assert!(
            one.len() == points.len()
                && one
                    .iter()
                    .zip(&points)
                    .all(|(a, b)| a.map(f64::to_bits) == b.map(f64::to_bits)),
            "one thread and several differ"
        );
    }
    assert!(
        !points.is_empty(),
        "a successful run has at least one sample"
    );
    for p in &points {
        assert!(shape.contains(p), "{p:?} outside {shape:?}");
    }
    let set = PointSet::from_points(&points);
    let bounds: Vec<(f64, f64)> = (0..N).map(|i| (min[i], max[i])).collect();
    // Toroidal distances only when every axis is periodic (what the metrics support).
    let torus = periodic.iter().all(|&p| p).then_some(&bounds[..]);
    if torus.is_some() || !periodic.iter().any(|&p| p) {
        let close = count_close_pairs(&set.coords, N, input.radius, torus);
        assert_eq!(close, 0, "{close} pairs closer than r = {}", input.radius);
    }
    if N == 2 && algorithm == Algorithm::Maximal && points.len() < 5000 {
        let shape2 = match &shape {
            Shape::Box(b) => Shape::Box(Aabb::new([b.min[0], b.min[1]], [b.max[0], b.max[1]])),
            Shape::Ball(b) => Shape::Ball(Ball {
                center: [b.center[0], b.center[1]],
                radius: b.radius,
            }),
            Shape::Custom(_) => return,
        };
        let p2 = [periodic[0], periodic[N - 1]];
        if let Ok(c) = covering_radius_2d(&set.coords, &shape2, p2) {
            assert!(
                c <= input.radius * (1.0 + 1e-9),
                "maximal set leaves a gap: {c}"
            );
        }
    }
}

fuzz_target!(|input: Input| {
    match input.dim % 6 {
        0 => run::<1>(&input),
        1 => run::<2>(&input),
        2 => run::<3>(&input),
        3 => run::<4>(&input),
        4 => run::<10>(&input),
        _ => run::<2>(&input),
    }
});
