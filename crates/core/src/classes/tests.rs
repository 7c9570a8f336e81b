use super::*;
use poisson_geom::pointset::PointSet;
use std::sync::Arc;

fn unit_box(dim: usize) -> Vec<(f64, f64)> {
    vec![(0.0, 1.0); dim]
}

/// The sets of `base` over `bounds` on 1, 2 and 3 threads.
fn on_threads(bounds: &[(f64, f64)], base: &Scatter) -> Vec<Scattered> {
    [1, 2, 3]
        .iter()
        .map(|&t| {
            let opts = Scatter {
                threads: t,
                ..base.clone()
            };
            scatter(bounds, &opts).unwrap()
        })
        .collect()
}

#[test]
fn wei_rules_give_his_matrices() {
    let r = [0.04, 0.02, 0.02];
    let u = RMatrix::from_rule(2, &r, ClassRule::Uniform).unwrap();
    let union = 1.0 / (1.0f64 / 0.0016 + 2.0 / 0.0004).sqrt();
    assert!((u.get(0, 1) - union).abs() < 1e-15 && u.get(0, 0) == 0.04 && u.get(1, 1) == 0.02);
    let g = RMatrix::from_rule(2, &r, ClassRule::Geometric).unwrap();
    assert!((g.get(0, 2) - 0.03).abs() < 1e-15 && g.get(1, 2) == 0.02);
    let o = RMatrix::from_rule(2, &r, ClassRule::Optimal).unwrap();
    // The sparsest class alone first, then classes 1 and 2 together against all so far.
    assert!((o.get(0, 1) - union).abs() < 1e-15 && (o.get(1, 2) - union).abs() < 1e-15);
    assert_eq!(o.get(0, 0), 0.04);
    let o = RMatrix::from_rule(2, &[0.04, 0.02], ClassRule::Optimal).unwrap();
    let two = 1.0 / (1.0f64 / 0.0016 + 1.0 / 0.0004).sqrt();
    assert!((o.get(0, 1) - two).abs() < 1e-15);
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(u.get(i, j), u.get(j, i));
        }
    }
}

#[test]
fn bad_matrices_name_classes() {
    let msg = |e: crate::Error| e.to_string();
    assert!(
        msg(RMatrix::from_rows(&[vec![0.1, 0.2], vec![0.3, 0.1]]).unwrap_err())
            .contains("symmetric")
    );
    assert!(msg(RMatrix::from_rows(&[vec![0.1, 0.2], vec![0.2]]).unwrap_err()).contains("square"));
    assert!(
        msg(RMatrix::from_rule(2, &[0.1, f64::NAN], ClassRule::Optimal).unwrap_err())
            .contains("finite")
    );
    assert!(
        msg(RMatrix::from_rule(2, &[0.1, -0.1], ClassRule::Uniform).unwrap_err())
            .contains("class 1")
    );
    assert!(
        msg(RMatrix::from_rule(2, &[], ClassRule::Uniform).unwrap_err()).contains("at least one")
    );
    let m = RMatrix::from_rule(2, &[1e-7], ClassRule::Uniform).unwrap();
    let e = scatter(&unit_box(2), &Scatter::new(m)).unwrap_err();
    assert_eq!(e.parameter(), Some("classes"), "{e}");
}

#[test]
fn every_pair_keeps_its_radius_in_2d_and_3d() {
    for (dim, radii) in [(2, vec![0.03, 0.02, 0.015]), (3, vec![0.08, 0.06, 0.05])] {
        for rule in [ClassRule::Uniform, ClassRule::Geometric, ClassRule::Optimal] {
            let m = RMatrix::from_rule(dim, &radii, rule).unwrap();
            let s = scatter(&unit_box(dim), &Scatter::new(m.clone()).with_seed(3)).unwrap();
            assert_eq!(violations(&s, &m), 0, "{dim}D {rule:?}");
            for c in 0..3 {
                assert!(
                    s.class.iter().filter(|&&k| k == c).count() > 50,
                    "{dim}D {rule:?}"
                );
            }
            assert!(s.set.coords.iter().all(|&x| (0.0..1.0).contains(&x)));
        }
    }
}

