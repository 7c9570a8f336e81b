//! `generate`: a set to stdout or a file, and one summary line on stderr.

use crate::args::GenerateArgs;
use crate::common::{check_out_dir, fmt_opt, timed, write_atomic};
use anyhow::{Context, Result, anyhow};
use poisson_core::{io, rho};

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
    let (set, secs) = timed(&params)?;
    match &a.out {
        Some(out) => write_atomic("--out", out, |w| Ok(io::write(&set, format, w)?))?,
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
        fmt_opt(rho(params.radius, set.len(), params.volume(), params.dim))
    );
    Ok(())
}
