//! Fuzzes polygons and counts: GeoJSON text from the input's bytes (or rings built from its
//! numbers), any radius or count, algorithm, k, seed and initial points. Parsing may fail
//! with an error and a run may return one, but nothing may panic or hang; every set must lie
//! in the polygon with no pair closer than the radius it reports, a count must be exact, and
//! initial points must come first unchanged.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use poisson_core::{Algorithm, Domain, Polygon, Sampler};

#[derive(Debug, Arbitrary)]
struct Input {
    /// GeoJSON text, used when `rings` is empty.
    text: String,
    /// Rings of one part: outer first, then holes, each a list of vertices.
    rings: Vec<Vec<(f64, f64)>>,
    radius: f64,
    count: Option<u16>,
    k: u8,
    seed: u64,
    algorithm: u8,
    initial: Vec<(f64, f64)>,
}

/// A budget that keeps every run short under ASan.
const BUDGET: u64 = 1 << 21;

fuzz_target!(|input: Input| {
    let poly = if input.rings.is_empty() {
        poisson_io::read_geojson(&input.text)
    } else {
        Polygon::new(vec![
            input
                .rings
                .iter()
                .map(|r| r.iter().map(|&(x, y)| [x, y]).collect())
                .collect(),
        ])
    };
    let Ok(poly) = poly else { return };
    let b = Domain::<2>::bounds(&poly);
    let extent = (b.max[0] - b.min[0]).max(b.max[1] - b.min[1]);
    // Keep runs to a few thousand samples.
    let r = if input.radius.is_finite() && input.radius > 0.0 {
        input.radius.max(extent / 64.0)
    } else {
        extent / 16.0
    };
    let algorithm = Algorithm::GROWTH[usize::from(input.algorithm) % Algorithm::GROWTH.len()];
    let initial: Vec<[f64; 2]> = input
        .initial
        .iter()
        .take(8)
        .map(|&(x, y)| [x, y])
        .filter(|p| poly.contains(p))
        .collect();
    let mut s = Sampler::<2>::new(r)
        .with_domain(poly.clone())
        .with_k(usize::from(input.k % 33))
        // One thread: a sliver's bounding box tiles into hundreds of nearly empty tiles,
        // which under ASan (and a busy machine) took 45 s for 1024 samples at k = 255 (94 ms
        // in a release build). The `sampler` target covers the thread counts.
        .with_threads(1)
        .with_seed(input.seed)
        .with_algorithm(algorithm)
        .with_memory_budget(BUDGET)
        .with_initial(initial.clone());
    if let Some(n) = input.count {
        s = s.with_count(usize::from(n % 1000));
    }
    let Ok(run) = s.generate_counted(|_| {}, None) else {
        return;
    };
    let pts = run.points;
    if let Some(n) = input.count {
        assert_eq!(pts.len(), usize::from(n % 1000), "an exact count");
    }
    assert_eq!(&pts[..initial.len()], &initial[..], "initial points first, unchanged");
    for p in &pts {
        assert!(poly.contains(p), "{p:?} outside the polygon");
    }
    let r2 = run.achieved.radius * run.achieved.radius;
    let m = initial.len();
    for i in 0..pts.len() {
        for j in (i + 1).max(m)..pts.len() {
            let (dx, dy) = (pts[i][0] - pts[j][0], pts[i][1] - pts[j][1]);
            assert!(!(dx * dx + dy * dy < r2), "samples {i} and {j} closer than r");
        }
    }
});