/// One class: rho (the least distance over the densest packing's for the count) and the
/// same bytes for the same seed.
#[test]
fn one_class_is_dense_and_repeatable() {
    let m = RMatrix::from_rule(2, &[0.01], ClassRule::Optimal).unwrap();
    let a = scatter(&unit_box(2), &Scatter::new(m.clone()).with_seed(1)).unwrap();
    let b = scatter(&unit_box(2), &Scatter::new(m.clone()).with_seed(1)).unwrap();
    assert_eq!(a, b);
    let n = a.class.len() as f64;
    let rho = 0.01 / (2.0 / (3f64.sqrt() * n)).sqrt();
    assert!(rho > 0.73, "rho {rho} at {n} samples");
    assert_eq!(violations(&a, &m), 0);
}

/// A field changed in a disc of 5% of the box changes the set only near it: of the samples
/// farther than 4 r from the disc, at least 99% are the same bits in both sets.
#[test]
fn an_edit_stays_local() {
    let r = 0.01;
    let m = RMatrix::from_rule(2, &[r], ClassRule::Optimal).unwrap();
    let disc = libm::sqrt(0.05 / std::f64::consts::PI);
    // Both runs on the grid of the least scale, 0.7: the edit changes the field's values,
    // not its range.
    let one: ScaleField = Arc::new(|_: &[f64], _: usize| 1.0);
    let plain = scatter(
        &unit_box(2),
        &Scatter::new(m.clone()).with_seed(9).with_field(one, 0.7),
    )
    .unwrap();
    let field: ScaleField = Arc::new(move |p: &[f64], _: usize| {
        if libm::hypot(p[0] - 0.5, p[1] - 0.5) < disc {
            0.7
        } else {
            1.0
        }
    });
    let edited = scatter(
        &unit_box(2),
        &Scatter::new(m.clone()).with_seed(9).with_field(field, 0.7),
    )
    .unwrap();
    assert_eq!(violations(&edited, &m), 0);
    let far = |s: &Scattered| -> std::collections::BTreeSet<(u64, u64)> {
        s.set
            .coords
            .chunks_exact(2)
            .filter(|p| libm::hypot(p[0] - 0.5, p[1] - 0.5) > disc + 4.0 * r)
            .map(|p| (p[0].to_bits(), p[1].to_bits()))
            .collect()
    };
    let (a, b) = (far(&plain), far(&edited));
    let same = a.intersection(&b).count() as f64 / a.len() as f64;
    assert!(same >= 0.99, "{same} of {} far samples kept", a.len());
}

/// A window runs the whole box's hashes: inside it, away from its edge, the same samples;
/// a set respliced after an edit is exact, equals the old set far from the edit and the
/// whole rerun near it (nearly everywhere).
#[test]
fn a_window_and_a_splice_agree_with_the_whole_run() {
    let r = 0.01;
    let m = RMatrix::from_rule(2, &[r, 0.7 * r], ClassRule::Optimal).unwrap();
    let one: ScaleField = Arc::new(|_: &[f64], _: usize| 1.0);
    let base = Scatter::new(m.clone()).with_seed(2).with_field(one, 0.5);
    let whole = scatter(&unit_box(2), &base).unwrap();
    let bits = |s: &Scattered, lo: f64, hi: f64| -> std::collections::BTreeSet<(u64, u64)> {
        s.set
            .coords
            .chunks_exact(2)
            .filter(|p| p.iter().all(|x| (lo..hi).contains(x)))
            .map(|p| (p[0].to_bits(), p[1].to_bits()))
            .collect()
    };
    let win = Scatter {
        window: Some(vec![(0.3, 0.7); 2]),
        ..base.clone()
    };
    let part = scatter(&unit_box(2), &win).unwrap();
    assert!(part.class.len() < whole.class.len() / 2);
    let (a, b) = (bits(&whole, 0.4, 0.6), bits(&part, 0.4, 0.6));
    let same = a.intersection(&b).count() as f64 / a.len() as f64;
    assert!(same > 0.99, "{same}");
    // Paint a denser square in the middle.
    let painted: ScaleField = Arc::new(|p: &[f64], _: usize| {
        if (0.45..0.55).contains(&p[0]) && (0.45..0.55).contains(&p[1]) {
            0.5
        } else {
            1.0
        }
    });
    let edited = Scatter {
        field: Some((painted, 0.5)),
        ..base.clone()
    };
    let spliced = respliced(&whole, &unit_box(2), &edited, &[(0.45, 0.55); 2], 8.0 * r).unwrap();
    assert_eq!(violations(&spliced, &m), 0);
    let rerun = scatter(&unit_box(2), &edited).unwrap();
    let all = |s: &Scattered| bits(s, 0.0, 1.0);
    let (x, y) = (all(&spliced), all(&rerun));
    let same = x.intersection(&y).count() as f64 / y.len() as f64;
    assert!(same > 0.99, "spliced vs rerun {same}");
    assert!(
        spliced.class.len() > whole.class.len(),
        "denser where painted"
    );
}

