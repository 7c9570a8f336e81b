//! Tiled, parallel runs: the set is a function of the parameters and the seed only (1, 2, 3
//! and 8 threads give the same bits, for every algorithm, shape, periodic setting and
//! dimension), it keeps the minimum distance across tile edges and periodic seams, streaming
//! hands over exactly the in-memory set, and a tiled set shows no seams.

#![allow(clippy::disallowed_methods, reason = "tests may use std arithmetic")]

use poisson_core::tiles::TileGraph;
use poisson_core::{Algorithm, Error, Sampler};
use poisson_measure::marginal_periodogram;
use std::sync::atomic::AtomicBool;

mod common;

/// All-pairs minimum distance, toroidal on `torus` extents.
fn min_dist<const N: usize>(pts: &[[f64; N]], torus: Option<[f64; N]>) -> f64 {
    let mut best = f64::INFINITY;
    common::each_pair(pts, torus, |_, _, d2| best = best.min(d2));
    best.sqrt()
}

fn bits<const N: usize>(pts: &[[f64; N]]) -> Vec<[u64; N]> {
    pts.iter().map(|p| p.map(f64::to_bits)).collect()
}

/// Runs `s` at 1, 2, 3 and 8 threads and checks the runs agree bit for bit, the run is
/// tiled, and no two samples are closer than r.
fn same_at_every_thread_count<const N: usize>(
    s: &Sampler<N>,
    what: &str,
    extent: [f64; N],
) -> Vec<[f64; N]> {
    assert!(s.tile_counts().is_some(), "{what}: not tiled");
    let one = s.clone().with_threads(1).generate().expect(what);
    for t in [2, 3, 8] {
        let other = s.clone().with_threads(t).generate().expect(what);
        assert!(
            bits(&one) == bits(&other),
            "{what}: {t} threads differ from one ({} vs {} samples)",
            other.len(),
            one.len()
        );
    }
    // Boxes from 0: a period of the extent on periodic axes, none on the others.
    let periodic = s.periodic();
    let torus = periodic.iter().any(|&p| p).then(|| {
        core::array::from_fn(|i| {
            if periodic[i] {
                extent[i]
            } else {
                f64::INFINITY
            }
        })
    });
    for p in &one {
        assert!(
            (0..N).all(|i| !periodic[i] || (p[i] >= 0.0 && p[i] < extent[i])),
            "{what}: {p:?} outside the periodic box"
        );
    }
    let d = min_dist(&one, torus);
    assert!(
        d >= s.radius(),
        "{what}: samples {d} apart, r = {}",
        s.radius()
    );
    assert!(one.len() > 20, "{what}: {} samples", one.len());
    one
}

/// Every algorithm in a box of two tiles along the first and last axes (the last is the
/// row axis) and a few radii across the others, periodic on those two axes and not; and in
/// a ball up to 3D. Tiles of 24 expected samples are 13 radii wide (24 in 1D).
fn cases<const N: usize>(r: f64, along: f64, across: f64) {
    let max: [f64; N] = core::array::from_fn(|i| {
        if i == 0 || i == N - 1 {
            along * r
        } else {
            across * r
        }
    });
    let ends: [bool; N] = core::array::from_fn(|i| i == 0 || i == N - 1);
    for algorithm in Algorithm::GROWTH {
        if algorithm == Algorithm::Maximal && N > 4 {
            continue;
        }
        for periodic in [false, true] {
            let s = Sampler::<N>::new(r)
                .with_box([0.0; N], max)
                .with_tile_size(24)
                .with_algorithm(algorithm)
                .with_periodic_axes(if periodic { ends } else { [false; N] })
                .with_seed(7);
            same_at_every_thread_count(&s, &format!("{N}D {algorithm} periodic {periodic}"), max);
        }
        if N <= 3 {
            let ball = Sampler::<N>::new(r)
                .with_tile_size(24)
                .with_algorithm(algorithm)
                .with_ball([0.5; N], along / 2.0 * r)
                .with_seed(9);
            let pts =
                same_at_every_thread_count(&ball, &format!("{N}D {algorithm} ball"), [1.0; N]);
            let inside = |p: &[f64; N]| {
                p.iter().map(|x| (x - 0.5) * (x - 0.5)).sum::<f64>() < (along / 2.0 * r).powi(2)
            };
            assert!(pts.iter().all(inside));
        }
    }
}

#[test]
fn one_dimension() {
    cases::<1>(0.004, 60.0, 1.0);
}

#[test]
fn two_dimensions() {
    cases::<2>(0.01, 28.0, 1.0);
}

#[test]
fn three_dimensions() {
    cases::<3>(0.01, 28.0, 4.0);
}

#[test]
fn four_dimensions() {
    cases::<4>(0.01, 28.0, 3.0);
}

#[test]
fn six_dimensions() {
    cases::<6>(0.01, 28.0, 2.2);
}

