//! The README's benchmark table: every peer at the same r and k in one process, median of
//! several runs after a warm-up, with rho and peak memory per sample (a counting allocator).
//!
//! `cargo bench -p poisson-benches --bench peer_table` (`-- --quick` for fewer, smaller cases).

use poisson_benches::Generator;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

struct Counting;
static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

#[allow(unsafe_code, reason = "a counting wrapper over the system allocator")]
// SAFETY: every call is forwarded to `System` unchanged; only counters are added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let now = CURRENT.fetch_add(l.size(), Ordering::Relaxed) + l.size();
        PEAK.fetch_max(now, Ordering::Relaxed);
        // SAFETY: forwarded.
        unsafe { System.alloc(l) }
    }
    unsafe fn alloc_zeroed(&self, l: Layout) -> *mut u8 {
        let now = CURRENT.fetch_add(l.size(), Ordering::Relaxed) + l.size();
        PEAK.fetch_max(now, Ordering::Relaxed);
        // SAFETY: forwarded.
        unsafe { System.alloc_zeroed(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        CURRENT.fetch_sub(l.size(), Ordering::Relaxed);
        // SAFETY: forwarded.
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, new: usize) -> *mut u8 {
        if new > l.size() {
            let now = CURRENT.fetch_add(new - l.size(), Ordering::Relaxed) + new - l.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        } else {
            CURRENT.fetch_sub(l.size() - new, Ordering::Relaxed);
        }
        // SAFETY: forwarded.
        unsafe { System.realloc(p, l, new) }
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

struct Row {
    samples: usize,
    median: f64,
    rho: f64,
    bytes_per_sample: f64,
}

fn measure(f: Generator, dim: usize, r: f64, reps: usize) -> Row {
    let base = CURRENT.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let warm = f(r, 30, 0);
    let samples = warm.len() / dim;
    let peak = PEAK.load(Ordering::Relaxed) - base;
    drop(warm);
    let mut times: Vec<f64> = (0..reps)
        .map(|i| {
            let t = Instant::now();
            let v = f(r, 30, i as u64 + 1);
            let s = t.elapsed().as_secs_f64();
            std::hint::black_box(v);
            s
        })
        .collect();
    times.sort_by(f64::total_cmp);
    Row {
        samples,
        median: times[times.len() / 2],
        rho: poisson_measure::rho(r, samples, 1.0, dim).unwrap_or(f64::NAN),
        bytes_per_sample: peak as f64 / samples as f64,
    }
}

fn table(title: &str, dim: usize, r: f64, reps: usize, peers: &[(&str, Generator)]) {
    println!("\n### {title}: {dim}D unit box, r = {r}, k = 30, median of {reps} runs\n");
    println!(
        "| implementation | threads | samples | median s | samples/s | rho | peak bytes/sample | speed vs poisson-lab |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let mut ours = None;
    for &(name, f) in peers {
        let row = measure(f, dim, r, reps);
        let rate = row.samples as f64 / row.median;
        let base = *ours.get_or_insert(rate);
        let threads = if name.contains("every core") {
            cores
        } else {
            1
        };
        println!(
            "| {name} | {threads} | {} | {:.4} | {:.3e} | {:.3} | {:.1} | {:.2}x |",
            row.samples,
            row.median,
            rate,
            row.rho,
            row.bytes_per_sample,
            rate / base
        );
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 3 } else { 7 };
    let two: [(&str, Generator); 7] = [
        ("poisson-lab (bridson)", poisson_benches::ours::<2>),
        (
            "poisson-lab (bridson, every core)",
            poisson_benches::ours_every_core::<2>,
        ),
        ("poisson-lab (surface)", poisson_benches::ours_surface::<2>),
        ("faster_poisson 1.3.0", poisson_benches::faster_poisson_2d),
        ("fast_poisson 1.0.2", poisson_benches::fast_poisson::<2>),
        ("poisson-diskus 1.0.0", poisson_benches::poisson_diskus::<2>),
        ("bluenoise 0.2.2", poisson_benches::bluenoise),
    ];
    table("2D ~100k", 2, 0.0025, reps, &two);
    if !quick {
        // fast_poisson takes minutes per 1M run here; `-- --slow` includes it.
        let slow = std::env::args().any(|a| a == "--slow");
        let million: Vec<(&str, Generator)> = two
            .iter()
            .copied()
            .filter(|(n, _)| slow || !n.starts_with("fast_poisson"))
            .collect();
        table("2D ~1M", 2, 0.0008, 3, &million);
    }
    let three: [(&str, Generator); 5] = [
        ("poisson-lab (bridson)", poisson_benches::ours::<3>),
        (
            "poisson-lab (bridson, every core)",
            poisson_benches::ours_every_core::<3>,
        ),
        ("faster_poisson 1.3.0", poisson_benches::faster_poisson_3d),
        ("fast_poisson 1.0.2", poisson_benches::fast_poisson::<3>),
        ("poisson-diskus 1.0.0", poisson_benches::poisson_diskus::<3>),
    ];
    table(
        "3D ~220k",
        3,
        if quick { 0.03 } else { 0.014 },
        reps,
        &three,
    );
    let four: [(&str, Generator); 5] = [
        ("poisson-lab (bridson)", poisson_benches::ours::<4>),
        (
            "poisson-lab (bridson, every core)",
            poisson_benches::ours_every_core::<4>,
        ),
        ("faster_poisson 1.3.0", poisson_benches::faster_poisson_4d),
        ("fast_poisson 1.0.2", poisson_benches::fast_poisson::<4>),
        ("poisson-diskus 1.0.0", poisson_benches::poisson_diskus::<4>),
    ];
    table("4D ~75k", 4, if quick { 0.08 } else { 0.054 }, reps, &four);
    println!("\n### Time per sample, poisson-lab (bridson) 2D\n");
    println!("| r | samples | median s | ns/sample |");
    println!("|---:|---:|---:|---:|");
    let radii: &[f64] = if quick {
        &[0.008, 0.0025]
    } else {
        &[0.008, 0.0025, 0.0008, 0.00025]
    };
    let mut per_sample = Vec::new();
    for &r in radii {
        let row = measure(
            poisson_benches::ours::<2>,
            2,
            r,
            if r < 0.0005 { 3 } else { 5 },
        );
        let ns = row.median * 1e9 / row.samples as f64;
        per_sample.push(ns);
        println!("| {r} | {} | {:.4} | {ns:.1} |", row.samples, row.median);
    }
    let (lo, hi) = per_sample
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
    let mid = 0.5 * (lo + hi);
    println!(
        "\nslowest / fastest = {:.3}: every row within {:.1}% of {mid:.1} ns/sample",
        hi / lo,
        100.0 * (hi - mid) / mid
    );
}
