use super::*;

/// A picture: a horizontal ramp from black (left) to white (right) over a black disc.
fn picture(w: usize, h: usize) -> Luma {
    let values = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| {
            let (dx, dy) = (x as f64 - w as f64 / 2.0, y as f64 - h as f64 / 2.0);
            if dx * dx + dy * dy < (h as f64 / 5.0).powi(2) {
                0.0
            } else {
                x as f64 / (w - 1) as f64
            }
        })
        .collect();
    Luma::new(w, h, values).unwrap()
}

#[test]
fn stipples_are_exact_in_count_even_in_share_and_thread_blind() {
    let luma = picture(64, 48);
    let bounds = [(0.0, 4.0 / 3.0), (0.0, 1.0)];
    let mut opts = Stipple::new(3000);
    opts.threads = 1;
    let one = stipple(&luma, bounds, &opts).unwrap();
    assert_eq!(one.points.len(), 6000);
    assert_eq!(one.tone.len(), 3000);
    assert!(
        one.points
            .chunks_exact(2)
            .all(|p| (0.0..=4.0 / 3.0).contains(&p[0]) && (0.0..=1.0).contains(&p[1]))
    );
    let (first, last) = (one.deviation[0], *one.deviation.last().unwrap());
    assert!(
        last < 0.1 && last < first / 2.0,
        "deviation {first} -> {last}"
    );
    // Weighted Voronoi stippling's shares grow with the square root of the darkness.
    let lloyd = stipple(
        &luma,
        bounds,
        &Stipple {
            capacity: false,
            ..opts.clone()
        },
    )
    .unwrap();
    let plain = *lloyd.deviation.last().unwrap();
    assert!(last < 0.7 * plain, "capacity {last} against Lloyd {plain}");
    for threads in [2, 3] {
        opts.threads = threads;
        assert_eq!(
            stipple(&luma, bounds, &opts).unwrap(),
            one,
            "{threads} threads"
        );
    }
}

#[test]
fn the_ink_follows_the_tone() {
    // Left half black, right half 75% white: a quarter of the darkness on the right.
    let values = (0..32 * 32)
        .map(|i| if i % 32 < 16 { 0.0 } else { 0.75 })
        .collect();
    let luma = Luma::new(32, 32, values).unwrap();
    let got = stipple(&luma, [(0.0, 1.0), (0.0, 1.0)], &Stipple::new(2000)).unwrap();
    let right = got.points.chunks_exact(2).filter(|p| p[0] > 0.5).count() as f64;
    // 2000 * 0.25 / 1.25 = 400.
    assert!(
        (right - 400.0).abs() < 20.0,
        "{right} dots on the light half"
    );
}

#[test]
fn bad_runs_name_their_parameter() {
    let luma = picture(8, 8);
    let b = [(0.0, 1.0), (0.0, 1.0)];
    let e = |o: &Stipple, b| stipple(&luma, b, o).unwrap_err().parameter();
    assert_eq!(e(&Stipple::new(0), b), Some("count"));
    assert_eq!(e(&Stipple::new(10_000_000), b), Some("count"));
    assert_eq!(
        e(
            &Stipple {
                gamma: 0.0,
                ..Stipple::new(10)
            },
            b
        ),
        Some("gamma")
    );
    assert_eq!(
        e(&Stipple::new(10), [(1.0, 0.0), (0.0, 1.0)]),
        Some("bounds")
    );
    let white = Luma::new(4, 4, vec![1.0; 16]).unwrap();
    assert_eq!(
        stipple(&white, b, &Stipple::new(5))
            .unwrap_err()
            .parameter(),
        Some("image")
    );
}

/// Stepping a run gives `stipple`'s bytes after as many steps, and its deviations.
#[test]
fn a_run_stepped_is_stipple() {
    let luma = picture(64, 48);
    let bounds = [(0.0, 4.0 / 3.0), (0.0, 1.0)];
    let mut opts = Stipple::new(300);
    opts.iterations = 7;
    let whole = stipple(&luma, bounds, &opts).unwrap();
    let mut run = StippleRun::new(&luma, bounds, &opts).unwrap();
    for _ in 0..7 {
        run.step();
    }
    assert_eq!(run.iterations(), 7);
    assert_eq!(run.points(), &whole.points[..]);
    assert_eq!(run.deviations(), &whole.deviation[..7]);
    assert_eq!(run.finish(&luma), whole);
}

/// The cell-by-cell search gives every dark sample its exact nearest dot (ties: the lower
/// index), brute force's, also where the dots are far from even (most of them in a corner,
/// so many samples' best in their block is farther than a cell side).
#[test]
fn each_sample_gets_its_exact_nearest_dot() {
    let luma = picture(40, 30);
    let bounds = [(0.0, 4.0 / 3.0), (0.0, 1.0)];
    let samples = cells::Samples::new(&luma, bounds, 200, 1.0).unwrap();
    let diagram = cells::Diagram::new(&samples, 200, bounds);
    let mut rng = poisson_geom::rng::Rng::new(7);
    let dots: Vec<f64> = (0..200)
        .flat_map(|i| {
            let s = if i < 150 { 0.1 } else { 1.0 };
            [s * rng.next_f64() * 4.0 / 3.0, s * rng.next_f64()]
        })
        .collect();
    for threads in [1, 3] {
        let owners = nearest::Grid::new(&diagram, &dots).owners(&samples, threads);
        for j in 0..samples.height {
            for i in 0..samples.width {
                let k = j * samples.width + i;
                if samples.darkness[k] <= 0.0 {
                    assert_eq!(owners[k], u32::MAX);
                    continue;
                }
                let [x, y] = samples.position(i, j);
                let d = |o: usize| (dots[2 * o] - x).powi(2) + (dots[2 * o + 1] - y).powi(2);
                let best = (0..200).min_by(|&a, &b| d(a).total_cmp(&d(b))).unwrap();
                assert_eq!(owners[k] as usize, best, "sample ({i}, {j})");
            }
        }
    }
}
