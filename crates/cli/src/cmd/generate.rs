//! `generate`: a set to stdout or a file, and one summary line on stderr. A file is written
//! as the tiles finish (streamed: only a band of tiles is in memory), atomically.

use crate::common::{check_out_dir, fmt_opt, in_memory, timed, timed_counted, write_atomic};
use crate::flags::names::{DEVICE, DIM, DOT_SCALE, FORMAT, INITIAL, MESH, OUT};
use crate::flags::user_error;
use crate::flags::{Device, GenerateArgs, OutFormat};
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::Achieved;
use poisson_io as io;
use poisson_measure::rho;
use std::path::Path;
use std::time::Instant;

/// Generates and writes a set.
///
/// # Errors
/// Bad parameters, an unwritable output.
pub fn run(a: &GenerateArgs) -> Result<()> {
    if let Some(mesh) = &a.surface.mesh {
        return super::mesh::generate(a, mesh);
    }
    let gpu = a.device.device == Device::Gpu;
    let params = if gpu {
        crate::device::params(&a.sample)?
    } else {
        crate::flags::sample_params(&a.sample)?
    };
    let format = match (a.format, &a.out) {
        (Some(f), _) => f,
        (None, Some(out)) => {
            OutFormat::from_path(out).unwrap_or(OutFormat::Points(io::Format::Csv))
        }
        (None, None) => OutFormat::Points(io::Format::Csv),
    };
    if let Some(out) = &a.out {
        check_out_dir(OUT, out)?;
    }
    let format = match format {
        OutFormat::Svg if gpu => bail!("{FORMAT} svg is not made with {DEVICE} gpu"),
        OutFormat::Svg => return svg(a, &params),
        OutFormat::Ply => bail!("{FORMAT} ply writes sets on a mesh (with {MESH})"),
        OutFormat::Points(f) => f,
    };
    if gpu {
        return on_gpu(a, &params, format);
    }
    if in_memory(&params) {
        let (set, got, secs) = timed_counted(&params)?;
        let write =
            |w: &mut dyn std::io::Write| io::write(&set, format, w).map_err(anyhow::Error::from);
        match &a.out {
            Some(out) => write_atomic(OUT, out, write)?,
            None => write(&mut std::io::stdout().lock()).context("writing to stdout")?,
        }
        warn_initial(&params, &got);
        summary(&params, set.len(), secs, Some(&got));
        return Ok(());
    }
    let (count, secs, got) = match &a.out {
        Some(out) => {
            let t = Instant::now();
            let mut got = None;
            let ((), n) = io::write_streamed(
                Path::new(out),
                format,
                params.dim,
                |e| anyhow!("{OUT} {out:?}: cannot write: {e}"),
                |sink| {
                    let mut failed = None;
                    let run = params.build().and_then(|s| {
                        s.stream(
                            &mut |coords| {
                                sink(coords).map_err(|e| {
                                    failed = Some(e);
                                    poisson_core::Error::Cancelled
                                })
                            },
                            &mut |_| {},
                            None,
                        )
                    });
                    match (run, failed) {
                        (_, Some(e)) => Err(anyhow!("{OUT} {out:?}: cannot write: {e}")),
                        (Err(e), None) => Err(user_error(&e)),
                        (Ok((_, achieved)), None) => {
                            got = Some(achieved);
                            Ok(())
                        }
                    }
                },
            )?;
            (n as usize, t.elapsed().as_secs_f64(), got)
        }
        None => {
            let (set, got, secs) = timed_counted(&params)?;
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            io::write(&set, format, &mut lock).context("writing to stdout")?;
            (set.len(), secs, Some(got))
        }
    };
    // A count streamed reports the radius it searched.
    let got = got.filter(|_| params.count.is_some());
    summary(&params, count, secs, got.as_ref());
    Ok(())
}

/// `--device gpu`: the set made on the GPU, written as the CPU's in-memory sets are.
fn on_gpu(a: &GenerateArgs, params: &poisson_core::Params, format: io::Format) -> Result<()> {
    let device = crate::device::OnGpu::open(params, a.device.adapter.as_deref())?;
    let (set, dispatches, secs) = device.run()?;
    let write =
        |w: &mut dyn std::io::Write| io::write(&set, format, w).map_err(anyhow::Error::from);
    match &a.out {
        Some(out) => write_atomic(OUT, out, write)?,
        None => write(&mut std::io::stdout().lock()).context("writing to stdout")?,
    }
    summary(params, set.len(), secs, None);
    eprintln!(
        "on the GPU: {} ({dispatches} dispatches, {} dart passes)",
        device.adapter(),
        device.plan.passes
    );
    Ok(())
}

