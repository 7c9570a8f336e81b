//! `generate`: a set to stdout or a file, and one summary line on stderr. A file is written
//! as the tiles finish (streamed: only a band of tiles is in memory), atomically.

use crate::args::GenerateArgs;
use crate::common::{check_out_dir, fmt_opt, timed};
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
        (None, Some(out)) => io::Format::from_path(out).unwrap_or(io::Format::Csv),
        (None, None) => io::Format::Csv,
    };
    if let Some(out) = &a.out {
        check_out_dir("--out", out)?;
    }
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
    eprintln!(
        "generated {} samples in {:.4} s ({:.0} samples/s), rho = {}",
        count,
        secs,
        count as f64 / secs.max(1e-12),
        fmt_opt(rho(params.radius, count, params.volume(), params.dim))
    );
    Ok(())
}
