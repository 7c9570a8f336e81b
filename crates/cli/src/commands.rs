//! The subcommands.

use crate::args::{
    BenchArgs, Cli, Command, GenerateArgs, StatsArgs, SweepArgs, TraceStudyArgs, parse_bounds,
};
use crate::draw;
use crate::output::write_atomic;
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::{Error, Params, PointSet, ShapeKind, generate_dyn, io, rho};
use std::time::Instant;

/// Runs a parsed command line.
///
/// # Errors
/// Any failure, as a message for the user.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        None => view(None),
        Some(Command::View(a)) => view(Some(&a)),
        Some(Command::Generate(a)) => generate(&a),
        Some(Command::Stats(a)) => stats(&a),
        Some(Command::Bench(a)) => bench(&a),
        Some(Command::Render(a)) => draw::render(&a),
        Some(Command::Demo(a)) => draw::demo(&a),
        Some(Command::BenchGpu(a)) => draw::bench_gpu(&a),
        Some(Command::Sweep(a)) => sweep(&a),
        Some(Command::Trace(a)) => draw::trace(&a),
        Some(Command::TraceStudy(a)) => trace_study(&a),
    }
}

fn view(a: Option<&crate::args::ViewArgs>) -> Result<()> {
    use poisson_viewer::{Settings, ShapeChoice};
    let start = match a {
        Some(a) if a.reset || a.radius.is_some() || a.k.is_some() || a.shape.is_some() => {
            let mut s = Settings::default();
            if let Some(r) = a.radius {
                if !(r.is_finite() && r > 0.0) {
                    bail!("--radius must be a finite number > 0, got {r}");
                }
                s.radius = r;
            }
            if let Some(k) = a.k {
                if k == 0 {
                    bail!("--k must be at least 1, got 0");
                }
                s.k = k;
            }
            if let Some(shape) = &a.shape {
                s.shape = match shape.as_str() {
                    "rectangle" | "box" => ShapeChoice::Rectangle,
                    "circle" | "ball" => ShapeChoice::Circle,
                    m if poisson_viewer::mask::BUILTIN.iter().any(|(n, _)| *n == m) => {
                        ShapeChoice::Mask(m.into())
                    }
                    other => {
                        bail!("--shape must be rectangle, circle, star or ring, got {other:?}")
                    }
                };
            }
            Some(s)
        }
        _ => None,
    };
    poisson_viewer::run(start).map_err(|e| {
        anyhow!("the viewer could not start: {e} (it needs a display; for headless use try `poisson-lab render`)")
    })
}

/// A core error as the user sees it: named by its command-line flag.
pub(crate) fn user_error(e: &Error) -> anyhow::Error {
    let msg = match e {
        Error::InvalidDimension { got, max } => {
            format!("--dim must be between 1 and {max}, got {got}")
        }
        Error::InvalidRadius(_)
        | Error::InvalidK(_)
        | Error::OverBudget { .. }
        | Error::Unresolvable { .. } => {
            format!("--{e}")
        }
        Error::InvalidBounds { .. }
        | Error::InvalidBall { .. }
        | Error::DimensionMismatch { .. } => {
            format!("--bounds: {e}")
        }
        Error::PeriodicNeedsBox { .. } => format!("--periodic: {e}"),
        Error::EmptyDomain { .. } => format!("--shape/--bounds: {e}"),
        Error::OutOfRange { what, .. } if *what == "radius" => format!("--{e}"),
        Error::OutOfRange { .. } => format!("--bounds: {e}"),
        Error::AlgorithmDimension { .. } => format!("--algorithm: {e}"),
        _ => e.to_string(),
    };
    anyhow!(msg)
}

/// Generates a set, timing generation alone.
pub(crate) fn timed(params: &Params) -> Result<(PointSet, f64)> {
    let t = Instant::now();
    let set = generate_dyn(params, |_| {}, None).map_err(|e| user_error(&e))?;
    Ok((set, t.elapsed().as_secs_f64()))
}

