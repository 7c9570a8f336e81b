//! The sweep's outputs: `sweep.csv`, `integration.csv`, PNG plots and `summary.md`.

use crate::rows::{IntegrationRow, Report, Row};
use poisson_io::{write_atomic, write_file_atomic};
use poisson_measure::median;
use poisson_plot::chart::{Chart, Mark, Scale, grid, log_log_fit};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

mod relax;

/// Medians over seeds of one (study, dim, algorithm, k, radius) point.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Dimension.
    pub dim: usize,
    /// Algorithm.
    pub algorithm: &'static str,
    /// k.
    pub k: usize,
    /// Gaussian blue noise's iterations (0: the sampler's set as it is).
    pub iterations: usize,
    /// Radius.
    pub radius: f64,
    /// Median samples.
    pub samples: f64,
    /// Median nanoseconds per sample.
    pub ns_per_sample: f64,
    /// Median candidates per sample.
    pub candidates_per_sample: f64,
    /// Median rho.
    pub rho: f64,
    /// Median uncovered fraction.
    pub uncovered: f64,
    /// Total violations over the seeds.
    pub violations: u64,
    /// Median low band (NaN where not measured; [`crate::sweep::Spectral`]).
    pub low_band: f64,
    /// Median effective Nyquist frequency, in units of sqrt(N) (NaN where not measured).
    pub effective_nyquist: f64,
    /// Whether no other point of its dimension has both higher rho and less time.
    pub pareto: bool,
}

/// Aggregates the rows of one study over seeds.
#[must_use]
pub fn points(rows: &[Row], study: &str) -> Vec<Point> {
    type Key = (usize, &'static str, usize, usize, u64);
    let mut groups: BTreeMap<Key, Vec<&Row>> = BTreeMap::new();
    for r in rows.iter().filter(|r| r.study == study) {
        groups
            .entry((r.dim, r.algorithm, r.k, r.iterations, r.radius.to_bits()))
            .or_default()
            .push(r);
    }
    let mut out: Vec<Point> = groups
        .into_iter()
        .map(|((dim, algorithm, k, iterations, rb), g)| {
            let m = |f: &dyn Fn(&Row) -> f64| median(&g.iter().map(|r| f(r)).collect::<Vec<_>>());
            Point {
                dim,
                algorithm,
                k,
                iterations,
                radius: f64::from_bits(rb),
                samples: m(&|r| r.samples as f64),
                ns_per_sample: m(&|r| r.ns_per_sample()),
                candidates_per_sample: m(&|r| r.candidates_per_sample()),
                rho: m(&|r| r.rho),
                uncovered: m(&|r| r.uncovered),
                violations: g.iter().map(|r| r.violations).sum(),
                low_band: m(&|r| r.spectral.low_band),
                effective_nyquist: m(&|r| r.spectral.effective_nyquist),
                pareto: false,
            }
        })
        .collect();
    let snapshot = out.clone();
    for p in &mut out {
        p.pareto = !snapshot.iter().any(|q| {
            q.dim == p.dim
                && q.rho >= p.rho
                && q.ns_per_sample <= p.ns_per_sample
                && (q.rho > p.rho || q.ns_per_sample < p.ns_per_sample)
        });
    }
    out
}

/// Why a report could not be written: the file, and what failed.
#[derive(Debug, thiserror::Error)]
pub enum WriteError {
    /// The output directory could not be created.
    #[error("{}: cannot create the directory: {source}", dir.display())]
    Directory {
        /// The directory asked for.
        dir: PathBuf,
        /// What the file system said.
        source: std::io::Error,
    },
    /// A file could not be written (or its PNG encoded).
    #[error("{}: {source}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// What failed.
        source: std::io::Error,
    },
}

fn write_text(path: &Path, text: &str) -> Result<(), WriteError> {
    write_file_atomic(path, text.as_bytes()).map_err(|source| WriteError::File {
        path: path.to_path_buf(),
        source,
    })
}

fn write_png(path: &Path, img: &image::RgbImage) -> Result<(), WriteError> {
    write_atomic(path, poisson_plot::png::fill(img)).map_err(|source| WriteError::File {
        path: path.to_path_buf(),
        source,
    })
}

