//! Sets on the user's terms: exact counts, progressive order, initial points, per-axis radii.

mod common;

use common::each_pair;
use poisson_core::{Aabb, Algorithm, Sampler};
use poisson_measure::{min_distance, rho};

/// The smallest pairwise distance, brute force.
fn min_dist<const N: usize>(pts: &[[f64; N]], torus: Option<[f64; N]>) -> f64 {
    let mut m = f64::INFINITY;
    each_pair(pts, torus, |_, _, d2| m = m.min(d2));
    m.sqrt()
}

fn rho_of<const N: usize>(pts: &[[f64; N]], volume: f64) -> f64 {
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let d = min_distance(&flat, N, None).expect("two points");
    rho(d, pts.len(), volume, N).expect("rho")
}

fn check_count<const N: usize>(s: Sampler<N>, n: usize, torus: Option<[f64; N]>) {
    let run = s.generate_counted(|_| {}, None).expect("count");
    assert_eq!(run.points.len(), n, "{N}D {:?}", s.shape());
    assert!(run.points.iter().all(|p| s.shape().contains(p)));
    if n > 1 && n <= 3000 {
        assert!(
            min_dist(&run.points, torus) >= run.achieved.radius,
            "{N}D n = {n}"
        );
    }
}

#[test]
fn exact_counts_over_many_n_dims_and_shapes() {
    for (i, n) in [1usize, 2, 3, 7, 50, 333, 2000].into_iter().enumerate() {
        let seed = i as u64;
        check_count(
            Sampler::<1>::new(0.1).with_count(n).with_seed(seed),
            n,
            None,
        );
        check_count(
            Sampler::<2>::new(0.1).with_count(n).with_seed(seed),
            n,
            None,
        );
        check_count(
            Sampler::<2>::new(0.1)
                .with_count(n)
                .with_ball([0.0, 0.0], 2.0)
                .with_algorithm(Algorithm::Surface),
            n,
            None,
        );
        check_count(
            Sampler::<2>::new(0.1)
                .with_count(n)
                .with_box([0.0, 0.0], [3.0, 1.0])
                .with_periodic(true),
            n,
            Some([3.0, 1.0]),
        );
        check_count(
            Sampler::<3>::new(0.1)
                .with_count(n)
                .with_algorithm(Algorithm::Dart),
            n,
            None,
        );
        check_count(Sampler::<4>::new(0.1).with_count(n), n, None);
    }
    for n in [1usize, 5, 300] {
        check_count(Sampler::<5>::new(0.1).with_count(n), n, None);
        check_count(Sampler::<6>::new(0.1).with_count(n), n, None);
        check_count(
            Sampler::<2>::new(0.1)
                .with_count(n)
                .with_algorithm(Algorithm::Maximal),
            n,
            None,
        );
    }
    // A domain with a custom shape (a ring, whose volume the domain does not know).
    struct Ring;
    impl poisson_core::Domain<2> for Ring {
        fn contains(&self, p: &[f64; 2]) -> bool {
            let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
            (0.5..1.0).contains(&r)
        }
        fn bounds(&self) -> Aabb<2> {
            Aabb::new([-1.0, -1.0], [1.0, 1.0])
        }
    }
    check_count(
        Sampler::<2>::new(0.1).with_count(777).with_domain(Ring),
        777,
        None,
    );
}

#[test]
fn counted_sets_are_well_spread() {
    // The surface variant in 2D, classic Bridson in 3D: the floors of the issue.
    let s2 = Sampler::<2>::new(0.1)
        .with_count(20_000)
        .with_algorithm(Algorithm::Surface);
    let p2 = s2.generate().expect("2D");
    assert_eq!(p2.len(), 20_000);
    let r2 = rho_of(&p2, 1.0);
    assert!(r2 >= 0.75, "2D rho {r2}");
    let p3 = Sampler::<3>::new(0.1)
        .with_count(20_000)
        .generate()
        .expect("3D");
    let r3 = rho_of(&p3, 1.0);
    assert!(r3 >= 0.70, "3D rho {r3}");
}

