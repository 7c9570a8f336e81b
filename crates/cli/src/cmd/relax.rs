//! `relax`: a point file relaxed to Gaussian blue noise ([`poisson_relax`]), written
//! atomically, with a progress bar that shows the energy.

use crate::common::{check_out_dir, write_atomic};
use crate::flags::names::{DEVICE, OUT};
use crate::flags::{Device, RelaxArgs, parse_bounds, user_error};
use anyhow::{Context, Result, anyhow};
use poisson_io as io;
use poisson_relax::{Bounds, Relax, relax};
use std::time::Instant;

/// Relaxes `a.file` into `a.out`.
///
/// # Errors
/// An unreadable file, bad flags, points outside the bounds, a radius the set cannot keep, an
/// unwritable output (no file is left).
pub fn run(a: &RelaxArgs) -> Result<()> {
    check_out_dir(OUT, &a.out)?;
    let format = io::Format::from_path(&a.out).unwrap_or(io::Format::Csv);
    let bytes = std::fs::read(&a.file).with_context(|| format!("cannot read {:?}", a.file))?;
    let mut set = io::read(&bytes, io::Format::from_path(&a.file))
        .map_err(|e| anyhow!("{:?}: {e}", a.file))?;
    let dim = set.dim;
    let bounds = match &a.bounds {
        Some(b) => parse_bounds(b, dim)?,
        None => vec![(0.0, 1.0); dim],
    };
    let bounds = Bounds::new(&bounds, &vec![a.periodic; dim]).map_err(|e| user_error(&e))?;
    let options = Relax::new()
        .with_iterations(a.iterations)
        .with_sigma(a.sigma)
        .with_step(a.step)
        .with_keep_radius(a.keep_radius)
        .with_threads(a.threads);
    let bar = indicatif::ProgressBar::new(a.iterations as u64);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} iterations, energy {msg}")
    {
        bar.set_style(style);
    }
    let gpu = match a.device {
        Device::Gpu => Some(crate::device::open(a.adapter.as_deref())?),
        Device::Cpu => None,
    };
    let t = Instant::now();
    let mut show = |it: usize, energy: f64| {
        bar.set_position(it as u64);
        bar.set_message(format!("{energy:.6e}"));
    };
    let done = match &gpu {
        None => {
            relax(&mut set.coords, &bounds, &options, &mut show).map_err(|e| match e.parameter() {
                Some("points") => anyhow!("{:?}: {e}", a.file),
                _ => user_error(&e),
            })
        }
        Some(gpu) => poisson_gpu::relax::relax(gpu, &mut set.coords, &bounds, &options, &mut show)
            .map_err(|e| match e.parameter() {
                Some("points") => anyhow!("{:?}: {e}", a.file),
                Some(_) => user_error(&e),
                None => anyhow!("{DEVICE} gpu: {}", crate::flags::message(&e)),
            }),
    };
    bar.finish_and_clear();
    let done = done?;
    bar.finish_and_clear();
    let secs = t.elapsed().as_secs_f64();
    write_atomic(OUT, &a.out, |w| {
        io::write(&set, format, w).map_err(|e| anyhow!("{OUT} {:?}: cannot write: {e}", a.out))
    })?;
    let (first, last) = (done.energy[0], done.energy[done.energy.len() - 1]);
    let keep = match a.keep_radius {
        Some(r) => format!(
            ", no pair nearer than {r} ({} rounds of pushes)",
            done.keep_rounds
        ),
        None => String::new(),
    };
    eprintln!(
        "relaxed {} points in {secs:.3} s ({} iterations, sigma {:.6}), energy {first:.6e} -> \
         {last:.6e}{keep}",
        set.len(),
        a.iterations,
        done.sigma
    );
    Ok(())
}
