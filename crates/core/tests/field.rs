//! Variable radius ([`Sampler::with_radius_field`]): the "bigger disks" rule checked by brute
//! force over random smooth and step fields in 1-4D, containment, determinism, density
//! fidelity against uniform Bridson and against the integral of r^-d, the stats of a field
//! set, and every bad input.

#![allow(clippy::disallowed_methods, reason = "tests may use std arithmetic")]

use poisson_core::{
    Aabb, Algorithm, Error, Params, PointSet, Sampler, ShapeKind, Spacing, field::Density,
    field::DensitySource, field::LinearGradient, field::Luma, field::RadiusMap,
};
use poisson_measure::stats;
use proptest::prelude::*;
use std::sync::Arc;

mod common;

/// Pairs closer than the larger of their radii, by brute force (toroidal on `torus`).
fn brute_conflicts<const N: usize>(
    pts: &[[f64; N]],
    radius: &dyn Fn(&[f64; N]) -> f64,
    torus: Option<[f64; N]>,
) -> usize {
    let r: Vec<f64> = pts.iter().map(radius).collect();
    let mut n = 0;
    common::each_pair(pts, torus, |i, j, d2| {
        let m = r[i].max(r[j]);
        n += usize::from(d2 < m * m);
    });
    n
}

/// A shared field.
type Field<const N: usize> = Arc<dyn Fn(&[f64; N]) -> f64 + Send + Sync>;

/// A smooth field: a sum of two waves mapped into [r_min, r_max].
fn smooth<const N: usize>(
    freq: [f64; 2],
    phase: f64,
    r_min: f64,
    r_max: f64,
) -> impl Fn(&[f64; N]) -> f64 + Send + Sync + Clone {
    move |p: &[f64; N]| {
        let s: f64 = p.iter().sum();
        let t = 0.5 + 0.25 * (freq[0] * s + phase).sin() + 0.25 * (freq[1] * p[0]).cos();
        r_min + (r_max - r_min) * t.clamp(0.0, 1.0)
    }
}

/// A step field: r_min below `at` on axis 0, r_max above (a jump, possibly on a cell edge).
fn step<const N: usize>(
    at: f64,
    r_min: f64,
    r_max: f64,
) -> impl Fn(&[f64; N]) -> f64 + Send + Sync + Clone {
    move |p: &[f64; N]| if p[0] < at { r_min } else { r_max }
}

fn algorithm() -> impl Strategy<Value = Algorithm> {
    prop_oneof![
        Just(Algorithm::Bridson),
        Just(Algorithm::Surface),
        Just(Algorithm::Dart)
    ]
}

/// One random case: the rule holds by brute force, every sample is in the domain, and the
/// same seed gives the same bits (on another thread count). `tiled`: tiles of 16 expected
/// samples at r_max, so even these small domains are tiled.
#[allow(clippy::too_many_arguments)]
fn check<const N: usize>(
    seed: u64,
    r_min: f64,
    ratio: f64,
    stepped: bool,
    at: f64,
    ball: bool,
    periodic: bool,
    algo: Algorithm,
    tiled: bool,
) -> Result<(), TestCaseError> {
    let r_max = r_min * ratio;
    let field: Field<N> = if stepped {
        Arc::new(step::<N>(at, r_min, r_max))
    } else {
        Arc::new(smooth::<N>([3.0 + at * 9.0, 5.0], at * 7.0, r_min, r_max))
    };
    let f2 = field.clone();
    let mut s = Sampler::<N>::new(r_min)
        .with_seed(seed)
        .with_algorithm(algo)
        .with_shared_field(Arc::new(move |p: &[f64; N]| f2(p)), r_min, r_max);
    if tiled {
        s = s.with_tile_size(16);
    }
    let periodic = periodic && !ball;
    if ball {
        s = s.with_ball([0.5; N], 0.5);
    } else {
        s = s.with_periodic(periodic);
    }
    let pts = s
        .generate()
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert!(!pts.is_empty());
    for p in &pts {
        prop_assert!(s.shape().contains(p), "{p:?} outside");
    }
    let torus = periodic.then_some([1.0; N]);
    let bad = brute_conflicts(&pts, &|p| field(p), torus);
    prop_assert_eq!(bad, 0, "{} samples, {} conflicts", pts.len(), bad);
    let again = s.clone().with_threads(3).generate().expect("second run");
    prop_assert!(again == pts, "not reproducible");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn the_rule_holds_in_1d_and_2d(seed: u64, ratio in 1.0..30.0f64, stepped: bool, at in 0.0..1.0f64,
                                    ball: bool, periodic: bool, algo in algorithm(), tiled: bool) {
        check::<1>(seed, 0.004, ratio, stepped, at, ball, periodic, algo, tiled)?;
        check::<2>(seed, 0.015, ratio.min(8.0), stepped, at, ball, periodic, algo, tiled)?;
    }

    #[test]
    fn the_rule_holds_in_3d_and_4d(seed: u64, ratio in 1.0..4.0f64, stepped: bool, at in 0.0..1.0f64,
                                    ball: bool, periodic: bool, algo in algorithm(), tiled: bool) {
        check::<3>(seed, 0.07, ratio, stepped, at, ball, periodic, algo, tiled)?;
        check::<4>(seed, 0.16, ratio.min(2.5), stepped, at, ball, periodic, algo, tiled)?;
    }
}

