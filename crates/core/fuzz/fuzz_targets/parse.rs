//! Fuzzes the point-file parser (CSV, JSON, .npy, and format sniffing) and the metrics on
//! whatever it accepts: no panic, no hang, whatever the bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;
use poisson_io::{Format, read};
use poisson_core::{Aabb, Shape};
use poisson_measure::{count_close_pairs, coverage, covering_radius_2d, min_distance};

fuzz_target!(|data: &[u8]| {
    let Some((&first, bytes)) = data.split_first() else {
        return;
    };
    let format = match first % 4 {
        0 => Some(Format::Csv),
        1 => Some(Format::Json),
        2 => Some(Format::Npy),
        _ => None,
    };
    let Ok(set) = read(bytes, format) else {
        return;
    };
    assert_eq!(set.coords.len(), set.len() * set.dim);
    if set.len() > 20_000 || set.dim == 0 {
        return;
    }
    let r = f64::from(first) / 255.0 + 1e-3;
    let _ = min_distance(&set.coords, set.dim, None);
    let _ = count_close_pairs(&set.coords, set.dim, r, None);
    let bounds = vec![(0.0, 1.0); set.dim];
    let _ = coverage(
        &set.coords,
        set.dim,
        r,
        &bounds,
        first & 1 == 1,
        &|_| true,
        64,
        1,
    );
    if set.dim == 2 && set.len() < 2000 {
        let _ = covering_radius_2d(&set.coords, &Shape::Box(Aabb::UNIT), [first & 2 == 2; 2]);
    }
});