/// The summary line on stderr: with `got`, the radius achieved.
fn summary(params: &poisson_core::Params, count: usize, secs: f64, got: Option<&Achieved>) {
    let quality = match (&params.density, got) {
        (Some(d), _) => format!("radius field {} to {}", d.map.r_min, d.map.r_max),
        (None, Some(g)) if !params.axis_radii.is_empty() => {
            // rho in the scaled space, where the radius is 1.
            let scale: f64 = g.axis_radii.iter().product();
            format!(
                "radii achieved {} (rho = {}, scaled by the radii)",
                list(&g.axis_radii),
                fmt_opt(rho(1.0, count, params.volume() / scale, params.dim))
            )
        }
        (None, Some(g)) if params.count.is_some() => format!(
            "radius achieved {} in {} run{}, rho = {}",
            g.radius,
            g.runs,
            if g.runs == 1 { "" } else { "s" },
            fmt_opt(rho(g.radius, count, params.volume(), params.dim))
        ),
        _ => format!(
            "rho = {}",
            fmt_opt(rho(params.radius, count, params.volume(), params.dim))
        ),
    };
    eprintln!(
        "generated {} samples in {:.4} s ({:.0} samples/s), {quality}",
        count,
        secs,
        count as f64 / secs.max(1e-12),
    );
}

/// `--format svg`: the set in memory, then one circle per sample.
fn svg(a: &GenerateArgs, params: &poisson_core::Params) -> Result<()> {
    if !(a.dot_scale.is_finite() && a.dot_scale > 0.0) {
        return Err(anyhow!(
            "{DOT_SCALE} must be a finite number > 0, got {}",
            a.dot_scale
        ));
    }
    if params.dim != 2 {
        return Err(anyhow!(
            "{FORMAT} svg: writes 2D sets, got {DIM} {}",
            params.dim
        ));
    }
    // Under --count the circles take the radius the search achieved, not the placeholder.
    let (set, got, secs) = if in_memory(params) || params.count.is_some() {
        let (set, got, secs) = timed_counted(params)?;
        (set, Some(got), secs)
    } else {
        let (set, secs) = timed(params)?;
        (set, None, secs)
    };
    let achieved = got
        .as_ref()
        .map_or_else(|| params.clone(), |g| params.achieved(g));
    let circles = achieved.circles(&set).map_err(|e| user_error(&e))?;
    let b = achieved.bounds();
    let bounds = [b[0], b[1]];
    let write = |w: &mut dyn std::io::Write| {
        poisson_plot::svg::write_circles(circles.iter().copied(), bounds, a.dot_scale, w)
            .map_err(|e| anyhow!("cannot write the SVG: {e}"))
    };
    match &a.out {
        Some(out) => write_atomic(OUT, out, write)?,
        None => write(&mut std::io::stdout().lock()).context("writing to stdout")?,
    }
    summary(params, set.len(), secs, got.as_ref());
    Ok(())
}

fn list(v: &[f64]) -> String {
    v.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
}

/// The warning line for initial points closer than the radius to each other (they are kept).
fn warn_initial(params: &poisson_core::Params, got: &Achieved) {
    let Some(init) = &params.initial else { return };
    let periodic = params.bounds();
    let periodic = params.periodic.then_some(periodic.as_slice());
    let pairs = if params.axis_radii.is_empty() {
        poisson_measure::count_close_pairs(&init.coords, init.dim, got.radius, periodic)
    } else {
        let scaled: Vec<f64> = init
            .coords
            .iter()
            .enumerate()
            .map(|(j, x)| x / got.axis_radii[j % init.dim])
            .collect();
        poisson_measure::count_close_pairs(&scaled, init.dim, 1.0, None)
    };
    if pairs > 0 {
        eprintln!(
            "warning: {pairs} pair{} of {INITIAL} points closer than the radius (kept as given)",
            if pairs == 1 { " is" } else { "s are" }
        );
    }
}
