//! `sweep`: what accuracy costs in time; the report is written by `poisson_study::report`.

use crate::common::{command_line, list};
use crate::flags::SweepArgs;
use crate::flags::names::{ALGORITHMS, DIMS, ITERATIONS, KS, OUT};
use crate::flags::user_error;
use anyhow::{Result, anyhow, bail};

/// Runs the sweep and writes its report.
///
/// # Errors
/// Bad lists, an unwritable directory, or a violation found.
pub fn run(a: &SweepArgs) -> Result<()> {
    let mut cfg = if a.quick {
        poisson_study::Config::quick()
    } else {
        poisson_study::Config::full()
    };
    if let Some(d) = &a.dims {
        cfg = cfg.with_dims(list(DIMS, d)?);
    }
    if let Some(al) = &a.algorithms {
        cfg.algorithms = list(ALGORITHMS, al)?;
    }
    if let Some(k) = &a.ks {
        cfg.ks = list(KS, k)?;
    }
    if let Some(i) = &a.iterations {
        cfg.iterations = list(ITERATIONS, i)?;
    }
    if let Some(s) = a.seeds {
        cfg.seeds = s;
    }
    cfg.seed = a.seed;
    cfg.threads = a.threads;
    cfg.validate().map_err(|e| user_error(&e))?;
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
    .map_err(|e| user_error(&e))?;
    bar.finish_and_clear();
    let files = poisson_study::report::write(&report, &a.out, &command_line())
        .map_err(|e| anyhow!("{OUT}: {e}"))?;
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
