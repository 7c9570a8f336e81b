//! The phases algorithm through the sampler: exact over 1000 seeds (brute force), maximal in
//! 2D (the exact covering radius at most r, bounded, periodic and off the lattice), dense
//! (rho), the same bits on any thread count, its golden stream, and the hard cases of
//! `docs/hard-cases.md` (60-63).

use poisson_core::phases::PhasePlan;
use poisson_core::{Aabb, Algorithm, Error, PointSet, Sampler};
use poisson_measure::{count_close_pairs, covering_radius_2d, rho};

fn phases<const N: usize>(r: f64, seed: u64, periodic: bool) -> Sampler<N> {
    Sampler::<N>::new(r)
        .with_algorithm(Algorithm::Phases)
        .with_periodic_axes([periodic; N])
        .with_seed(seed)
}

fn close_pairs<const N: usize>(pts: &[[f64; N]], r: f64, b: &Aabb<N>, periodic: bool) -> u64 {
    let torus: Vec<(f64, f64)> = (0..N).map(|i| (b.min[i], b.max[i])).collect();
    let flat = PointSet::from_points(pts).coords;
    count_close_pairs(&flat, N, r, periodic.then_some(&torus[..]))
}

#[test]
fn exact_for_1000_seeds_in_2d_and_3d() {
    for seed in 0..1000 {
        for periodic in [false, true] {
            let p2 = phases::<2>(0.09, seed, periodic).generate().unwrap();
            assert_eq!(
                close_pairs(&p2, 0.09, &Aabb::UNIT, periodic),
                0,
                "2D seed {seed}"
            );
            let p3 = phases::<3>(0.22, seed, periodic).generate().unwrap();
            assert_eq!(
                close_pairs(&p3, 0.22, &Aabb::UNIT, periodic),
                0,
                "3D seed {seed}"
            );
            for p in &p2 {
                assert!(p.iter().all(|&x| (0.0..1.0).contains(&x)), "{p:?}");
            }
        }
    }
}

#[test]
fn maximal_in_2d() {
    let off = Aabb::new([0.3, -0.7], [1.3, 0.45]);
    let mut finished = 0;
    for (seed, periodic, b) in [
        (1, false, Aabb::UNIT),
        (2, true, Aabb::UNIT),
        (3, false, Aabb::UNIT),
        (4, true, Aabb::UNIT),
        (5, false, off),
        (6, false, off),
    ] {
        let r = 0.005;
        let s = phases::<2>(r, seed, periodic).with_box(b.min, b.max);
        let plan = s.phase_plan().unwrap();
        finished += plan.run(1).fine.len();
        let pts = s.generate().unwrap();
        let flat = PointSet::from_points(&pts).coords;
        let shape = poisson_core::Shape::Box(b);
        // The lattice alone reaches r (1 + 1/width); the finish closes the rest.
        let cover = covering_radius_2d(&flat, &shape, [periodic; 2]).unwrap();
        assert!(cover <= r, "seed {seed}: covering radius {} r", cover / r);
        assert_eq!(close_pairs(&pts, r, &b, periodic), 0, "seed {seed}");
        let density = rho(r, pts.len(), b.volume(), 2).unwrap();
        assert!(density >= 0.75, "rho {density}");
    }
    assert!(
        finished > 0,
        "the finish placed no sample: the test does not reach it"
    );
    let r = 0.06;
    let n = phases::<3>(r, 1, true).generate().unwrap().len();
    let density = rho(r, n, 1.0, 3).unwrap();
    assert!(density >= 0.72, "3D rho {density}");
}