#[test]
fn periodic_axes_one_by_one_and_thin_boxes() {
    let s = Sampler::<3>::new(0.03)
        .with_tile_size(16)
        .with_periodic_axes([true, false, true])
        .with_seed(3);
    same_at_every_thread_count(&s, "periodic x and z", [1.0; 3]);
    // A box thinner than a tile on one axis is tiled along the other.
    let thin = Sampler::<2>::new(0.01)
        .with_tile_size(32)
        .with_box([0.0, 0.0], [1.0, 0.015]);
    let n = thin.tile_counts().expect("tiled along x");
    assert!(n[0] > 2 && n[1] == 1, "{n:?}");
    same_at_every_thread_count(&thin, "thin box", [1.0, 0.015]);
}

#[test]
fn small_runs_are_one_grid_and_match_iter() {
    let s = Sampler::<2>::new(0.05).with_seed(4);
    assert_eq!(s.tile_counts(), None);
    let lazy: Vec<[f64; 2]> = s.iter().unwrap().collect();
    assert_eq!(bits(&lazy), bits(&s.generate().unwrap()));
    assert!(Sampler::<2>::new(0.004).tile_counts().is_some());
}

#[test]
fn streaming_hands_over_the_generated_set() {
    for algorithm in Algorithm::GROWTH {
        let s = Sampler::<2>::new(0.02)
            .with_tile_size(40)
            .with_algorithm(algorithm)
            .with_seed(11);
        let mut streamed = Vec::new();
        let mut calls = 0;
        let n = s
            .stream(|tile| {
                calls += 1;
                streamed.extend_from_slice(tile);
                Ok(())
            })
            .unwrap();
        let all = s.generate().unwrap();
        assert_eq!(n, all.len());
        assert_eq!(bits(&streamed), bits(&all), "{algorithm}");
        // Maximal mode too: each tile fills its own gaps, so it streams tile by tile.
        assert!(calls > 4, "{algorithm}: {calls} tiles handed over");
    }
    // A failing sink stops the run with its error.
    let err = Sampler::<2>::new(0.02)
        .with_tile_size(40)
        .stream(|_| Err(Error::Cancelled))
        .unwrap_err();
    assert!(matches!(err, Error::Cancelled));
}

#[test]
fn a_cancelled_tiled_run_stops() {
    let cancel = AtomicBool::new(true);
    let err = Sampler::<2>::new(0.01)
        .generate_with(|_| {}, Some(&cancel))
        .unwrap_err();
    assert!(matches!(err, Error::Cancelled));
}

#[test]
fn tile_size_zero_is_an_error() {
    let err = Sampler::<2>::new(0.01)
        .with_tile_size(0)
        .generate()
        .unwrap_err();
    assert_eq!(err.parameter(), Some("tile_size"));
}

/// The mean marginal periodogram over both axes.
fn seam_score(pts: &[[f64; 2]], r: f64) -> f64 {
    let flat: Vec<f64> = pts.iter().flatten().copied().collect();
    (0..2)
        .map(|a| marginal_periodogram(&flat, 2, a, r, (0.0, 1.0)).expect("enough bins"))
        .sum::<f64>()
        / 2.0
}

#[test]
fn tiles_leave_no_seams_and_a_planted_seam_shows() {
    let r = 0.004;
    let tiled = Sampler::<2>::new(r).with_tile_size(1500).with_seed(2);
    let n = tiled.tile_counts().unwrap();
    assert!(n[0] >= 4 && n[1] >= 4, "{n:?}");
    let serial = seam_score(
        &tiled.clone().with_tile_size(usize::MAX).generate().unwrap(),
        r,
    );
    let tiled_score = seam_score(&tiled.generate().unwrap(), r);
    // A 4x4 union of independently generated pieces: the seams a tiling must not leave.
    let mut union = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            let lo = [i as f64 / 4.0, j as f64 / 4.0];
            let hi = [lo[0] + 0.25, lo[1] + 0.25];
            union.extend(
                Sampler::<2>::new(r)
                    .with_box(lo, hi)
                    .with_seed(i * 4 + j)
                    .generate()
                    .unwrap(),
            );
        }
    }
    let planted = seam_score(&union, r);
    assert!(
        tiled_score < serial * 1.5 + 0.05,
        "tiled {tiled_score} vs one grid {serial}"
    );
    assert!(
        planted > 2.0 * tiled_score,
        "planted {planted} vs tiled {tiled_score}"
    );
}

