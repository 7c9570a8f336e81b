//! Timing probe for the exact covering radius (`covering_radius_2d`): the median of `REPS`
//! calls (default 5) on an ordinary set, a periodic maximal set and the thin periodic strip
//! of hard case 49, `cargo run --release -p poisson-measure --example cover_time -- [REPS]`.
//! It uses only the public API, so a copy builds at older commits for side-by-side runs.
use poisson_core::{Aabb, Algorithm, Sampler, Shape};
use poisson_measure::covering_radius_2d;
use std::time::Instant;

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(5)
        .max(1);
    let strip = Aabb::new(
        [3.787_615_500_671_483e-270, 1.053_889_209_260_376e-309],
        [
            3.787_615_500_671_483e-270 + 1.314_063_876_594_556_5e-221,
            1.053_889_209_260_376e-309 + 2.092_424_002_942_166e-110,
        ],
    );
    let cases = [
        (
            "unit box, r = 0.002, bridson",
            Aabb::UNIT,
            0.002,
            [false; 2],
            Algorithm::Bridson,
            30,
            3,
        ),
        (
            "unit box periodic in x, r = 0.002, maximal",
            Aabb::UNIT,
            0.002,
            [true, false],
            Algorithm::Maximal,
            30,
            3,
        ),
        (
            "strip 1e-221 x 2e-110 periodic in y, r = 2.7e-112, maximal (hard case 49)",
            strip,
            2.728_795_063_481_686e-112,
            [false, true],
            Algorithm::Maximal,
            1535,
            0,
        ),
    ];
    for (name, b, r, periodic, algorithm, k, seed) in cases {
        let pts = Sampler::<2>::new(r)
            .with_box(b.min, b.max)
            .with_periodic_axes(periodic)
            .with_k(k)
            .with_algorithm(algorithm)
            .with_seed(seed)
            .generate()
            .expect("a set");
        let flat: Vec<f64> = pts.iter().flatten().copied().collect();
        let mut ms = Vec::new();
        let mut c = 0.0;
        for _ in 0..reps {
            let t = Instant::now();
            c = covering_radius_2d(&flat, &Shape::Box(b), periodic).expect("a covering radius");
            ms.push(t.elapsed().as_secs_f64() * 1e3);
        }
        ms.sort_by(f64::total_cmp);
        println!(
            "{name}: {} samples, covering radius {:.6} r, median {:.3} ms",
            pts.len(),
            c / r,
            ms[reps / 2]
        );
    }
}
