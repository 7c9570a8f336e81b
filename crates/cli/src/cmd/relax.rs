//! `relax`: a point file relaxed to Gaussian blue noise ([`poisson_relax`]), written
//! atomically, with a progress bar that shows the energy.

use crate::common::{check_out_dir, write_atomic};
use crate::flags::names::{
    ALGORITHM, COUNT, DENSITY, DEVICE, FORMAT, ITERATIONS, KEEP_RADIUS, METHOD, OUT, SHAPE,
};
use crate::flags::{
    Device, GenerateArgs, Keep, Method, OutFormat, RelaxArgs, parse_bounds, user_error,
};
use anyhow::{Context, Result, anyhow};
use poisson_io as io;
use poisson_relax::{Bounds, Relax, relax};
use std::time::Instant;

/// Relaxes `coords` (on `gpu`, else the CPU; under `field`, adaptively on the CPU) with the
/// energy on a progress bar; returns what the relaxation did and its seconds. Errors name the
/// flags, and the points' errors `file`.
///
/// # Errors
/// As [`poisson_relax::relax`], [`poisson_relax::relax_field`] and
/// [`poisson_gpu::relax::relax`].
pub fn relax_shown(
    coords: &mut [f64],
    (bounds, field): (&Bounds, Option<&poisson_relax::Field<'_>>),
    options: &Relax,
    iterations: usize,
    gpu: Option<&poisson_gpu::Gpu>,
    file: Option<&str>,
) -> Result<(poisson_relax::Relaxed, f64)> {
    let bar = indicatif::ProgressBar::new(iterations as u64);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} iterations, energy {msg}")
    {
        bar.set_style(style);
    }
    let t = Instant::now();
    let mut show = |it: usize, energy: f64| {
        bar.set_position(it as u64);
        bar.set_message(format!("{energy:.6e}"));
    };
    let named = |e: &dyn std::fmt::Display, param: Option<&str>| match (param, file) {
        (Some("points"), Some(f)) => Some(anyhow!("{f:?}: {e}")),
        _ => None,
    };
    let done =
        match gpu {
            None => match field {
                Some(f) => poisson_relax::relax_field(coords, bounds, options, f, &mut show),
                None => relax(coords, bounds, options, &mut show),
            }
            .map_err(|e| named(&e, e.parameter()).unwrap_or_else(|| user_error(&e))),
            Some(gpu) => poisson_gpu::relax::relax(gpu, coords, bounds, options, &mut show)
                .map_err(|e| match (named(&e, e.parameter()), e.parameter()) {
                    (Some(n), _) => n,
                    (None, Some(_)) => user_error(&e),
                    (None, None) => anyhow!("{DEVICE} gpu: {}", crate::flags::message(&e)),
                }),
        };
    bar.finish_and_clear();
    Ok((done?, t.elapsed().as_secs_f64()))
}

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
    let density = a.field.density(dim)?;
    let field = density.map(|d| {
        let b = bounds.clone();
        move |p: &[f64]| d.radius_at(p, &b).unwrap_or(f64::NAN)
    });
    let bounds = Bounds::new(&bounds, &vec![a.periodic; dim]).map_err(|e| user_error(&e))?;
    let options = Relax::new()
        .with_keep_field(a.keep_field)
        .with_method(a.method)
        .with_iterations(a.iterations)
        .with_sigma(a.sigma)
        .with_step(a.step)
        .with_keep_radius(a.keep_radius)
        .with_threads(a.threads);
    let gpu = match a.device.device {
        Device::Gpu if a.method != poisson_relax::Method::Gbn => anyhow::bail!(
            "{METHOD} {} runs on the CPU ({DEVICE} gpu relaxes by gbn)",
            a.method.name()
        ),
        Device::Gpu if field.is_some() => anyhow::bail!(
            "{DENSITY}: {DEVICE} gpu relaxes one radius; a radius field relaxes on the CPU"
        ),
        Device::Gpu => Some(crate::device::open(a.device.adapter.as_deref())?),
        Device::Cpu => None,
    };
    let (done, secs) = relax_shown(
        &mut set.coords,
        (
            &bounds,
            field.as_ref().map(|f| f as &poisson_relax::Field<'_>),
        ),
        &options,
        a.iterations,
        gpu.as_ref(),
        Some(&a.file),
    )?;
    write_atomic(OUT, &a.out, |w| {
        io::write(&set, format, w).map_err(|e| anyhow!("{OUT} {:?}: cannot write: {e}", a.out))
    })?;
    let (first, last) = (done.energy[0], done.energy[done.energy.len() - 1]);
    let keep = match a.keep_radius {
        Some(r) => format!(
            ", no pair nearer than {r} ({} rounds of pushes)",
            done.keep_rounds
        ),
        None if a.keep_field => format!(
            ", no pair nearer than the field's radius ({} rounds of pushes)",
            done.keep_rounds
        ),
        None => String::new(),
    };
    eprintln!(
        "relaxed {} points in {secs:.3} s ({} {} iterations{}), energy {first:.6e} -> \
         {last:.6e}{keep}",
        set.len(),
        a.iterations,
        a.method.name(),
        match a.method {
            poisson_relax::Method::Gbn => format!(", sigma {:.6}", done.sigma),
            poisson_relax::Method::Lloyd => String::new(),
        }
    );
    Ok(())
}