#[test]
fn progressive_prefixes_are_well_spread() {
    let base = Sampler::<2>::new(0.1)
        .with_count(8000)
        .with_algorithm(Algorithm::Surface)
        .with_seed(5);
    let plain = base.generate().expect("plain");
    let prog = base
        .clone()
        .with_progressive(true)
        .generate()
        .expect("progressive");
    // The same set, another order.
    let key = |v: &[[f64; 2]]| {
        let mut k: Vec<[u64; 2]> = v.iter().map(|p| [p[0].to_bits(), p[1].to_bits()]).collect();
        k.sort_unstable();
        k
    };
    assert_eq!(key(&plain), key(&prog));
    for (frac, floor) in [(4, 0.6), (2, 0.6), (16, 0.55)] {
        let prefix = &prog[..prog.len() / frac];
        let r = rho_of(prefix, 1.0);
        assert!(r >= floor, "prefix 1/{frac}: rho {r}");
        // The plain order's prefix is one corner of the square, not spread at all.
        let bb = poisson_core::PointSet::from_points(prefix).bounding_box();
        assert!(bb[0].1 - bb[0].0 > 0.9 && bb[1].1 - bb[1].0 > 0.9);
    }
    // Progressive without a count works on any set.
    let any = Sampler::<3>::new(0.08)
        .with_progressive(true)
        .generate()
        .expect("3D");
    assert!(rho_of(&any[..any.len() / 4], 1.0) > 0.5);
}

/// Initial points: first, unchanged, respected by every new sample.
fn check_initial<const N: usize>(s: Sampler<N>, init: &[[f64; N]], torus: Option<[f64; N]>) {
    let pts = s
        .clone()
        .with_initial(init.to_vec())
        .generate()
        .expect("initial");
    assert!(pts.len() > init.len());
    for (a, b) in pts.iter().zip(init) {
        assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
    }
    let r2 = s.radius() * s.radius();
    let m = init.len();
    each_pair(&pts, torus, |i, j, d2| {
        if j >= m {
            assert!(
                d2 >= r2,
                "{N}D {}: pair {i} {j} at {}",
                s.shape().name(),
                d2.sqrt()
            );
        }
    });
}

#[test]
fn initial_points_come_first_and_are_respected() {
    // Two of them closer than r to each other: kept as they are.
    let init2 = [[0.5, 0.5], [0.51, 0.5], [0.1, 0.9], [0.999_999, 0.0]];
    for algo in [
        Algorithm::Bridson,
        Algorithm::Surface,
        Algorithm::Dart,
        Algorithm::Maximal,
    ] {
        let s = Sampler::<2>::new(0.05).with_algorithm(algo).with_seed(3);
        check_initial(s.clone(), &init2, None);
        check_initial(s.with_periodic(true), &init2, Some([1.0, 1.0]));
    }
    let init3 = [[0.2, 0.2, 0.2], [0.7, 0.1, 0.4]];
    check_initial(Sampler::<3>::new(0.1), &init3, None);
    check_initial(Sampler::<4>::new(0.25), &[[0.5; 4]], None);
    // Large enough to tile: each tile holds the initial points in its reach, so the rule
    // holds across tile edges (a line of them crosses every tile of a row; some sit on a
    // tile edge, pairs straddle one, and 2000 are scattered), the same bits on any thread
    // count. Maximal mode and periodic axes keep one grid.
    let big = Sampler::<2>::new(0.004);
    assert!(big.tile_counts().is_some());
    let mut init: Vec<[f64; 2]> = (0..50).map(|i| [i as f64 / 50.0, 0.5]).collect();
    let (nx, _) = {
        let t = big.tile_counts().expect("tiles");
        (t[0], t[1])
    };
    for k in 1..nx {
        let x = k as f64 / nx as f64;
        init.extend([[x, 0.25], [x - 0.001, 0.75], [x + 0.001, 0.75]]);
    }
    let mut rng = poisson_core::Rng::new(11);
    init.extend((0..2000).map(|_| [rng.next_f64(), rng.next_f64()]));
    let with = big.clone().with_initial(init.clone());
    assert!(with.tile_counts().is_some());
    check_initial(big.clone().with_threads(1), &init, None);
    let one = with.clone().with_threads(1).generate().expect("1 thread");
    for t in [2, 3, 8] {
        assert_eq!(
            one,
            with.clone().with_threads(t).generate().expect("threads"),
            "{t}"
        );
    }
    assert!(
        big.clone()
            .with_initial(init.clone())
            .with_algorithm(Algorithm::Maximal)
            .tile_counts()
            .is_none()
    );
    // Maximal mode fills around them: the exact covering radius stays within r.
    let pts = Sampler::<2>::new(0.05)
        .with_algorithm(Algorithm::Maximal)
        .with_initial(init2.to_vec())
        .generate()
        .expect("maximal");
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let cover = poisson_measure::covering_radius_2d(
        &flat,
        &poisson_core::Shape::Box(Aabb::UNIT),
        [false; 2],
    )
    .expect("cover");
    assert!(cover <= 0.05, "covering radius {cover}");
    // A radius field honours them too.
    let f = |p: &[f64; 2]| 0.02 + 0.04 * p[0];
    let pts = Sampler::<2>::new(0.02)
        .with_radius_field(f, 0.02, 0.06)
        .with_initial(init2.to_vec())
        .generate()
        .expect("field");
    assert_eq!(pts[..4], init2);
    each_pair(&pts, None, |i, j, d2| {
        if j >= 4 {
            let m = f(&pts[i]).max(f(&pts[j]));
            assert!(d2 >= m * m);
        }
    });
    // With a count, the initial points are part of it and stay.
    let pts = Sampler::<2>::new(0.1)
        .with_count(500)
        .with_initial(init2.to_vec())
        .generate()
        .expect("count");
    assert_eq!(pts.len(), 500);
    assert_eq!(pts[..4], init2);
}

