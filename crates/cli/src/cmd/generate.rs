//! `generate`: a set to stdout or a file, and one summary line on stderr. A file is written
//! as the tiles finish (streamed: only a band of tiles is in memory), atomically.

use crate::common::{check_out_dir, fmt_opt};
use crate::device::run_error;
use crate::flags::names::{DEVICE, DIM, DOT_SCALE, FORMAT, INITIAL, MESH, OUT};
use crate::flags::user_error;
use crate::flags::{GenerateArgs, OutFormat};
use anyhow::{Result, anyhow, bail};
use poisson_core::Achieved;
use poisson_io as io;
use poisson_measure::rho;
use poisson_run::{Device, Run};
use std::path::Path;
use std::time::Instant;

/// Generates and writes a set.
///
/// # Errors
/// Bad parameters, an unwritable output.
pub fn run(a: &GenerateArgs) -> Result<()> {
    super::relax::check_unused(a)?;
    if a.sample.algorithm == Some(crate::flags::Method::Gbn) && a.surface.mesh.is_none() {
        return super::relax::generate(a);
    }
    if let Some(mesh) = &a.surface.mesh {
        return super::mesh::generate(a, mesh);
    }
    let device = crate::device::device(&a.device);
    let params = crate::device::params(&a.sample, &device)?;
    let format = crate::common::out_format(a);
    if let Some(out) = &a.out {
        check_out_dir(OUT, out)?;
    }
    if params.classes().is_some() {
        return super::classes::generate(a, &params, format);
    }
    let format = match format {
        OutFormat::Svg if device.is_gpu() => bail!("{FORMAT} svg is not made with {DEVICE} gpu"),
        OutFormat::Svg => return svg(a, &params),
        OutFormat::Ply => bail!("{FORMAT} ply writes sets on a mesh (with {MESH})"),
        OutFormat::Points(f) => f,
    };
    let run = crate::device::plan(&params, &device)?;
    // A tour needs the whole set.
    if run.in_memory() || a.out.is_none() || a.plot.order != crate::flags::SetOrder::Generated {
        return in_memory(a, &run, format);
    }
    let out = a.out.as_deref().unwrap_or_default();
    let t = Instant::now();
    let mut got = None;
    let about = crate::common::provenance(a, &params, crate::common::kept_radius(&params));
    let bar = crate::common::spinner("generate");
    let ((), count) = io::write_streamed(
        Path::new(out),
        format,
        params.dim(),
        Some(&about),
        |e| anyhow!("{OUT} {out:?}: cannot write: {e}"),
        |sink| {
            let mut failed = None;
            let streamed = run.stream(
                &mut |coords| {
                    sink(coords).map_err(|e| {
                        failed = Some(e);
                        poisson_core::Error::Cancelled
                    })
                },
                &mut |p| bar.set_message(format!("generate: {} samples", p.samples)),
                None,
            );
            match (streamed, failed) {
                (_, Some(e)) => Err(anyhow!("{OUT} {out:?}: cannot write: {e}")),
                (Err(e), None) => Err(run_error(&e)),
                (Ok((_, achieved)), None) => {
                    got = Some(achieved);
                    Ok(())
                }
            }
        },
    )?;
    bar.finish_and_clear();
    // A count streamed reports the radius it searched.
    let got = got.filter(|_| params.count().is_some());
    summary(
        &params,
        count as usize,
        t.elapsed().as_secs_f64(),
        got.as_ref(),
    );
    Ok(())
}