/// `generate --algorithm gbn`: the CPU's default set of the run, relaxed to Gaussian blue
/// noise on the device asked for (the relaxation is the GPU's part: the same bytes either
/// way), and written as `generate` writes a set.
///
/// # Errors
/// A domain other than a box (a ball, a polygon, a mask), a radius field, SVG output; the
/// run's and the relaxation's errors.
pub fn generate(a: &GenerateArgs) -> Result<()> {
    let device = crate::device::device(&a.device);
    let params = crate::device::params(&a.sample, &poisson_run::Device::Cpu)?;
    if params.shape_kind() != poisson_core::ShapeKind::Box || params.polygon().is_some() {
        anyhow::bail!("{ALGORITHM} gbn relaxes sets in a box ({SHAPE} box, no polygon or mask)");
    }
    if params.density().is_some() && a.sample.count.is_some() {
        anyhow::bail!(
            "{COUNT} with {DENSITY}: {ALGORITHM} gbn relaxes the field --rmin/--rmax give, whose \
             scale a count would search; give the radii alone"
        );
    }
    let OutFormat::Points(format) = crate::common::out_format(a) else {
        anyhow::bail!("{FORMAT}: {ALGORITHM} gbn writes csv, json or npy");
    };
    if let Some(out) = &a.out {
        check_out_dir(OUT, out)?;
    }
    let run = crate::device::plan(&params, &poisson_run::Device::Cpu)?;
    let made = run
        .generate(&mut |_| {}, None)
        .map_err(|e| crate::device::run_error(&e))?;
    let mut set = made.set;
    let dim = params.dim();
    let periodic: Vec<bool> = (0..dim)
        .map(|k| params.periodic_axes().contains(&k))
        .collect();
    let bounds = Bounds::new(&params.bounds(), &periodic).map_err(|e| user_error(&e))?;
    let field = params.density().is_some().then(|| {
        let p = params.clone();
        move |x: &[f64]| p.radius_at(x).unwrap_or(f64::NAN)
    });
    if field.is_some() && matches!(a.relaxed.keep_radius, Some(Keep::Radius(_))) {
        anyhow::bail!(
            "{KEEP_RADIUS} R with {DENSITY}: a field keeps its own radii (give {KEEP_RADIUS} alone)"
        );
    }
    if field.is_some() && !matches!(device, poisson_run::Device::Cpu) {
        anyhow::bail!(
            "{DENSITY}: {DEVICE} gpu relaxes one radius; a radius field relaxes on the CPU"
        );
    }
    let keep = a
        .relaxed
        .keep_radius
        .filter(|_| field.is_none())
        .map(|k| match k {
            Keep::RunRadius => made.achieved.radius,
            Keep::Radius(r) => r,
        });
    let iterations = a
        .relaxed
        .iterations
        .unwrap_or(poisson_relax::DEFAULT_ITERATIONS);
    let options = Relax::new()
        .with_iterations(iterations)
        .with_keep_radius(keep)
        .with_keep_field(options_keep_field(&a.relaxed, field.is_some()))
        .with_threads(a.sample.threads);
    let gpu = match &device {
        poisson_run::Device::Cpu => None,
        _ => Some(crate::device::open(a.device.adapter.as_deref())?),
    };
    let (done, secs) = relax_shown(
        &mut set.coords,
        (
            &bounds,
            field.as_ref().map(|f| f as &poisson_relax::Field<'_>),
        ),
        &options,
        iterations,
        gpu.as_ref(),
        None,
    )?;
    super::plot::order_set(a.plot.order, a.sample.threads, &mut set)?;
    // A relaxed set keeps a radius only when it was told to.
    let about = crate::common::provenance(a, &params, keep.map(|r| vec![r]));
    crate::common::write_set(a, &set, format, Some(&about))?;
    let (first, last) = (done.energy[0], done.energy[done.energy.len() - 1]);
    let kept = match (keep, options_keep_field(&a.relaxed, field.is_some())) {
        (Some(r), _) => format!(", no pair nearer than {r}"),
        (None, true) => ", no pair nearer than the field's radius".to_string(),
        (None, false) => String::new(),
    };
    eprintln!(
        "generated {} samples in {:.4} s (radius {}), relaxed in {secs:.3} s ({iterations} \
         iterations, sigma {:.6}), energy {first:.6e} -> {last:.6e}{kept}",
        set.len(),
        made.secs,
        made.achieved.radius,
        done.sigma
    );
    Ok(())
}

/// Whether `generate --algorithm gbn` keeps a field's radii: `--keep-radius` alone under
/// `--density`.
fn options_keep_field(a: &crate::flags::GbnArgs, field: bool) -> bool {
    field && a.keep_radius.is_some()
}

/// Refuses `generate`'s relaxation flags without `--algorithm gbn`.
///
/// # Errors
/// `--iterations` or `--keep-radius` given with another algorithm.
pub fn check_unused(a: &GenerateArgs) -> Result<()> {
    let given = [
        (ITERATIONS, a.relaxed.iterations.is_some()),
        (KEEP_RADIUS, a.relaxed.keep_radius.is_some()),
    ];
    match given.iter().find(|(_, g)| *g) {
        Some((flag, _)) if a.sample.algorithm != Some(Method::Gbn) => {
            anyhow::bail!("{flag} applies with {ALGORITHM} gbn")
        }
        _ => Ok(()),
    }
}
