//! The phases sampler on the GPU (lavapipe in CI) against its CPU twin
//! `poisson_core::phases::PhasePlan::run`: the same grid, word for word, the same open cells
//! and the same finish, for 50 seeds in 2D and in 3D, bounded and periodic, and two runs of
//! one seed equal; every set exact.

use poisson_core::phases::{DEFAULT_PASSES, PhasePlan};
use poisson_measure::count_close_pairs;

/// Compares `seeds` seeds and returns the open cells they had in all.
fn compare<const N: usize>(gpu: &poisson_gpu::Gpu, r: f64, periodic: bool, seeds: u64) -> u32 {
    let mut opened = 0;
    for seed in 0..seeds {
        let plan = PhasePlan::new([0.0; N], [1.0; N], r, [periodic; N], seed, DEFAULT_PASSES)
            .expect("a plan");
        let twin = plan.run(2);
        let got = poisson_gpu::phases::run(gpu, &plan)
            .expect("a GPU run")
            .grid;
        let (g, t) = (&got.words, &twin.words);
        let differ: Vec<usize> = (0..t.len() / N)
            .filter(|&c| g[c * N..c * N + N] != t[c * N..c * N + N])
            .collect();
        assert!(
            differ.is_empty(),
            "{N}D seed {seed} periodic {periodic}: {} of {} cells differ, first {:?}: GPU {:?}, CPU {:?}",
            differ.len(),
            t.len() / N,
            differ.first(),
            differ.first().map(|&c| &g[c * N..c * N + N]),
            differ.first().map(|&c| &t[c * N..c * N + N]),
        );
        assert_eq!(got.open, twin.open, "{N}D seed {seed}: open cells differ");
        assert_eq!(got, twin, "{N}D seed {seed}: the finish differs");
        opened += twin.open.iter().map(|w| w.count_ones()).sum::<u32>();
        let pts: Vec<[f64; N]> = plan.points(&got);
        assert!(pts.len() > 10);
        let flat: Vec<f64> = pts.iter().flatten().copied().collect();
        let torus = [(0.0, 1.0); N];
        let close = count_close_pairs(&flat, N, r, periodic.then_some(&torus[..]));
        assert_eq!(close, 0, "{N}D seed {seed}: pairs closer than {r}");
    }
    opened
}

#[test]
fn the_shader_equals_its_cpu_twin_for_50_seeds() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    let opened = compare::<2>(&gpu, 0.03, false, 50) + compare::<2>(&gpu, 0.03, true, 50);
    // The shader's open bits are compared, not only its samples: some cell must be open.
    assert!(opened > 0, "no 2D seed left an open cell");
    compare::<3>(&gpu, 0.12, false, 50);
    compare::<3>(&gpu, 0.1, true, 50);
    compare::<1>(&gpu, 0.01, true, 5);
}

#[test]
fn two_gpu_runs_of_one_seed_are_equal_and_large_sets_match() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    let plan = PhasePlan::new([0.0; 2], [1.0; 2], 0.002, [false; 2], 9, DEFAULT_PASSES).unwrap();
    let a = poisson_gpu::phases::run(&gpu, &plan).unwrap().grid;
    let b = poisson_gpu::phases::run(&gpu, &plan).unwrap().grid;
    assert_eq!(a, b);
    assert_eq!(a, plan.run(2));
    // About one cell in 10^4 is left open at this size, and the finish places samples in some.
    assert!(a.open.iter().any(|&w| w != 0) && !a.fine.is_empty());
}