/// Writes every output into `dir` (created if missing); returns the files written.
///
/// # Errors
/// [`WriteError`], naming the directory or the file that could not be written.
pub fn write(report: &Report, dir: &Path, command: &str) -> Result<Vec<PathBuf>, WriteError> {
    std::fs::create_dir_all(dir).map_err(|source| WriteError::Directory {
        dir: dir.to_path_buf(),
        source,
    })?;
    let mut files = Vec::new();
    let table = |header: &str, lines: Vec<String>| {
        let mut csv = String::from(header);
        for l in lines {
            csv.push('\n');
            csv.push_str(&l);
        }
        csv.push('\n');
        csv
    };
    for (name, text) in [
        (
            "sweep.csv",
            table(Row::HEADER, report.rows.iter().map(Row::csv).collect()),
        ),
        (
            "integration.csv",
            table(
                IntegrationRow::HEADER,
                report.integration.iter().map(IntegrationRow::csv).collect(),
            ),
        ),
    ] {
        let p = dir.join(name);
        write_text(&p, &text)?;
        files.push(p);
    }

    let trade = points(&report.rows, "tradeoff");
    let scaling = points(&report.rows, "scaling");
    let dims: Vec<usize> = {
        let mut d: Vec<usize> = trade.iter().map(|p| p.dim).collect();
        d.dedup();
        d
    };
    let p = dir.join("tradeoff.png");
    write_png(
        &p,
        &grid(&tradeoff_charts(&trade, &dims, report.probes), 2, 640, 420),
    )?;
    files.push(p);
    let p = dir.join("scaling.png");
    write_png(&p, &scaling_chart(&scaling, &dims).render(720, 440))?;
    files.push(p);
    let p = dir.join("rmse.png");
    write_png(&p, &grid(&rmse_charts(report), 2, 640, 440))?;
    files.push(p);
    let relax = points(&report.rows, crate::relaxed::STUDY);
    if !relax.is_empty() {
        let p = dir.join("relax.png");
        write_png(&p, &grid(&relax::charts(&relax), 2, 640, 420))?;
        files.push(p);
    }

    let p = dir.join("summary.md");
    write_text(&p, &summary(report, &trade, &scaling, command))?;
    files.push(p);
    Ok(files)
}

/// Trade-off: rho and coverage against time per sample, two charts per dimension.
fn tradeoff_charts(trade: &[Point], dims: &[usize], probes: usize) -> Vec<Chart> {
    let mut charts = Vec::new();
    for &d in dims {
        let mut rho_c = Chart::new(
            &format!("{d}D: rho against time, one dot per k; Pareto front dashed"),
            "ns per sample",
            "rho",
            Scale::Log,
            Scale::Linear,
        );
        let mut cov_c = Chart::new(
            &format!("{d}D: uncovered fraction against time"),
            "ns per sample",
            "uncovered fraction (0 drawn at 1 / (2 probes))",
            Scale::Log,
            Scale::Log,
        );
        let mut algos: Vec<&str> = trade
            .iter()
            .filter(|p| p.dim == d)
            .map(|p| p.algorithm)
            .collect();
        algos.dedup();
        let here: Vec<Point> = trade.iter().filter(|p| p.dim == d).cloned().collect();
        let degenerate = degenerate(&here);
        for a in &algos {
            let pts: Vec<&Point> = trade
                .iter()
                .filter(|p| p.dim == d && p.algorithm == *a && !degenerate(p))
                .collect();
            rho_c.add_noted(
                *a,
                pts.iter().map(|p| (p.ns_per_sample, p.rho)).collect(),
                pts.iter().map(|p| note(p)).collect(),
                Mark::LineDots,
            );
            let floor = 0.5 / probes.max(1) as f64;
            cov_c.add_noted(
                *a,
                pts.iter()
                    .map(|p| (p.ns_per_sample, p.uncovered.max(floor)))
                    .collect(),
                pts.iter().map(|p| note(p)).collect(),
                Mark::LineDots,
            );
        }
        add_apart(
            &mut rho_c,
            trade.iter().filter(|p| p.dim == d && degenerate(p)),
            |p| (p.ns_per_sample, p.rho),
        );
        let mut front: Vec<(f64, f64)> = trade
            .iter()
            .filter(|p| p.dim == d && p.pareto && !degenerate(p))
            .map(|p| (p.ns_per_sample, p.rho))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        rho_c.add("Pareto front", front, Mark::Dashed);
        charts.push(rho_c);
        charts.push(cov_c);
    }
    charts
}

