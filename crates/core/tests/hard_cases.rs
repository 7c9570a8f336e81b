//! The hard cases of `docs/hard-cases.md`, one test (or more) per entry. Each names its entry.

#![allow(clippy::disallowed_methods, reason = "tests may use std arithmetic")]

use poisson_core::{Aabb, Algorithm, Ball, Error, Params, PointSet, Sampler, Shape, Spacing, ulp};
use poisson_measure::{count_close_pairs, coverage, covering_radius_2d, min_distance, rho};

fn flat<const N: usize>(pts: &[[f64; N]]) -> Vec<f64> {
    PointSet::from_points(pts).coords
}

/// All-pairs minimum distance.
fn brute_min(c: &[f64], dim: usize) -> f64 {
    let n = c.len() / dim;
    let mut best = f64::INFINITY;
    for i in 0..n {
        for j in i + 1..n {
            let d: f64 = (0..dim)
                .map(|a| (c[i * dim + a] - c[j * dim + a]).powi(2))
                .sum();
            best = best.min(d);
        }
    }
    best.sqrt()
}

/// Entry 1: a grid near the memory budget. The same run fits a budget just above what it
/// needs and fails with the bytes needed just below, in 2D (dense) and 10D (sparse).
#[test]
fn tiny_radius_at_the_memory_budget() {
    let r = 0.0005;
    let err = Sampler::<2>::new(r)
        .with_memory_budget(1 << 20)
        .generate()
        .unwrap_err();
    let Error::OverBudget { needed_bytes, .. } = err else {
        panic!("expected OverBudget, got {err:?}");
    };
    let needed = u64::try_from(needed_bytes).unwrap();
    assert!(needed > 1 << 20);
    let ok = Sampler::<2>::new(r)
        .with_memory_budget(needed)
        .generate()
        .unwrap();
    assert!(ok.len() > 2_000_000);
    assert!(matches!(
        Sampler::<2>::new(r)
            .with_memory_budget(needed - 1)
            .generate(),
        Err(Error::OverBudget { .. })
    ));
    // 10D: exact at a radius of a third of the box (the sparse grid has its own test,
    // properties.rs `high_dimensions_in_bounded_memory`), and a radius whose samples alone
    // would not fit is refused before any allocation.
    let pts = Sampler::<10>::new(0.9)
        .with_box([0.0; 10], [2.0; 10])
        .with_seed(3)
        .generate()
        .unwrap();
    assert!(pts.len() > 100, "{}", pts.len());
    assert!(brute_min(&flat(&pts), 10) >= 0.9);
    let err = Sampler::<10>::new(1e-3).generate().unwrap_err();
    assert!(matches!(err, Error::OverBudget { .. }), "{err:?}");
    assert!(err.to_string().contains("memory budget of 4 GiB"), "{err}");
}

/// Entry 2: bounds around 1e15 and extents of very different sizes.
#[test]
fn bounds_near_1e15_and_unresolvable_radii() {
    let lo = [1e15, -1e15];
    let hi = [1e15 + 20_000.0, -1e15 + 15_000.0];
    // ulp(1e15) = 0.125: 4096 ulps = 512 is the smallest radius allowed there.
    assert_eq!(ulp(1e15), 0.125);
    let pts = Sampler::<2>::new(600.0)
        .with_box(lo, hi)
        .generate()
        .unwrap();
    assert!(pts.len() > 300);
    assert!(brute_min(&flat(&pts), 2) >= 600.0);
    assert!(
        pts.iter()
            .all(|p| (0..2).all(|i| p[i] >= lo[i] && p[i] < hi[i]))
    );
    let err = Sampler::<2>::new(500.0)
        .with_box(lo, hi)
        .generate()
        .unwrap_err();
    let Error::Unresolvable { min_radius, .. } = err else {
        panic!("expected Unresolvable, got {err:?}");
    };
    assert_eq!(min_radius, 512.0);
    // Extents 1000 and 0.01: a near-1D strip, exact all along.
    let pts = Sampler::<2>::new(0.004)
        .with_box([0.0, 0.0], [1000.0, 0.01])
        .with_seed(2)
        .generate()
        .unwrap();
    let c = flat(&pts);
    assert!(pts.len() > 200_000);
    assert!(min_distance(&c, 2, None).unwrap() >= 0.004);
    assert_eq!(count_close_pairs(&c, 2, 0.004, None), 0);
}

