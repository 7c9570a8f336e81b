//! Maximal mode: no point of the domain farther than r from a sample, checked exactly in 2D
//! and by dense probing in 3D and 4D.

use poisson_core::{
    Aabb, Algorithm, Ball, Error, PointSet, Sampler, Shape, limits::MAXIMAL_MAX_DIM,
};
use poisson_measure::{coverage, covering_radius_2d, covering_radius_polygon, min_distance};

fn flat<const N: usize>(pts: &[[f64; N]]) -> Vec<f64> {
    PointSet::from_points(pts).coords
}

/// A 2D maximal set in the unit square's bounds: its exact covering radius `cover` is at
/// most r, and no pair is closer than r (toroidally when `periodic`).
fn assert_maximal_2d(what: &str, pts: &[f64], cover: f64, r: f64, periodic: bool) {
    assert!(
        cover <= r * (1.0 + 1e-12),
        "{what}: covering radius {cover} > r {r}"
    );
    let torus = [(0.0, 1.0), (0.0, 1.0)];
    let md = min_distance(pts, 2, periodic.then_some(&torus[..])).expect("two samples or more");
    assert!(md >= r, "{what}: min distance {md}");
}

#[test]
fn maximal_2d_box_is_exactly_maximal() {
    for (seed, periodic) in [(1u64, false), (2, true), (3, false)] {
        let r = 0.02;
        let s = Sampler::<2>::new(r)
            .with_seed(seed)
            .with_periodic(periodic)
            .with_algorithm(Algorithm::Maximal);
        let pts = flat(&s.generate().unwrap());
        let shape = Shape::Box(Aabb::UNIT);
        let cover = covering_radius_2d(&pts, &shape, [periodic; 2]).unwrap();
        assert_maximal_2d(&format!("seed {seed}"), &pts, cover, r, periodic);
        // Classic Bridson on the same seed leaves gaps: the check can fail.
        let classic = flat(
            &s.clone()
                .with_algorithm(Algorithm::Bridson)
                .generate()
                .unwrap(),
        );
        let c2 = covering_radius_2d(&classic, &shape, [periodic; 2]).unwrap();
        assert!(c2 > r, "seed {seed}: Bridson already maximal? {c2}");
    }
}

#[test]
fn maximal_2d_disk_and_offset_box() {
    let r = 0.03;
    let ball = Ball {
        center: [-3.0, 5.0],
        radius: 0.6,
    };
    let pts = flat(
        &Sampler::<2>::new(r)
            .with_ball(ball.center, ball.radius)
            .with_algorithm(Algorithm::Maximal)
            .with_seed(7)
            .generate()
            .unwrap(),
    );
    let cover = covering_radius_2d(&pts, &Shape::Ball(ball), [false; 2]).unwrap();
    assert!(cover <= r * (1.0 + 1e-12), "disk: {cover}");
    let b = Aabb::new([-2.0, 10.0], [-1.3, 10.25]);
    let pts = flat(
        &Sampler::<2>::new(r)
            .with_box(b.min, b.max)
            .with_algorithm(Algorithm::Maximal)
            .with_seed(8)
            .generate()
            .unwrap(),
    );
    let cover = covering_radius_2d(&pts, &Shape::Box(b), [false; 2]).unwrap();
    assert!(cover <= r * (1.0 + 1e-12), "offset box: {cover}");
}

