//! Polygons with holes: containment, every part reached, the count following the area,
//! maximal fill to the edges, and hard shapes (slivers, holes on the outer ring, 1e15).

use poisson_core::{Algorithm, Domain, Polygon, Sampler};
use poisson_measure::coverage;

/// A polygon shipped in `assets/polygons`.
fn asset(name: &str) -> Polygon {
    let path = format!(
        "{}/../../assets/polygons/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("a shipped polygon");
    poisson_io::read_geojson(&text).expect("parses")
}

fn outline() -> Polygon {
    asset("outline.geojson")
}

/// A triangle, one part without holes.
fn triangle(v: [[f64; 2]; 3]) -> Polygon {
    Polygon::new(vec![vec![v.to_vec()]]).expect("a triangle")
}

/// The unit square with a hole over its left half that shares three edges with it.
fn edge_hole() -> Polygon {
    Polygon::new(vec![vec![
        vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        vec![[0.0, 0.0], [0.5, 0.0], [0.5, 1.0], [0.0, 1.0]],
    ]])
    .expect("edge hole")
}

/// A sliver along a diagonal, 1e83 times thinner than its box, with subnormal vertices
/// (found by the polygon fuzz target).
const DIAGONAL_SLIVER: [[f64; 2]; 3] = [
    [-5.344687647454282e-79, -5.344687647454282e-79],
    [4.4065188178279867e-308, 8.1231739068030575e-84],
    [1.756489e-317, 0.0],
];

fn min_dist(pts: &[[f64; 2]]) -> f64 {
    let mut m = f64::INFINITY;
    for i in 0..pts.len() {
        for j in i + 1..pts.len() {
            let (dx, dy) = (pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]);
            let d = (dx * dx + dy * dy).sqrt();
            m = m.min(d);
        }
    }
    m
}

#[test]
fn samples_stay_inside_and_reach_every_part() {
    let poly = outline();
    assert_eq!(poly.parts().len(), 2);
    for algo in [
        Algorithm::Bridson,
        Algorithm::Surface,
        Algorithm::Dart,
        Algorithm::Maximal,
    ] {
        let pts = Sampler::<2>::new(0.02)
            .with_domain(poly.clone())
            .with_algorithm(algo)
            .generate()
            .expect("polygon");
        assert!(pts.iter().all(|p| poly.contains(p)), "{algo}");
        // None in the holes, none in the notch.
        assert!(
            !pts.iter()
                .any(|p| p[0] > 0.15 && p[0] < 0.35 && p[1] > 0.15 && p[1] < 0.35)
        );
        assert!(!pts.iter().any(|p| p[0] > 0.41 && p[0] < 0.44 && p[1] > 0.9));
        // The island, which no growth from the main part can reach.
        assert!(pts.iter().filter(|p| p[0] > 0.85).count() > 20, "{algo}");
        assert!(min_dist(&pts) >= 0.02, "{algo}");
    }
}

#[test]
fn the_count_follows_the_area() {
    // Uniform density at r in the unit square, then the polygon's count over its area.
    let r = 0.008;
    let mean = |make: &dyn Fn(u64) -> usize| (0..4).map(make).sum::<usize>() as f64 / 4.0;
    let square = mean(&|s| {
        Sampler::<2>::new(r)
            .with_seed(s)
            .generate()
            .expect("box")
            .len()
    });
    // The square's own edges count too: compare with the polygon's, scaled by area and
    // corrected by neither; the outline's perimeter is larger, so this is a strict test.
    let poly = outline();
    let n = mean(&|s| {
        Sampler::<2>::new(r)
            .with_seed(s)
            .with_domain(poly.clone())
            .generate()
            .expect("polygon")
            .len()
    });
    let ratio = n / (square * poly.area());
    assert!(
        (ratio - 1.0).abs() < 0.03,
        "count over area x density: {ratio}"
    );
}