fn params_rho(params: &Params, n: usize) -> Option<f64> {
    rho(params.radius, n, params.volume(), params.dim)
}

fn fmt_opt(x: Option<f64>) -> String {
    x.map_or_else(|| "n/a".into(), |v| format!("{v:.4}"))
}

fn generate(a: &GenerateArgs) -> Result<()> {
    let params = a.sample.params().map_err(|e| anyhow!(e))?;
    let format = match (a.format, &a.out) {
        (Some(f), _) => f,
        (None, Some(out)) => io::Format::from_path(out).unwrap_or(io::Format::Csv),
        (None, None) => io::Format::Csv,
    };
    if let Some(out) = &a.out {
        check_out_dir("--out", out)?;
    }
    let (set, secs) = timed(&params)?;
    match &a.out {
        Some(out) => write_atomic(out, |w| Ok(io::write(&set, format, w)?))?,
        None => {
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            io::write(&set, format, &mut lock).context("writing to stdout")?;
        }
    }
    eprintln!(
        "generated {} samples in {:.4} s ({:.0} samples/s), rho = {}",
        set.len(),
        secs,
        set.len() as f64 / secs.max(1e-12),
        fmt_opt(params_rho(&params, set.len()))
    );
    Ok(())
}

/// Fails before any work when `path`'s directory does not exist.
pub(crate) fn check_out_dir(flag: &str, path: &str) -> Result<()> {
    let dir = std::path::Path::new(path)
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    if !dir.is_dir() {
        bail!(
            "{flag} {path:?}: directory {} does not exist",
            dir.display()
        );
    }
    Ok(())
}

fn stats(a: &StatsArgs) -> Result<()> {
    if !(a.radius.is_finite() && a.radius > 0.0) {
        bail!("--radius must be a finite number > 0, got {}", a.radius);
    }
    if !(poisson_core::SCALE_MIN..=poisson_core::SCALE_MAX).contains(&a.radius) {
        bail!(
            "--radius must be between {:e} and {:e} so that squared distances stay exact in f64, got {:e}",
            poisson_core::SCALE_MIN,
            poisson_core::SCALE_MAX,
            a.radius
        );
    }
    let bytes = std::fs::read(&a.file).with_context(|| format!("cannot read {:?}", a.file))?;
    let set = io::read(&bytes, io::Format::from_path(&a.file))
        .map_err(|e| anyhow!("{:?}: {e}", a.file))?;
    let dim = set.dim;
    let bounds = match &a.bounds {
        Some(b) => parse_bounds(b, dim).map_err(|e| anyhow!(e))?,
        None => vec![(0.0, 1.0); dim],
    };
    for (axis, &(lo, hi)) in bounds.iter().enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            bail!("--bounds: axis {axis} must be finite with min < max, got {lo}:{hi}");
        }
    }
    let params = Params {
        dim,
        radius: a.radius,
        shape: a.shape,
        bounds: bounds.clone(),
        periodic: a.periodic,
        ..Params::default()
    };
    let periodic = a.periodic.then_some(bounds.as_slice());
    if a.periodic && a.shape != ShapeKind::Box {
        bail!("--periodic: periodic boundaries need a box domain");
    }
    let min = poisson_core::min_distance(&set.coords, dim, periodic);
    let close = poisson_core::count_close_pairs(&set.coords, dim, a.radius, periodic);
    let rho = params_rho(&params, set.len());
    let cov = poisson_core::coverage(
        &set.coords,
        dim,
        a.radius,
        &bounds,
        a.periodic,
        &|p| params.contains(p),
        a.probes,
        0x5eed,
    );
    // In 2D the covering radius is exact: the set is maximal when it is <= r.
    let cover = if dim == 2 {
        let b = poisson_core::Aabb::new([bounds[0].0, bounds[1].0], [bounds[0].1, bounds[1].1]);
        let shape = match a.shape {
            ShapeKind::Box => poisson_core::Shape::Box(b),
            ShapeKind::Ball => poisson_core::Shape::Ball(poisson_core::Ball::inscribed(&b)),
        };
        Some(poisson_core::covering_radius_2d(
            &set.coords,
            &shape,
            [a.periodic; 2],
        )?)
    } else {
        None
    };
    if a.json {
        let v = serde_json::json!({
            "count": set.len(),
            "covering_radius": cover.filter(|c| c.is_finite()),
            "maximal": cover.map(|c| c <= a.radius),
            "dim": dim,
            "min_distance": min,
            "pairs_closer_than_radius": close,
            "rho": rho,
            "uncovered_fraction": cov.uncovered,
            "uncovered_std_error": cov.std_error,
            "probes": cov.probes,
        });
        println!("{v}");
    } else {
        println!("count: {}", set.len());
        println!("dim: {dim}");
        println!(
            "min_distance: {}",
            min.map_or_else(|| "n/a (fewer than 2 points)".into(), |m| format!("{m}"))
        );
        println!("pairs_closer_than_radius: {close}");
        println!("rho: {}", fmt_opt(rho));
        println!(
            "uncovered_fraction: {:.6} (+/- {:.6}, {} probes)",
            cov.uncovered, cov.std_error, cov.probes
        );
        if let Some(c) = cover {
            let verdict = if c <= a.radius {
                "maximal"
            } else {
                "not maximal"
            };
            println!("covering_radius: {c} ({verdict}: exact, 2D)");
        }
    }
    Ok(())
}