/// FNV-1a over the bits of every coordinate.
fn fnv<const N: usize>(pts: &[[f64; N]]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for p in pts {
        for x in p {
            for b in x.to_bits().to_le_bytes() {
                h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

#[test]
fn tiled_golden_hash_is_stable() {
    // A tiled run's stream: tiles seeded from (seed, tile index), phases shuffled per row.
    // Update only on a deliberate change of the stream, and say so in the changelog.
    let got = [
        fnv(&Sampler::<2>::new(0.01)
            .with_tile_size(256)
            .with_seed(2016)
            .generate()
            .unwrap()),
        fnv(&Sampler::<3>::new(0.03)
            .with_tile_size(256)
            .with_periodic(true)
            .with_seed(2016)
            .generate()
            .unwrap()),
    ];
    assert!(
        Sampler::<3>::new(0.03)
            .with_tile_size(256)
            .with_periodic(true)
            .tile_counts()
            .is_some()
    );
    assert_eq!(got, TILED_GOLDEN, "the tiled sample stream changed");
}
const TILED_GOLDEN: [u64; 2] = [11_739_656_984_669_370_667, 14_232_006_798_626_207_482];

/// Runs every tile of `s`'s graph in a shuffled order that respects the dependencies (a
/// tile runs once all it reads are done, picked at random from those ready) and joins the
/// outputs in id order: the set another engine would assemble.
fn through_the_graph<const N: usize>(s: &Sampler<N>, shuffle: u64) -> Vec<[f64; N]> {
    use std::sync::Arc;
    let graph = TileGraph::new(s).expect("valid").expect("tiled");
    let mut rng = poisson_core::Rng::new(shuffle);
    let mut outs: Vec<Option<Arc<poisson_core::tiles::TileOutput<N>>>> = vec![None; graph.len()];
    let mut left: Vec<usize> = (0..graph.len()).collect();
    while !left.is_empty() {
        let ready: Vec<usize> = (0..left.len())
            .filter(|&i| graph.before(left[i]).iter().all(|&j| outs[j].is_some()))
            .collect();
        let pick = ready[rng.below(ready.len())];
        let id = left.swap_remove(pick);
        assert!(
            graph.before(id).iter().all(|&j| j < id),
            "tile {id} reads a later tile"
        );
        let before: Vec<_> = graph
            .before(id)
            .iter()
            .map(|&j| outs[j].clone().expect("done"))
            .collect();
        outs[id] = Some(Arc::new(graph.run(id, &before, None).expect("tile")));
    }
    let mut set = graph.initial().to_vec();
    for out in outs {
        set.extend_from_slice(out.expect("every tile ran").samples());
    }
    set
}

#[test]
fn the_tile_graph_run_in_any_order_is_the_generated_set() {
    let uniform = Sampler::<2>::new(0.006).with_seed(5).with_tile_size(300);
    let cases2: Vec<(&str, Sampler<2>)> = vec![
        ("2D box", uniform.clone()),
        ("2D periodic", uniform.clone().with_periodic(true)),
        (
            "2D field",
            Sampler::<2>::new(0.004)
                .with_seed(2)
                .with_tile_size(300)
                .with_radius_field(|p: &[f64; 2]| 0.004 + 0.008 * p[0], 0.004, 0.012),
        ),
        (
            "2D initial points",
            uniform
                .clone()
                .with_initial(vec![[0.5, 0.5], [0.1, 0.9], [0.93, 0.07]]),
        ),
        (
            "2D maximal",
            uniform.clone().with_algorithm(Algorithm::Maximal),
        ),
        ("2D ball", uniform.clone().with_ball([0.5, 0.5], 0.5)),
    ];
    for (what, s) in &cases2 {
        let want = s.generate().expect(what);
        for shuffle in 0..2 {
            assert!(
                bits(&through_the_graph(s, shuffle)) == bits(&want),
                "{what}: the graph's set differs (order {shuffle})"
            );
        }
    }
    let three = Sampler::<3>::new(0.03).with_seed(9).with_tile_size(200);
    for (what, s) in [
        ("3D box", three.clone()),
        ("3D periodic", three.with_periodic(true)),
    ] {
        let want = s.generate().expect(what);
        assert!(
            bits(&through_the_graph(&s, 7)) == bits(&want),
            "{what}: differs"
        );
    }
}

#[test]
fn the_tile_graph_refuses_wrong_inputs_and_is_none_for_one_grid() {
    let none = TileGraph::new(&Sampler::<2>::new(0.2)).expect("valid");
    assert!(none.is_none());
    let g = TileGraph::new(&Sampler::<2>::new(0.003))
        .expect("valid")
        .expect("tiled");
    let e = g
        .run(g.len(), &[], None)
        .expect_err("out of range")
        .to_string();
    assert!(e.contains("must be below"), "{e}");
    let late = (0..g.len())
        .find(|&i| !g.before(i).is_empty())
        .expect("a tile reads another");
    let e = g
        .run(late, &[], None)
        .expect_err("missing outputs")
        .to_string();
    assert!(e.contains("earlier tiles, got 0 outputs"), "{e}");
    assert!(TileGraph::new(&Sampler::<2>::new(-1.0)).is_err());
}