/// The same bytes on 1, 2 and 3 threads, with a field and in 3D.
#[test]
fn threads_change_nothing() {
    let one: ScaleField = Arc::new(|p: &[f64], c: usize| {
        if p[0] < 0.5 {
            0.6
        } else {
            1.0 - 0.1 * c as f64
        }
    });
    for (dim, radii) in [(2, vec![0.02, 0.014, 0.01]), (3, vec![0.08, 0.06])] {
        let m = RMatrix::from_rule(dim, &radii, ClassRule::Optimal).unwrap();
        let base = Scatter::new(m.clone())
            .with_seed(7)
            .with_field(one.clone(), 0.6);
        let sets = on_threads(&unit_box(dim), &base);
        assert_eq!(sets[0], sets[1], "{dim}D, 2 threads");
        assert_eq!(sets[0], sets[2], "{dim}D, 3 threads");
        assert_eq!(violations(&sets[0], &m), 0);
    }
}

/// Periodic axes: every pair keeps its radius across the seams too (the run without them
/// does not), on boxes whose tiles an axis are odd or even in number and whose last cell is
/// cut short, the same bytes on 1, 2 and 3 threads; a period under twice a radius is
/// refused by name.
#[test]
fn periodic_axes_keep_every_radius_across_the_seam() {
    let radii = [0.009, 0.006, 0.003];
    let m = RMatrix::from_rule(2, &radii, ClassRule::Optimal).unwrap();
    // 0.8 / h = 377.1 cells (23 tiles of 16, the last 25 wide) by 471.4 (29 tiles).
    let bounds = [(0.0, 0.8), (0.1, 1.1)];
    let periods = [(0, 0.8), (1, 1.0)];
    let plain = scatter(&bounds, &Scatter::new(m.clone()).with_seed(2)).unwrap();
    assert!(
        violations_wrapped(&plain, &m, &periods) > 0,
        "the seams need their test"
    );
    let base = Scatter::new(m.clone())
        .with_seed(2)
        .with_periodic(vec![0, 1]);
    let sets = on_threads(&bounds, &base);
    assert_eq!(sets[0], sets[1], "2 threads");
    assert_eq!(sets[0], sets[2], "3 threads");
    assert_eq!(violations_wrapped(&sets[0], &m, &periods), 0);
    assert!(sets[0].set.len() > 20_000, "{}", sets[0].set.len());
    // The seams are as dense as the middle: the strips within 0.02 of a face and around
    // the centre line hold nearly the same count.
    let strip = |lo: f64, hi: f64| {
        sets[0]
            .set
            .iter()
            .filter(|p| p[0] >= lo && p[0] < hi)
            .count()
    };
    let (edge, middle) = (strip(0.0, 0.02) + strip(0.78, 0.8), strip(0.38, 0.42));
    assert!(
        (edge as f64 - middle as f64).abs() < 0.08 * middle as f64,
        "{edge} at the seam, {middle} in the middle"
    );
    // 3D, one axis periodic; a period under twice the widest radius.
    let m3 = RMatrix::from_rule(3, &[0.08, 0.05], ClassRule::Optimal).unwrap();
    let s3 = scatter(
        &unit_box(3),
        &Scatter::new(m3.clone()).with_seed(4).with_periodic(vec![2]),
    )
    .unwrap();
    assert_eq!(violations_wrapped(&s3, &m3, &[(2, 1.0)]), 0);
    let narrow = [(0.0, 1.0), (0.0, 0.15), (0.0, 1.0)];
    let err = scatter(&narrow, &Scatter::new(m3).with_periodic(vec![1])).unwrap_err();
    assert_eq!(err.parameter(), Some("periodic"));
}

