//! Gaussian blue-noise relaxation on the GPU (lavapipe in CI) against its CPU twin
//! `poisson_relax::gbn::gbn_step`: the same bytes and the same energies after the whole path
//! (the lattice, the iterations, the way back and the spacing guarantee), for 20 seeds each in
//! 2D and 3D, walled and periodic. Every start holds the hard cases: a point twice (the
//! gradient is undefined at distance 0), points on the lower and the upper bound.

use poisson_core::{Params, Spacing};
use poisson_relax::{Bounds, Relax, relax};

/// A Poisson set of about `n` points in the unit box, then a copy of its first point and a
/// point on each bound.
fn start(dim: usize, n: usize, periodic: bool, seed: u64) -> Vec<f64> {
    let mut pts = Params::new(dim, Spacing::Count(n))
        .with_periodic(periodic)
        .with_seed(seed)
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .expect("a Poisson set")
        .coords;
    let first = pts[..dim].to_vec();
    pts.extend(first);
    pts.extend(std::iter::repeat_n(0.0, dim));
    pts.extend(std::iter::repeat_n(1.0, dim));
    pts
}

fn compare(gpu: &poisson_gpu::Gpu, dim: usize, n: usize, periodic: bool, seeds: u64) {
    let bounds = Bounds::unit(dim, periodic);
    for seed in 0..seeds {
        let options = Relax::new()
            .with_iterations(12)
            .with_threads(2)
            .with_keep_radius((seed % 2 == 1).then_some(0.3 / (n as f64).powf(1.0 / dim as f64)));
        let mut cpu = start(dim, n, periodic, seed);
        let mut dev = cpu.clone();
        let a = relax(&mut cpu, &bounds, &options, &mut |_, _| {}).expect("the CPU relaxes");
        let b = poisson_gpu::relax::relax(gpu, &mut dev, &bounds, &options, &mut |_, _| {})
            .expect("the GPU relaxes");
        let differ = cpu
            .chunks_exact(dim)
            .zip(dev.chunks_exact(dim))
            .position(|(c, d)| {
                c.iter()
                    .map(|x| x.to_bits())
                    .ne(d.iter().map(|x| x.to_bits()))
            });
        assert!(
            differ.is_none(),
            "{dim}D seed {seed} periodic {periodic}: point {differ:?} differs: CPU {:?}, GPU {:?}",
            differ.map(|i| &cpu[i * dim..(i + 1) * dim]),
            differ.map(|i| &dev[i * dim..(i + 1) * dim]),
        );
        assert_eq!(
            a, b,
            "{dim}D seed {seed} periodic {periodic}: energies differ"
        );
        assert!(
            a.energy.last() < a.energy.first(),
            "{dim}D seed {seed}: the energy did not fall: {:?}",
            a.energy
        );
    }
}

#[test]
fn the_shader_equals_its_cpu_twin_for_20_seeds() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    compare(&gpu, 2, 600, false, 20);
    compare(&gpu, 2, 600, true, 20);
    compare(&gpu, 3, 500, false, 20);
    compare(&gpu, 3, 500, true, 20);
}

#[test]
fn other_dimensions_and_a_long_run_match_too() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    compare(&gpu, 1, 200, false, 2);
    compare(&gpu, 3, 5000, false, 1);
    compare(&gpu, 4, 300, true, 2);
    // More iterations than one read of the energies (8), and an odd count.
    let bounds = Bounds::unit(2, true);
    let options = Relax::new().with_iterations(37);
    let mut cpu = start(2, 2000, true, 7);
    let mut dev = cpu.clone();
    let a = relax(&mut cpu, &bounds, &options, &mut |_, _| {}).expect("the CPU relaxes");
    let mut seen = Vec::new();
    let b = poisson_gpu::relax::relax(&gpu, &mut dev, &bounds, &options, &mut |it, e| {
        seen.push((it, e));
    })
    .expect("the GPU relaxes");
    assert_eq!(cpu, dev);
    assert_eq!(a, b);
    let want: Vec<(usize, f64)> = (1..=37).zip(a.energy.iter().copied()).collect();
    assert_eq!(
        seen, want,
        "the progress callback saw other iterations or energies"
    );
}

/// What the GPU refuses, an error naming `device`: 7 axes.
#[test]
fn seven_axes_are_refused_naming_the_device() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    let mut pts = vec![0.5; 7 * 4];
    let e = poisson_gpu::relax::relax(
        &gpu,
        &mut pts,
        &Bounds::unit(7, true),
        &Relax::new(),
        &mut |_, _| {},
    )
    .expect_err("refused");
    assert_eq!(e.parameter(), Some("device"), "{e}");
    assert!(e.to_string().contains("1 to 6 axes"), "{e}");
}