/// Entry 3: a domain smaller than r on one axis; r exactly equal to an extent.
#[test]
fn domain_smaller_than_r_on_one_axis_and_r_equal_to_extent() {
    // Thinner than r: classic candidates come from the whole shell, so most miss the strip
    // and Bridson may stop early (still exact); maximal mode fills the strip to a chain.
    let strip = Sampler::<2>::new(0.05).with_box([0.0, 0.0], [1.0, 0.01]);
    for seed in 0..20 {
        let c = flat(&strip.clone().with_seed(seed).generate().unwrap());
        assert!(!c.is_empty());
        assert!(brute_min(&c, 2) >= 0.05);
        let m = flat(
            &strip
                .clone()
                .with_seed(seed)
                .with_algorithm(Algorithm::Maximal)
                .generate()
                .unwrap(),
        );
        assert!(
            (10..=21).contains(&(m.len() / 2)),
            "seed {seed}: {}",
            m.len() / 2
        );
        assert!(brute_min(&m, 2) >= 0.05);
        let cover = covering_radius_2d(
            &m,
            &Shape::Box(Aabb::new([0.0, 0.0], [1.0, 0.01])),
            [false; 2],
        )
        .unwrap();
        assert!(cover <= 0.05, "seed {seed}: covering radius {cover}");
    }
    // r equal to the extent of [0, 1): two points of a half-open unit interval are always
    // closer than 1, so exactly one sample in 1D, in every algorithm. In 2D and 3D opposite
    // corners are sqrt(d) apart, so up to 2^d samples fit, and maximal mode still covers.
    for algo in Algorithm::GROWTH {
        for dim in [1usize, 2, 3] {
            let set = Params::new(dim, Spacing::Radius(1.0))
                .with_algorithm(algo)
                .with_seed(7)
                .build()
                .and_then(|s| s.generate(&mut |_| {}, None))
                .unwrap();
            if dim == 1 {
                assert_eq!(set.len(), 1, "{algo}");
            }
            assert!(set.len() <= 1 << dim, "{algo} {dim}D: {}", set.len());
            assert!(set.len() < 2 || brute_min(&set.coords, dim) >= 1.0);
            if dim == 2 && algo == Algorithm::Maximal {
                let cover = covering_radius_2d(&set.coords, &Shape::Box(Aabb::UNIT), [false; 2]);
                assert!(cover.unwrap() <= 1.0);
            }
        }
    }
    // A ball smaller than r: one sample, inside it.
    let pts = Sampler::<3>::new(1.0)
        .with_ball([5.0, -5.0, 0.0], 0.01)
        .generate()
        .unwrap();
    assert_eq!(pts.len(), 1);
    assert!(
        Ball {
            center: [5.0, -5.0, 0.0],
            radius: 0.01
        }
        .contains(&pts[0])
    );
}

/// Entry 5: candidates exactly at distance r are accepted (min distance >= r, not > r), and
/// points exactly on cell boundaries are found by the grid. A 1D lattice at exactly r (0.25,
/// exact in binary) fills [0, 1) with exactly 4 samples at most, and maximal mode's exact
/// covering radius never exceeds r.
#[test]
fn candidates_at_exactly_r_and_samples_on_cell_boundaries() {
    for seed in 0..200 {
        let pts = Sampler::<1>::new(0.25).with_seed(seed).generate().unwrap();
        assert!(pts.len() <= 4, "seed {seed}: {}", pts.len());
        let mut xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
        xs.sort_by(f64::total_cmp);
        assert!(xs.windows(2).all(|w| w[1] - w[0] >= 0.25));
    }
    // The surface variant proposes candidates at r (1 + 1e-7): right at the edge, all seeds.
    for seed in 0..50 {
        let c = flat(
            &Sampler::<2>::new(0.0625)
                .with_algorithm(Algorithm::Surface)
                .with_seed(seed)
                .generate()
                .unwrap(),
        );
        assert!(brute_min(&c, 2) >= 0.0625, "seed {seed}");
    }
    // Points exactly on cell boundaries (multiples of 1/16) in the metrics' grid.
    let lattice: Vec<f64> = (0..16)
        .flat_map(|i| (0..16).flat_map(move |j| [f64::from(i) / 16.0, f64::from(j) / 16.0]))
        .collect();
    assert_eq!(min_distance(&lattice, 2, None), Some(1.0 / 16.0));
    assert_eq!(count_close_pairs(&lattice, 2, 1.0 / 16.0, None), 0);
    assert_eq!(
        count_close_pairs(&lattice, 2, 1.0 / 16.0 + 1e-12, None),
        2 * 16 * 15
    );
}