/// Points already placed, several to a cell and of any class: first in the output,
/// unchanged, every new sample at its radius from each (on a periodic box too, across the
/// seam), counted in their class's count, the same bytes on 1, 2 and 3 threads; a point
/// outside the box or of no class is refused by name.
#[test]
fn placed_points_lead_and_keep_their_radii() {
    let radii = [0.03, 0.015];
    let m = RMatrix::from_rule(2, &radii, ClassRule::Optimal).unwrap();
    // A cluster in one cell, a point by the seam of x, one of each class.
    let coords = vec![0.5, 0.5, 0.5001, 0.5, 0.5, 0.5001, 0.999, 0.3, 0.2, 0.7];
    let placed = Arc::new(Placed {
        set: PointSet::new(2, coords.clone()).unwrap(),
        class: vec![0, 1, 1, 0, 1],
    });
    let base = Scatter {
        initial: Some(placed.clone()),
        ..Scatter::new(m.clone()).with_seed(3).with_periodic(vec![0])
    };
    let sets = on_threads(&unit_box(2), &base);
    assert_eq!(sets[0], sets[1]);
    assert_eq!(sets[0], sets[2]);
    let s = &sets[0];
    assert_eq!(&s.set.coords[..10], &coords[..]);
    assert_eq!(&s.class[..5], &[0, 1, 1, 0, 1]);
    // The placed points' own close pairs (the cluster's 3) are all there are.
    let cluster = 3;
    assert_eq!(violations_wrapped(s, &m, &[(0, 1.0)]), cluster);
    let rest = Scattered {
        set: PointSet::new(2, s.set.coords[6..].to_vec()).unwrap(),
        class: s.class[3..].to_vec(),
        scale: s.scale[3..].to_vec(),
    };
    assert_eq!(violations_wrapped(&rest, &m, &[(0, 1.0)]), 0);
    let classes = Classes::new(radii.to_vec(), Cross::Rule(ClassRule::Optimal))
        .unwrap()
        .with_counts(vec![100, 300])
        .unwrap()
        .with_initial(Placed::clone(&placed))
        .unwrap();
    let (counted, _) = scatter_counts(
        &unit_box(2),
        &Scatter {
            initial: Some(placed.clone()),
            ..Scatter::new(m.clone())
        },
        &classes,
        &[100, 300],
        1.0,
    )
    .unwrap();
    assert_eq!(&counted.set.coords[..10], &coords[..]);
    let of = |c: u32| counted.class.iter().filter(|&&k| k == c).count();
    assert_eq!((of(0), of(1)), (100, 300));
    for bad in [
        Placed {
            set: PointSet::new(2, vec![1.5, 0.5]).unwrap(),
            class: vec![0],
        },
        Placed {
            set: PointSet::new(2, vec![0.5, 0.5]).unwrap(),
            class: vec![2],
        },
    ] {
        let opts = Scatter {
            initial: Some(Arc::new(bad)),
            ..Scatter::new(m.clone())
        };
        assert_eq!(
            scatter(&unit_box(2), &opts).unwrap_err().parameter(),
            Some("initial")
        );
    }
}