#[test]
fn the_same_bits_on_any_thread_count_and_a_stable_stream() {
    let s = phases::<2>(0.003, 11, false);
    let one = s.clone().with_threads(1).generate().unwrap();
    for t in [2, 3, 8] {
        assert_eq!(
            s.clone().with_threads(t).generate().unwrap(),
            one,
            "{t} threads"
        );
    }
    let s3 = phases::<3>(0.03, 5, true);
    let one3 = s3.clone().with_threads(1).generate().unwrap();
    assert_eq!(s3.with_threads(3).generate().unwrap(), one3);
    // FNV-1a over the coordinates' bits: changes only with a deliberate change of the
    // algorithm or its stream (noted in the changelog).
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for x in one.iter().flatten() {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    assert_eq!(
        (one.len(), h),
        (79_067, 0x3228_eec0_a817_53bd),
        "hash {h:#x}"
    );
}

#[test]
fn the_finish_is_the_same_on_any_thread_count() {
    let plan = phases::<2>(0.002, 1, false).phase_plan().unwrap();
    let one = plan.run(1);
    let open: u32 = one.open.iter().map(|w| w.count_ones()).sum();
    // About 4 open cells a colour here: colours of 4 or more run threaded.
    assert!(open >= 36 && !one.fine.is_empty(), "{open} open cells");
    for t in [2, 3, 8] {
        let again = plan.finish(one.words.clone(), one.open.clone(), t);
        assert_eq!(again, one, "{t} threads");
    }
}

/// Hard case 60: a radius so small the grid passes its cell limit, or the memory budget, and
/// one larger than the box (a single cell).
#[test]
fn radii_at_the_lattice_limits() {
    let e = phases::<2>(1e-6, 0, false).generate().unwrap_err();
    assert_eq!(e.parameter(), Some("radius"), "{e}");
    let e = phases::<2>(1e-3, 0, false)
        .with_memory_budget(1 << 20)
        .generate()
        .unwrap_err();
    assert!(matches!(e, Error::OverBudget { .. }), "{e}");
    for seed in 0..20 {
        let one = phases::<2>(5.0, seed, false).generate().unwrap();
        assert_eq!(one.len(), 1);
        let three = phases::<3>(2.0, seed, false).generate().unwrap();
        assert_eq!(three.len(), 1);
    }
}

/// Hard case 61: bounds 1e12 from the origin: the lattice coarsens to the f64 spacing there
/// and stays exact; 1e15 with a small radius cannot hold a cell and is refused.
#[test]
fn bounds_far_from_the_origin() {
    let b = Aabb::new([1e12, -1e12], [1e12 + 1.0, -1e12 + 1.0]);
    for seed in 0..5 {
        let s = phases::<2>(0.05, seed, false).with_box(b.min, b.max);
        let pts = s.generate().unwrap();
        assert_eq!(close_pairs(&pts, 0.05, &b, false), 0);
        for p in &pts {
            assert!(p[0] >= b.min[0] && p[0] < b.max[0] && p[1] >= b.min[1] && p[1] < b.max[1]);
        }
        assert!(s.phase_plan().unwrap().lattice.width < 4096);
    }
    let e = phases::<2>(0.05, 0, false)
        .with_box([1e15, 0.0], [1e15 + 1.0, 1.0])
        .generate()
        .unwrap_err();
    assert_eq!(e.parameter(), Some("bounds"), "{e}");
}

/// Hard case 62: periodic boxes of one to four cells are refused (the colours would meet
/// themselves across the seam); five cells is the shortest periodic axis, and exact.
#[test]
fn short_periodic_axes() {
    for r in [0.9, 0.5, 0.36] {
        let e = phases::<2>(r, 0, true).generate().unwrap_err();
        assert_eq!(e.parameter(), Some("periodic"), "{r}: {e}");
    }
    let plan = PhasePlan::new([0.0; 2], [1.0; 2], 0.3, [true; 2], 0, 8).unwrap();
    assert_eq!(plan.lattice.cells[0], 5);
    for seed in 0..50 {
        let pts = phases::<2>(0.3, seed, true).generate().unwrap();
        assert_eq!(close_pairs(&pts, 0.3, &Aabb::UNIT, true), 0, "seed {seed}");
    }
}

/// The options the phases algorithm does not take are errors, not silently ignored.
#[test]
fn options_it_does_not_take_are_errors() {
    let s = phases::<2>(0.05, 0, false);
    let ball = s.clone().with_ball([0.5, 0.5], 0.5);
    assert_eq!(ball.generate().unwrap_err().parameter(), Some("algorithm"));
    assert!(s.clone().with_count(100).generate().is_err());
    assert!(s.clone().with_initial(vec![[0.5, 0.5]]).generate().is_err());
    assert!(s.clone().iter().is_err());
    let e = phases::<4>(0.3, 0, false).generate().unwrap_err();
    assert_eq!(e.parameter(), Some("algorithm"), "{e}");
}