/// Entry 5b: the upper bound. Boxes are half-open, [min, max): no sample is ever on max; on a
/// periodic axis max is the same point as min.
#[test]
fn no_sample_on_the_upper_bound() {
    for seed in 0..100 {
        for periodic in [false, true] {
            let pts = Sampler::<2>::new(0.3)
                .with_box([-1.0, 2.0], [0.0, 2.5])
                .with_periodic(periodic)
                .with_seed(seed)
                .generate()
                .unwrap();
            assert!(
                pts.iter()
                    .all(|p| p[0] < 0.0 && p[1] < 2.5 && p[0] >= -1.0 && p[1] >= 2.0)
            );
        }
    }
}

/// Entry 6: k = 1 and a very large k; dimensions 1 and 12.
#[test]
fn extreme_k_and_dimensions() {
    let one = flat(
        &Sampler::<2>::new(0.05)
            .with_k(1)
            .with_seed(4)
            .generate()
            .unwrap(),
    );
    assert!(one.len() / 2 >= 1);
    assert!(brute_min(&one, 2) >= 0.05);
    let many = flat(&Sampler::<2>::new(0.1).with_k(100_000).generate().unwrap());
    assert!(brute_min(&many, 2) >= 0.1);
    // With so many candidates the set is nearly maximal: almost nothing left uncovered.
    let b = [(0.0, 1.0), (0.0, 1.0)];
    let cov = coverage(&many, 2, 0.1, &b, false, &|_| true, 100_000, 1);
    assert!(cov.uncovered < 1e-3, "{cov:?}");
    // 12D in a box only two radii wide: most candidates leave the box, so a run can end at
    // its first sample (seed 0 does; about half the seeds do); every run is exact.
    let mut grew = 0;
    for seed in 0..8 {
        let set = Params::new(12, Spacing::Radius(1.0))
            .with_bounds(vec![(0.0, 2.0); 12])
            .with_seed(seed)
            .build()
            .and_then(|s| s.generate(&mut |_| {}, None))
            .unwrap();
        grew += usize::from(set.len() > 1000);
        assert!(set.len() < 2 || min_distance(&set.coords, 12, None).unwrap() >= 1.0);
        assert_eq!(count_close_pairs(&set.coords, 12, 1.0, None), 0);
    }
    assert!(grew >= 2, "{grew} of 8 seeds grew");
    let err = Params::new(13, Spacing::Radius(0.01))
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .unwrap_err();
    assert!(matches!(err, Error::InvalidDimension { got: 13, max: 12 }));
}

/// Entry 7: metrics on degenerate sets: 0 or 1 point, all points equal, a huge N.
#[test]
fn metrics_on_degenerate_sets() {
    let unit = Shape::Box(Aabb::UNIT);
    let b = [(0.0, 1.0), (0.0, 1.0)];
    assert_eq!(min_distance(&[], 2, None), None);
    assert_eq!(min_distance(&[0.3, 0.3], 2, None), None);
    assert_eq!(count_close_pairs(&[], 2, 0.1, None), 0);
    assert_eq!(rho(0.1, 0, 1.0, 2), None);
    assert_eq!(
        covering_radius_2d(&[], &unit, [false; 2]),
        Ok(f64::INFINITY)
    );
    let one = covering_radius_2d(&[0.0, 0.0], &unit, [false; 2]).unwrap();
    assert!((one - 2f64.sqrt()).abs() < 1e-12);
    // 500 copies of one point: distance 0, every pair close, coverage of a disk.
    let same = vec![0.5; 1000];
    assert_eq!(min_distance(&same, 2, None), Some(0.0));
    assert_eq!(count_close_pairs(&same, 2, 0.1, None), 500 * 499 / 2);
    let cov = coverage(&same, 2, 0.25, &b, false, &|_| true, 50_000, 2);
    let expect = 1.0 - core::f64::consts::PI * 0.0625;
    assert!(
        (cov.uncovered - expect).abs() < 5.0 * cov.std_error + 1e-3,
        "{cov:?}"
    );
    let c = covering_radius_2d(&same, &unit, [false; 2]).unwrap();
    assert!((c - 0.5f64.sqrt()).abs() < 1e-12);
    // NaN and infinite coordinates do not panic or hang.
    let bad = [f64::NAN, 0.5, 0.2, f64::INFINITY, 0.1, 0.1];
    let _ = min_distance(&bad, 2, None);
    let _ = count_close_pairs(&bad, 2, 0.1, None);
    let _ = coverage(&bad, 2, 0.1, &b, false, &|_| true, 1000, 3);
    let _ = covering_radius_2d(&bad, &unit, [false; 2]);
    // A huge N: two million samples, exact minimum distance in linear time.
    let big = flat(&Sampler::<2>::new(0.0005).with_seed(1).generate().unwrap());
    assert!(big.len() / 2 > 2_000_000);
    let m = min_distance(&big, 2, None).unwrap();
    assert!((0.0005..0.0006).contains(&m), "{m}");
    assert_eq!(count_close_pairs(&big, 2, 0.0005, None), 0);
}

