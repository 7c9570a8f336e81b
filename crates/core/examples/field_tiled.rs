//! Issue 30's tiled radius fields: a linear gradient from `R_MIN` to `R_MAX` along x over
//! the unit square (defaults 0.0005 to 0.0014, about 1M samples), on 1 and on 2 threads,
//! alternated, medians of `REPS` runs; the sets' FNV-1a hashes must agree.
//!
//! `cargo run --release -p poisson-core --example field_tiled [REPS] [R_MIN] [R_MAX]`
//!
//! `ONE_GRID=1` times the same field on one grid instead (tiling off: the run before
//! tiles), 1 thread against 2 as well.
//!
//! `STREAM=1` streams one set instead (every core) to a sink that only counts and hashes,
//! and prints the time and the peak resident memory (VmHWM): `STREAM=1 cargo run --release
//! -p poisson-core --example field_tiled 1 0.00005 0.00014` is about 1e8 samples.

use poisson_core::Sampler;
use poisson_core::field::{LinearGradient, RadiusMap};
use std::time::Instant;

mod common;
use common::{Timed, arg, peak_mib};

fn main() {
    let (reps, r_min, r_max) = (arg(1, 3usize), arg(2, 0.0005f64), arg(3, 0.0014f64));
    let map = RadiusMap::new(r_min, r_max);
    let field = LinearGradient::along(0, &poisson_core::Aabb::UNIT, map).expect("gradient");
    let mut s = Sampler::<2>::new(r_min)
        .with_seed(1)
        .with_radius_field(field, r_min, r_max);
    if std::env::var_os("ONE_GRID").is_some() {
        s = s.with_tile_size(usize::MAX);
    }
    let kind = s.run_kind().expect("parameters");
    let what = format!(
        "gradient {r_min} to {r_max} ({kind:?}, tiles {:?})",
        s.tile_counts()
    );
    if std::env::var_os("STREAM").is_none() {
        let timed = Timed::of(reps, |threads| {
            s.clone().with_threads(threads).generate().expect("run")
        });
        println!("{what}: {}", timed.line());
        return;
    }
    let (mut n, mut h) = (0usize, 0xcbf2_9ce4_8422_2325u64);
    let t = Instant::now();
    s.stream(|tile| {
        n += tile.len();
        for x in tile.iter().flatten() {
            h = (h ^ x.to_bits()).wrapping_mul(0x100_0000_01b3);
        }
        Ok(())
    })
    .expect("run");
    println!(
        "{what}: {n} samples streamed in {:.1} s (every core of this machine), peak RSS {:.0} \
         MiB, hash {h:016x}",
        t.elapsed().as_secs_f64(),
        peak_mib()
    );
}
