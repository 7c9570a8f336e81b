//! `generate`: a set to stdout or a file, and one summary line on stderr. A file is written
//! as the tiles finish (streamed: only a band of tiles is in memory), atomically.

use crate::args::{GenerateArgs, OutFormat};
use crate::common::{check_out_dir, fmt_opt, timed, write_atomic};
use crate::flags::user_error;
use anyhow::{Context, Result, anyhow};
use poisson_core::{io, rho, stream_dyn};
use std::path::Path;
use std::time::Instant;

/// Generates and writes a set.
///
/// # Errors
/// Bad parameters, an unwritable output.
pub fn run(a: &GenerateArgs) -> Result<()> {
    let params = a.sample.params().map_err(|e| anyhow!(e))?;
    let format = match (a.format, &a.out) {
        (Some(f), _) => f,
        (None, Some(out)) => {
            OutFormat::from_path(out).unwrap_or(OutFormat::Points(io::Format::Csv))
        }
        (None, None) => OutFormat::Points(io::Format::Csv),
    };
    if let Some(out) = &a.out {
        check_out_dir("--out", out)?;
    }
    let format = match format {
        OutFormat::Svg => return svg(a, &params),
        OutFormat::Points(f) => f,
    };
    let (count, secs) = match &a.out {
        Some(out) => {
            let t = Instant::now();
            let ((), n) = io::write_streamed(
                Path::new(out),
                format,
                params.dim,
                |e| anyhow!("--out {out:?}: cannot write: {e}"),
                |sink| {
                    let mut failed = None;
                    let run = stream_dyn(
                        &params,
                        |coords| {
                            sink(coords).map_err(|e| {
                                failed = Some(e);
                                poisson_core::Error::Cancelled
                            })
                        },
                        |_| {},
                        None,
                    );
                    match (run, failed) {
                        (_, Some(e)) => Err(anyhow!("--out {out:?}: cannot write: {e}")),
                        (Err(e), None) => Err(user_error(&e)),
                        (Ok(_), None) => Ok(()),
                    }
                },
            )?;
            (n as usize, t.elapsed().as_secs_f64())
        }
        None => {
            let (set, secs) = timed(&params)?;
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            io::write(&set, format, &mut lock).context("writing to stdout")?;
            (set.len(), secs)
        }
    };
    summary(&params, count, secs);
    Ok(())
}

/// The summary line on stderr.
fn summary(params: &poisson_core::Params, count: usize, secs: f64) {
    let quality = match &params.density {
        Some(d) => format!("radius field {} to {}", d.map.r_min, d.map.r_max),
        None => format!(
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
            "--dot-scale must be a finite number > 0, got {}",
            a.dot_scale
        ));
    }
    if params.dim != 2 {
        return Err(anyhow!(
            "--format svg: writes 2D sets, got --dim {}",
            params.dim
        ));
    }
    let (set, secs) = timed(params)?;
    let write = |w: &mut dyn std::io::Write| {
        io::write_svg(&set, params, a.dot_scale, w).map_err(|e| user_error(&e))
    };
    match &a.out {
        Some(out) => write_atomic("--out", out, write)?,
        None => write(&mut std::io::stdout().lock()).context("writing to stdout")?,
    }
    summary(params, set.len(), secs);
    Ok(())
}