/// Entry 9: what fuzzing found, kept as regressions. A radius of 1e-305 in a subnormal
/// extent squared to 0 and the shell sampler looped forever; now radii and coordinates are
/// held where squares stay normal. A point far outside a periodic box made the covering
/// radius gather thousands of images; now periodic samples are wrapped first.
#[test]
fn fuzz_regressions() {
    let err = Sampler::<1>::new(1.0027589838452795e-305)
        .with_box([1.265e-321], [1.265e-321 + 5.562684646591794e-309])
        .with_k(92)
        .generate()
        .unwrap_err();
    assert!(
        matches!(err, Error::OutOfRange { what: "radius", .. }),
        "{err:?}"
    );
    assert!(err.to_string().contains("radius must be between"), "{err}");
    let err = Sampler::<2>::new(1e140)
        .with_box([0.0, 0.0], [1e160, 1.0])
        .generate()
        .unwrap_err();
    assert!(
        matches!(err, Error::OutOfRange { what: "bounds", .. }),
        "{err:?}"
    );
    assert!(matches!(
        Sampler::<2>::new(1e200).generate(),
        Err(Error::OutOfRange { what: "radius", .. })
    ));
    let unit = Shape::Box(Aabb::UNIT);
    let c = covering_radius_2d(&[21.0, 21.0], &unit, [true; 2]).unwrap();
    assert!((c - 0.5f64.sqrt()).abs() < 1e-12, "{c}");
    // A 4D box of volume 1e-476 (0 in f64) at r = 8e-121: about 500k samples. The volume
    // used to round to 0 and let the run past any budget; it is now counted in units of r^4.
    let r = 8.041323211422407e-121;
    let e = 4.483094640249093e-120;
    let err = Sampler::<4>::new(r)
        .with_box([0.0; 4], [e, e, e, 1.1476722279037678e-117])
        .with_memory_budget(1 << 20)
        .generate()
        .unwrap_err();
    assert!(matches!(err, Error::OverBudget { .. }), "{err:?}");
    // The same with a fourth axis far thinner than r: one layer of a 3D set, ~500k samples.
    let err = Sampler::<4>::new(r)
        .with_box([0.0; 4], [e, e, 2.47e-116, 1.6e-309])
        .with_memory_budget(1 << 20)
        .generate()
        .unwrap_err();
    assert!(matches!(err, Error::OverBudget { .. }), "{err:?}");
    // A box whose area underflows to 0: the grid stays about two cells per sample.
    let tiny = Shape::Box(Aabb::new([0.0, 0.0], [2.78e-309, 1.089e-320]));
    assert!(covering_radius_2d(&[1e-309, 5e-321], &tiny, [false; 2]).is_ok());
    // A sample 1e10 away from a bounded box: the walk stays on the grid.
    let c = covering_radius_2d(&[0.0, 11_111_111_111.0], &unit, [false; 2]).unwrap();
    assert!(c > 1.1e10 && c.is_finite(), "{c}");
    // A periodic box 1e188 times narrower than r: the neighbourhood is clamped to the grid
    // (it overflowed to nothing, and every candidate was accepted).
    let pts = Sampler::<1>::new(8.041323211422407e-121)
        .with_box(
            [1.0185275587317038e-305],
            [1.0185275587317038e-305 + 5.56268514393456e-309],
        )
        .with_periodic(true)
        .with_k(4)
        .generate()
        .unwrap();
    assert_eq!(pts.len(), 1);
    let pts = Sampler::<2>::new(1e6)
        .with_box([0.0, 0.0], [1e-9, 1e-9])
        .with_periodic(true)
        .generate()
        .unwrap();
    assert_eq!(pts.len(), 1);
}

/// A maximal set in the box `b`, periodic along y when `periodic`: its size and exact
/// covering radius.
fn maximal_strip(b: Aabb<2>, periodic: bool, r: f64, k: usize, seed: u64) -> (usize, f64) {
    let axes = [false, periodic];
    let pts = Sampler::<2>::new(r)
        .with_box(b.min, b.max)
        .with_periodic_axes(axes)
        .with_k(k)
        .with_seed(seed)
        .with_algorithm(Algorithm::Maximal)
        .generate()
        .expect("a set");
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let c = poisson_measure::covering_radius_2d(&flat, &Shape::Box(b), axes).expect("cover");
    (pts.len(), c)
}

