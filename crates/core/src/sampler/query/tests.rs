//! The grid queries' fast paths against their plain forms: the same samples, in the same
//! order.

use super::super::run::Samples;
use super::*;

/// Runs `s` to its end, then at probes near each of its samples (four a sample, up to 1.5 r
/// off on each axis, wrapped) checks that `near_any` offers exactly the samples `plain`
/// lists there, in the same order (so a predicate stops at the same one). The number of
/// samples offered.
fn offers_match<const N: usize>(
    s: &Sampler<N>,
    seed: u64,
    plain: impl Fn(&Store<N>, &[f64; N]) -> Vec<[u64; N]>,
) -> usize {
    let mut run = Samples::start(s).expect("valid");
    while run.advance() {}
    let store = &run.store;
    let mut rng = poisson_geom::rng::Rng::new(seed);
    let mut offered = 0;
    for p in run.points() {
        for _ in 0..4 {
            let mut q = *p;
            for v in &mut q {
                *v += (rng.next_f64() - 0.5) * 3.0 * s.radius;
            }
            store.geom.wrap(&mut q);
            let mut got = Vec::new();
            store.near_any(&q, |x| {
                got.push(x.map(f64::to_bits));
                false
            });
            assert_eq!(got, plain(store, &q), "probe {q:?}");
            offered += got.len();
        }
    }
    offered
}

/// The dense bucket grid's nested loops against the recursive walk.
fn nested_loops_offer_what_the_walk_offers<const N: usize>(s: &Sampler<N>) -> usize {
    offers_match(s, 3, |store, q| {
        let Layout::Bucket { heads, next } = &store.layout else {
            panic!("a bucket grid was expected");
        };
        assert!(matches!(heads, Cells::Dense { .. }), "a dense bucket grid");
        let c = store.geom.cell_of(q);
        let (lists, lens) = store.bucket_lists(q, &c);
        let mut walked = Vec::new();
        let mut cur = [0u64; N];
        store.visit(heads, next, &lists, &lens, 0, 0.0, &mut cur, &mut |x| {
            walked.push(x.map(f64::to_bits));
            false
        });
        walked
    })
}

/// The slot grid's index deltas inside the grid against the per-axis offsets.
fn deltas_offer_what_the_offsets_offer<const N: usize>(s: &Sampler<N>) -> usize {
    offers_match(s, 5, |store, q| {
        let Layout::Slot { slots, offs, .. } = &store.layout else {
            panic!("a slot grid was expected");
        };
        let g = &store.geom;
        let c = g.cell_of(q);
        offs.offsets
            .iter()
            .filter_map(|o| g.neighbour(&c, o))
            .map(|n| slots.get(&n))
            .filter(|&v| v != 0)
            .map(|v| store.points[v as usize].map(f64::to_bits))
            .collect()
    })
}

#[test]
fn slot_deltas_offer_the_samples_of_the_offsets() {
    let cases = [
        deltas_offer_what_the_offsets_offer(&Sampler::<1>::new(0.01)),
        deltas_offer_what_the_offsets_offer(&Sampler::<2>::new(0.03).with_periodic(true)),
        deltas_offer_what_the_offsets_offer(&Sampler::<3>::new(0.08).with_seed(2)),
        deltas_offer_what_the_offsets_offer(
            &Sampler::<3>::new(0.1).with_periodic_axes([true, false, true]),
        ),
    ];
    assert!(cases.iter().all(|&n| n > 0), "samples offered: {cases:?}");
}

#[test]
fn nested_loops_offer_the_samples_of_the_recursive_walk() {
    let init2 = vec![[0.5, 0.5], [0.51, 0.5]];
    let init3 = vec![[0.5; 3]];
    let cases = [
        nested_loops_offer_what_the_walk_offers(&Sampler::<1>::new(0.01).with_initial(vec![[0.5]])),
        nested_loops_offer_what_the_walk_offers(&Sampler::<2>::new(0.04).with_initial(init2)),
        nested_loops_offer_what_the_walk_offers(
            &Sampler::<3>::new(0.1)
                .with_initial(init3)
                .with_periodic_axes([true, false, true]),
        ),
        nested_loops_offer_what_the_walk_offers(&Sampler::<4>::new(0.25).with_seed(4)),
        nested_loops_offer_what_the_walk_offers(&Sampler::<4>::new(0.3).with_periodic(true)),
    ];
    assert!(cases.iter().all(|&n| n > 0), "samples offered: {cases:?}");
}
