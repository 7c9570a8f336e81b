use super::*;

/// The smallest squared distance between two points, brute force, with the periodic wrap
/// of the box's f64 period as `stats` measures it.
fn min_d2<const N: usize>(pts: &[[f64; N]], lo: [f64; N], hi: [f64; N], per: [bool; N]) -> f64 {
    let mut best = f64::INFINITY;
    for (i, a) in pts.iter().enumerate() {
        for b in &pts[i + 1..] {
            let mut s = 0.0;
            for k in 0..N {
                let mut d = (a[k] - b[k]).abs();
                if per[k] {
                    let p = hi[k] - lo[k];
                    d = d.min(p - d);
                }
                s += d * d;
            }
            best = best.min(s);
        }
    }
    best
}

fn check<const N: usize>(r: f64, lo: [f64; N], hi: [f64; N], per: [bool; N], seed: u64) {
    let plan = PhasePlan::new(lo, hi, r, per, seed, DEFAULT_PASSES).unwrap();
    let grid = plan.run(1);
    let pts: Vec<[f64; N]> = plan.points(&grid);
    assert!(!pts.is_empty());
    for p in &pts {
        for k in 0..N {
            assert!(
                p[k] >= lo[k] && p[k] < hi[k],
                "{p:?} outside {lo:?}..{hi:?}"
            );
        }
    }
    let d2 = min_d2(&pts, lo, hi, per);
    assert!(
        d2 >= r * r,
        "closest pair {} < r {r} (seed {seed})",
        d2.sqrt()
    );
    assert!(d2.sqrt() >= r);
    assert_eq!(plan.run(3), grid, "threads change the set");
}

#[test]
fn exact_in_every_dimension_bounded_and_periodic() {
    for seed in 0..6 {
        check(0.05, [0.0], [1.0], [false], seed);
        check(0.01, [0.0], [1.0], [true], seed);
        check(0.04, [0.0, 0.0], [1.0, 1.0], [false, false], seed);
        check(0.04, [-1.0, 0.5], [0.0, 1.0], [true, true], seed);
        check(0.04, [0.0, 0.0], [1.0, 1.0], [true, false], seed);
        check(0.12, [0.0; 3], [1.0; 3], [false; 3], seed);
        check(0.1, [0.0; 3], [1.0; 3], [true; 3], seed);
    }
}

#[test]
fn the_plan_bounds_every_sum() {
    let p = PhasePlan::new([0.0; 3], [1.0; 3], 0.01, [false; 3], 1, 8).unwrap();
    let l = &p.lattice;
    assert!(l.width >= 4096 && l.width < 8192, "{}", l.width);
    assert!(3 * l.width * l.width <= l.cover && l.cover < l.conflict);
    assert!((2 * l.width + 1).pow(2) >= l.conflict);
    // The widest sum the shader makes: dim terms, each under `conflict`.
    assert!(u64::from(l.conflict) * 3 < 1 << 31);
    assert_eq!(libm::log2(l.unit).fract(), 0.0);
}

#[test]
fn far_from_the_origin_the_lattice_coarsens_or_refuses() {
    let p = PhasePlan::new([1e12, 0.0], [1e12 + 1.0, 1.0], 0.05, [false; 2], 1, 8).unwrap();
    assert!(p.lattice.width < 4096 && p.lattice.width >= MIN_WIDTH);
    check(0.05, [1e12, 0.0], [1e12 + 1.0, 1.0], [false; 2], 3);
    let e = PhasePlan::new([1e15, 0.0], [1e15 + 1.0, 1.0], 0.05, [false; 2], 1, 8).unwrap_err();
    assert!(e.to_string().contains("bounds"), "{e}");
}

#[test]
fn bad_parameters_name_themselves() {
    let e = PhasePlan::new([0.0; 2], [1.0; 2], 0.4, [true, false], 0, 8).unwrap_err();
    assert!(e.to_string().contains("periodic"), "{e}");
    let e = PhasePlan::new([0.0; 4], [1.0; 4], 0.3, [false; 4], 0, 8).unwrap_err();
    assert_eq!(e.parameter(), Some("algorithm"), "{e}");
    let e = PhasePlan::new([0.0; 2], [1.0; 2], 1e-6, [false; 2], 0, 8).unwrap_err();
    assert!(e.to_string().contains("radius"), "{e}");
    assert!(PhasePlan::new([0.0; 2], [1.0; 2], f64::NAN, [false; 2], 0, 8).is_err());
    assert!(PhasePlan::new([1.0; 2], [1.0; 2], 0.1, [false; 2], 0, 8).is_err());
}

#[test]
fn the_colours_part_their_cells() {
    for n in 5..20u32 {
        let per = PhasePlan::new([0.0], [f64::from(n) * 0.0706], 0.07, [true], 0, 1).unwrap();
        let l = &per.lattice;
        let cells = l.cells[0];
        let mut colour = vec![u32::MAX; cells as usize];
        for c in 0..l.colours[0] {
            for j in 0..l.span(0, c) {
                let at = l.cell_of(0, c, j) as usize;
                assert_eq!(colour[at], u32::MAX, "cell {at} coloured twice");
                // The finish's colour of a cell is the passes' colour.
                assert_eq!(l.colour_index([at as u32, 0, 0]), c, "cell {at} of {cells}");
                colour[at] = c;
            }
        }
        for a in 0..cells {
            assert_ne!(
                colour[a as usize],
                u32::MAX,
                "cell {a} of {cells} has no colour"
            );
            for o in 1..=REACH as u32 {
                let b = (a + o) % cells;
                assert_ne!(colour[a as usize], colour[b as usize], "{a} {b} of {cells}");
            }
        }
    }
}