/// Found by the `sampler` fuzz target (2026-12-16): the covering radius of a box 1e-221 by
/// 1e-202, periodic on its long axis. Squared distances underflowed, and a periodic axis
/// walked cells counted by the other axis's (1e20 times smaller) side, so it never ended.
#[test]
fn covering_radius_at_tiny_anisotropic_scales() {
    let lo = [1.086_453_555_927_7e-311, 2.444_539_151_514_52e-309];
    let hi = [
        lo[0] + 1.249_785_523_836_551_2e-221,
        lo[1] + 2.815_767_752_020_184_3e-202,
    ];
    let (n, c) = maximal_strip(Aabb::new(lo, hi), true, 3.326_531_125_006_367_4e-111, 30, 0);
    assert_eq!(n, 1);
    // Half the period along y (the x extent is negligible), within rounding.
    let half = 0.5 * (hi[1] - lo[1]);
    assert!((c - half).abs() <= 1e-9 * half, "{c} against {half}");
}

/// The box the sampler fuzz target found twice: 1e-221 wide from `x0`, 2e-110 long from
/// y = 1e-309.
fn fuzz_strip(x0: f64) -> Aabb<2> {
    let lo = [x0, 1.053_889_209_260_376e-309];
    let hi = [
        lo[0] + 1.314_063_876_594_556_5e-221,
        lo[1] + 2.092_424_002_942_166e-110,
    ];
    Aabb::new(lo, hi)
}

#[test]
fn maximal_fills_a_box_far_thinner_than_long_at_tiny_scales() {
    // Found by the sampler fuzz target: 1e-221 wide at x = 1e-311, 2e-110 long (periodic),
    // r = 3.3e-111. Splitting stopped at level 0 because the ulps of the y coordinates were
    // weighed against the x side, so a gap of 2.1r between samples stayed open.
    let strip = fuzz_strip(1.086_453_555_927_7e-311);
    let r = 3.326_531_125_006_367_4e-111;
    for seed in [302_303_107_079_995_391, 0, 1, 2, 3] {
        let (_, c) = maximal_strip(strip, true, r, 1535, seed);
        assert!(
            c <= r * (1.0 + 1e-9),
            "seed {seed}: covering radius {c} against r = {r}"
        );
    }
}

#[test]
fn covering_radius_of_a_strip_far_longer_than_wide() {
    // Found by the sampler fuzz target (a timeout): a maximal set in a box 1e-221 wide and
    // 2e-110 long (periodic), r = 2.7e-112. The covering radius's nearest-sample search grew
    // square rings of cells until they passed the narrower side times the ring count, so from
    // each of 256 cells 1e-111 by 0.006 (in the box's units) it walked the whole grid's rings,
    // 2.3e7 visits: 7.0 s for seed 0 in a release build, over a minute under the fuzzer for
    // its seed. Now well under a millisecond.
    let strip = fuzz_strip(3.787_615_500_671_483e-270);
    let r = 2.728_795_063_481_686e-112;
    for seed in [302_422_872_243_044_351, 0, 1] {
        let (n, c) = maximal_strip(strip, true, r, 1535, seed);
        // About one sample per r of the 77r period, r to 2r apart.
        assert!((39..=77).contains(&n), "seed {seed}: {n} samples");
        assert!(
            c <= r * (1.0 + 1e-9) && c >= 0.5 * r,
            "seed {seed}: covering radius {c} against r = {r}"
        );
    }
}

#[test]
fn maximal_fills_a_box_one_ulp_wide() {
    // Found by the sampler fuzz target: a box 5e-324 wide (one ulp at x = 1e-311) and 2e-110
    // long, r = 2.7e-112. x cannot be split, and that stopped the splitting of y too (every
    // axis stopped at the first to run out of ulps), so gaps of 1.2r stayed open.
    let lo = [1.086_453_555_927_7e-311, 1.053_889_209_260_376e-309];
    let hi = [lo[0] + 5e-324, lo[1] + 2.092_424_007_549_183_3e-110];
    assert!(hi[0] > lo[0]);
    let r = 2.728_795_063_481_686e-112;
    for seed in [302_584_582_056_706_047, 0, 1] {
        let (_, c) = maximal_strip(Aabb::new(lo, hi), false, r, 1280, seed);
        assert!(
            c <= r * (1.0 + 1e-9),
            "seed {seed}: covering radius {c} against r = {r}"
        );
    }
}
