//! Adaptive Gaussian blue noise under a radius field (`relax_field`): the relaxed set keeps
//! its density (local counts follow 1/r^2), is bluer than the field's Poisson set, keeps the
//! field's spacing when asked, gives the same bytes on any thread count, and refuses what it
//! cannot do by name.

mod common;

use common::low_band;
use poisson_core::field::{Density, DensitySource, Luma, RadiusMap};
use poisson_core::{Params, Spacing};
use poisson_relax::{Bounds, Method, Relax, relax_field};
use std::sync::Arc;

/// A field periodic in x (a sine across the unit torus: radii 0.005 to 0.01), so the torus
/// has no seam in it, and the core's Poisson set under it.
fn field_and_set() -> (Params, Vec<f64>) {
    let w = 256;
    let values: Vec<f64> = (0..w)
        .map(|i| 0.5 + 0.5 * (std::f64::consts::TAU * (i as f64 + 0.5) / w as f64).sin())
        .collect();
    let luma = Luma::new(w, 1, values).expect("a picture");
    let density = Density {
        source: DensitySource::Image(Arc::new(luma)),
        map: RadiusMap::new(0.005, 0.01),
    };
    let params = Params::new(2, Spacing::Field(density))
        .with_periodic(true)
        .with_seed(4);
    let set = params
        .build()
        .and_then(|s| s.generate(&mut |_| {}, None))
        .expect("a Poisson set under the field")
        .coords;
    (params, set)
}

/// Pearson's correlation of `a` and `b`.
fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

/// Counts over 32 x 32 blocks against the mean of 1/r^2 over each block.
fn block_fit(points: &[f64], radius: &dyn Fn(&[f64]) -> f64) -> f64 {
    let b = 32;
    let mut counts = vec![0.0; b * b];
    for p in points.chunks_exact(2) {
        let (i, j) = ((p[0] * b as f64) as usize, (p[1] * b as f64) as usize);
        counts[j.min(b - 1) * b + i.min(b - 1)] += 1.0;
    }
    let expect: Vec<f64> = (0..b * b)
        .map(|c| {
            let (i, j) = (c % b, c / b);
            (0..16)
                .map(|s| {
                    let x = (i as f64 + (s % 4) as f64 / 4.0 + 0.125) / b as f64;
                    let y = (j as f64 + (s / 4) as f64 / 4.0 + 0.125) / b as f64;
                    radius(&[x, y]).powi(-2)
                })
                .sum::<f64>()
        })
        .collect();
    pearson(&counts, &expect)
}

#[test]
fn a_field_set_relaxes_keeping_its_density_and_its_spacing() {
    let (params, start) = field_and_set();
    let field = |p: &[f64]| params.radius_at(p).expect("a field");
    let bounds = Bounds::unit(2, true);
    let options = Relax::new().with_iterations(40).with_keep_field(true);
    let mut pts = start.clone();
    let t = std::time::Instant::now();
    let done =
        relax_field(&mut pts, &bounds, &options, &field, &mut |_, _| {}).expect("it relaxes");
    println!("40 iterations in {:.2} s", t.elapsed().as_secs_f64());
    assert!(
        done.energy.last() < done.energy.first(),
        "{:?}",
        done.energy
    );
    let (fit0, fit1) = (block_fit(&start, &field), block_fit(&pts, &field));
    let (lb0, lb1) = (low_band(&start, 2), low_band(&pts, 2));
    println!(
        "{} points: counts against 1/r^2 over 32x32 blocks, Pearson {fit0:.4} -> {fit1:.4}; \
         low band {lb0:.4e} -> {lb1:.4e}; {} rounds of pushes",
        pts.len() / 2,
        done.keep_rounds
    );
    assert!(fit1 >= 0.97, "the density is lost: Pearson {fit1}");
    assert!(lb1 < lb0, "not bluer: {lb1} against {lb0}");
    // The field's rule, by brute force: no pair nearer than the larger of its radii.
    let n = pts.len() / 2;
    let radii: Vec<f64> = pts.chunks_exact(2).map(field).collect();
    for i in 0..n {
        let p = &pts[2 * i..2 * i + 2];
        for j in i + 1..n {
            let q = &pts[2 * j..2 * j + 2];
            let d = |k: usize| {
                let d = (p[k] - q[k]).abs();
                d.min(1.0 - d)
            };
            let r = radii[i].max(radii[j]);
            assert!(d(0).hypot(d(1)) >= r, "points {i} and {j} nearer than {r}");
        }
    }
    let short = options.with_iterations(3);
    let mut two = start.clone();
    relax_field(
        &mut two,
        &bounds,
        &short.clone().with_threads(2),
        &field,
        &mut |_, _| {},
    )
    .expect("it relaxes");
    let mut one = start;
    relax_field(
        &mut one,
        &bounds,
        &short.with_threads(1),
        &field,
        &mut |_, _| {},
    )
    .expect("it relaxes");
    assert_eq!(one, two, "1 and 2 threads");
}

#[test]
fn a_field_refuses_lloyd_one_radius_and_bad_radii() {
    let start: Vec<f64> = (0..100).map(|i| (i as f64 * 0.618_034) % 1.0).collect();
    let field = |p: &[f64]| 0.01 + 0.01 * p[0];
    let bounds = Bounds::unit(2, true);
    let mut pts = start.clone();
    let run = |pts: &mut [f64], o: &Relax, f: &poisson_relax::Field<'_>| {
        relax_field(pts, &bounds, o, f, &mut |_, _| {}).expect_err("refused")
    };
    let e = run(&mut pts, &Relax::new().with_method(Method::Lloyd), &field);
    assert_eq!(e.parameter(), Some("method"), "{e}");
    let e = run(&mut pts, &Relax::new().with_keep_radius(Some(0.01)), &field);
    assert_eq!(e.parameter(), Some("keep_radius"), "{e}");
    let e = run(&mut pts, &Relax::new(), &|_| f64::NAN);
    assert_eq!(e.parameter(), Some("radius_field"), "{e}");
    assert_eq!(pts, start, "a refused run leaves the points");
}
