use super::*;

fn random(n: usize, dim: usize, seed: u64) -> Vec<f64> {
    let mut rng = Rng::new(seed);
    (0..n * dim).map(|_| rng.next_f64()).collect()
}

#[test]
fn a_tour_is_a_permutation_the_same_on_any_thread_count() {
    let pts = random(30_000, 2, 4);
    let opts = |threads| TourOptions {
        threads,
        piece: 4096,
        ..TourOptions::default()
    };
    let one = tour(&pts, 2, &opts(1)).unwrap();
    let mut seen = one.clone();
    seen.sort_unstable();
    assert!(seen.iter().enumerate().all(|(i, &j)| i == j));
    for threads in [2, 3] {
        assert_eq!(
            tour(&pts, 2, &opts(threads)).unwrap(),
            one,
            "{threads} threads"
        );
    }
}

#[test]
fn a_tour_is_near_the_random_uniform_constant() {
    // Beardwood-Halton-Hammersley: an optimal tour of n uniform points in the unit square is
    // about 0.7124 sqrt(n) (Johnson, McGeoch and Rothberg 1996); local search ends within
    // a few percent of it, a Hilbert curve some 25% above.
    let n = 20_000;
    let pts = random(n, 2, 7);
    let order = tour(&pts, 2, &TourOptions::default()).unwrap();
    let ratio = path_length(&pts, 2, &order) / (0.7124 * (n as f64).sqrt());
    assert!(ratio < 1.06, "{ratio}");
    let curve: Vec<usize> = curve::hilbert_order(&pts, 2)
        .into_iter()
        .map(|i| i as usize)
        .collect();
    let start = path_length(&pts, 2, &curve) / (0.7124 * (n as f64).sqrt());
    assert!(start > 1.15, "{start}");
}

#[test]
fn three_dimensions_and_small_sets_work() {
    let pts = random(3000, 3, 1);
    let order = tour(&pts, 3, &TourOptions::default()).unwrap();
    assert_eq!(order.len(), 3000);
    let identity: Vec<usize> = (0..3000).collect();
    assert!(path_length(&pts, 3, &order) < 0.2 * path_length(&pts, 3, &identity));
    for n in 0..10 {
        let pts = random(n, 2, 3);
        let mut order = tour(&pts, 2, &TourOptions::default()).unwrap();
        order.sort_unstable();
        assert_eq!(order, (0..n).collect::<Vec<_>>());
    }
    // Every point in one place.
    let same = vec![0.5; 200];
    assert_eq!(tour(&same, 2, &TourOptions::default()).unwrap().len(), 100);
}

#[test]
fn bad_input_names_its_parameter() {
    let opts = TourOptions::default();
    assert_eq!(
        tour(&[0.0; 5], 2, &opts).unwrap_err().parameter(),
        Some("dim")
    );
    assert_eq!(
        tour(&[0.0, f64::NAN], 2, &opts).unwrap_err().parameter(),
        Some("points")
    );
    let bad = TourOptions {
        piece: 2,
        ..opts.clone()
    };
    assert_eq!(
        tour(&[0.0; 4], 2, &bad).unwrap_err().parameter(),
        Some("piece")
    );
    let bad = TourOptions {
        kicks: Some(-1.0),
        ..opts
    };
    assert_eq!(
        tour(&[0.0; 4], 2, &bad).unwrap_err().parameter(),
        Some("kicks")
    );
}