/// Whether a point of `points` is a degenerate run: far below the median count (k = 1 stops
/// after a few dozen samples), it tells nothing of the trade-off, so charts draw it apart, in
/// grey and not joined to its series.
pub(crate) fn degenerate(points: &[Point]) -> impl Fn(&Point) -> bool + use<> {
    let counts: Vec<f64> = points.iter().map(|p| p.samples).collect();
    let typical = median(&counts);
    move |p: &Point| p.samples < 0.5 * typical
}

/// Draws `apart` on `chart` in grey dots at `at`, each noted with its sampler and count.
pub(crate) fn add_apart<'a>(
    chart: &mut Chart,
    apart: impl Iterator<Item = &'a Point>,
    at: impl Fn(&Point) -> (f64, f64),
) {
    let apart: Vec<&Point> = apart.collect();
    if apart.is_empty() {
        return;
    }
    let notes = apart
        .iter()
        .map(|p| format!("{} {}: {:.0} samples", p.algorithm, note(p), p.samples))
        .collect();
    chart.add_apart(
        "degenerate (under half the median count)",
        apart.iter().map(|p| at(p)).collect(),
        notes,
    );
}

/// A point's note on a chart: its iterations (`100 it`), or its k (`k=30`; none for phases,
/// which takes no k).
pub(crate) fn note(p: &Point) -> String {
    if p.iterations > 0 {
        format!("{} it", p.iterations)
    } else if p.algorithm == poisson_core::Algorithm::Phases.name() {
        String::new()
    } else {
        format!("k={}", p.k)
    }
}

/// Linear scaling: time per sample against N, one line per dimension.
fn scaling_chart(scaling: &[Point], dims: &[usize]) -> Chart {
    let mut sc = Chart::new(
        "Bridson k = 30: time per sample against N (flat = linear)",
        "samples",
        "ns per sample",
        Scale::Log,
        Scale::Log,
    );
    for &d in dims {
        let pts: Vec<(f64, f64)> = scaling
            .iter()
            .filter(|p| p.dim == d)
            .map(|p| (p.samples, p.ns_per_sample))
            .collect();
        sc.add(format!("{d}D"), pts, Mark::LineDots);
    }
    sc
}

/// RMSE against N, one panel per integrand, the fitted slopes in the legend.
fn rmse_charts(report: &Report) -> Vec<Chart> {
    let (integrands, samplers) = integration_names(report);
    let mut rmse_charts = Vec::new();
    for f in &integrands {
        let mut c = Chart::new(
            &format!("{f}: RMSE against N (fitted slope)"),
            "samples",
            "RMSE",
            Scale::Log,
            Scale::Log,
        );
        for s in &samplers {
            let pts: Vec<(f64, f64)> = report
                .integration
                .iter()
                .filter(|r| r.integrand == *f && r.sampler == *s)
                .map(|r| (r.n_mean, r.rmse))
                .collect();
            let slope = log_log_fit(&pts).map_or(String::new(), |(m, _)| format!(" {m:+.2}"));
            c.add(format!("{s}{slope}"), pts, Mark::LineDots);
        }
        rmse_charts.push(c);
    }
    rmse_charts
}

/// The integrands (sorted) and samplers (in first-seen order) of the integration rows.
fn integration_names(report: &Report) -> (Vec<&'static str>, Vec<&str>) {
    let mut integrands: Vec<&'static str> =
        report.integration.iter().map(|r| r.integrand).collect();
    integrands.sort_unstable();
    integrands.dedup();
    let mut samplers: Vec<&str> = Vec::new();
    for r in &report.integration {
        if !samplers.contains(&r.sampler.as_str()) {
            samplers.push(&r.sampler);
        }
    }
    (integrands, samplers)
}