fn bench(a: &BenchArgs) -> Result<()> {
    if a.reps == 0 {
        bail!("--reps must be at least 1, got 0");
    }
    let params = a.sample.params().map_err(|e| anyhow!(e))?;
    let (warm, _) = timed(&params)?;
    let mut times = Vec::with_capacity(a.reps);
    let mut samples = warm.len();
    for _ in 0..a.reps {
        let (set, secs) = timed(&params)?;
        samples = set.len();
        times.push(secs);
    }
    times.sort_by(f64::total_cmp);
    let median = if times.len() % 2 == 1 {
        times[times.len() / 2]
    } else {
        0.5 * (times[times.len() / 2 - 1] + times[times.len() / 2])
    };
    let per_s = samples as f64 / median.max(1e-12);
    let rho = params_rho(&params, samples);
    if a.json {
        let v = serde_json::json!({
            "samples": samples,
            "median_s": median,
            "samples_per_s": per_s,
            "rho": rho,
        });
        println!("{v}");
    } else {
        println!(
            "samples: {samples}\nmedian_s: {median:.6}\nsamples_per_s: {per_s:.0}\nrho: {}",
            fmt_opt(rho)
        );
    }
    Ok(())
}

/// Parses a comma-separated list for `flag`.
fn list<T: std::str::FromStr>(flag: &str, s: &str) -> Result<Vec<T>>
where
    T::Err: std::fmt::Display,
{
    s.split(',')
        .map(|x| {
            x.trim()
                .parse::<T>()
                .map_err(|e| anyhow!("{flag}: cannot read {x:?}: {e}"))
        })
        .collect()
}

