//! Quality and speed of the phases sampler beside `maximal` in 2D: rho, the exact covering
//! radius over r, and the median time of `REPS` runs (default 3) on 1 and 2 threads,
//! `cargo run --release -p poisson-measure --example phases_quality -- [REPS] [RADIUS]`.
use poisson_core::phases::{DEFAULT_PASSES, PhasePlan};
use poisson_core::{Aabb, Algorithm, Sampler, Shape};
use poisson_measure::{covering_radius_2d, rho};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let reps: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(3).max(1);
    let r: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(0.002);
    for periodic in [[false; 2], [true; 2]] {
        let plan = PhasePlan::new([0.0; 2], [1.0; 2], r, periodic, 1, DEFAULT_PASSES)?;
        let mut pts = Vec::new();
        for threads in [1, 2] {
            let t = median(
                (0..reps)
                    .map(|_| {
                        let t0 = Instant::now();
                        let grid = plan.run(threads);
                        pts = plan.points::<2>(&grid);
                        t0.elapsed().as_secs_f64()
                    })
                    .collect(),
            );
            println!(
                "phases  periodic {periodic:?} threads {threads}: {} samples, {t:.3} s, {:.2e} samples/s",
                pts.len(),
                pts.len() as f64 / t
            );
        }
        let flat: Vec<f64> = pts.iter().flatten().copied().collect();
        let cover = covering_radius_2d(&flat, &Shape::Box(Aabb::UNIT), periodic)?;
        println!(
            "phases  rho {:.4}, covering radius {:.6} r",
            rho(r, pts.len(), 1.0, 2).unwrap_or(f64::NAN),
            cover / r
        );
        let s = Sampler::<2>::new(r)
            .with_algorithm(Algorithm::Maximal)
            .with_periodic_axes(periodic)
            .with_seed(1);
        let mut m = Vec::new();
        for threads in [1, 2] {
            let s = s.clone().with_threads(threads);
            let mut times = Vec::new();
            for _ in 0..reps {
                let t0 = Instant::now();
                m = s.generate()?;
                times.push(t0.elapsed().as_secs_f64());
            }
            let t = median(times);
            println!(
                "maximal periodic {periodic:?} threads {threads}: {} samples, {t:.3} s, {:.2e} samples/s",
                m.len(),
                m.len() as f64 / t
            );
        }
        println!(
            "maximal rho {:.4}",
            rho(r, m.len(), 1.0, 2).unwrap_or(f64::NAN)
        );
    }
    Ok(())
}
