//! Quick end-to-end checks of the sampler in every dimension.

#![allow(clippy::disallowed_methods, reason = "tests may use std arithmetic")]

use poisson_core::{Algorithm, PointSet, Sampler};
use poisson_measure::{min_distance, rho};

fn brute_min(points: &[f64], dim: usize) -> f64 {
    let n = points.len() / dim;
    let mut best = f64::INFINITY;
    for i in 0..n {
        for j in i + 1..n {
            let d: f64 = (0..dim)
                .map(|a| (points[i * dim + a] - points[j * dim + a]).powi(2))
                .sum();
            best = best.min(d);
        }
    }
    best.sqrt()
}

#[test]
fn every_dimension_holds_the_radius() {
    macro_rules! dims {
        ($($n:literal => $r:expr),*) => {$(
            // Maximal mode is covered by tests/maximal.rs (and refused above 4D).
            for algo in Algorithm::GROWTH.into_iter().filter(|&a| $n <= 3 || a != Algorithm::Maximal) {
                let pts = Sampler::<$n>::new($r).with_box([0.0; $n], [2.0; $n]).with_seed(9).with_algorithm(algo).generate().unwrap();
                let set = PointSet::from_points(&pts);
                assert!(pts.len() > 10, "{} {algo}: {}", $n, pts.len());
                let m = brute_min(&set.coords, $n);
                assert!(m >= $r, "dim {} {algo}: min {m} < {}", $n, $r);
                assert_eq!(min_distance(&set.coords, $n, None), Some(m));
                let rho = rho($r, pts.len(), 2f64.powi($n), $n).unwrap();
                eprintln!("dim {} {algo}: {} samples, rho {rho:.3}", $n, pts.len());
            }
        )*};
    }
    dims!(1 => 0.01, 2 => 0.05, 3 => 0.12, 4 => 0.2, 5 => 0.3, 6 => 0.6, 7 => 0.7, 8 => 0.8, 9 => 0.9, 10 => 1.0);
}

/// A description's periodic axes are the sampler's, axis by axis: samples keep the radius
/// across the wrapped faces of those axes alone, and an axis past the dimension is refused.
#[test]
fn a_descriptions_periodic_axes_wrap_and_no_others() {
    use poisson_core::{Params, Spacing};
    let r = 0.05;
    let p = Params::new(2, Spacing::Radius(r))
        .with_seed(9)
        .with_periodic_axes(vec![0]);
    let set = p.build().unwrap().generate(&mut |_| {}, None).unwrap();
    let want = Sampler::<2>::new(r)
        .with_seed(9)
        .with_periodic_axes([true, false])
        .generate()
        .unwrap();
    assert_eq!(set, PointSet::from_points(&want));
    // Across the seam of x every pair keeps r (on the torus of x); y does not wrap, so some
    // pair is nearer than r across the seam of y.
    let wrapped = |axis: usize, a: &[f64], b: &[f64]| {
        let mut d2 = 0.0;
        for i in 0..2 {
            let mut d = (a[i] - b[i]).abs();
            if i == axis {
                d = d.min(1.0 - d);
            }
            d2 += d * d;
        }
        d2.sqrt()
    };
    let pts: Vec<&[f64]> = set.iter().collect();
    let closest = |axis: usize| {
        let mut best = f64::INFINITY;
        for (i, a) in pts.iter().enumerate() {
            for b in &pts[i + 1..] {
                best = best.min(wrapped(axis, a, b));
            }
        }
        best
    };
    assert!(closest(0) >= r, "x wraps: {}", closest(0));
    assert!(closest(1) < r, "y does not wrap: {}", closest(1));
    let past = Params::new(2, Spacing::Radius(r)).with_periodic_axes(vec![2]);
    let e = past.validate().unwrap_err().to_string();
    assert!(e.contains("periodic") && e.contains("axis 2"), "{e}");
}
