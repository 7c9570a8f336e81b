//! Issue 30's streamed count: `N` samples (default 100,000,000) of the unit square by
//! `with_count`, streamed to a sink that only counts and hashes them (nothing is kept), on
//! `THREADS` threads (default 0: every core). Prints the count handed over, the radius the
//! search found and its runs, the time, and the process's peak resident memory (VmHWM).
//!
//! `cargo run --release -p poisson-core --example count_stream [N] [THREADS]`

use poisson_core::{RunKind, Sampler};
use std::time::Instant;

mod common;
use common::{arg, peak_mib};

fn main() {
    let (n, threads) = (arg(1, 100_000_000usize), arg(2, 0usize));
    let s = Sampler::<2>::new(0.1)
        .with_count(n)
        .with_seed(1)
        .with_threads(threads);
    let kind = s.run_kind().expect("parameters");
    assert_eq!(kind, RunKind::CountStream, "a count of {n} is not streamed");
    let (mut seen, mut h, mut calls) = (0usize, 0xcbf2_9ce4_8422_2325u64, 0usize);
    let t = Instant::now();
    let (count, got) = s
        .stream_counted(
            |tile| {
                seen += tile.len();
                calls += 1;
                for x in tile.iter().flatten() {
                    h = (h ^ x.to_bits()).wrapping_mul(0x100_0000_01b3);
                }
                Ok(())
            },
            |_| {},
            None,
        )
        .expect("run");
    let secs = t.elapsed().as_secs_f64();
    println!(
        "count {n}: {count} samples handed over in {calls} tiles ({}), radius {:e} after {} runs, \
         {secs:.1} s ({threads} threads; 0 = every core of this machine), peak RSS {:.0} MiB, hash {h:016x}",
        if count == n && seen == n {
            "exact"
        } else {
            "NOT EXACT"
        },
        got.radius,
        got.runs,
        peak_mib()
    );
}
