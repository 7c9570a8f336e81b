//! Multi-class scattering (`poisson_core::classes::scatter`) in the unit square: seconds
//! (median of 3), samples and rho per class and for the union, and the pairs nearer than
//! their `r_ij` by the independent sweep (`classes::violations`).
//!
//! `cargo bench -p poisson-benches --bench classes -- [RULE] [R0 R1 ...] [--seed S]
//! [--rounds K] [--per-cell C] [--threads T] [--field] [--spectra]` (threads 0: every
//! core; `--field`: every class's radii scaled from 0.5 to 1 along x, in a phase of its own); `--spectra` adds each set's low band: the mean
//! periodogram (white noise 1, `poisson_measure::spectrum`) over `0 < |k| < 0.35 sqrt(N)`
//! cycles per side, the band `poisson_measure::mask` judges masks by;
//! default `optimal 0.0016 0.00113 0.0008` (about a million samples in all). It also
//! prints the stability under a 5% disc edited and under a polygon's vertex moved, and with
//! `--brush` the viewer's density brush: milliseconds a dab's update takes
//! (`classes::respliced`, median of 9 dabs of radius 0.06 at scale 0.6).

use poisson_core::classes::{ClassRule, RMatrix, ScaleField, Scatter, scatter, violations};
use std::collections::BTreeSet;
use std::sync::Arc;
use std::time::Instant;

/// The least distance over the densest packing's for `n` points in the unit square.
fn rho(min: f64, n: usize) -> f64 {
    min / (2.0 / (3f64.sqrt() * n as f64)).sqrt()
}

/// `, low band X` for `pts` when asked: the mean periodogram over `0 < |k| < 0.35 sqrt(N)`.
fn low_band(pts: &[[f64; 2]], asked: bool) -> String {
    if !asked {
        return String::new();
    }
    let band = 0.35 * (pts.len() as f64).sqrt();
    let size = ((2.0 * band).ceil() as usize + 2).next_power_of_two();
    let fixed = poisson_measure::spectrum::to_fixed(pts, [(0.0, 1.0), (0.0, 1.0)]);
    let s = poisson_measure::spectrum::periodogram(&[fixed], size).expect("a spectrum");
    let h = (size / 2) as i64;
    let (mut sum, mut n) = (0.0, 0usize);
    for ky in -h..h {
        for kx in -h..h {
            let k = ((kx * kx + ky * ky) as f64).sqrt();
            if k > 0.0 && k < band {
                sum += s.at(kx, ky);
                n += 1;
            }
        }
    }
    format!(", low band {:.3}", sum / n as f64)
}

