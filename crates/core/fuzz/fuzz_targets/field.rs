//! Fuzzes radius fields: any r_min and r_max, a field built from the input (constant, steps,
//! waves, a gradient, or a picture decoded from the input's bytes), any box, periodic axes,
//! algorithm, k and seed, in 1D to 3D. A run may return an error (a bad range, a field value
//! outside it, the memory budget) but must not panic or hang, and every set it returns must
//! lie in its box with no pair closer than the larger of their two radii. Small tile sizes
//! tile even these small boxes (the tiled field run): a tiled run must give the same bits
//! on one thread as on several.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use poisson_core::{Aabb, Algorithm, field::Density, field::DensitySource, field::RadiusField, field::RadiusMap, Sampler};
use std::sync::Arc;

#[derive(Debug, Arbitrary)]
struct Input {
    dim: u8,
    r_min: f64,
    r_max: f64,
    lo: [f64; 3],
    extent: [f64; 3],
    periodic: u8,
    k: u8,
    seed: u64,
    algorithm: u8,
    kind: u8,
    /// Where steps jump and how fast waves turn.
    knots: [f64; 4],
    gamma: f64,
    invert: bool,
    /// Expected samples per tile at r_max (0: the default): small values tile small boxes.
    tile: u8,
    threads: u8,
    /// A picture file (2D), decoded with the same code as `--density`.
    picture: Vec<u8>,
}

/// A budget that keeps every run short under ASan.
const BUDGET: u64 = 1 << 21;

fn run<const N: usize>(input: &Input) {
    let min: [f64; N] = core::array::from_fn(|i| input.lo[i]);
    let max: [f64; N] = core::array::from_fn(|i| input.lo[i] + input.extent[i]);
    let bounds = Aabb::new(min, max);
    let periodic: [bool; N] = core::array::from_fn(|i| input.periodic >> i & 1 == 1);
    let (a, b) = (input.r_min, input.r_max);
    let knots = input.knots;
    let field: Arc<dyn RadiusField<N>> = match input.kind % 5 {
        0 => Arc::new(move |_: &[f64; N]| a),
        1 => Arc::new(move |p: &[f64; N]| if p[0] < knots[0] { a } else { b }),
        2 => Arc::new(move |p: &[f64; N]| {
            let t = 0.5 + 0.5 * (knots[1] * p[0] + knots[2] * p[N - 1]).sin();
            a + (b - a) * t
        }),
        3 => {
            let map = RadiusMap {
                r_min: a,
                r_max: b,
                gamma: input.gamma,
                invert: input.invert,
            };
            let d = Density {
                source: DensitySource::Gradient {
                    axis: usize::from(input.kind / 5) % N,
                },
                map,
            };
            match d.field::<N>(&bounds) {
                Ok(f) => f,
                Err(_) => return,
            }
        }
        _ => {
            let Ok(luma) = poisson_io::read_picture(&input.picture) else {
                return;
            };
            if luma.width() * luma.height() > 1 << 16 {
                return;
            }
            let d = Density {
                source: DensitySource::Image(Arc::new(luma)),
                map: RadiusMap::new(a, b),
            };
            match d.field::<N>(&bounds) {
                Ok(f) => f,
                Err(_) => return,
            }
        }
    };
    // Under ASan a run of some 14k samples in 3D at k = 76 took over 20 s (0.44 s in a
    // release build): keep runs to a few thousand r_min-cells, as the sampler target does.
    let cells: f64 = (0..N)
        .map(|i| (bounds.extent()[i] / a).max(1.0))
        .product();
    if !(cells <= 4096.0) {
        return;
    }
    let algorithm = Algorithm::GROWTH[usize::from(input.algorithm) % Algorithm::GROWTH.len()];
    let mut s = Sampler::<N>::new(a)
        .with_box(min, max)
        .with_periodic_axes(periodic)
        .with_k(usize::from(input.k))
        .with_seed(input.seed)
        .with_algorithm(algorithm)
        .with_memory_budget(BUDGET)
        .with_shared_field(field.clone(), a, b);
    if input.tile > 0 {
        s = s.with_tile_size(usize::from(input.tile));
    }
    let Ok(points) = s.clone().with_threads(1).generate() else {
        return;
    };
    if s.tile_counts().is_some() {
        let threads = 2 + usize::from(input.threads % 7);
        let other = s.clone().with_threads(threads).generate();
        assert!(
            other.as_ref().is_ok_and(|o| *o == points),
            "a tiled field run differs on {threads} threads"
        );
    }
    assert!(!points.is_empty(), "a successful run has at least one sample");
    for p in &points {
        assert!(bounds.contains(p), "{p:?} outside {bounds:?}");
    }
    if points.len() > 3000 {
        return;
    }
    let extent = bounds.extent();
    let r: Vec<f64> = points.iter().map(|p| field.radius(p)).collect();
    for i in 0..points.len() {
        for j in i + 1..points.len() {
            let mut d2 = 0.0;
            for k in 0..N {
                let mut d = (points[i][k] - points[j][k]).abs();
                if periodic[k] && d > 0.5 * extent[k] {
                    d = extent[k] - d;
                }
                d2 += d * d;
            }
            let m = r[i].max(r[j]);
            assert!(!(d2 < m * m), "samples {i} and {j} conflict");
        }
    }
}

fuzz_target!(|input: Input| {
    match input.dim % 3 {
        0 => run::<1>(&input),
        1 => run::<2>(&input),
        _ => run::<3>(&input),
    }
});