fn sweep(a: &SweepArgs) -> Result<()> {
    let mut cfg = if a.quick {
        poisson_study::Config::quick()
    } else {
        poisson_study::Config::full()
    };
    if let Some(d) = &a.dims {
        cfg = cfg.with_dims(list("--dims", d)?);
    }
    if let Some(al) = &a.algorithms {
        cfg.algorithms = list("--algorithms", al)?;
    }
    if let Some(k) = &a.ks {
        cfg.ks = list("--ks", k)?;
    }
    if let Some(s) = a.seeds {
        cfg.seeds = s;
    }
    cfg.seed = a.seed;
    cfg.validate().map_err(|e| anyhow!(e))?;
    let bar = indicatif::ProgressBar::new(cfg.total_steps() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} eta {eta} {msg}",
        )
        .map_err(|e| anyhow!("{e}"))?
        .progress_chars("=> "),
    );
    let report = poisson_study::run(&cfg, &mut |done, _, what| {
        bar.set_position(done as u64);
        bar.set_message(what.to_string());
    })
    .map_err(|e| anyhow!(e))?;
    bar.finish_and_clear();
    let command = std::env::args()
        .skip(1)
        .fold(String::from("poisson-lab"), |acc, x| acc + " " + &x);
    let files = poisson_study::report::write(&report, &a.out, &command).map_err(|e| anyhow!(e))?;
    let violations: u64 = report.rows.iter().map(|r| r.violations).sum();
    eprintln!(
        "sweep: {} sets in {:.1} s, {violations} violations; wrote {}",
        report.rows.len(),
        report.seconds,
        files
            .iter()
            .map(|f| f.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    if violations > 0 {
        bail!("sweep: {violations} pairs closer than the radius");
    }
    Ok(())
}

fn trace_study(a: &TraceStudyArgs) -> Result<()> {
    use poisson_study::plot::{Chart, Mark, Scale, grid};
    use poisson_trace::study;
    let cfg = if a.quick {
        study::Config::quick()
    } else {
        study::Config::full()
    };
    let t = Instant::now();
    let rows = study::run(&cfg, &mut |what| eprint!("\r\x1b[K{what}")).map_err(|e| anyhow!(e))?;
    eprintln!();
    std::fs::create_dir_all(&a.out).with_context(|| format!("--out {}", a.out.display()))?;
    let command = std::env::args()
        .skip(1)
        .fold(String::from("poisson-lab"), |acc, x| acc + " " + &x);
    let mut spp_charts = Vec::new();
    let mut time_charts = Vec::new();
    let mut scenes: Vec<&str> = rows.iter().map(|r| r.scene).collect();
    scenes.dedup();
    for sc in &scenes {
        let dim = rows.iter().find(|r| r.scene == *sc).map_or(0, |r| r.dim);
        let mut by_spp = Chart::new(
            &format!("{sc} ({dim}D samples): RMSE against spp"),
            "samples per pixel",
            "RMSE",
            Scale::Log,
            Scale::Log,
        );
        let mut by_time = Chart::new(
            &format!("{sc} ({dim}D samples): RMSE against time"),
            "seconds (samples + render)",
            "RMSE",
            Scale::Log,
            Scale::Log,
        );
        for kind in poisson_trace::SamplerKind::ALL {
            let pts: Vec<&study::Row> = rows
                .iter()
                .filter(|r| r.scene == *sc && r.sampler == kind.name())
                .collect();
            by_spp.add(
                kind.name(),
                pts.iter().map(|r| (r.spp as f64, r.rmse)).collect(),
                Mark::LineDots,
            );
            by_time.add(
                kind.name(),
                pts.iter()
                    .map(|r| (r.sample_s + r.render_s, r.rmse))
                    .collect(),
                Mark::LineDots,
            );
        }
        spp_charts.push(by_spp);
        time_charts.push(by_time);
    }
    let png = |img: &image::RgbImage| -> Result<Vec<u8>> {
        let mut buf = std::io::Cursor::new(Vec::new());
        img.write_to(&mut buf, image::ImageFormat::Png)?;
        Ok(buf.into_inner())
    };
    let files = [
        ("trace.csv", study::csv(&rows).into_bytes()),
        ("rmse_spp.png", png(&grid(&spp_charts, 2, 620, 420))?),
        ("rmse_time.png", png(&grid(&time_charts, 2, 620, 420))?),
        (
            "summary.md",
            study::summary(&rows, &cfg, &command).into_bytes(),
        ),
    ];
    for (name, bytes) in &files {
        let path = a.out.join(name);
        io::write_file_atomic(&path, bytes).with_context(|| format!("--out {}", path.display()))?;
    }
    eprintln!(
        "trace-study: {} points in {:.1} s; wrote {} files to {}",
        rows.len(),
        t.elapsed().as_secs_f64(),
        files.len(),
        a.out.display()
    );
    Ok(())
}