/// Tiled maximal mode (each tile fills its own box's gaps, `tiled.rs`): exactly maximal in
/// 2D over many small tiles of a box, a periodic box, a disk and a polygon with a hole, and
/// the same set on 1 and 3 threads.
#[test]
fn tiled_maximal_is_exactly_maximal_on_every_thread_count() {
    let r = 0.01;
    let ring = vec![[0.05, 0.1], [0.95, 0.05], [0.8, 0.9], [0.3, 0.97]];
    let hole = vec![[0.4, 0.4], [0.45, 0.6], [0.6, 0.5]];
    let polygon = poisson_core::Polygon::new(vec![vec![ring, hole]]).expect("polygon");
    let disk = Shape::Ball(Ball {
        center: [0.5, 0.5],
        radius: 0.45,
    });
    let cases: [(&str, Sampler<2>, Option<Shape<2>>, bool); 4] = [
        (
            "box",
            Sampler::<2>::new(r),
            Some(Shape::Box(Aabb::UNIT)),
            false,
        ),
        (
            "periodic box",
            Sampler::<2>::new(r).with_periodic(true),
            Some(Shape::Box(Aabb::UNIT)),
            true,
        ),
        (
            "disk",
            Sampler::<2>::new(r).with_shape(disk.clone()),
            Some(disk),
            false,
        ),
        (
            "polygon",
            Sampler::<2>::new(r).with_domain(polygon.clone()),
            None,
            false,
        ),
    ];
    for (what, s, shape, periodic) in cases {
        let s = s
            .with_tile_size(150)
            .with_seed(5)
            .with_algorithm(Algorithm::Maximal);
        let tiles = s.tile_counts().expect("tiled");
        assert!(tiles[0] * tiles[1] >= 9, "{what}: {tiles:?}");
        let pts = s.clone().with_threads(1).generate().unwrap();
        let three = s.clone().with_threads(3).generate().unwrap();
        assert!(pts == three, "{what}: 1 and 3 threads differ");
        let pts = flat(&pts);
        let cover = match &shape {
            Some(shape) => covering_radius_2d(&pts, shape, [periodic; 2]).unwrap(),
            None => covering_radius_polygon(&pts, &polygon).unwrap(),
        };
        assert_maximal_2d(what, &pts, cover, r, periodic);
    }
}

fn probe<const N: usize>(r: f64, periodic: bool, ball: bool) {
    let mut s = Sampler::<N>::new(r)
        .with_seed(11)
        .with_periodic(periodic)
        .with_algorithm(Algorithm::Maximal);
    if ball {
        s = s.with_ball([0.5; N], 0.5);
    }
    let pts = flat(&s.generate().expect("maximal run"));
    let bounds = vec![(0.0, 1.0); N];
    let inside = |p: &[f64]| !ball || p.iter().map(|x| (x - 0.5) * (x - 0.5)).sum::<f64>() < 0.25;
    let c = coverage(&pts, N, r, &bounds, periodic, &inside, 150_000, 5);
    assert_eq!(
        c.uncovered, 0.0,
        "{N}D periodic={periodic} ball={ball}: {c:?}"
    );
    let classic = flat(
        &s.with_algorithm(Algorithm::Bridson)
            .generate()
            .expect("classic run"),
    );
    let c2 = coverage(&classic, N, r, &bounds, periodic, &inside, 150_000, 5);
    assert!(
        c2.uncovered > 0.0,
        "the probe can see Bridson's gaps: {c2:?}"
    );
}

#[test]
fn maximal_3d_and_4d_by_dense_probing() {
    probe::<3>(0.1, false, false);
    probe::<3>(0.1, true, false);
    probe::<3>(0.1, false, true);
    probe::<4>(0.25, false, false);
    probe::<4>(0.25, true, false);
}

#[test]
fn maximal_in_one_dimension_and_too_many() {
    let pts = Sampler::<1>::new(0.01)
        .with_algorithm(Algorithm::Maximal)
        .generate()
        .unwrap();
    let mut xs: Vec<f64> = pts.iter().map(|p| p[0]).collect();
    xs.sort_by(f64::total_cmp);
    // Maximal in 1D: consecutive gaps at most 2r, the ends within r.
    assert!(xs[0] <= 0.01 && 1.0 - xs[xs.len() - 1] <= 0.01);
    assert!(
        xs.windows(2)
            .all(|w| w[1] - w[0] <= 0.02 && w[1] - w[0] >= 0.01)
    );
    let err = Sampler::<5>::new(0.5)
        .with_algorithm(Algorithm::Maximal)
        .generate()
        .unwrap_err();
    assert_eq!(
        err,
        Error::AlgorithmDimension {
            algorithm: "maximal",
            got: 5,
            max: MAXIMAL_MAX_DIM
        }
    );
}