/// A set made whole, then written (to stdout, or atomically to `--out`): a counted run, one
/// with initial points, a GPU run, and any set bound for stdout.
fn in_memory(a: &GenerateArgs, run: &Run, format: io::Format) -> Result<()> {
    let params = run.params();
    let bar = crate::common::spinner("generate");
    let mut made = run
        .generate(
            &mut |p| bar.set_message(format!("generate: {} samples", p.samples)),
            None,
        )
        .map_err(|e| run_error(&e))?;
    bar.finish_and_clear();
    super::plot::order_set(a.plot.order, a.sample.threads, &mut made.set)?;
    let radius = crate::common::kept_radius(params).or_else(|| {
        // A count's set keeps the radius it reached (a field's count keeps no one radius).
        let counted = matches!(params.spacing(), poisson_core::Spacing::Count(_));
        counted.then(|| vec![made.achieved.radius])
    });
    let about = crate::common::provenance(a, params, radius);
    crate::common::write_set(a, &made.set, format, Some(&about))?;
    let count = made.set.len();
    if let (Some(dispatches), Some(plan)) = (made.dispatches, run.plan()) {
        summary(params, count, made.secs, None);
        eprintln!(
            "on the GPU: {} ({dispatches} dispatches, {} dart passes)",
            run.adapter().unwrap_or_default(),
            plan.passes
        );
        return Ok(());
    }
    if run.in_memory() {
        warn_initial(params, &made.achieved);
        summary(params, count, made.secs, Some(&made.achieved));
    } else {
        let got = Some(&made.achieved).filter(|_| params.count().is_some());
        summary(params, count, made.secs, got);
    }
    Ok(())
}

/// The summary line on stderr: with `got`, the radius achieved.
fn summary(params: &poisson_core::Params, count: usize, secs: f64, got: Option<&Achieved>) {
    let quality = match (&params.density(), got) {
        (Some(d), _) => format!("radius field {} to {}", d.map.r_min, d.map.r_max),
        (None, Some(g)) if !params.axis_radii().is_empty() => {
            // rho in the scaled space, where the radius is 1.
            let scale: f64 = g.axis_radii.iter().product();
            format!(
                "radii achieved {} (rho = {}, scaled by the radii)",
                list(&g.axis_radii),
                fmt_opt(rho(1.0, count, params.volume() / scale, params.dim()))
            )
        }
        (None, Some(g)) if params.count().is_some() => format!(
            "radius achieved {} in {} run{}, rho = {}",
            g.radius,
            g.runs,
            if g.runs == 1 { "" } else { "s" },
            fmt_opt(rho(g.radius, count, params.volume(), params.dim()))
        ),
        _ => format!(
            "rho = {}",
            fmt_opt(
                params
                    .radius()
                    .and_then(|r| rho(r, count, params.volume(), params.dim()))
            )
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
    if params.dim() != 2 {
        return Err(anyhow!(
            "{FORMAT} svg: writes 2D sets, got {DIM} {}",
            params.dim()
        ));
    }
    // Under --count the circles take the radius the search achieved, not the placeholder.
    let run = crate::device::plan(params, &Device::Cpu)?;
    let made = run.generate(&mut |_| {}, None).map_err(|e| run_error(&e))?;
    let got = Some(made.achieved).filter(|_| run.in_memory() || params.count().is_some());
    let (set, secs) = (made.set, made.secs);
    let achieved = params.clone().with_spacing(made.spacing);
    let circles = achieved.circles(&set).map_err(|e| user_error(&e))?;
    let b = achieved.bounds();
    super::plot::write_svg(
        &a.plot,
        a.sample.threads,
        circles,
        [b[0], b[1]],
        a.dot_scale,
        a.out.as_deref(),
    )?;
    summary(params, set.len(), secs, got.as_ref());
    Ok(())
}

fn list(v: &[f64]) -> String {
    v.iter().map(f64::to_string).collect::<Vec<_>>().join(",")
}

/// The warning line for initial points closer than the radius to each other (they are kept).
fn warn_initial(params: &poisson_core::Params, got: &Achieved) {
    let Some(init) = &params.initial() else {
        return;
    };
    let periodic = params.bounds();
    let periodic = params.periodic().then_some(periodic.as_slice());
    let pairs = if params.axis_radii().is_empty() {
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
