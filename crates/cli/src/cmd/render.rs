//! `render`: a set (generated or read) to PNG on the GPU, with its periodogram and radial
//! profile.

use crate::common::{
    check_out_dir, check_radius, open_gpu, render_options, save_png, timed, timed_achieved,
};
use crate::flags::names::{AXES, INPUT, MESH, OUT, RADIAL, SETS, SPECTRUM};
use crate::flags::user_error;
use crate::flags::{RenderArgs, parse_bounds};
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::{Params, PointSet, ShapeKind, Spacing};
use poisson_gpu::spectrum::analyse;
use poisson_gpu::{PointRenderer, View, project};
use poisson_io as io;
use poisson_measure::psa::{Domain, Request};
use std::time::Instant;

/// The bounds of a read set: its bounding box, or 0:1 on an axis where it has no extent.
fn data_bounds(set: &PointSet) -> Vec<(f64, f64)> {
    set.bounding_box()
        .into_iter()
        .map(|(lo, hi)| {
            if lo.is_finite() && hi > lo {
                (lo, hi)
            } else {
                (0.0, 1.0)
            }
        })
        .collect()
}

/// A read set, its bounds (`--bounds`, or the data's), the radius its disks and grid take
/// (`--radius`, a field's r_min, or the set's minimum distance) and, under `--density`, the
/// field's parameters.
fn read_input(a: &RenderArgs, file: &str) -> Result<Input> {
    let bytes = std::fs::read(file).with_context(|| format!("{INPUT} {file:?}: cannot read"))?;
    let set = io::read(&bytes, io::Format::from_path(file))
        .map_err(|e| anyhow!("{INPUT} {file:?}: {e}"))?;
    let bounds = match &a.sample.bounds {
        Some(b) => parse_bounds(b, set.dim)?,
        None => data_bounds(&set),
    };
    let density = a.sample.field.density(set.dim)?;
    let radius = match (
        &density,
        a.sample.radius.as_ref().map(crate::flags::Radii::smallest),
    ) {
        (Some(d), _) => d.map.r_min,
        (None, Some(r)) => {
            check_radius(r)?;
            r
        }
        (None, None) => poisson_measure::min_distance(&set.coords, set.dim, None).unwrap_or(0.01),
    };
    // A field's parameters hold its r_min as their radius, the radius above.
    let field =
        density.map(|d| Params::new(set.dim, Spacing::Field(d)).with_bounds(bounds.clone()));
    Ok((set, bounds, radius, field))
}

/// A generated set with its bounds, the radius it achieved and its parameters.
fn generate(a: &RenderArgs) -> Result<Input> {
    let params = crate::flags::sample_params(&a.sample)?;
    let (i, j) = a.axes;
    if params.dim() > 1 && (i >= params.dim() || j >= params.dim() || i == j) {
        bail!(
            "{AXES} must be two different axes below {}, got {i},{j}",
            params.dim()
        );
    }
    // Under --count, disks and the grid take the radius the search achieved.
    let (set, params, secs) = timed_achieved(&params)?;
    eprintln!("generated {} samples in {secs:.4} s", set.len());
    // The achieved spacing names its radius: a count's is the one its run found.
    let radius = params.radius().unwrap_or_default();
    Ok((set, params.bounds(), radius, Some(params)))
}

/// What is drawn: the set, its bounds, the radius of its disks, its parameters.
type Input = (PointSet, Vec<(f64, f64)>, f64, Option<Params>);

