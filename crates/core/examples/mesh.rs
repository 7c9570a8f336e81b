//! Issue 26's figures: a sphere of about 1e5 triangles sampled at about 1e5 samples, on one
//! and on two threads (median of 5 runs each), with rho and the largest gap over r; then the
//! test meshes (sphere, torus, cube, a fold, 10x triangle sizes, two parts of areas 1 and 4)
//! with their measures; last, the set of one run given back as initial points (issue 30:
//! each point's triangle found through the index of triangles by cell).
//!
//! `cargo run --release -p poisson-core --example mesh [-- RINGS SEGMENTS RADIUS]`
//! (`MESH_K=30` for one k only)

mod common;
#[path = "../tests/shapes/mod.rs"]
mod shapes;

use poisson_core::mesh::{Mesh, MeshSampler};
use poisson_core::{Params, PointSet, Spacing};
use std::time::Instant;

fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let (rings, segments, r) = match args[..] {
        [a, b, c] => (a as u32, b as u32, c),
        _ => (224, 224, 0.009),
    };
    let (v, t) = shapes::sphere(1.0, rings, segments);
    let mesh = Mesh::new(v, t).expect("a sphere is a mesh");
    println!(
        "sphere: {} triangles ({} degenerate), area {:.4}, r = {r}",
        mesh.triangles().len(),
        mesh.degenerate(),
        mesh.area()
    );
    shapes_table();
    let args_k = std::env::var("MESH_K").ok().and_then(|k| k.parse().ok());
    for k in args_k.map_or(vec![10, 30], |k| vec![k]) {
        for threads in [1, 2] {
            let params = Params::surface(Spacing::Radius(r))
                .with_k(k)
                .with_threads(threads);
            let sampler = MeshSampler::new(&mesh, &params).expect("a surface's description");
            let mut times = Vec::new();
            let mut set = None;
            for _ in 0..5 {
                let t0 = Instant::now();
                set = Some(sampler.generate().expect("the run"));
                times.push(t0.elapsed().as_secs_f64());
            }
            let set = set.expect("five runs");
            let stats = poisson_measure::mesh_stats(&mesh, &set.points, r, 20 * set.points.len())
                .expect("the measures");
            println!(
                "k {k:2}, {threads} thread(s): {} samples in {:.3} s (median of 5), {:.2e} \
                 samples/s, rho {:.3}, largest gap {:.3} r, pairs under r {}",
                set.points.len(),
                common::median(times.clone()),
                set.points.len() as f64 / common::median(times),
                stats.rho.unwrap_or(f64::NAN),
                stats.largest_gap.unwrap_or(f64::NAN) / r,
                stats.pairs_closer_than_radius
            );
        }
    }
    let one = Params::surface(Spacing::Radius(r)).with_threads(1);
    let set = MeshSampler::new(&mesh, &one)
        .and_then(|s| s.generate())
        .expect("the run");
    let mut times = Vec::new();
    for _ in 0..3 {
        let t0 = Instant::now();
        let given = one
            .clone()
            .with_initial(Some(PointSet::from_points(&set.points)));
        let again = MeshSampler::new(&mesh, &given)
            .and_then(|s| s.generate())
            .expect("the run from initial points");
        times.push(t0.elapsed().as_secs_f64());
        assert!(again.points.len() >= set.points.len());
    }
    println!(
        "initial points: the {} samples given back, one thread, in {:.3} s (median of 3)",
        set.points.len(),
        common::median(times)
    );
}

/// The test meshes' measures at k = 10 (`mesh_stats`, 40 probes a sample).
fn shapes_table() {
    let lin = shapes::lin;
    let cases: Vec<(&str, shapes::Soup, f64)> = vec![
        ("sphere 60x120", shapes::sphere(1.0, 60, 120), 0.05),
        ("torus 80x30", shapes::torus(1.0, 0.3, 80, 30), 0.03),
        ("cube", shapes::cube(), 0.04),
        ("fold 0.1 r apart", shapes::fold(0.005), 0.05),
        (
            "10x triangle sizes",
            shapes::sheet(&shapes::graded_columns(), &lin(0.0, 1.0, 10), 0.0),
            0.01,
        ),
        ("two parts, areas 1 and 4", shapes::two_parts(), 0.005),
    ];
    println!(
        "| mesh | triangles | r | samples | pairs under r | rho | largest gap / r | uncovered |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (name, (v, t), r) in cases {
        let mesh = Mesh::new(v, t).expect("a mesh");
        let set = MeshSampler::new(&mesh, &Params::surface(Spacing::Radius(r)).with_seed(1))
            .and_then(|s| s.generate())
            .expect("a set");
        let st = poisson_measure::mesh_stats(&mesh, &set.points, r, 40 * set.points.len())
            .expect("the measures");
        println!(
            "| {name} | {} | {r} | {} | {} | {:.3} | {:.3} | {:.5} |",
            mesh.triangles().len(),
            set.points.len(),
            st.pairs_closer_than_radius,
            st.rho.unwrap_or(f64::NAN),
            st.largest_gap.unwrap_or(f64::NAN) / r,
            st.uncovered_fraction,
        );
        if name.starts_with("two parts") {
            let small = set.points.iter().filter(|p| p[2] < 1.0).count() as f64;
            let big = set.points.len() as f64 - small;
            println!(
                "|  | counts {small} : {big} = 1 : {:.4} |  |  |  |  |  |  |",
                big / small
            );
        }
    }
    println!();
}
