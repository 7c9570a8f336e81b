//! Issue 30's polygon figures, one thread each: the 177-country map
//! (`assets/polygons/world-110m.geojson`) at r = 0.5 degrees against the box of the same
//! bounds, alternated, medians of `REPS` runs; then a Koch snowflake of level 9 (786,432
//! vertices) at about 1e5 samples, Bridson's and maximal mode, with the process's peak memory
//! and maximal mode's exact covering radius. Each set's FNV-1a hash of its coordinates' bits,
//! so two builds can be compared. Then the exact covering radius (`stats --polygon`'s) of the
//! map's set against the box's, alternated, medians.
//!
//! `cargo run --release -p poisson-core --example polygon [REPS]` (default 5).

use poisson_core::{Aabb, Algorithm, Domain, Polygon, Sampler, Shape};
use poisson_measure::{covering_radius_2d, covering_radius_polygon};
use std::time::Instant;

mod common;
use common::{hash, median};

/// One timed run: (samples, seconds, hash).
fn run(s: &Sampler<2>) -> (usize, f64, u64) {
    let t = Instant::now();
    let pts = s.generate().expect("run");
    (pts.len(), t.elapsed().as_secs_f64(), hash(&pts))
}

/// The peak resident memory so far, in MiB (Linux; 0 elsewhere).
fn peak_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .map_or(0.0, |kb| kb / 1024.0)
}

fn main() {
    let reps: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(5);
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/polygons/world-110m.geojson"
    ))
    .expect("the world map in assets/polygons");
    let t = Instant::now();
    let world = poisson_io::read_geojson(&text).expect("parses");
    let build = t.elapsed().as_secs_f64();
    let b = Domain::<2>::bounds(&world);
    let on_map = Sampler::<2>::new(0.5)
        .with_threads(1)
        .with_domain(world.clone());
    let on_box = Sampler::<2>::new(0.5)
        .with_threads(1)
        .with_domain(Aabb::new(b.min, b.max));
    let (mut map_rates, mut box_rates) = (Vec::new(), Vec::new());
    let (mut map_set, mut box_set) = ((0, 0), (0, 0));
    let flat = |pts: Vec<[f64; 2]>| pts.into_iter().flatten().collect::<Vec<f64>>();
    let map_pts = flat(on_map.generate().expect("map"));
    let box_pts = flat(on_box.generate().expect("box"));
    for _ in 0..reps {
        let (n, s, h) = run(&on_map);
        map_rates.push(n as f64 / s);
        map_set = (n, h);
        let (n, s, h) = run(&on_box);
        box_rates.push(n as f64 / s);
        box_set = (n, h);
    }
    let (m, x) = (median(map_rates), median(box_rates));
    println!(
        "world-110m ({} parts, read and indexed in {build:.3} s) r=0.5: {} samples, {m:.0}/s, hash {:016x}",
        world.parts().len(),
        map_set.0,
        map_set.1
    );
    println!(
        "box of the same bounds: {} samples, {x:.0}/s, hash {:016x}; map/box {:.2}",
        box_set.0,
        box_set.1,
        m / x
    );
    let (mut map_cover, mut box_cover) = (Vec::new(), Vec::new());
    let shape = Shape::Box(Aabb::new(b.min, b.max));
    let (mut mc, mut bc) = (0.0, 0.0);
    for _ in 0..reps {
        let t = Instant::now();
        mc = covering_radius_polygon(&map_pts, &world).expect("cover");
        map_cover.push(t.elapsed().as_secs_f64());
        let t = Instant::now();
        bc = covering_radius_2d(&box_pts, &shape, [false; 2]).expect("cover");
        box_cover.push(t.elapsed().as_secs_f64());
    }
    let (m, x) = (median(map_cover), median(box_cover));
    println!(
        "covering radius: map {mc:.4} in {m:.3} s, box {bc:.4} in {x:.3} s; map/box time {:.2}",
        m / x
    );
    let t = Instant::now();
    let koch = Polygon::koch_snowflake(9).expect("koch");
    let build = t.elapsed().as_secs_f64();
    let r = 0.0018;
    for algorithm in [Algorithm::Bridson, Algorithm::Maximal] {
        let s = Sampler::<2>::new(r)
            .with_threads(1)
            .with_algorithm(algorithm)
            .with_domain(koch.clone());
        let t = Instant::now();
        let pts = s.generate().expect("koch run");
        let secs = t.elapsed().as_secs_f64();
        let peak = peak_mib();
        let cover = covering_radius_polygon(&flat(pts.clone()), &koch).expect("cover");
        println!(
            "koch level 9 (786432 vertices, built in {build:.3} s) r={r} {algorithm}: {} samples in {secs:.3} s, hash {:016x}, peak {peak:.0} MiB, covering radius {cover:.6} ({})",
            pts.len(),
            hash(&pts),
            if cover <= r { "<= r: exact" } else { "> r" }
        );
    }
}
