//! The phases sampler on the GPU (lavapipe in CI) against its CPU twin
//! `poisson_core::phases::PhasePlan::run`: the same grid, word for word, for 50 seeds in 2D
//! and in 3D, bounded and periodic, and two runs of one seed equal; every set exact.

use poisson_core::phases::{DEFAULT_PASSES, PhasePlan};
use poisson_measure::count_close_pairs;

fn compare<const N: usize>(gpu: &poisson_gpu::Gpu, r: f64, periodic: bool, seeds: u64) {
    for seed in 0..seeds {
        let plan = PhasePlan::new([0.0; N], [1.0; N], r, [periodic; N], seed, DEFAULT_PASSES)
            .expect("a plan");
        let twin = plan.run(2);
        let got = poisson_gpu::phases::run(gpu, &plan)
            .expect("a GPU run")
            .grid;
        let differ: Vec<usize> = (0..twin.len() / N)
            .filter(|&c| got[c * N..c * N + N] != twin[c * N..c * N + N])
            .collect();
        assert!(
            differ.is_empty(),
            "{N}D seed {seed} periodic {periodic}: {} of {} cells differ, first {:?}: GPU {:?}, CPU {:?}",
            differ.len(),
            twin.len() / N,
            differ.first(),
            differ.first().map(|&c| &got[c * N..c * N + N]),
            differ.first().map(|&c| &twin[c * N..c * N + N]),
        );
        let pts: Vec<[f64; N]> = plan.points(&got);
        assert!(pts.len() > 10);
        let flat: Vec<f64> = pts.iter().flatten().copied().collect();
        let torus = [(0.0, 1.0); N];
        let close = count_close_pairs(&flat, N, r, periodic.then_some(&torus[..]));
        assert_eq!(close, 0, "{N}D seed {seed}: pairs closer than {r}");
    }
}

#[test]
fn the_shader_equals_its_cpu_twin_for_50_seeds() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    compare::<2>(&gpu, 0.03, false, 50);
    compare::<2>(&gpu, 0.03, true, 50);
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
}
