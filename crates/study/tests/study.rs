//! Known answers of the accuracy study.

use poisson_core::Rng;
use poisson_measure::reference::{Reference, owen, sobol2};
use poisson_measure::{min_distance, rho};
use poisson_plot::chart::log_log_fit;
use poisson_study::integrate::{Integrand, rmse};

#[test]
fn integrand_values_match_a_fine_midpoint_estimate() {
    let m = 2000usize;
    for f in Integrand::ALL {
        let mut s = 0.0;
        for j in 0..m {
            for i in 0..m {
                s += f.eval([(i as f64 + 0.5) / m as f64, (j as f64 + 0.5) / m as f64]);
            }
        }
        let fine = s / (m * m) as f64;
        // Midpoint error: O(h^2) for smooth integrands, O(h) along an edge.
        assert!(
            (fine - f.exact()).abs() < 2e-4,
            "{}: exact {} vs fine {fine}",
            f.name(),
            f.exact()
        );
    }
}

fn set_rho(points: &[f64]) -> f64 {
    let md = min_distance(points, 2, None).expect("two or more points");
    rho(md, points.len() / 2, 1.0, 2).expect("a rho")
}

#[test]
fn random_and_jittered_rho_match_lagae_and_dutre() {
    // Lagae & Dutre 2008, table 1: random about 0.01, jittered grid about 0.05 (4096 points).
    let mut random = Vec::new();
    let mut jittered = Vec::new();
    for seed in 0..8 {
        random.push(set_rho(&Reference::Random.points(4096, seed)));
        jittered.push(set_rho(&Reference::Jittered.points(4096, seed)));
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (r, j) = (mean(&random), mean(&jittered));
    assert!((0.004..0.025).contains(&r), "random rho {r}");
    assert!((0.025..0.09).contains(&j), "jittered rho {j}");
}

#[test]
fn hexagonal_lattice_has_rho_one() {
    let (m, rows) = (16usize, 16usize);
    let a = 1.0 / m as f64;
    let h = a * 3f64.sqrt() / 2.0;
    let mut pts = Vec::new();
    for j in 0..rows {
        for i in 0..m {
            pts.extend([(i as f64 + 0.5 * (j % 2) as f64) * a, j as f64 * h]);
        }
    }
    let area = 1.0 * rows as f64 * h;
    let torus = [(0.0, 1.0), (0.0, rows as f64 * h)];
    let md = min_distance(&pts, 2, Some(&torus)).unwrap();
    let r = rho(md, m * rows, area, 2).unwrap();
    assert!((r - 1.0).abs() < 1e-9, "{r}");
}

#[test]
fn random_rmse_falls_as_inverse_square_root() {
    let f = Integrand::Gaussian;
    let mut pts = Vec::new();
    for &n in &[64usize, 256, 1024, 4096] {
        let est: Vec<f64> = (0..300)
            .map(|s| f.estimate(&Reference::Random.points(n, 1000 + s)))
            .collect();
        pts.push((n as f64, rmse(&est, f.exact())));
    }
    let (slope, _) = log_log_fit(&pts).unwrap();
    assert!((slope + 0.5).abs() < 0.08, "slope {slope}");
}

#[test]
fn scrambled_sobol_is_a_02_net() {
    // Every 2^-a x 2^-(m-a) box holds exactly one of the first 2^m points, scrambled or not.
    let m = 8u32;
    let n = 1usize << m;
    let mut rng = Rng::new(3);
    for scramble in [false, true] {
        let (sx, sy) = (rng.next_u64() as u32, rng.next_u64() as u32);
        let pts: Vec<[u32; 2]> = (0..n as u32)
            .map(|i| {
                let [x, y] = sobol2(i);
                if scramble {
                    [owen(x, sx), owen(y, sy)]
                } else {
                    [x, y]
                }
            })
            .collect();
        for a in 0..=m {
            let mut seen = vec![false; n];
            for p in &pts {
                let (cx, cy) = (
                    (u64::from(p[0]) >> (32 - a)) as usize,
                    (u64::from(p[1]) >> (32 - (m - a))) as usize,
                );
                let cell = (cx << (m - a)) | cy;
                assert!(
                    !seen[cell],
                    "a = {a}, scramble = {scramble}: two points in one box"
                );
                seen[cell] = true;
            }
        }
    }
}

#[test]
fn log_log_fit_recovers_a_power_law() {
    let pts: Vec<(f64, f64)> = (1..6)
        .map(|i| (f64::from(i), 3.0 * f64::from(i).powf(-0.75)))
        .collect();
    let (slope, icept) = log_log_fit(&pts).unwrap();
    assert!((slope + 0.75).abs() < 1e-12 && (icept - 3f64.log10()).abs() < 1e-12);
}
