//! `bench`: the median generation time in process, after a warm-up.

use crate::common::{fmt_opt, timed_counted};
use crate::flags::names::REPS;
use crate::flags::{BenchArgs, Device};
use anyhow::{Result, bail};
use poisson_measure::rho;

/// Times generation and prints the median.
///
/// # Errors
/// Bad parameters.
pub fn run(a: &BenchArgs) -> Result<()> {
    if a.reps == 0 {
        bail!("{REPS} must be at least 1, got 0");
    }
    if a.device.device == Device::Gpu {
        return on_gpu(a);
    }
    let params = crate::flags::sample_params(&a.sample)?;
    let bar = crate::common::spinner("bench: the warm-up run");
    let (warm, mut got, _) = timed_counted(&params)?;
    let mut times = Vec::with_capacity(a.reps);
    let mut samples = warm.len();
    for rep in 0..a.reps {
        bar.set_message(format!("bench: run {} of {}", rep + 1, a.reps));
        let (set, g, secs) = timed_counted(&params)?;
        samples = set.len();
        got = g;
        times.push(secs);
    }
    bar.finish_and_clear();
    let median = poisson_measure::median(&times);
    let per_s = samples as f64 / median.max(1e-12);
    // Under --count, the radius the search achieved.
    let radius = params.spacing().achieved(&got).min_radius();
    let rho = radius.and_then(|r| rho(r, samples, params.volume(), params.dim()));
    if a.json {
        let mut v = serde_json::json!({
            "samples": samples,
            "median_s": median,
            "samples_per_s": per_s,
            "rho": rho,
        });
        if params.count().is_some() {
            v["radius"] = serde_json::json!(got.radius);
            v["runs"] = serde_json::json!(got.runs);
        }
        println!("{v}");
    } else {
        println!(
            "samples: {samples}\nmedian_s: {median:.6}\nsamples_per_s: {per_s:.0}\nrho: {}",
            fmt_opt(rho)
        );
        if params.count().is_some() {
            println!("radius: {}\nruns: {}", got.radius, got.runs);
        }
    }
    Ok(())
}

/// `bench --device gpu`: the median of the GPU runs after a warm-up (which builds the
/// pipeline), readback included; the JSON adds the adapter, dispatches and passes.
fn on_gpu(a: &BenchArgs) -> Result<()> {
    let device = crate::device::device(&a.device);
    let params = crate::device::params(&a.sample, &device)?;
    let run = crate::device::plan(&params, &device)?;
    let once = || {
        run.generate(&mut |_| {}, None)
            .map_err(|e| crate::device::run_error(&e))
    };
    let bar = crate::common::spinner("bench: the warm-up run on the GPU (it builds the pipeline)");
    let mut made = once()?;
    let mut times = Vec::with_capacity(a.reps);
    for rep in 0..a.reps {
        bar.set_message(format!("bench: run {} of {} on the GPU", rep + 1, a.reps));
        made = once()?;
        times.push(made.secs);
    }
    bar.finish_and_clear();
    let (set, dispatches) = (made.set, made.dispatches.unwrap_or(0));
    let median = poisson_measure::median(&times);
    let samples = set.len();
    let per_s = samples as f64 / median.max(1e-12);
    let rho = params
        .radius()
        .and_then(|r| rho(r, samples, params.volume(), params.dim()));
    let adapter = run.adapter().unwrap_or_default();
    let passes = run.plan().map_or(0, |p| p.passes);
    if a.json {
        let v = serde_json::json!({
            "samples": samples,
            "median_s": median,
            "samples_per_s": per_s,
            "rho": rho,
            "device": "gpu",
            "adapter": adapter,
            "passes": passes,
            "dispatches": dispatches,
        });
        println!("{v}");
    } else {
        println!(
            "samples: {samples}\nmedian_s: {median:.6}\nsamples_per_s: {per_s:.0}\nrho: {}\n\
             adapter: {adapter}\npasses: {passes}\ndispatches: {dispatches}",
            fmt_opt(rho)
        );
    }
    Ok(())
}