#[test]
fn jumps_on_cell_edges_keep_the_rule() {
    // r_min = 2^-7: the level grids' cells are powers of two, so a jump at 0.5 sits on an
    // edge of every level.
    let (r_min, r_max) = (1.0 / 128.0, 1.0 / 16.0);
    for at in [0.5, 0.25, 0.5 - 1e-12] {
        let f = step::<2>(at, r_min, r_max);
        let pts = Sampler::<2>::new(r_min)
            .with_seed(4)
            .with_radius_field(f.clone(), r_min, r_max)
            .generate()
            .unwrap();
        assert_eq!(brute_conflicts(&pts, &f, None), 0);
        // Dense where the field is small.
        let fine = pts.iter().filter(|p| p[0] < at).count() as f64 / at;
        let coarse = pts.iter().filter(|p| p[0] >= at).count() as f64 / (1.0 - at);
        assert!(fine > 20.0 * coarse, "{fine} {coarse}");
    }
}

/// Mean count over seeds.
fn mean_count(make: impl Fn(u64) -> Sampler<2>) -> f64 {
    let seeds = 0..6u64;
    let n = seeds.clone().count() as f64;
    seeds
        .map(|s| make(s).generate().expect("run").len() as f64)
        .sum::<f64>()
        / n
}

#[test]
fn a_constant_field_has_uniform_density() {
    for algo in [Algorithm::Bridson, Algorithm::Surface, Algorithm::Dart] {
        let r = 0.012;
        let uniform = mean_count(|s| Sampler::new(r).with_seed(s).with_algorithm(algo));
        let field = mean_count(|s| {
            Sampler::new(r)
                .with_seed(s)
                .with_algorithm(algo)
                .with_radius_field(move |_: &[f64; 2]| r, r, r)
        });
        let rel = field / uniform - 1.0;
        assert!(rel.abs() < 0.05, "{algo}: {field} vs {uniform} ({rel:+.3})");
    }
}

#[test]
fn counts_per_strip_follow_the_integral_of_r_to_the_minus_d() {
    // r = a + b x over the unit square: the share of strip [x0, x1] is
    // (1 / (a + b x0) - 1 / (a + b x1)) / (1 / a - 1 / (a + b)).
    let (a, b) = (0.004, 0.016);
    let g = LinearGradient::along(0, &Aabb::UNIT, RadiusMap::new(a, a + b)).unwrap();
    let mut counts = [0.0f64; 5];
    for seed in 0..4 {
        let pts = Sampler::<2>::new(a)
            .with_seed(seed)
            .with_radius_field(g, a, a + b)
            .generate()
            .unwrap();
        for p in &pts {
            counts[((p[0] * 5.0) as usize).min(4)] += 1.0;
        }
    }
    let total: f64 = counts.iter().sum();
    let inv = |x: f64| 1.0 / (a + b * x);
    for (i, c) in counts.iter().enumerate() {
        let (x0, x1) = (i as f64 / 5.0, (i + 1) as f64 / 5.0);
        let share = (inv(x0) - inv(x1)) / (inv(0.0) - inv(1.0));
        let rel = c / (total * share) - 1.0;
        assert!(
            rel.abs() < 0.05,
            "strip {i}: {c} against {} ({rel:+.3})",
            total * share
        );
    }
}

