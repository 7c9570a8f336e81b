//! What the subcommands share: timing a run, output paths and atomic writes, PNGs, the GPU,
//! list parsing and medians.

use crate::flags::names::{ADAPTER, OUT};
use crate::flags::{GenerateArgs, OutFormat, user_error};
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::{Achieved, Params, PointSet};
use poisson_run::Device;
use std::io::Write;
use std::path::Path;
use std::time::Instant;

/// Generates a set on the CPU ([`poisson_run::Run`]), timing generation alone.
///
/// # Errors
/// The core's errors, named by their flags.
pub fn timed(params: &Params) -> Result<(PointSet, f64)> {
    let (set, _, secs) = timed_counted(params)?;
    Ok((set, secs))
}

/// [`timed_counted`] with the parameters as achieved (the run's outcome's spacing,
/// [`poisson_core::Spacing::achieved`]): under `--count` the searched radius, which every
/// later use of the radius must see.
///
/// # Errors
/// The core's errors, named by their flags.
pub fn timed_achieved(params: &Params) -> Result<(PointSet, Params, f64)> {
    let (set, got, secs) = timed_counted(params)?;
    let achieved = params.spacing().achieved(&got);
    Ok((set, params.clone().with_spacing(achieved), secs))
}

/// [`timed`] that also reports what the run achieved (the searched radius of `--count`).
///
/// # Errors
/// The core's errors, named by their flags.
pub fn timed_counted(params: &Params) -> Result<(PointSet, Achieved, f64)> {
    let run = crate::device::plan(params, &Device::Cpu)?;
    let made = run
        .generate(&mut |_| {}, None)
        .map_err(|e| crate::device::run_error(&e))?;
    Ok((made.set, made.achieved, made.secs))
}

/// Fails before any work when `path`'s directory does not exist.
///
/// # Errors
/// A message naming `flag`, the path and the missing directory.
pub fn check_out_dir(flag: &str, path: &str) -> Result<()> {
    let dir = Path::new(path)
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        bail!(
            "{flag} {path:?}: directory {} does not exist",
            dir.display()
        );
    }
    Ok(())
}

/// Writes `path` through `fill`, atomically (a temporary file beside the target, then a
/// rename, [`poisson_io::write_atomic`]), so a failed run leaves no partial file.
///
/// # Errors
/// When the directory is not writable or `fill` fails, naming `flag`; the temporary file is
/// removed.
pub fn write_atomic(
    flag: &str,
    path: &str,
    fill: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    let target = Path::new(path);
    if target.file_name().is_none() {
        bail!("{flag} {path:?}: not a file name");
    }
    let mut inner = None;
    let result = poisson_io::write_atomic(target, |w| {
        fill(w).map_err(|e| {
            let msg = e.to_string();
            inner = Some(e);
            std::io::Error::other(msg)
        })
    });
    if let Some(e) = inner {
        return Err(e);
    }
    let dir = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    result.with_context(|| format!("{flag} {path:?}: cannot write in {}", dir.display()))
}

/// Writes an image as PNG, atomically.
///
/// # Errors
/// As [`write_atomic`], and a failed encoding, naming `flag`.
pub fn save_png<P>(flag: &str, path: &str, img: &image::ImageBuffer<P, Vec<u8>>) -> Result<()>
where
    P: image::PixelWithColorType<Subpixel = u8>,
{
    write_atomic(flag, path, |w| {
        poisson_plot::png::encode(img, w)
            .with_context(|| format!("{flag} {path:?}: PNG encoding failed"))
    })
}

/// Opens the device, naming `--adapter` in the error when it was given.
///
/// # Errors
/// No usable adapter.
pub fn open_gpu(adapter: Option<&str>) -> Result<poisson_gpu::Gpu> {
    poisson_gpu::Gpu::new(adapter).map_err(|e| match adapter {
        Some(a) => anyhow!("{ADAPTER} {a:?}: {e}"),
        None => anyhow!(e),
    })
}

/// Parses a comma-separated list for `flag`.
///
/// # Errors
/// A message naming `flag` and the item that is not a `T`.
pub fn list<T: std::str::FromStr>(flag: &str, s: &str) -> Result<Vec<T>>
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