#[test]
fn maximal_mode_fills_the_polygon() {
    let poly = outline();
    let r = 0.03;
    let pts = Sampler::<2>::new(r)
        .with_domain(poly.clone())
        .with_algorithm(Algorithm::Maximal)
        .generate()
        .expect("maximal");
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let b = Domain::<2>::bounds(&poly);
    let bounds = [(b.min[0], b.max[0]), (b.min[1], b.max[1])];
    let c = coverage(
        &flat,
        2,
        r,
        &bounds,
        false,
        &|p| poly.contains(&[p[0], p[1]]),
        200_000,
        1,
    );
    assert_eq!(c.uncovered, 0.0, "{c:?}");
    // Exactly: the covering radius inside the polygon is at most r; Bridson's is not.
    let exact = poisson_measure::covering_radius_polygon(&flat, &poly).expect("cover");
    assert!(exact <= r, "maximal: covering radius {exact} > {r}");
    let plain = Sampler::<2>::new(r)
        .with_domain(poly.clone())
        .with_k(3)
        .generate()
        .expect("bridson");
    let flat: Vec<f64> = plain.iter().flatten().copied().collect();
    let loose = poisson_measure::covering_radius_polygon(&flat, &poly).expect("cover");
    assert!(loose > r, "k = 3: {loose}");
    // Against a brute-force grid of the polygon: never below the densest probe.
    let mut probe = 0.0f64;
    for i in 0..400 {
        for j in 0..400 {
            let q = [i as f64 / 400.0, j as f64 / 400.0];
            if poly.contains(&q) {
                let d = plain
                    .iter()
                    .map(|p| (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]))
                    .fold(f64::INFINITY, f64::min);
                probe = probe.max(d.sqrt());
            }
        }
    }
    assert!(
        loose >= probe && loose < probe + 0.005,
        "{loose} against probes {probe}"
    );
}

#[test]
fn hard_polygons() {
    // A sliver thinner than r still gets a sample; so does a small island far away.
    let sliver = Polygon::new(vec![
        vec![vec![[0.0, 0.0], [1.0, 0.0], [1.0, 0.001], [0.0, 0.001]]],
        vec![vec![[5.0, 5.0], [5.01, 5.0], [5.0, 5.01]]],
    ])
    .expect("sliver");
    let pts = Sampler::<2>::new(0.05)
        .with_domain(sliver.clone())
        .generate()
        .expect("sliver run");
    assert!(pts.iter().any(|p| p[1] < 0.001) && pts.iter().any(|p| p[0] >= 5.0));
    assert!(pts.iter().all(|p| sliver.contains(p)));
    // A hole sharing an edge with the outer ring.
    let edge_hole = edge_hole();
    assert!((edge_hole.area() - 0.5).abs() < 1e-15);
    let pts = Sampler::<2>::new(0.05)
        .with_domain(edge_hole.clone())
        .generate()
        .expect("edge hole run");
    assert!(pts.iter().all(|p| p[0] >= 0.5), "a sample in the hole");
    // Vertices at 1e15: a radius the coordinates resolve.
    let far = triangle([[1e15, 1e15], [1e15 + 4096.0, 1e15], [1e15, 1e15 + 4096.0]]);
    let pts = Sampler::<2>::new(512.0)
        .with_domain(far.clone())
        .generate()
        .expect("far run");
    assert!(pts.len() > 5 && pts.iter().all(|p| far.contains(p)));
    assert!(min_dist(&pts) >= 512.0);
    // A sliver along a diagonal, 1e83 times thinner than its box (found by the polygon fuzz
    // target: thousands of empty tiles each threw 256 darts; now a tile asks the polygon for
    // its part first). An exact count, inside.
    let diag = triangle(DIAGONAL_SLIVER);
    let run = Sampler::<2>::new(1.0)
        .with_domain(diag.clone())
        .with_count(280)
        .with_seed(1_095_938_080_767)
        .generate_counted(|_| {}, None)
        .expect("sliver count");
    assert_eq!(run.points.len(), 280);
    assert!(run.points.iter().all(|p| diag.contains(p)));
    assert!(min_dist(&run.points) >= run.achieved.radius);
    // A sliver whose count jumps with the radius (528 samples just below 5.0876e-81, 340
    // just above: growth hardly moves along it): the search stops once its bracket is that
    // narrow, not after 40 runs (a polygon fuzz timeout under ASan).
    let jumpy = triangle([
        [-5.344687647454282e-79, -5.3446876474542863e-79],
        [-1.710300150136522e-77, -1.7271675638945391e-77],
        [2.7798970537e-312, 2.590327e-318],
    ]);
    let run = Sampler::<2>::new(1.0)
        .with_domain(jumpy.clone())
        .with_k(17)
        .with_threads(1)
        .with_seed(1_953_789_044)
        .with_memory_budget(1 << 21)
        .with_count(455)
        .generate_counted(|_| {}, None)
        .expect("jumpy count");
    assert_eq!(run.points.len(), 455);
    assert!(run.achieved.runs <= 20, "{} runs", run.achieved.runs);
    assert!(run.points.iter().all(|p| jumpy.contains(p)));
    // A needle whose box would take 10^7 tiles: one grid, refused at once by the budget.
    let needle = triangle([
        [-5.344687647454282e-79, -5.344687647454282e-79],
        [-5.344687647454282e-79, -5.344687328245408e-79],
        [2.121963457e-314, 1.79266204420746e-310],
    ]);
    let e = Sampler::<2>::new(1.0)
        .with_domain(needle)
        .with_count(255)
        .with_memory_budget(1 << 21)
        .generate()
        .unwrap_err();
    assert_eq!(e.parameter(), Some("count"), "{e}");
}