#[test]
fn stats_measure_the_rule_and_the_fidelity() {
    let density = Density {
        source: DensitySource::Gradient { axis: 0 },
        map: RadiusMap::new(0.004, 0.02),
    };
    let params = Params::new(2, Spacing::Field(density.clone())).with_seed(3);
    let set = params
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .unwrap();
    let st = stats(&set, &params, 20_000).unwrap();
    assert_eq!(st.pairs_closer_than_radius, 0);
    let fid = st.density.clone().unwrap();
    assert!(fid.cells_used >= 4, "{fid:?}");
    assert!(fid.max_relative_error < 0.1, "{fid:?}");
    // Bridson leaves few gaps where one more sample fits.
    assert!(st.uncovered_fraction < 0.05, "{}", st.uncovered_fraction);
    assert!(st.to_json()["density_fidelity"]["max_relative_error"].is_number());
    // A planted violation is counted: the first point again, a hair away.
    let mut coords = set.coords.clone();
    coords.extend_from_slice(&[set.coords[0] + 1e-6, set.coords[1]]);
    let bad = PointSet::new(2, coords).unwrap();
    assert_eq!(
        stats(&bad, &params, 1000).unwrap().pairs_closer_than_radius,
        1
    );
    // The uniform radius is not what the pairs are measured against.
    let st_uniform = stats(&set, &params.with_spacing(Spacing::Radius(0.02)), 1000).unwrap();
    assert!(st_uniform.pairs_closer_than_radius > 0);
}

#[test]
fn an_image_field_stipples_dark_parts_densely() {
    // Left half black, right half white.
    let luma = Luma::from_grey8(2, 1, &[0, 255]).unwrap();
    let params = Params::new(
        2,
        Spacing::Field(Density {
            source: DensitySource::Image(Arc::new(luma)),
            map: RadiusMap::new(0.005, 0.03),
        }),
    );
    let set = params
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .unwrap();
    let left = set.iter().filter(|p| p[0] < 0.25).count();
    let right = set.iter().filter(|p| p[0] > 0.75).count();
    assert!(left > 10 * right, "{left} {right}");
    let st = stats(&set, &params, 1000).unwrap();
    assert_eq!(st.pairs_closer_than_radius, 0);
    // A picture has two dimensions only.
    let p3 = Params::new(
        3,
        Spacing::Field(params.density().expect("a field").clone()),
    );
    let e = p3
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .unwrap_err();
    assert!(matches!(e, Error::DimensionMismatch { .. }), "{e}");
}

#[test]
fn bad_fields_are_refused_with_the_point() {
    let nan = Sampler::<2>::new(0.01)
        .with_radius_field(
            |p: &[f64; 2]| if p[0] > 0.5 { f64::NAN } else { 0.02 },
            0.01,
            0.05,
        )
        .generate()
        .unwrap_err();
    assert_eq!(nan.parameter(), Some("radius_field"));
    let msg = nan.to_string();
    assert!(msg.contains("NaN") && msg.contains(" at ("), "{msg}");
    let low = Sampler::<2>::new(0.01)
        .with_radius_field(|_: &[f64; 2]| 0.001, 0.01, 0.05)
        .generate()
        .unwrap_err();
    assert!(low.to_string().contains("0.001"), "{low}");
    for (a, b, name) in [
        (0.0, 0.1, "r_min"),
        (-1.0, 0.1, "r_min"),
        (0.2, 0.1, "r_min"),
        (0.1, f64::NAN, "r_max"),
    ] {
        let e = Sampler::<2>::new(0.01)
            .with_radius_field(|_: &[f64; 2]| 0.1, a, b)
            .generate()
            .unwrap_err();
        assert_eq!(e.parameter(), Some(name), "{a} {b}: {e}");
    }
    let maximal = Sampler::<2>::new(0.01)
        .with_algorithm(Algorithm::Maximal)
        .with_radius_field(|_: &[f64; 2]| 0.02, 0.01, 0.05)
        .generate()
        .unwrap_err();
    assert!(matches!(maximal, Error::Unsupported { .. }), "{maximal}");
    let iter = Sampler::<2>::new(0.01)
        .with_radius_field(|_: &[f64; 2]| 0.02, 0.01, 0.05)
        .iter()
        .unwrap_err();
    assert!(matches!(iter, Error::Unsupported { .. }));
}