/// The summary's integration section: one row per sampler, the fitted slope and the RMSE at
/// the largest N of each integrand.
fn integration_section(s: &mut String, report: &Report) {
    let _ = writeln!(s, "\n## Integration error at matched sample counts (2D)\n");
    let _ = writeln!(s, "![rmse](rmse.png)\n");
    let _ = writeln!(
        s,
        "Fitted log-log slopes of RMSE against N (uniform random converges as N^-0.5):\n"
    );
    let (integrands, samplers) = integration_names(report);
    let largest = report
        .integration
        .iter()
        .map(|r| r.n_target)
        .max()
        .unwrap_or(0);
    let _ = write!(s, "| sampler |");
    for f in &integrands {
        let _ = write!(s, " {f} slope | {f} RMSE at N={largest} |");
    }
    let _ = writeln!(s, " disk bias at N={largest} | s per set at N={largest} |");
    let _ = write!(s, "|---|");
    for _ in &integrands {
        let _ = write!(s, "---|---|");
    }
    let _ = writeln!(s, "---|---|");
    for sm in &samplers {
        let _ = write!(s, "| {sm} |");
        let mut secs = f64::NAN;
        let disk_bias = report
            .integration
            .iter()
            .find(|r| r.sampler == *sm && r.integrand == "disk" && r.n_target == largest)
            .map_or(f64::NAN, |r| r.bias);
        for f in &integrands {
            let rows: Vec<&IntegrationRow> = report
                .integration
                .iter()
                .filter(|r| r.sampler == *sm && r.integrand == *f)
                .collect();
            let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.n_mean, r.rmse)).collect();
            let slope = log_log_fit(&pts).map_or(f64::NAN, |(m, _)| m);
            let at = rows.iter().find(|r| r.n_target == largest);
            secs = at.map_or(f64::NAN, |r| r.seconds_per_set);
            let _ = write!(
                s,
                " {slope:+.2} | {:.2e} |",
                at.map_or(f64::NAN, |r| r.rmse)
            );
        }
        let _ = writeln!(s, " {disk_bias:+.2e} | {secs:.2e} |");
    }
}

/// The markdown summary.
#[must_use]
pub fn summary(report: &Report, trade: &[Point], scaling: &[Point], command: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# What accuracy costs in time\n");
    let _ = writeln!(
        s,
        "Made by `{command}` in {:.0} s. Every number below is a median over seeds; the \
         raw rows are in `sweep.csv` and `integration.csv` beside this file. A set generated \
         in under {:.0} ms is timed twice and the faster time kept (the first run finds the \
         caches cold after the previous set's metrics).\n",
        report.seconds,
        crate::rows::QUICK_SET_S * 1e3
    );
    let violations: u64 = report.rows.iter().map(|r| r.violations).sum();
    let _ = writeln!(
        s,
        "Minimum-distance violations over all {} sets: **{violations}**.\n",
        report.rows.len()
    );
    let _ = writeln!(s, "## Trade-off: density and coverage against time\n");
    let _ = writeln!(s, "![trade-off](tradeoff.png)\n");
    let _ = writeln!(
        s,
        "| dim | algorithm | k | samples | ns/sample | candidates/sample | rho | uncovered | violations | Pareto |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|");
    for p in trade {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.0} | {:.0} | {:.2} | {:.4} | {:.2e} | {} | {} |",
            p.dim,
            p.algorithm,
            p.k,
            p.samples,
            p.ns_per_sample,
            p.candidates_per_sample,
            p.rho,
            p.uncovered,
            p.violations,
            if p.pareto { "yes" } else { "" }
        );
    }
    let _ = writeln!(s, "\n## Linear scaling (Bridson, k = 30)\n");
    let _ = writeln!(s, "![scaling](scaling.png)\n");
    let _ = writeln!(s, "| dim | radius | samples | ns/sample |");
    let _ = writeln!(s, "|---|---|---|---|");
    for p in scaling {
        let _ = writeln!(
            s,
            "| {} | {:.5} | {:.0} | {:.0} |",
            p.dim, p.radius, p.samples, p.ns_per_sample
        );
    }
    relax::section(&mut s, &points(&report.rows, crate::relaxed::STUDY));
    integration_section(&mut s, report);
    let _ = writeln!(
        s,
        "\nOn the unit square, Poisson-disk sets are denser in a strip along the edges (samples \
         pack against a wall), so the fraction of samples inside an integrand's support is \
         biased: the disk-bias column is the mean error, and where it is close to the RMSE the \
         error is mostly that bias, not noise. The periodic Bridson set has no edges: compare \
         its row."
    );
    s
}
