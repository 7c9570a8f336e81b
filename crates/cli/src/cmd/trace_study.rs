//! `trace-study`: RMSE of every sampler over spp and time; the report is written by
//! `poisson_trace::study`.

use crate::common::command_line;
use crate::flags::TraceStudyArgs;
use crate::flags::names::OUT;
use anyhow::{Result, anyhow};
use poisson_trace::study;
use std::time::Instant;

/// Runs the study and writes its report.
///
/// # Errors
/// A failed render or an unwritable directory.
pub fn run(a: &TraceStudyArgs) -> Result<()> {
    let cfg = if a.quick {
        study::Config::quick()
    } else {
        study::Config::full()
    };
    let t = Instant::now();
    let bar = crate::common::spinner("trace-study");
    let rows =
        study::run(&cfg, &mut |what| bar.set_message(what.to_string())).map_err(|e| anyhow!(e))?;
    bar.finish_and_clear();
    let files =
        study::write(&rows, &cfg, &a.out, &command_line()).map_err(|e| anyhow!("{OUT}: {e}"))?;
    eprintln!(
        "trace-study: {} points in {:.1} s; wrote {} files to {}",
        rows.len(),
        t.elapsed().as_secs_f64(),
        files.len(),
        a.out.display()
    );
    Ok(())
}
