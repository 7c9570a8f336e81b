//! Property tests: brute-force minimum distance, containment, determinism, isotropy and the
//! hard edges of the domain, for every algorithm, shape and periodic setting.

#![allow(clippy::disallowed_methods, reason = "tests may use std arithmetic")]

use poisson_core::{Aabb, Algorithm, Ball, Error, PointSet, Sampler, Shape};
use poisson_measure::{covering_radius_2d, min_distance};
use proptest::prelude::*;

/// All-pairs minimum distance, toroidal on the given extents.
fn brute_min(pts: &[f64], dim: usize, torus: Option<&[f64]>) -> f64 {
    let n = pts.len() / dim;
    let mut best = f64::INFINITY;
    for i in 0..n {
        for j in i + 1..n {
            let mut s = 0.0;
            for a in 0..dim {
                let mut d = (pts[i * dim + a] - pts[j * dim + a]).abs();
                if let Some(e) = torus
                    && d > 0.5 * e[a]
                {
                    d = e[a] - d;
                }
                s += d * d;
            }
            best = best.min(s);
        }
    }
    best.sqrt()
}

fn algorithm() -> impl Strategy<Value = Algorithm> {
    prop_oneof![
        Just(Algorithm::Bridson),
        Just(Algorithm::Surface),
        Just(Algorithm::Dart)
    ]
}

/// Every algorithm, maximal mode included (it runs up to 4D).
fn any_algorithm() -> impl Strategy<Value = Algorithm> {
    prop_oneof![algorithm(), Just(Algorithm::Maximal)]
}

