//! Fuzzes the polygon's index of edges against the edge-by-edge test: rings from the
//! input's numbers, each edge cut into pieces (collinear vertices) until the polygon has
//! enough edges to be indexed; then every vertex, its neighbours one ulp away, edge
//! midpoints, the input's own probe points and a lattice over the box must get the same
//! containment from both, and a clean box must agree with containment at its points.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use poisson_core::{Domain, Polygon};

#[derive(Debug, Arbitrary)]
struct Input {
    /// Parts, each an outer ring then holes, each a list of vertices.
    parts: Vec<Vec<Vec<(f64, f64)>>>,
    /// Each edge is cut into this many pieces (1..=16).
    cuts: u8,
    probes: Vec<(f64, f64)>,
}

fuzz_target!(|input: Input| {
    let cuts = usize::from(input.cuts % 16) + 1;
    let parts: Vec<Vec<Vec<[f64; 2]>>> = input
        .parts
        .iter()
        .take(8)
        .map(|part| {
            part.iter()
                .take(4)
                .map(|r| {
                    let r: Vec<[f64; 2]> = r.iter().take(64).map(|&(x, y)| [x, y]).collect();
                    let mut out = Vec::with_capacity(r.len() * cuts);
                    for (i, a) in r.iter().enumerate() {
                        let b = r[(i + 1) % r.len()];
                        for k in 0..cuts {
                            let t = k as f64 / cuts as f64;
                            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
                        }
                    }
                    out
                })
                .collect()
        })
        .collect();
    let Ok(poly) = Polygon::new(parts) else { return };
    let b = Domain::<2>::bounds(&poly);
    let mut probes: Vec<[f64; 2]> = input.probes.iter().take(64).map(|&(x, y)| [x, y]).collect();
    for r in poly.parts().iter().flatten() {
        for (i, a) in r.iter().enumerate() {
            let c = r[(i + 1) % r.len()];
            probes.extend([
                *a,
                [a[0].next_up(), a[1]],
                [a[0].next_down(), a[1]],
                [a[0], a[1].next_up()],
                [a[0], a[1].next_down()],
                [0.5 * (a[0] + c[0]), 0.5 * (a[1] + c[1])],
                [a[0], c[1]],
            ]);
        }
    }
    for i in 0..=16 {
        for j in 0..=16 {
            let (u, v) = (i as f64 / 16.0, j as f64 / 16.0);
            probes.push([
                b.min[0] + u * (b.max[0] - b.min[0]),
                b.min[1] + v * (b.max[1] - b.min[1]),
            ]);
        }
    }
    for p in &probes {
        assert_eq!(
            poly.contains(p),
            poly.contains_by_edges(p),
            "at {p:?} in {poly:?}"
        );
    }
    // Boxes around the probes: a box said clean agrees with containment at its points.
    let w = 0.01 * (b.max[0] - b.min[0]).max(b.max[1] - b.min[1]);
    for p in probes.iter().take(32) {
        let (lo, hi) = ([p[0] - w, p[1] - w], [p[0] + w, p[1] + w]);
        if !(lo[0].is_finite() && hi[0].is_finite() && lo[1].is_finite() && hi[1].is_finite()) {
            continue;
        }
        if let Some(state) = poly.box_state(&lo, &hi) {
            assert!(poly.edges_meeting(&lo, &hi).is_empty());
            for q in [lo, hi, [lo[0], hi[1]], [hi[0], lo[1]], *p] {
                assert_eq!(poly.contains_by_edges(&q), state, "box {lo:?} {hi:?} at {q:?}");
            }
        }
    }
});
