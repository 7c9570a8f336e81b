//! Polygon containment against hand-made cases, and the index against the edge-by-edge test.

use super::exact::orient;
use super::*;

#[test]
fn vertices_edges_and_holes() {
    let sq = vec![vec![
        [0.0, 0.0],
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [0.0, 0.0],
    ]];
    let p = Polygon::new(vec![sq.clone()]).unwrap();
    assert_eq!(p.area(), 1.0);
    assert!(p.contains(&[0.5, 0.5]));
    assert!(
        p.contains(&[0.0, 0.0]),
        "the lower-left vertex is inside (half-open)"
    );
    assert!(
        !p.contains(&[1.0, 0.5]),
        "the right edge is outside (half-open)"
    );
    assert!(!p.contains(&[1.5, 0.5]) && !p.contains(&[-0.1, 0.5]));
    // A hole touching the outer ring at a vertex.
    let mut holed = sq;
    holed.push(vec![[0.0, 0.0], [0.5, 0.0], [0.5, 0.5]]);
    let h = Polygon::new(vec![holed]).unwrap();
    assert!((h.area() - 0.875).abs() < 1e-15);
    assert!(!h.contains(&[0.4, 0.1]) && h.contains(&[0.1, 0.4]));
    // Near-collinear points decided exactly: one ulp left or right of a long diagonal.
    let tri = Polygon::new(vec![vec![vec![
        [0.0, 0.0],
        [1e15, 1e15 + 1.0],
        [0.0, 1e15],
    ]]])
    .unwrap();
    let y = 0.3e15;
    assert!(tri.contains(&[0.0, y]));
    let (a, b) = ([0.5, 0.5], [12.0, 12.0]);
    let on = [24.0, 24.0];
    assert_eq!(orient(&a, &b, &on), 0);
    assert_eq!(orient(&a, &b, &[24.0, 24.0f64.next_up()]), 1);
    assert_eq!(orient(&a, &b, &[24.0, 24.0f64.next_down()]), -1);
}

/// Points where the index could go wrong: every vertex and its neighbours one ulp away,
/// edge midpoints, the grid's sides, and random points of the box.
fn probes(poly: &Polygon, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = crate::rng::Rng::new(seed);
    let b = poly.bounds;
    let mut out = Vec::new();
    for r in poly.parts.iter().flatten() {
        for (a, c) in edges(r) {
            out.push(*a);
            out.push([a[0].next_up(), a[1]]);
            out.push([a[0].next_down(), a[1]]);
            out.push([a[0], a[1].next_up()]);
            out.push([a[0], a[1].next_down()]);
            out.push([0.5 * (a[0] + c[0]), 0.5 * (a[1] + c[1])]);
        }
    }
    let (xs, ys) = poly.index.as_ref().expect("indexed").sides();
    for _ in 0..4000 {
        let u = [rng.next_f64(), rng.next_f64()];
        let p = [
            b.min[0] + u[0] * (b.max[0] - b.min[0]),
            b.min[1] + u[1] * (b.max[1] - b.min[1]),
        ];
        out.push(p);
        out.push([xs[rng.below(xs.len())], p[1]]);
        out.push([p[0], ys[rng.below(ys.len())]]);
        out.push([xs[rng.below(xs.len())], ys[rng.below(ys.len())]]);
    }
    out
}

fn square(c: [f64; 2], h: f64, n: usize) -> Vec<[f64; 2]> {
    // n points per side, counter-clockwise.
    let mut r = Vec::new();
    for k in 0..4 {
        for i in 0..n {
            let t = -h + 2.0 * h * i as f64 / n as f64;
            r.push(match k {
                0 => [c[0] + t, c[1] - h],
                1 => [c[0] + h, c[1] + t],
                2 => [c[0] - t, c[1] + h],
                _ => [c[0] - h, c[1] - t],
            });
        }
    }
    r
}