#[test]
fn maximal_mode_at_shared_edges_and_subnormal_scales() {
    // A hole sharing an edge with the outer ring: the shared edge has no inside on either
    // side, so the gap test must not ask for it to be covered; the fill still ends exact.
    let edge_hole = edge_hole();
    let r = 0.05;
    let pts = Sampler::<2>::new(r)
        .with_domain(edge_hole.clone())
        .with_algorithm(Algorithm::Maximal)
        .generate()
        .expect("maximal, edge hole");
    assert!(pts.iter().all(|p| p[0] >= 0.5), "a sample in the hole");
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let cover = poisson_measure::covering_radius_polygon(&flat, &edge_hole).expect("cover");
    assert!(cover <= r, "edge hole: covering radius {cover} > {r}");
    // A sharp wedge and a diagonal sliver with subnormal vertices (the polygon fuzz target's timeout: its
    // gap test probed 32 directions per vertex, each an exact orientation): both fill.
    for (poly, r) in [
        (triangle([[0.0, 0.0], [1.0, 0.001], [1.0, 0.003]]), 0.01),
        (triangle(DIAGONAL_SLIVER), 1e-80),
        // A needle 3e-88 wide, across cubes of 6e-81: darts thrown into the cubes never hit
        // it, so they split for 24 levels (9.8 s in a release build; the polygon fuzz
        // target's next timeout); darts now go into the polygon's part of each cube.
        (
            triangle([
                [-5.344687647454282e-79, -5.3446876506084226e-79],
                [-5.344687647454282e-79, -5.344687647454282e-79],
                [5.855346767344753e-85, 6.8064647e-317],
            ]),
            5.344687647454282e-79 / 64.0,
        ),
    ] {
        let pts = Sampler::<2>::new(r)
            .with_domain(poly.clone())
            .with_algorithm(Algorithm::Maximal)
            .generate()
            .expect("maximal");
        assert!(pts.iter().all(|p| poly.contains(p)));
        assert!(min_dist(&pts) >= r);
        let flat: Vec<f64> = pts.iter().flatten().copied().collect();
        let cover = poisson_measure::covering_radius_polygon(&flat, &poly).expect("cover");
        assert!(
            cover <= r,
            "covering radius {cover} > {r} with {} samples",
            pts.len()
        );
    }
}

fn world() -> Polygon {
    asset("world-110m.geojson")
}

#[test]
fn every_country_is_reached_on_any_thread_count() {
    // The 177 countries (287 parts): a tiled run reaches each part bigger than a disk, also
    // an island that a tile cuts or that covers little of its tile (Cuba, Novaya Zemlya:
    // missed before the tiles tried the polygon's own points), and the same bits on 1, 2
    // and 8 threads.
    let map = world();
    assert_eq!(map.parts().len(), 287);
    let r = 0.5;
    let run = |t: usize| {
        Sampler::<2>::new(r)
            .with_threads(t)
            .with_domain(map.clone())
            .generate()
            .expect("world")
    };
    let pts = run(1);
    assert_eq!(pts, run(2));
    assert_eq!(pts, run(8));
    assert!(pts.iter().all(|p| map.contains(p)));
    for (i, part) in map.parts().iter().enumerate() {
        let one = Polygon::new(vec![part.clone()]).expect("a part");
        if one.area() > r * r {
            assert!(
                pts.iter().any(|p| one.contains(p)),
                "part {i} (area {}) has no sample",
                one.area()
            );
        }
    }
}

#[test]
fn a_snowflake_of_many_edges_fills_exactly() {
    // Koch level 6 (12,288 edges, indexed): samples inside, r apart, and maximal mode's
    // covering radius at most r, measured exactly.
    let koch = Polygon::koch_snowflake(6).expect("koch");
    let r = 0.01;
    let pts = Sampler::<2>::new(r)
        .with_domain(koch.clone())
        .with_algorithm(Algorithm::Maximal)
        .generate()
        .expect("maximal");
    assert!(pts.len() > 3000, "{}", pts.len());
    assert!(pts.iter().all(|p| koch.contains(p)));
    assert!(min_dist(&pts) >= r);
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    let cover = poisson_measure::covering_radius_polygon(&flat, &koch).expect("cover");
    assert!(cover <= r, "covering radius {cover} > {r}");
    assert!(Polygon::koch_snowflake(12).is_err());
}