#[test]
fn bad_initial_points_and_counts_are_named() {
    let e = Sampler::<2>::new(0.05)
        .with_initial(vec![[0.5, 0.5], [1.5, 0.5]])
        .generate()
        .unwrap_err();
    assert_eq!(e.parameter(), Some("initial"), "{e}");
    assert!(e.to_string().contains("point 2"), "{e}");
    let e = Sampler::<2>::new(0.05)
        .with_initial(vec![[f64::NAN, 0.5]])
        .generate()
        .unwrap_err();
    assert_eq!(e.parameter(), Some("initial"), "{e}");
    let e = Sampler::<2>::new(0.1).with_count(0).generate().unwrap_err();
    assert_eq!(e.parameter(), Some("count"), "{e}");
    let e = Sampler::<2>::new(0.1)
        .with_count(1)
        .with_initial(vec![[0.1, 0.1], [0.9, 0.9]])
        .generate()
        .unwrap_err();
    assert_eq!(e.parameter(), Some("count"), "{e}");
    // More than the domain can hold at any radius the budget allows: an error, at once.
    let e = Sampler::<2>::new(0.1)
        .with_box([0.0, 0.0], [1e-6, 1e-6])
        .with_count(1_000_000)
        .with_memory_budget(1 << 20)
        .generate()
        .unwrap_err();
    assert_eq!(e.parameter(), Some("count"), "{e}");
}

#[test]
fn per_axis_radii_keep_the_scaled_distance() {
    let radii = [0.01, 0.04];
    let to_scaled = |v: &[[f64; 2]]| -> Vec<[f64; 2]> {
        v.iter()
            .map(|p| [p[0] / radii[0], p[1] / radii[1]])
            .collect()
    };
    for algo in [Algorithm::Bridson, Algorithm::Surface, Algorithm::Maximal] {
        let s = Sampler::<2>::new(1.0)
            .with_axis_radii(radii)
            .with_algorithm(algo);
        let pts = s.generate().expect("anisotropic");
        assert!(pts.iter().all(|p| Aabb::<2>::UNIT.contains(p)));
        assert!(min_dist(&to_scaled(&pts), None) >= 1.0, "{algo}");
        // Denser along x than along y: nearest neighbours mostly differ in x.
        assert!(pts.len() > 1000);
    }
    // A ball and periodic axes.
    let s = Sampler::<2>::new(1.0)
        .with_axis_radii(radii)
        .with_ball([0.5, 0.5], 0.5);
    let pts = s.generate().expect("ball");
    assert!(pts.iter().all(|p| s.shape().contains(p)));
    assert!(min_dist(&to_scaled(&pts), None) >= 1.0);
    let s = Sampler::<2>::new(1.0)
        .with_axis_radii(radii)
        .with_periodic(true);
    let pts = s.generate().expect("periodic");
    assert!(min_dist(&to_scaled(&pts), Some([100.0, 25.0])) >= 1.0);
    // With a count and initial points.
    let init = vec![[0.3, 0.3]];
    let run = Sampler::<2>::new(1.0)
        .with_axis_radii(radii)
        .with_count(700)
        .with_initial(init.clone())
        .generate_counted(|_| {}, None)
        .expect("count");
    assert_eq!(run.points.len(), 700);
    assert_eq!(run.points[0], init[0]);
    let scaled: Vec<[f64; 2]> = run
        .points
        .iter()
        .map(|p| {
            [
                p[0] / run.achieved.axis_radii[0],
                p[1] / run.achieved.axis_radii[1],
            ]
        })
        .collect();
    assert!(min_dist(&scaled, None) >= 1.0 - 1e-9);
    // Bad radii name the parameter.
    for bad in [[0.0, 0.1], [-0.1, 0.1], [f64::NAN, 0.1]] {
        let e = Sampler::<2>::new(1.0)
            .with_axis_radii(bad)
            .generate()
            .unwrap_err();
        assert_eq!(e.parameter(), Some("radius"), "{e}");
    }
}
