//! A .npy file measured in bands (as one larger than memory is) gives the measures of the
//! whole set read at once.

use poisson_core::{Params, PointSet, Rng, Sampler, ShapeKind, Spacing};
use poisson_io as io;
use poisson_measure::{stats, stats_npy_file};
use std::path::PathBuf;

/// A fresh directory for one test's files.
fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("poisson-bands-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn write_npy(path: &std::path::Path, set: &PointSet) {
    let mut bytes = Vec::new();
    io::write(set, io::Format::Npy, &mut bytes).expect("npy");
    std::fs::write(path, bytes).expect("write npy");
}

fn params(dim: usize, radius: f64, shape: ShapeKind, budget: u64) -> Params {
    let mut p = Params::new(dim, Spacing::Radius(radius));
    p = p.with_shape(shape);
    p = p.with_memory_budget(budget);
    p
}

#[test]
fn bands_give_the_whole_sets_measures() {
    let d = dir("whole");
    // White noise (many close pairs), a Poisson set, a 3D set, and a disk.
    let mut rng = Rng::new(7);
    let noise: Vec<f64> = (0..40_000).map(|_| rng.next_f64()).collect();
    let poisson = Sampler::<2>::new(0.01).with_seed(3).generate().expect("2D");
    let solid = Sampler::<3>::new(0.04).with_seed(4).generate().expect("3D");
    let cases = [
        (
            PointSet::new(2, noise).expect("noise"),
            0.01,
            ShapeKind::Box,
        ),
        (
            PointSet::new(2, poisson.iter().flatten().copied().collect()).expect("set"),
            0.01,
            ShapeKind::Box,
        ),
        (
            PointSet::new(3, solid.iter().flatten().copied().collect()).expect("set"),
            0.04,
            ShapeKind::Box,
        ),
        (
            PointSet::new(2, poisson.iter().flatten().copied().collect()).expect("set"),
            0.01,
            ShapeKind::Ball,
        ),
    ];
    for (i, (set, r, shape)) in cases.into_iter().enumerate() {
        let path = d.join(format!("set-{i}.npy"));
        write_npy(&path, &set);
        let whole = stats(&set, &params(set.dim, r, shape, 1 << 30), 100_000).expect("stats");
        // A budget a tenth of the need: about ten bands.
        let need = set.len() as u64 * (8 * set.dim as u64 + 200);
        let walk =
            stats_npy_file(&path, &params(set.dim, r, shape, need / 10), 100_000).expect("bands");
        assert!(walk.bands >= 8, "case {i}: {} bands", walk.bands);
        let s = &walk.stats;
        assert_eq!(s.count, whole.count, "case {i}");
        assert_eq!(s.min_distance, whole.min_distance, "case {i}");
        assert_eq!(
            s.pairs_closer_than_radius, whole.pairs_closer_than_radius,
            "case {i}"
        );
        assert_eq!(s.rho, whole.rho, "case {i}");
        assert_eq!(
            (s.uncovered_fraction, s.probes),
            (whole.uncovered_fraction, whole.probes),
            "case {i}"
        );
        if shape == ShapeKind::Box && set.dim == 2 {
            assert_eq!(s.maximal, whole.maximal, "case {i}");
            if let Some(c) = s.covering_radius {
                let w = whole.covering_radius.expect("covering radius");
                assert!((c - w).abs() <= 1e-12 * w, "case {i}: {c} against {w}");
            } else {
                // Only known to be over the halo.
                assert!(
                    whole.covering_radius.expect("cover") > walk.halo,
                    "case {i}"
                );
            }
        }
        if i == 0 {
            assert!(
                whole.pairs_closer_than_radius > 1000,
                "white noise has close pairs"
            );
        }
        // No spill files are left beside the input.
        let left: Vec<_> = std::fs::read_dir(&d)
            .expect("read dir")
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().contains("bands"))
            .collect();
        assert!(left.is_empty(), "spill files left: {left:?}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn bands_refuse_what_they_cannot_measure() {
    let d = dir("refuse");
    let set = Sampler::<2>::new(0.02)
        .with_seed(1)
        .generate()
        .expect("set");
    let set = PointSet::new(2, set.iter().flatten().copied().collect()).expect("set");
    let path = d.join("set.npy");
    write_npy(&path, &set);
    let mut p = params(2, 0.02, ShapeKind::Box, 1 << 12);
    p = p.with_periodic(true);
    let e = stats_npy_file(&path, &p, 1000).expect_err("periodic in bands");
    assert_eq!(e.parameter(), Some("periodic"), "{e}");
    // Read whole, the same request is measured.
    p = p.with_memory_budget(1 << 30);
    assert!(stats_npy_file(&path, &p, 1000).is_ok());
    // A truncated file: a clear error, no spill files left.
    let bytes = std::fs::read(&path).expect("read");
    let cut = d.join("cut.npy");
    std::fs::write(&cut, &bytes[..bytes.len() - 100]).expect("write");
    let e = stats_npy_file(&cut, &params(2, 0.02, ShapeKind::Box, 1 << 12), 1000)
        .expect_err("truncated");
    assert!(e.to_string().contains("expected"), "{e}");
    let names: Vec<String> = std::fs::read_dir(&d)
        .expect("dir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains("bands")), "{names:?}");
    let _ = std::fs::remove_dir_all(&d);
}