/// The least distance between the points of `pts` (x, y each), by a sweep over x.
fn least(pts: &[[f64; 2]]) -> f64 {
    let mut p = pts.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut best = f64::INFINITY;
    for i in 0..p.len() {
        for q in &p[i + 1..] {
            if q[0] - p[i][0] >= best {
                break;
            }
            best = best.min((q[0] - p[i][0]).hypot(q[1] - p[i][1]));
        }
    }
    best
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let mut rule = ClassRule::Optimal;
    let (mut radii, mut seed) = (Vec::new(), 1u64);
    let (mut rounds, mut per_cell, mut threads) = (None, None, 0);
    let (mut spectra, mut brush, mut ramp) = (false, false, false);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || -> u64 { it.next().expect("a value").parse().expect("a number") };
        if a == "--spectra" {
            spectra = true;
        } else if a == "--brush" {
            brush = true;
        } else if a == "--field" {
            ramp = true;
        } else if a == "--seed" {
            seed = value();
        } else if a == "--rounds" {
            rounds = Some(value() as usize);
        } else if a == "--threads" {
            threads = value() as usize;
        } else if a == "--per-cell" {
            per_cell = Some(value() as usize);
        } else if let Some((_, r)) = ClassRule::ALL.iter().find(|(n, _)| n == a) {
            rule = *r;
        } else {
            radii.push(a.parse::<f64>().expect("a radius"));
        }
    }
    if radii.is_empty() {
        radii = vec![0.0016, 0.00113, 0.0008];
    }
    let m = RMatrix::from_rule(2, &radii, rule).expect("a matrix");
    let mut opts = Scatter::new(m.clone()).with_seed(seed);
    opts.rounds = rounds.unwrap_or(opts.rounds);
    opts.per_cell = per_cell.unwrap_or(opts.per_cell);
    opts.threads = threads;
    if ramp {
        // Every class's radii from half at x = 0 to whole at x = 1, each class its own
        // phase: the bigger-disks rule across classes and scales.
        let field: ScaleField =
            Arc::new(|p: &[f64], c: usize| 0.5 + 0.5 * ((p[0] + 0.1 * c as f64) % 1.0));
        opts = opts.with_field(field, 0.5);
    }
    let mut times = Vec::new();
    let mut got = None;
    for _ in 0..3 {
        let t = Instant::now();
        got = Some(scatter(&[(0.0, 1.0), (0.0, 1.0)], &opts).expect("a set"));
        times.push(t.elapsed().as_secs_f64());
    }
    let runs: Vec<String> = times.iter().map(|t| format!("{t:.2}")).collect();
    times.sort_by(f64::total_cmp);
    let s = got.expect("three runs");
    println!(
        "{} rule, radii {radii:?}: {} samples in {:.2} s (median of {}), {} violations",
        rule.name(),
        s.class.len(),
        times[1],
        runs.join(", "),
        violations(&s, &m)
    );
    let all: Vec<[f64; 2]> = s.set.coords.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
    for c in 0..radii.len() {
        let pts: Vec<[f64; 2]> = all
            .iter()
            .zip(&s.class)
            .filter(|(_, k)| **k as usize == c)
            .map(|(p, _)| *p)
            .collect();
        println!(
            "class {c}: {} samples, rho {:.4}{}",
            pts.len(),
            rho(least(&pts), pts.len()),
            low_band(&pts, spectra)
        );
    }
    println!(
        "union: rho {:.4}{}",
        rho(least(&all), all.len()),
        low_band(&all, spectra)
    );
    stability(&m, seed, &opts);
    polygon_stability(&m, seed);
    if brush {
        dabs(&m, seed);
    }
}