#[test]
fn extreme_ratios_stay_bounded_or_fail_cleanly() {
    // 1e6 : 1 along a gradient as steep as the rule allows (r = x): 21 levels, the fine
    // ones hashed; the set stays small because a sample at x keeps everything within x away.
    let (a, b) = (1e-6, 1.0);
    let g = LinearGradient::along(0, &Aabb::UNIT, RadiusMap::new(a, b)).unwrap();
    let s = Sampler::<2>::new(a).with_radius_field(g, a, b);
    let pts = s.generate().unwrap();
    assert!(pts.len() > 10_000 && pts.len() < 2_000_000, "{}", pts.len());
    assert!(pts.iter().any(|p| p[0] < 1e-3), "the fine end is reached");
    let params = Params::new(
        2,
        Spacing::Field(Density {
            source: DensitySource::Gradient { axis: 0 },
            map: RadiusMap::new(a, b),
        }),
    );
    let set = PointSet::from_points(&pts);
    assert_eq!(stats(&set, &params, 0).unwrap().pairs_closer_than_radius, 0);
    // The same under a budget it cannot fit: a clean error, at once.
    let e = s.with_memory_budget(1 << 20).generate().unwrap_err();
    assert_eq!(e.parameter(), Some("r_min"), "{e}");
    assert!(e.to_string().contains("memory budget"), "{e}");
    // A field that is small everywhere: the expected count is over the budget up front.
    let e = Sampler::<2>::new(1e-7)
        .with_radius_field(|_: &[f64; 2]| 1e-7, 1e-7, 1.0)
        .generate()
        .unwrap_err();
    assert_eq!(e.parameter(), Some("r_min"), "{e}");
}

#[test]
fn shapes_and_periodic_axes_take_a_field() {
    let f = |p: &[f64; 2]| 0.01 + 0.03 * p[1];
    let box_ = Sampler::<2>::new(0.01)
        .with_periodic_axes([true, false])
        .with_radius_field(f, 0.01, 0.04);
    let pts = box_.generate().unwrap();
    assert_eq!(brute_conflicts(&pts, &f, Some([1.0, 1e300])), 0);
    let ball = Sampler::<2>::new(0.01)
        .with_shape(poisson_core::Shape::Ball(poisson_core::Ball {
            center: [0.5, 0.5],
            radius: 0.4,
        }))
        .with_radius_field(f, 0.01, 0.04);
    let pts = ball.generate().unwrap();
    assert!(pts.iter().all(|p| (p[0] - 0.5).hypot(p[1] - 0.5) < 0.4));
    assert_eq!(ShapeKind::Ball, "ball".parse().unwrap());
}

/// Fuzz regression: radii 1e18 times the domain (64 levels, the coarse ones a single cell)
/// made the cell range of a query overflow its integer conversion, and conflicts went
/// unseen. The field flips between a radius near the domain's size and 1e18.
#[test]
fn radii_far_larger_than_the_domain_keep_the_rule() {
    let (a, b) = (0.274, 2.8e18);
    let f = move |p: &[f64; 3]| if (p[0] * 1e6) as i64 % 2 == 0 { a } else { b };
    for algo in [Algorithm::Bridson, Algorithm::Surface, Algorithm::Dart] {
        let pts = Sampler::<3>::new(a)
            .with_box([0.0, 0.0, 0.0], [0.9, 0.35, 0.46])
            .with_algorithm(algo)
            .with_radius_field(f, a, b)
            .generate()
            .unwrap();
        assert_eq!(
            brute_conflicts(&pts, &f, None),
            0,
            "{algo}: {} samples",
            pts.len()
        );
    }
}