#[test]
fn the_index_gives_the_edge_by_edge_answer() {
    let koch = Polygon::koch_snowflake(4).expect("koch").parts[0][0].clone();
    let inner: Vec<[f64; 2]> = koch
        .iter()
        .rev()
        .map(|p| [0.3 + 0.4 * p[0], 0.3 + 0.4 * p[1]])
        .collect();
    let shapes = [
        Polygon::koch_snowflake(4).expect("koch"),
        // A snowflake with a snowflake hole, and a second part overlapping both.
        Polygon::new(vec![
            vec![koch.clone(), inner],
            vec![square([0.5, 0.5], 0.25, 20)],
        ])
        .expect("holed"),
        // A hole sharing edges with its outer ring, on grid-like coordinates.
        Polygon::new(vec![vec![
            square([0.5, 0.5], 0.5, 40),
            square([0.25, 0.5], 0.25, 20),
        ]])
        .expect("edge hole"),
        // A hole that reaches past its outer ring, to the right and below (found by the
        // polygon_index fuzz target: the grid covered the outer rings only, so the walk's
        // right end missed the hole's edges beyond it).
        Polygon::new(vec![vec![
            square([0.5, 0.5], 0.5, 20),
            square([1.2, 0.3], 0.35, 10),
        ]])
        .expect("hole past its ring"),
        // 30 nested squares, more than a walk tracks.
        Polygon::new(
            (1..=30)
                .map(|i| vec![square([0.0, 0.0], f64::from(i), 3)])
                .collect(),
        )
        .expect("nested"),
    ];
    for (k, poly) in shapes.iter().enumerate() {
        assert!(poly.index.is_some(), "shape {k} is indexed");
        for p in probes(poly, k as u64) {
            let brute = poly.bounds.contains(&p) && poly.parts.iter().any(|q| in_part(q, &p));
            assert_eq!(poly.contains(&p), brute, "shape {k} at {p:?}");
            if poly.bounds.contains(&p) {
                for pi in 0..poly.parts.len() {
                    assert_eq!(poly.in_part(pi, &p), in_part(&poly.parts[pi], &p));
                }
            }
        }
        // The edges near a box, against a filter of all of them.
        let mut rng = crate::rng::Rng::new(99);
        let b = poly.bounds;
        let mut clean = 0;
        for _ in 0..400 {
            let at = |rng: &mut crate::rng::Rng, i: usize| {
                b.min[i] + (1.2 * rng.next_f64() - 0.1) * (b.max[i] - b.min[i])
            };
            let lo = [at(&mut rng, 0), at(&mut rng, 1)];
            let size = if rng.below(2) == 0 { 0.1 } else { 0.002 };
            let hi = [lo[0] + size * rng.next_f64(), lo[1] + size * rng.next_f64()];
            let want: Vec<_> = poly
                .parts
                .iter()
                .flatten()
                .flat_map(|r| edges(r))
                .filter(|(a, c)| {
                    a[0].min(c[0]) <= hi[0]
                        && a[0].max(c[0]) >= lo[0]
                        && a[1].min(c[1]) <= hi[1]
                        && a[1].max(c[1]) >= lo[1]
                })
                .map(|(a, c)| (*a, *c))
                .collect();
            assert_eq!(
                poly.edges_meeting(&lo, &hi),
                want,
                "shape {k} box {lo:?} {hi:?}"
            );
            // A box said to be wholly inside or outside: its sides, corner and random points
            // agree, and no edge meets it.
            if let Some(state) = poly.box_state(&lo, &hi) {
                assert!(want.is_empty(), "shape {k}: edges in a clean box");
                for _ in 0..50 {
                    let t = [rng.next_f64(), rng.next_f64()];
                    let (x, y) = (
                        lo[0] + t[0] * (hi[0] - lo[0]),
                        lo[1] + t[1] * (hi[1] - lo[1]),
                    );
                    for q in [[x, y], [lo[0], y], [hi[0], y], [x, hi[1]], hi] {
                        assert_eq!(poly.contains(&q), state, "shape {k} at {q:?}");
                    }
                }
                clean += 1;
            }
        }
        assert!(clean > 20, "shape {k}: only {clean} boxes found clean");
    }
}

#[test]
fn degenerate_and_malformed_input() {
    for parts in [
        vec![],
        vec![vec![vec![[0.0, 0.0], [1.0, 1.0]]]],
        vec![vec![vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]]],
        vec![vec![vec![[0.0, 0.0], [1.0, 0.0], [f64::NAN, 1.0]]]],
        vec![vec![vec![[0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]]],
    ] {
        let e = Polygon::new(parts).unwrap_err();
        assert_eq!(e.parameter(), Some("polygon"), "{e}");
    }
}

#[test]
fn a_subnormal_point_beside_huge_edges_gets_the_edge_by_edge_answer() {
    // Hard case 59: a subnormal x one ulp left of the lowest vertex, at its height, in two
    // parts of 96 edges spanning 1e49 to 1e52. The index walked the row with products of
    // differences that underflowed in expansion arithmetic, and said outside where the edge
    // by edge test said inside; the predicate now takes such determinants in integers.
    let text = include_str!("hard_case_59.txt");
    let hex = |w: &str| f64::from_bits(u64::from_str_radix(w, 16).expect("hex bits"));
    let mut point = [0.0; 2];
    let mut parts: Vec<Vec<Vec<[f64; 2]>>> = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words[0] {
            "point" => point = [hex(words[1]), hex(words[2])],
            _ => {
                let part: usize = words[1].parse().expect("part index");
                let ring = words[2..]
                    .chunks(2)
                    .map(|v| [hex(v[0]), hex(v[1])])
                    .collect();
                if parts.len() <= part {
                    parts.push(Vec::new());
                }
                parts[part].push(ring);
            }
        }
    }
    let poly = Polygon::new(parts).expect("the fuzzer's polygon is valid");
    assert!(poly.index.is_some(), "the case needs the index");
    let mut probes = vec![point];
    for r in poly.parts().iter().flatten() {
        for a in r {
            probes.extend([*a, [a[0].next_down(), a[1]], [a[0].next_up(), a[1]]]);
        }
    }
    for p in &probes {
        assert_eq!(poly.contains(p), poly.contains_by_edges(p), "at {p:?}");
        for (a, b) in poly.parts().iter().flatten().flat_map(|r| rings::edges(r)) {
            assert_eq!(
                orient(a, b, p),
                exact::big_orient(a, b, p),
                "{a:?} {b:?} {p:?}"
            );
        }
    }
    // Outside both rings, as exact rational arithmetic says (Python's fractions, the same
    // half-open ray test); the edge-by-edge test had said inside, the index outside.
    assert!(!poly.contains_by_edges(&point), "the point is outside");
}