/// The viewer's brush: a painted grid of 256 x 256 scales, dabs of radius 0.06 at scale 0.6
/// at nine places, each respliced; the median milliseconds and the violations after.
fn dabs(m: &RMatrix, seed: u64) {
    // The viewer's least scale (`poisson_viewer::panels::scatter::LEAST_SCALE`).
    let least_scale = 0.6;
    const CELLS: usize = 256;
    let field = |paint: Arc<Vec<f32>>| -> ScaleField {
        Arc::new(move |p: &[f64], _: usize| {
            let cell = |x: f64| ((x * CELLS as f64) as usize).min(CELLS - 1);
            f64::from(paint[cell(p[1]) * CELLS + cell(p[0])])
        })
    };
    let mut paint = vec![1.0f32; CELLS * CELLS];
    let r_max = (0..m.classes()).map(|c| m.reach(c)).fold(0.0, f64::max);
    // The plain set on the grid of the brush's least scale, as the viewer makes it.
    let base = Scatter::new(m.clone()).with_seed(seed);
    let mut set = scatter(
        &[(0.0, 1.0), (0.0, 1.0)],
        &base
            .clone()
            .with_field(field(Arc::new(paint.clone())), least_scale),
    )
    .expect("a set");
    let (b, mut times) = (0.06, Vec::new());
    for k in 0..9 {
        let c = [0.2 + 0.3 * (k % 3) as f64, 0.2 + 0.3 * (k / 3) as f64];
        for y in 0..CELLS {
            for x in 0..CELLS {
                let (px, py) = (
                    (x as f64 + 0.5) / CELLS as f64,
                    (y as f64 + 0.5) / CELLS as f64,
                );
                if (px - c[0]).hypot(py - c[1]) < b {
                    paint[y * CELLS + x] = least_scale as f32;
                }
            }
        }
        let side = 1.0 / CELLS as f64;
        let edit = [
            (c[0] - b - side, c[0] + b + side),
            (c[1] - b - side, c[1] + b + side),
        ];
        let opts = base
            .clone()
            .with_field(field(Arc::new(paint.clone())), least_scale);
        let t = Instant::now();
        set = poisson_core::classes::respliced(&set, &[(0.0, 1.0); 2], &opts, &edit, 8.0 * r_max)
            .expect("respliced");
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let runs: Vec<String> = times.iter().map(|t| format!("{t:.1}")).collect();
    times.sort_by(f64::total_cmp);
    println!(
        "brush: {} samples, a dab's update {:.1} ms (median of 9: {}), {} violations after",
        set.class.len(),
        times[4],
        runs.join(", "),
        violations(&set, m)
    );
}

/// A polygon (a square with a vertex at the middle of its lower side) with that vertex
/// moved up by 0.05: the share of the samples farther than 4 r_max from the two triangles
/// the move sweeps that keep their bits, both sets exact.
fn polygon_stability(m: &RMatrix, seed: u64) {
    use poisson_core::classes::{Classes, Cross};
    use poisson_core::{Params, Polygon, ShapeKind, Spacing};
    let r_max = (0..m.classes()).map(|c| m.reach(c)).fold(0.0, f64::max);
    let radii: Vec<f64> = (0..m.classes()).map(|c| m.get(c, c)).collect();
    let rows: Vec<Vec<f64>> = (0..m.classes())
        .map(|i| (0..m.classes()).map(|j| m.get(i, j)).collect())
        .collect();
    let set = |dy: f64| {
        let ring = vec![[0.0, 0.0], [0.5, dy], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let poly = Polygon::new(vec![vec![ring]]).expect("a polygon");
        let classes = Classes::new(
            radii.clone(),
            Cross::Matrix(RMatrix::from_rows(&rows).expect("rows")),
        )
        .expect("classes");
        let p = Params::new(2, Spacing::Radius(m.min()))
            .with_seed(seed)
            .with_shape(ShapeKind::Polygon)
            .with_polygon(Some(Arc::new(poly)))
            .with_bounds(vec![(0.0, 1.0); 2])
            .with_classes(classes);
        let (s, kept) = p.scatter().expect("a set");
        assert_eq!(violations(&s, &kept), 0, "an exact set");
        s
    };
    let (a, b) = (set(0.0), set(0.05));
    // The moved region lies below y = 0.05; far means above 0.05 + 4 r_max.
    let far = |s: &poisson_core::classes::Scattered| -> BTreeSet<(u64, u64, u32)> {
        s.set
            .coords
            .chunks_exact(2)
            .zip(&s.class)
            .filter(|(p, _)| p[1] > 0.05 + 4.0 * r_max)
            .map(|(p, &c)| (p[0].to_bits(), p[1].to_bits(), c))
            .collect()
    };
    let (fa, fb) = (far(&a), far(&b));
    println!(
        "polygon stability: {} of {} samples beyond 4 r_max of a vertex moved keep their bits ({:.4})",
        fa.intersection(&fb).count(),
        fa.len(),
        fa.intersection(&fb).count() as f64 / fa.len() as f64
    );
}

/// The field scaled to 0.7 in a disc of 5% of the square (both runs on the grid of scale
/// 0.7): the share of the samples farther than 4 r_max from the disc that keep their bits.
fn stability(m: &RMatrix, seed: u64, opts: &Scatter) {
    let disc = (0.05 / std::f64::consts::PI).sqrt();
    let r_max = (0..m.classes()).map(|c| m.reach(c)).fold(0.0, f64::max);
    let one: ScaleField = Arc::new(|_: &[f64], _: usize| 1.0);
    let edit: ScaleField = Arc::new(move |p: &[f64], _: usize| {
        if (p[0] - 0.5).hypot(p[1] - 0.5) < disc {
            0.7
        } else {
            1.0
        }
    });
    let far = |f: ScaleField| -> BTreeSet<(u64, u64, u32)> {
        let s = scatter(
            &[(0.0, 1.0), (0.0, 1.0)],
            &opts.clone().with_field(f, 0.7).with_seed(seed),
        )
        .expect("a set");
        assert_eq!(violations(&s, m), 0, "an exact set");
        s.set
            .coords
            .chunks_exact(2)
            .zip(&s.class)
            .filter(|(p, _)| (p[0] - 0.5).hypot(p[1] - 0.5) > disc + 4.0 * r_max)
            .map(|(p, &c)| (p[0].to_bits(), p[1].to_bits(), c))
            .collect()
    };
    let (a, b) = (far(one), far(edit));
    println!(
        "stability: {} of {} samples beyond 4 r_max of a 5% disc edited keep their bits ({:.4})",
        a.intersection(&b).count(),
        a.len(),
        a.intersection(&b).count() as f64 / a.len() as f64
    );
}
