//! Criterion benchmarks against the peer crates at the same r and k.
//! `cargo bench -p poisson-benches --bench peers`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use poisson_benches::Generator;

fn case(c: &mut Criterion, name: &str, r: f64, peers: &[(&str, Generator)]) {
    let mut g = c.benchmark_group(name);
    g.sample_size(10);
    for &(peer, f) in peers {
        let n = f(r, 30, 1).len();
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::new(peer, r), &r, |b, &r| {
            b.iter(|| f(r, 30, 1))
        });
    }
    g.finish();
}

fn benches(c: &mut Criterion) {
    let two: [(&str, Generator); 5] = [
        ("poisson-lab", poisson_benches::ours::<2>),
        ("poisson-lab-surface", poisson_benches::ours_surface::<2>),
        ("fast_poisson", poisson_benches::fast_poisson::<2>),
        ("poisson-diskus", poisson_benches::poisson_diskus::<2>),
        ("bluenoise", poisson_benches::bluenoise),
    ];
    case(c, "2d", 0.0025, &two);
    let three: [(&str, Generator); 3] = [
        ("poisson-lab", poisson_benches::ours::<3>),
        ("fast_poisson", poisson_benches::fast_poisson::<3>),
        ("poisson-diskus", poisson_benches::poisson_diskus::<3>),
    ];
    case(c, "3d", 0.014, &three);
    let four: [(&str, Generator); 3] = [
        ("poisson-lab", poisson_benches::ours::<4>),
        ("fast_poisson", poisson_benches::fast_poisson::<4>),
        ("poisson-diskus", poisson_benches::poisson_diskus::<4>),
    ];
    case(c, "4d", 0.054, &four);
}

criterion_group!(peers, benches);
criterion_main!(peers);