/// A tiled field run (`RunKind::FieldTiled`): many tiles, the rule by brute force, every
/// sample inside, and the same bits on 1, 2, 3 and 8 threads, with and without periodic
/// axes, in a box and a disk; streamed tile by tile.
#[test]
fn a_tiled_field_is_the_same_on_every_thread_count() {
    let (r_min, r_max) = (0.004, 0.012);
    let field = smooth::<2>([7.0, 4.0], 0.3, r_min, r_max);
    for (periodic, ball) in [(false, false), (true, false), (false, true)] {
        let f = field.clone();
        let mut s = Sampler::<2>::new(r_min)
            .with_seed(12)
            .with_tile_size(200)
            .with_shared_field(Arc::new(move |p: &[f64; 2]| f(p)), r_min, r_max);
        s = if ball {
            s.with_ball([0.5, 0.5], 0.45)
        } else {
            s.with_periodic(periodic)
        };
        assert_eq!(s.run_kind().unwrap(), poisson_core::RunKind::FieldTiled);
        let tiles = s.tile_counts().expect("tiled");
        assert!(tiles[0] * tiles[1] >= 16, "{tiles:?}");
        let one = s.clone().with_threads(1).generate().unwrap();
        for threads in [2, 3, 8] {
            let other = s.clone().with_threads(threads).generate().unwrap();
            assert!(
                other == one,
                "periodic {periodic} ball {ball}: {threads} threads differ"
            );
        }
        assert!(one.len() > 2000, "{} samples", one.len());
        assert!(one.iter().all(|p| s.shape().contains(p)));
        let torus = periodic.then_some([1.0; 2]);
        let bad = brute_conflicts(&one, &|p| field(p), torus);
        assert_eq!(bad, 0, "periodic {periodic} ball {ball}: {bad} conflicts");
        let mut streamed = Vec::new();
        let mut calls = 0;
        s.stream(|tile| {
            calls += 1;
            streamed.extend_from_slice(tile);
            Ok(())
        })
        .unwrap();
        assert!(streamed == one && calls > 4, "{calls} tiles streamed");
    }
}

#[test]
fn a_count_over_a_field_scales_the_field_and_keeps_its_shape() {
    // The field as given holds far fewer (or far more) than the count: the search scales
    // it, so the count is exact, the rule holds at the scaled radii, and the density keeps
    // the field's shape (finer on the left).
    let shape = |p: &[f64; 2]| 0.01 + 0.03 * p[0];
    for (n, r_min) in [(3000, 0.01), (400, 0.01), (3000, 0.002)] {
        let k = r_min / 0.01;
        let counted = Sampler::<2>::new(r_min)
            .with_radius_field(move |p: &[f64; 2]| shape(p) * k, r_min, 0.04 * k)
            .with_count(n)
            .with_seed(3)
            .generate_counted(|_| {}, None)
            .unwrap();
        assert_eq!(counted.points.len(), n, "count {n} from r_min {r_min}");
        let scale = counted.achieved.radius / r_min;
        let scaled =
            |p: &[f64; 2]| (shape(p) * k * scale).clamp(counted.achieved.radius, 0.04 * k * scale);
        assert_eq!(brute_conflicts(&counted.points, &scaled, None), 0);
        let left = counted.points.iter().filter(|p| p[0] < 0.5).count();
        assert!(left > 2 * (n - left), "{left} of {n} on the left");
    }
    // The same through Params (the front ends' path): exact, and deterministic.
    let mut p = Params::new(
        2,
        poisson_core::Spacing::Field(Density {
            source: DensitySource::Gradient { axis: 1 },
            map: RadiusMap::new(0.02, 0.06),
        }),
    );
    p = p.with_count(1234);
    let a = p
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .unwrap();
    assert_eq!(a.len(), 1234);
    assert_eq!(
        a,
        p.build()
            .and_then(|s| s.generate(&mut |_| {}, None))
            .unwrap()
    );
}