/// Renders a set and, when asked, its spectrum.
///
/// # Errors
/// Bad options, unreadable input, unwritable outputs, no adapter.
pub fn run(a: &RenderArgs) -> Result<()> {
    for (flag, path) in [
        (OUT, Some(&a.out)),
        (SPECTRUM, a.spectrum.as_ref()),
        (RADIAL, a.radial.as_ref()),
    ] {
        if let Some(p) = path {
            check_out_dir(flag, p)?;
        }
    }
    if a.sets == 0 {
        bail!("{SETS} must be at least 1, got 0");
    }
    let wants_spectrum = a.spectrum.is_some() || a.radial.is_some();
    if wants_spectrum {
        poisson_measure::spectrum::check_size(a.frequencies).map_err(|e| user_error(&e))?;
    }
    let gpu = open_gpu(a.draw.adapter.as_deref())?;
    if let Some(mesh) = &a.mesh {
        if wants_spectrum {
            bail!("{SPECTRUM} and {RADIAL} analyse 2D sets, not a set on {MESH}");
        }
        return super::mesh::render(a, &gpu, mesh);
    }
    let (set, bounds, radius, params) = match &a.input {
        Some(file) => read_input(a, file)?,
        None => generate(a)?,
    };
    let points = project(&set, a.axes).map_err(|e| user_error(&e))?;
    let (i, j) = if set.dim == 1 { (0, 0) } else { a.axes };
    let (lo, hi) = (
        [bounds[i].0, if set.dim == 1 { 0.0 } else { bounds[j].0 }],
        [bounds[i].1, if set.dim == 1 { 1.0 } else { bounds[j].1 }],
    );
    let view = View::fit(lo, hi, a.draw.size.0, a.draw.size.1, 0.02);
    let mut opts = render_options(&a.draw, radius);
    opts.by_order = a.order;
    if a.grid {
        opts.grid = Some(radius / (set.dim as f64).sqrt());
        opts.grid_origin = lo;
    }
    // Under a radius field, disks are drawn at their own radius (stipples).
    let scales: Vec<f32> = match &params {
        Some(p) if p.density().is_some() && opts.style == poisson_gpu::Style::Disks => set
            .iter()
            .map(|x| (p.radius_at(x).unwrap_or(radius) / radius) as f32)
            .collect(),
        _ => Vec::new(),
    };
    let t = Instant::now();
    let img = PointRenderer::render_scaled(&gpu, &points, &scales, &view, &opts)
        .map_err(|e| user_error(&e))?;
    save_png(OUT, &a.out, &img)?;
    eprintln!(
        "rendered {} points to {} ({}x{}) in {:.3} s on {}",
        points.len(),
        a.out,
        img.width(),
        img.height(),
        t.elapsed().as_secs_f64(),
        poisson_gpu::adapter_summary(&gpu.info)
    );
    if wants_spectrum {
        spectrum(a, &gpu, points, params.as_ref(), (lo, hi), radius)?;
    }
    Ok(())
}

/// The spectrum of the drawn set (and, for a generated one, of `--sets - 1` more seeds) as
/// `spectrum` analyses it, written to `--spectrum` and `--radial`.
fn spectrum(
    a: &RenderArgs,
    gpu: &poisson_gpu::Gpu,
    points: Vec<[f64; 2]>,
    params: Option<&Params>,
    (lo, hi): ([f64; 2], [f64; 2]),
    radius: f64,
) -> Result<()> {
    // The same analysis as `spectrum`: crops inside a bounded domain under a Hann
    // window, a small periodic box whole.
    let n = points.len();
    let mut sets = vec![points];
    if let Some(params) = params.filter(|_| a.input.is_none()) {
        for m in 1..a.sets {
            let mut p = params.clone();
            p = p.with_seed(params.seed().wrapping_add(m as u64));
            let (s, _) = timed(&p)?;
            sets.push(project(&s, a.axes).map_err(|e| user_error(&e))?);
        }
    }
    let request = Request {
        domain: Domain {
            bounds: [(lo[0], hi[0]), (lo[1], hi[1])],
            disk: a.sample.shape == ShapeKind::Ball,
            periodic: crate::flags::Periodic::on_plane(
                a.sample.periodic.as_ref(),
                a.axes.0,
                a.axes.1,
            )?,
        },
        radius: Some(radius),
        frequencies: Some(a.frequencies),
    };
    let t = Instant::now();
    let an =
        analyse(&sets, &request, (!a.cpu_spectrum).then_some(gpu)).map_err(|e| user_error(&e))?;
    eprintln!(
        "spectrum of {} set(s), {}x{} frequencies in {:.3} s on the {}",
        sets.len(),
        a.frequencies,
        a.frequencies,
        t.elapsed().as_secs_f64(),
        if a.cpu_spectrum { "CPU" } else { "GPU" }
    );
    if let Some(path) = &a.spectrum {
        save_png(SPECTRUM, path, &an.image())?;
    }
    if let Some(path) = &a.radial {
        let title = format!(
            "radial power of {} point(s), {} set(s), {} square(s)",
            n,
            sets.len(),
            an.squares
        );
        let chart = poisson_plot::chart::spectrum_chart(
            &an.frequencies,
            &an.radial,
            an.effective_nyquist,
            radius,
            &title,
        );
        save_png(RADIAL, path, &chart.render(640, 320))?;
    }
    Ok(())
}
