//! Void-and-cluster on the GPU (`shaders/noise.wgsl`, lavapipe in CI) against its CPU twin
//! `poisson_noise::generate`: the same ranks, bit for bit, for every kind and dimension, for
//! sizes that are not whole tiles, for several seeds and for masks made side by side.

use poisson_noise::{Kind, Mask, Settings, generate, generate_channels};

fn settings(size: &[usize], kind: Kind, sigma: f64, seed: u64) -> Settings {
    Settings::new(size, kind)
        .expect("a size")
        .with_sigma(sigma)
        .expect("a sigma")
        .with_seed(seed)
}

fn same(gpu: &poisson_gpu::Gpu, s: &Settings, what: &str) {
    let on_gpu = poisson_gpu::noise::generate(gpu, s).expect("the device makes the mask");
    let on_cpu: Mask = generate(s, 2).expect("the CPU makes the mask");
    let differ = on_gpu
        .ranks()
        .iter()
        .zip(on_cpu.ranks())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(
        differ, 0,
        "{what}: {differ} ranks differ between GPU and CPU"
    );
}

#[test]
fn the_shader_equals_its_cpu_twin_in_2d() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    for seed in 0..6 {
        same(
            &gpu,
            &settings(&[32, 32], Kind::VoidCluster, 1.5, seed),
            "32x32",
        );
    }
    // Not whole tiles of 16x16, a wider kernel, and Ulichney's sigma on a 64x64 mask.
    same(
        &gpu,
        &settings(&[37, 21], Kind::VoidCluster, 1.9, 7),
        "37x21",
    );
    same(
        &gpu,
        &settings(&[64, 64], Kind::VoidCluster, 1.5, 1),
        "64x64",
    );
    // A kernel wider than the mask (each residue once on the torus).
    same(&gpu, &settings(&[6, 40], Kind::VoidCluster, 3.0, 2), "6x40");
}

#[test]
fn the_shader_equals_its_cpu_twin_in_1d_3d_and_stbn() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    same(&gpu, &settings(&[700], Kind::VoidCluster, 1.5, 3), "700");
    same(
        &gpu,
        &settings(&[12, 10, 9], Kind::VoidCluster, 1.5, 4),
        "12x10x9",
    );
    // Large enough that 512 steps a dispatch would pass lavapipe's loop limit (65,535
    // iterations an invocation, then every loop is left): the steps a dispatch are bounded.
    same(
        &gpu,
        &settings(&[32, 32, 16], Kind::VoidCluster, 1.5, 1),
        "32x32x16",
    );
    let st = settings(&[16, 12, 8], Kind::Stbn, 1.5, 5)
        .with_time_sigma(2.0)
        .expect("a time sigma");
    same(&gpu, &st, "16x12x8 stbn");
}

#[test]
fn channels_made_side_by_side_equal_the_cpus() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    let s = settings(&[24, 24], Kind::VoidCluster, 1.5, 9);
    let (gpu_masks, counts) =
        poisson_gpu::noise::generate_channels(&gpu, &s, 3).expect("the device makes the masks");
    let cpu_masks = generate_channels(&s, 3, 2).expect("the CPU makes the masks");
    assert_eq!(gpu_masks, cpu_masks);
    assert!(counts.swaps > 0, "the prototypes relax: {counts:?}");
    // Two runs of one seed are equal.
    let again = poisson_gpu::noise::generate(&gpu, &s).expect("a second run");
    assert_eq!(again, cpu_masks[0]);
}
