//! `bench-gpu`: the spectrum shader against its CPU twin, generation by the phases
//! algorithm on the GPU against its CPU twin, and points to PNG.

use crate::common::{list, median_time, open_gpu, timed};
use crate::flags::BenchGpuArgs;
use crate::flags::names::{FREQUENCIES, PHASES, POINTS};
use crate::flags::user_error;
use anyhow::{Result, bail};
use poisson_core::{Params, Spacing};
use poisson_gpu::spectrum::periodogram_gpu;
use poisson_gpu::{PointRenderer, RenderOptions, View, project};
use poisson_measure::spectrum::{periodogram, to_fixed};
use poisson_run::{Device, RunError};
use std::sync::Arc;

/// Times the GPU layer and prints a markdown table.
///
/// # Errors
/// Bad lists, no adapter, GPU failures.
pub fn run(a: &BenchGpuArgs) -> Result<()> {
    let ns: Vec<usize> = list(POINTS, &a.points)?;
    let ks: Vec<usize> = list(FREQUENCIES, &a.frequencies)?;
    for &k in &ks {
        poisson_measure::spectrum::check_size(k).map_err(|e| user_error(&e))?;
    }
    let gpu = Arc::new(open_gpu(a.adapter.as_deref())?);
    println!("adapter: {}\n", poisson_gpu::adapter_summary(&gpu.info));
    println!(
        "| points | frequencies | GPU median s | CPU twin median s ({} threads) | CPU / GPU |",
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!("|---:|---:|---:|---:|---:|");
    let bar = crate::common::spinner("bench-gpu");
    for &n in &ns {
        let mut rng = poisson_core::Rng::new(n as u64);
        let pts: Vec<[f64; 2]> = (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect();
        let sets = vec![to_fixed(&pts, [(0.0, 1.0), (0.0, 1.0)])];
        for &k in &ks {
            bar.set_message(format!("bench-gpu: the spectrum of {n} points, {k}x{k}"));
            let g = median_time(
                || {
                    periodogram_gpu(&gpu, &sets, k)
                        .map(|_| ())
                        .map_err(|e| user_error(&e))
                },
                a.reps,
            )?;
            let c = median_time(
                || {
                    periodogram(&sets, k)
                        .map(|_| ())
                        .map_err(|e| user_error(&e))
                },
                a.reps,
            )?;
            bar.suspend(|| println!("| {n} | {k}x{k} | {g:.4} | {c:.4} | {:.2}x |", c / g));
        }
    }
    bar.finish_and_clear();
    if !a.phases.trim().is_empty() {
        phases(a, &gpu)?;
    }
    if a.render_points > 0 {
        // About the requested count: Bridson at rho ~0.73 in the unit square.
        let r = (0.623 / a.render_points as f64).sqrt();
        let params = Params::new(2, Spacing::Radius(r));
        let (set, gen_s) = timed(&params)?;
        let points = project(&set, (0, 1)).map_err(|e| user_error(&e))?;
        let (w, h) = a.render_size;
        let view = View::fit([0.0, 0.0], [1.0, 1.0], w, h, 0.02);
        let opts = RenderOptions {
            width: w,
            height: h,
            radius: r,
            ..RenderOptions::default()
        };
        let mut png = Vec::new();
        let s = median_time(
            || {
                let img = PointRenderer::render(&gpu, &points, &view, &opts)
                    .map_err(|e| user_error(&e))?;
                png.clear();
                poisson_plot::png::encode(&img, &mut png)?;
                Ok(())
            },
            a.reps,
        )?;
        println!(
            "\npoints to PNG: {} points at {w}x{h}: median {s:.3} s (render, readback, PNG encode; {} bytes); generation took {gen_s:.3} s",
            points.len(),
            png.len()
        );
    }
    Ok(())
}

/// The phases table: each count's median GPU run (readback included) against the CPU twin on
/// every core, the same set.
fn phases(a: &BenchGpuArgs, gpu: &Arc<poisson_gpu::Gpu>) -> Result<()> {
    let ns: Vec<usize> = list(PHASES, &a.phases)?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "\n| samples (2D, phases) | GPU median s | GPU samples/s | dispatches | CPU twin median s ({threads} threads) | CPU / GPU |"
    );
    println!("|---:|---:|---:|---:|---:|---:|");
    let bar = crate::common::spinner("bench-gpu: phases");
    for n in ns {
        bar.set_message(format!("bench-gpu: phases, {n} samples"));
        // rho ~0.78 for the phases algorithm: r = rho * sqrt(2 / (sqrt(3) n)).
        let r = 0.78 * (2.0 / (3f64.sqrt() * n.max(1) as f64)).sqrt();
        let mut params = Params::new(2, Spacing::Radius(r));
        params = params.with_algorithm(poisson_run::GPU_ALGORITHM);
        let run = crate::device::plan(&params, &Device::Open(Arc::clone(gpu)))?;
        let Some(plan) = run.plan() else {
            bail!("a GPU run has a phases plan");
        };
        let mut got = (0, 0);
        let g = median_time(
            || {
                let made = run.generate(&mut |_| {}, None).map_err(|e| match e {
                    // bench-gpu has no --device: the device's own message.
                    RunError::Gpu(e) => user_error(&e),
                    e => crate::device::run_error(&e),
                })?;
                got = (made.set.len(), made.dispatches.unwrap_or(0));
                Ok(())
            },
            a.reps,
        )?;
        let c = median_time(
            || {
                std::hint::black_box(plan.run(0));
                Ok(())
            },
            a.reps,
        )?;
        bar.suspend(|| {
            println!(
                "| {} | {g:.4} | {:.0} | {} | {c:.4} | {:.2}x |",
                got.0,
                got.0 as f64 / g,
                got.1,
                c / g
            );
        });
    }
    bar.finish_and_clear();
    Ok(())
}