/// `f` run once to warm up, then `reps` times (at least once): the median wall time.
///
/// # Errors
/// The first failure of `f`.
pub fn median_time(mut f: impl FnMut() -> Result<()>, reps: usize) -> Result<f64> {
    f()?;
    let t: Vec<f64> = (0..reps.max(1))
        .map(|_| {
            let s = Instant::now();
            f().map(|()| s.elapsed().as_secs_f64())
        })
        .collect::<Result<_>>()?;
    Ok(poisson_measure::median(&t))
}

/// A value with four decimals, or `n/a`.
#[must_use]
pub fn fmt_opt(x: Option<f64>) -> String {
    x.map_or_else(|| "n/a".into(), |v| format!("{v:.4}"))
}

/// A minimum distance as `stats` prints it: the number, or why there is none.
#[must_use]
pub fn fmt_min_distance(x: Option<f64>) -> String {
    x.map_or_else(|| "n/a (fewer than 2 points)".into(), |m| format!("{m}"))
}

/// The command line as typed, for a report to quote as the way to rerun it.
#[must_use]
pub fn command_line() -> String {
    std::env::args()
        .skip(1)
        .fold(String::from("poisson-lab"), |acc, x| acc + " " + &x)
}

/// Checks a radius given on the command line, naming `--radius`.
///
/// # Errors
/// A radius that is not finite and positive, or out of the range the core resolves.
pub fn check_radius(r: f64) -> Result<()> {
    poisson_core::limits::check_radius(r).map_err(|e| user_error(&e))
}

/// The renderer's options from the drawing flags.
#[must_use]
pub fn render_options(d: &crate::flags::DrawArgs, radius: f64) -> poisson_gpu::RenderOptions {
    poisson_gpu::RenderOptions {
        width: d.size.0,
        height: d.size.1,
        style: d.style,
        theme: d.theme,
        radius,
        ..poisson_gpu::RenderOptions::default()
    }
}

/// `generate`'s output format: `--format`, else the `--out` extension's, else CSV.
#[must_use]
pub fn out_format(a: &GenerateArgs) -> OutFormat {
    a.format
        .or_else(|| a.out.as_deref().and_then(OutFormat::from_path))
        .unwrap_or(OutFormat::Points(poisson_io::Format::Csv))
}

/// A spinner on stderr with `what` and the time so far, for a run that takes seconds: drawn
/// only when stderr is a terminal (to a pipe or a file it writes nothing, no escape codes),
/// and cleared when dropped or finished.
#[must_use]
pub fn spinner(what: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new_spinner();
    if let Ok(style) = indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}") {
        bar.set_style(style);
    }
    bar.set_message(what.to_string());
    bar.enable_steady_tick(std::time::Duration::from_millis(120));
    bar
}

/// What `generate` writes into its CSV and JSON files of a run: the domain `stats` reads
/// back (issue 51). `radius`: the one radius the set keeps, when it keeps one (a count's is
/// the radius achieved; a radius field and a relaxed set without a kept radius have none).
#[must_use]
pub fn provenance(
    a: &GenerateArgs,
    params: &poisson_core::Params,
    radius: Option<Vec<f64>>,
) -> poisson_io::Provenance {
    poisson_io::Provenance {
        radius,
        bounds: Some(params.bounds()),
        shape: Some(params.shape_kind().name().into()),
        polygon: a.sample.polygon.clone(),
        seed: Some(params.seed()),
        periodic: Some(params.periodic_axes().to_vec()),
    }
}

/// The radius a run's set keeps, from its spacing: one radius, or one per axis.
#[must_use]
pub fn kept_radius(params: &poisson_core::Params) -> Option<Vec<f64>> {
    match params.spacing() {
        poisson_core::Spacing::Radius(r) => Some(vec![*r]),
        poisson_core::Spacing::AxisRadii(r) => Some(r.clone()),
        _ => None,
    }
}

/// Writes `generate`'s `set` to stdout, or atomically to `--out`, with what the file says
/// of its run.
///
/// # Errors
/// An unwritable output or stdout.
pub fn write_set(
    a: &GenerateArgs,
    set: &PointSet,
    format: poisson_io::Format,
    about: Option<&poisson_io::Provenance>,
) -> Result<()> {
    let write = |w: &mut dyn Write| {
        poisson_io::write_described(set, format, about, w).map_err(anyhow::Error::from)
    };
    match &a.out {
        Some(out) => write_atomic(OUT, out, write),
        None => write(&mut std::io::stdout().lock()).context("writing to stdout"),
    }
}
