//! Tours through blue-noise sets: for each count, the time and pen-up length of
//! `poisson_core::tour` against the Hilbert curve it starts from and a greedy nearest-neighbour
//! order (what vpype's `linesort` does for dots), on the same set.
//!
//! `cargo bench -p poisson-benches --bench tour -- [N ...] [--threads T] [--kicks K]
//! [--piece P]`; default N = 20,000 and 1,000,000, the machine's threads, the defaults of
//! `TourOptions`. Sets: the default Bridson set at exactly N samples in the unit square, seed 1.

use poisson_core::tour::{TourOptions, curve_order, path_length, tour};
use poisson_core::{Params, Spacing};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let mut counts = Vec::new();
    let mut opts = TourOptions::default();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || {
            it.next()
                .expect("a value")
                .parse::<f64>()
                .expect("a number")
        };
        match a.as_str() {
            "--threads" => opts.threads = value() as usize,
            "--kicks" => opts.kicks = Some(value()),
            "--piece" => opts.piece = value() as usize,
            n => counts.push(n.parse::<usize>().expect("a count")),
        }
    }
    if counts.is_empty() {
        counts = vec![20_000, 1_000_000];
    }
    println!(
        "| N | tour s | tour / sqrt(N) | Hilbert / sqrt(N) | greedy / sqrt(N) | tour / greedy |"
    );
    println!("|---|---|---|---|---|---|");
    for n in counts {
        let set = Params::new(2, Spacing::Count(n))
            .with_seed(1)
            .build()
            .expect("params")
            .generate(&mut |_| {}, None)
            .expect("set");
        let pts = set.coords;
        let mut times = Vec::new();
        let mut order = Vec::new();
        for _ in 0..3 {
            let t = Instant::now();
            order = tour(&pts, 2, &opts).expect("tour");
            times.push(t.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        let root = (n as f64).sqrt();
        let ours = path_length(&pts, 2, &order);
        let curve = path_length(&pts, 2, &curve_order(&pts, 2));
        let greedy = path_length(&pts, 2, &greedy(&pts));
        println!(
            "| {n} | {:.3} | {:.4} | {:.4} | {:.4} | {:.3} |",
            times[1],
            ours / root,
            curve / root,
            greedy / root,
            ours / greedy
        );
    }
}

/// Greedy nearest neighbour from the first point: each step to the nearest point not yet
/// visited, found ring by ring in a grid of about two points a cell.
fn greedy(pts: &[f64]) -> Vec<usize> {
    let n = pts.len() / 2;
    let side = ((n as f64 / 2.0).sqrt() as usize).max(1);
    let cell_of = |i: usize| {
        let c = |v: f64| ((v * side as f64) as usize).min(side - 1);
        (c(pts[2 * i]), c(pts[2 * i + 1]))
    };
    let mut cells: Vec<Vec<usize>> = vec![Vec::new(); side * side];
    for i in 0..n {
        let (x, y) = cell_of(i);
        cells[y * side + x].push(i);
    }
    let mut left = n;
    let mut order = Vec::with_capacity(n);
    let mut at = 0;
    let remove = |cells: &mut Vec<Vec<usize>>, i: usize| {
        let (x, y) = cell_of(i);
        let c = &mut cells[y * side + x];
        let k = c.iter().position(|&j| j == i).expect("in its cell");
        c.swap_remove(k);
    };
    remove(&mut cells, 0);
    order.push(0);
    left -= 1;
    while left > 0 {
        let (cx, cy) = cell_of(at);
        let (mut best, mut best_d) = (usize::MAX, f64::INFINITY);
        for r in 0..=side as i64 {
            for y in cy as i64 - r..=cy as i64 + r {
                for x in cx as i64 - r..=cx as i64 + r {
                    let on_ring = (y - cy as i64).abs() == r || (x - cx as i64).abs() == r;
                    if !on_ring || x < 0 || y < 0 || x >= side as i64 || y >= side as i64 {
                        continue;
                    }
                    for &j in &cells[y as usize * side + x as usize] {
                        let d = (pts[2 * j] - pts[2 * at]).powi(2)
                            + (pts[2 * j + 1] - pts[2 * at + 1]).powi(2);
                        if d < best_d {
                            (best, best_d) = (j, d);
                        }
                    }
                }
            }
            let reach = r as f64 / side as f64;
            if best != usize::MAX && best_d <= reach * reach {
                break;
            }
        }
        remove(&mut cells, best);
        order.push(best);
        at = best;
        left -= 1;
    }
    order
}