/// Runs one random case in dimension N and checks every property.
fn check<const N: usize>(
    seed: u64,
    origin: f64,
    extents: [f64; N],
    r_frac: f64,
    ball: bool,
    periodic: bool,
    algo: Algorithm,
) -> Result<(), TestCaseError> {
    let min: [f64; N] = core::array::from_fn(|i| origin * (i as f64 + 1.0));
    let max: [f64; N] = core::array::from_fn(|i| min[i] + extents[i]);
    let aabb = Aabb::new(min, max);
    let smallest = extents.iter().fold(f64::INFINITY, |m, &e| m.min(e));
    // At most about 20000 cells of side r, so the brute-force check stays quick (a thin
    // axis with long others could otherwise ask for a million samples).
    let cells: f64 = extents.iter().map(|e| e / (r_frac * smallest)).product();
    let r = r_frac * smallest * (cells / 20_000.0).max(1.0).powf(1.0 / N as f64);
    let shape = if ball {
        Shape::Ball(Ball::inscribed(&aabb))
    } else {
        Shape::Box(aabb)
    };
    let periodic = periodic && !ball;
    let s = Sampler::<N>::new(r)
        .with_shape(shape.clone())
        .with_periodic(periodic)
        .with_seed(seed)
        .with_algorithm(algo)
        .with_k(10);
    let pts = s
        .generate()
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert!(!pts.is_empty());
    for p in &pts {
        prop_assert!(shape.contains(p), "{p:?} outside {shape:?}");
    }
    let set = PointSet::from_points(&pts);
    let ext = aabb.extent();
    let torus = periodic.then_some(&ext[..]);
    let m = brute_min(&set.coords, N, torus);
    prop_assert!(
        m >= r,
        "N={N} {algo}: min distance {m} < r {r} ({} points)",
        pts.len()
    );
    let bounds: Vec<(f64, f64)> = (0..N).map(|i| (min[i], max[i])).collect();
    let fast = min_distance(&set.coords, N, periodic.then_some(&bounds[..]));
    if pts.len() > 1 {
        prop_assert_eq!(fast, Some(m));
    }
    if algo == Algorithm::Maximal && N == 2 {
        let b2 = Aabb::new([min[0], min[1]], [max[0], max[1]]);
        let shape2 = if ball {
            Shape::Ball(Ball::inscribed(&b2))
        } else {
            Shape::Box(b2)
        };
        let cover = covering_radius_2d(&set.coords, &shape2, [periodic; 2])
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(
            cover <= r * (1.0 + 1e-9),
            "not maximal: covering radius {cover} > {r}"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn low_dimensions(seed: u64, origin in -50.0..50.0f64, e in prop::array::uniform3(0.3..3.0f64),
                      r_frac in 0.04..0.3f64, ball: bool, periodic: bool, algo in any_algorithm()) {
        check::<1>(seed, origin, [e[0]], r_frac * 0.2, ball, periodic, algo)?;
        check::<2>(seed, origin, [e[0], e[1]], r_frac * 0.5, ball, periodic, algo)?;
        check::<3>(seed, origin, e, r_frac, ball, periodic, algo)?;
    }

    #[test]
    fn high_dimensions(seed: u64, origin in -5.0..5.0f64, e in prop::array::uniform8(0.6..1.2f64),
                       r_frac in 0.35..0.6f64, ball: bool, periodic: bool, algo in algorithm()) {
        check::<4>(seed, origin, [e[0], e[1], e[2], e[3]], r_frac * 0.7, ball, periodic, algo)?;
        check::<5>(seed, origin, [e[0], e[1], e[2], e[3], e[4]], r_frac * 0.85, ball, periodic, algo)?;
        check::<6>(seed, origin, [e[0], e[1], e[2], e[3], e[4], e[5]], r_frac, ball, periodic, algo)?;
        check::<8>(seed, origin, e, r_frac * 1.2, ball, periodic, algo)?;
    }
}

fn fnv<const N: usize>(points: &[[f64; N]]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for x in points.iter().flatten() {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

#[test]
fn golden_hash_is_stable() {
    // The same parameters and seed must give these exact bits on every run and platform
    // (xoshiro256++ and libm, no hash-ordered containers). Update only on a deliberate change
    // of the stream, and say so in the changelog.
    let a = Sampler::<2>::new(0.05).with_seed(2016).generate().unwrap();
    let b = Sampler::<2>::new(0.05).with_seed(2016).generate().unwrap();
    assert_eq!(fnv(&a), fnv(&b));
    assert_eq!((a.len(), fnv(&a)), GOLDEN, "the sample stream changed");
    let c = Sampler::<2>::new(0.05).with_seed(2017).generate().unwrap();
    assert_ne!(fnv(&a), fnv(&c));
    // The other streams: the 3D slot grid, the 4D bucket walk, the 6D inverse-CDF shell and
    // the surface variant's rotation.
    let more = [
        fnv(&Sampler::<3>::new(0.2).with_seed(2016).generate().unwrap()),
        fnv(&Sampler::<4>::new(0.3).with_seed(2016).generate().unwrap()),
        fnv(&Sampler::<6>::new(0.5).with_seed(2016).generate().unwrap()),
        fnv(&Sampler::<2>::new(0.05)
            .with_seed(2016)
            .with_algorithm(Algorithm::Surface)
            .generate()
            .unwrap()),
    ];
    assert_eq!(more, GOLDEN_MORE, "a sample stream changed");
}
const GOLDEN: (usize, u64) = (256, 10_499_261_825_269_186_663);
const GOLDEN_MORE: [u64; 4] = [
    17_913_882_370_242_599_610,
    11_933_011_785_568_724_523,
    18_342_554_570_439_781_430,
    4_899_028_384_942_930_966,
];

#[test]
fn isotropic_in_every_orthant() {
    // The offset from each sample to its nearest neighbour must fall in every orthant about
    // equally often: a sampler that only proposes candidates towards +x fails this.
    let pts = Sampler::<3>::new(0.04)
        .with_periodic(true)
        .with_seed(3)
        .generate()
        .unwrap();
    let n = pts.len();
    let mut counts = [0usize; 8];
    for (i, p) in pts.iter().enumerate() {
        let mut best = (f64::INFINITY, 0usize);
        for (j, q) in pts.iter().enumerate() {
            if i != j {
                let d: f64 = (0..3).map(|a| (p[a] - q[a]).powi(2)).sum();
                if d < best.0 {
                    best = (d, j);
                }
            }
        }
        let q = pts[best.1];
        let o = (0..3).fold(0, |o, a| o | (usize::from(q[a] > p[a]) << a));
        counts[o] += 1;
    }
    let mean = n as f64 / 8.0;
    for c in counts {
        assert!((c as f64 - mean).abs() < 5.0 * mean.sqrt(), "{counts:?}");
    }
}

#[test]
fn domain_smaller_than_r_holds_one_sample() {
    for algo in Algorithm::GROWTH {
        let pts = Sampler::<2>::new(1.0)
            .with_box([0.0, 0.0], [0.5, 0.3])
            .with_algorithm(algo)
            .generate()
            .unwrap();
        assert_eq!(pts.len(), 1, "{algo}");
        let pts = Sampler::<3>::new(2.0)
            .with_ball([1.0, 1.0, 1.0], 0.5)
            .with_algorithm(algo)
            .generate()
            .unwrap();
        assert_eq!(pts.len(), 1, "{algo}");
        let pts = Sampler::<4>::new(3.0)
            .with_algorithm(algo)
            .generate()
            .unwrap();
        assert_eq!(pts.len(), 1, "{algo}");
        if algo != Algorithm::Maximal {
            let pts = Sampler::<6>::new(3.0)
                .with_algorithm(algo)
                .generate()
                .unwrap();
            assert_eq!(pts.len(), 1, "{algo}");
        }
    }
}

#[test]
fn bounds_near_1e9_stay_exact() {
    let lo = [1e9, -1e9];
    let hi = [1e9 + 1.0, -1e9 + 0.7];
    for periodic in [false, true] {
        let pts = Sampler::<2>::new(0.01)
            .with_box(lo, hi)
            .with_periodic(periodic)
            .generate()
            .unwrap();
        assert!(pts.len() > 2000);
        let set = PointSet::from_points(&pts);
        let ext = [1.0, 0.7];
        assert!(brute_min(&set.coords, 2, periodic.then_some(&ext[..])) >= 0.01);
        assert!(
            pts.iter()
                .all(|p| (0..2).all(|i| p[i] >= lo[i] && p[i] < hi[i]))
        );
    }
}

#[test]
fn extents_that_are_not_whole_cells() {
    // 1/0.0707 cells across: neither the slot nor the bucket grid divides it evenly.
    for periodic in [false, true] {
        let pts = Sampler::<2>::new(0.1)
            .with_box([0.0, 0.0], [1.0, 0.3337])
            .with_periodic(periodic)
            .generate()
            .unwrap();
        let set = PointSet::from_points(&pts);
        let ext = [1.0, 0.3337];
        assert!(brute_min(&set.coords, 2, periodic.then_some(&ext[..])) >= 0.1);
        let pts = Sampler::<4>::new(0.3)
            .with_box([0.0; 4], [1.0, 0.77, 1.31, 0.5])
            .with_periodic(periodic)
            .generate()
            .unwrap();
        let set = PointSet::from_points(&pts);
        let ext = [1.0, 0.77, 1.31, 0.5];
        assert!(brute_min(&set.coords, 4, periodic.then_some(&ext[..])) >= 0.3);
    }
}

#[test]
fn periodic_domains_narrower_than_2r() {
    for w in [0.15, 0.25, 0.39] {
        let pts = Sampler::<2>::new(0.2)
            .with_box([0.0, 0.0], [w, 2.0])
            .with_periodic(true)
            .generate()
            .unwrap();
        let set = PointSet::from_points(&pts);
        assert!(brute_min(&set.coords, 2, Some(&[w, 2.0])) >= 0.2, "w = {w}");
    }
}

#[test]
fn every_error_variant() {
    for r in [f64::NAN, f64::INFINITY, 0.0, -1.0] {
        assert!(matches!(
            Sampler::<2>::new(r).generate(),
            Err(Error::InvalidRadius(_))
        ));
    }
    assert_eq!(
        Sampler::<2>::new(0.1).with_k(0).generate().unwrap_err(),
        Error::InvalidK(0)
    );
    assert!(matches!(
        Sampler::<2>::new(0.1)
            .with_box([0.0, 1.0], [1.0, 0.5])
            .generate(),
        Err(Error::InvalidBounds { axis: 1, .. })
    ));
    assert!(matches!(
        Sampler::<2>::new(0.1)
            .with_ball([0.0, 0.0], -1.0)
            .generate(),
        Err(Error::InvalidBall { .. })
    ));
    assert!(matches!(
        Sampler::<2>::new(0.1)
            .with_ball([0.0, 0.0], 1.0)
            .with_periodic(true)
            .generate(),
        Err(Error::PeriodicNeedsBox { .. })
    ));
    assert!(matches!(
        Sampler::<2>::new(1e-9).generate(),
        Err(Error::OverBudget { .. })
    ));
    assert!(matches!(
        Sampler::<10>::new(1e-4).generate(),
        Err(Error::OverBudget { .. })
    ));
    assert!(matches!(
        Sampler::<2>::new(1e-3)
            .with_box([1e15, 0.0], [1e15 + 1e4, 1.0])
            .generate(),
        Err(Error::Unresolvable { .. })
    ));
    struct Nothing;
    impl poisson_core::Domain<2> for Nothing {
        fn contains(&self, _: &[f64; 2]) -> bool {
            false
        }
        fn bounds(&self) -> Aabb<2> {
            Aabb::UNIT
        }
    }
    assert!(matches!(
        Sampler::<2>::new(0.1).with_domain(Nothing).generate(),
        Err(Error::EmptyDomain { .. })
    ));
    let p = poisson_core::Params::new(0, poisson_core::Spacing::Radius(0.01));
    assert!(matches!(
        p.build().and_then(|s| s.generate(&mut |_| {}, None)),
        Err(Error::InvalidDimension { .. })
    ));
    let p = poisson_core::Params::new(3, poisson_core::Spacing::Radius(0.01))
        .with_bounds(vec![(0.0, 1.0)]);
    assert!(matches!(
        p.build().and_then(|s| s.generate(&mut |_| {}, None)),
        Err(Error::DimensionMismatch { .. })
    ));
    let flag = std::sync::atomic::AtomicBool::new(true);
    assert_eq!(
        Sampler::<2>::new(0.001).generate_with(|_| {}, Some(&flag)),
        Err(Error::Cancelled)
    );
}

#[test]
fn lazy_iterator_matches_generate() {
    let s = Sampler::<3>::new(0.1).with_seed(4);
    let lazy: Vec<[f64; 3]> = s.iter().unwrap().collect();
    assert_eq!(lazy, s.generate().unwrap());
    let first: Vec<[f64; 3]> = s.iter().unwrap().take(5).collect();
    assert_eq!(first, lazy[..5]);
}

#[test]
fn high_dimensions_in_bounded_memory() {
    // 10D with a grid that could not be dense: the sparse grid holds it.
    let pts = Sampler::<10>::new(0.9)
        .with_ball([0.0; 10], 2.0)
        .with_seed(1)
        .generate()
        .unwrap();
    let set = PointSet::from_points(&pts);
    assert!(pts.len() > 50);
    assert!(brute_min(&set.coords, 10, None) >= 0.9);
}

/// A million small sets, brute-force checked: 2D boxes (plain and periodic) and disks in
/// every algorithm, 3D every 4th seed, 5D every 10th, and the exact covering radius of each
/// 2D maximal set. Ignored by default because it takes minutes (about 3 on one core of the CI machine):
/// `cargo test --release -p poisson-core --test properties -- --ignored million`
/// (`MILLION_SEEDS=N` runs the first N seeds instead).
#[test]
#[ignore = "minutes of work; run on demand with the command in its doc comment"]
fn million_seed_sweep() {
    let seeds: u64 = std::env::var("MILLION_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let mut samples = 0u64;
    for seed in 0..seeds {
        let algo = Algorithm::GROWTH[(seed % 4) as usize];
        let periodic = seed % 3 == 0;
        let disk = seed % 3 == 1;
        let mut s = Sampler::<2>::new(0.2)
            .with_seed(seed)
            .with_algorithm(algo)
            .with_k(1 + (seed % 37) as usize);
        s = if disk {
            s.with_ball([0.5, 0.5], 0.5)
        } else {
            s.with_periodic(periodic)
        };
        let a = s.generate().unwrap();
        samples += a.len() as u64;
        assert!(!a.is_empty(), "seed {seed}: empty");
        assert!(
            a.iter().all(|p| s.shape().contains(p)),
            "seed {seed}: outside"
        );
        let set = PointSet::from_points(&a);
        let torus = [1.0, 1.0];
        assert!(
            brute_min(&set.coords, 2, periodic.then_some(&torus[..])) >= 0.2,
            "seed {seed}"
        );
        if algo == Algorithm::Maximal {
            let c = covering_radius_2d(&set.coords, s.shape(), [periodic && !disk; 2]).unwrap();
            assert!(c <= 0.2 * (1.0 + 1e-9), "seed {seed}: not maximal ({c})");
        }
        if seed % 4 == 0 {
            let b = Sampler::<3>::new(0.3)
                .with_seed(seed)
                .with_algorithm(algo)
                .with_periodic(periodic)
                .generate()
                .unwrap();
            let torus = [1.0; 3];
            let m = brute_min(
                &PointSet::from_points(&b).coords,
                3,
                periodic.then_some(&torus[..]),
            );
            assert!(m >= 0.3, "3D seed {seed}");
        }
        if seed % 10 == 0 && algo != Algorithm::Maximal {
            let b = Sampler::<5>::new(0.5)
                .with_seed(seed)
                .with_algorithm(algo)
                .generate()
                .unwrap();
            assert!(
                brute_min(&PointSet::from_points(&b).coords, 5, None) >= 0.5,
                "5D seed {seed}"
            );
        }
    }
    eprintln!("million-seed sweep: {seeds} seeds, {samples} 2D samples, no violation");
}

#[test]
fn maximal_golden_hash_is_stable() {
    // Maximal mode's streams: gap filling in the 2D and 3D slot grids and the 4D bucket
    // grid, in 2D buckets (initial points closer than r share a cell) and in 3D tiles. Update only on a
    // deliberate change of the stream, and say so in the changelog.
    let maximal = Algorithm::Maximal;
    let got = [
        fnv(&Sampler::<2>::new(0.05)
            .with_seed(2016)
            .with_algorithm(maximal)
            .generate()
            .unwrap()),
        fnv(&Sampler::<3>::new(0.2)
            .with_seed(2016)
            .with_algorithm(maximal)
            .generate()
            .unwrap()),
        fnv(&Sampler::<4>::new(0.3)
            .with_seed(2016)
            .with_algorithm(maximal)
            .generate()
            .unwrap()),
        fnv(&Sampler::<2>::new(0.05)
            .with_seed(2016)
            .with_algorithm(maximal)
            .with_initial(vec![[0.5, 0.5], [0.52, 0.5], [0.1, 0.9]])
            .generate()
            .unwrap()),
        fnv(&Sampler::<3>::new(0.04)
            .with_seed(2016)
            .with_algorithm(maximal)
            .with_tile_size(256)
            .generate()
            .unwrap()),
    ];
    assert_eq!(got, MAXIMAL_GOLDEN, "a maximal stream changed");
}
const MAXIMAL_GOLDEN: [u64; 5] = [
    2_144_766_450_556_180_193,
    9_798_254_235_272_116_023,
    13_042_368_686_594_896_455,
    12_108_977_578_159_886_105,
    14_301_519_645_663_946_539,
];
