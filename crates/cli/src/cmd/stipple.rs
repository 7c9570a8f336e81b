//! `stipple`: a picture's tone as exactly N dots, written as points or as SVG (on a
//! plotter's page, dots sized and layered by tone, in a tour's order).

use crate::common::{check_out_dir, write_atomic};
use crate::flags::names::{COUNT, DOT_SIZE, FORMAT, OUT};
use crate::flags::{OutFormat, StippleArgs, StippleMethod, user_error};
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::PointSet;
use poisson_plot::page::{Page, Plot, fit};
use poisson_relax::stipple::{Stipple, stipple};
use std::time::Instant;

/// Runs `stipple`.
///
/// # Errors
/// An unreadable picture, bad counts, sizes, pages or bounds; an unwritable output.
pub fn run(a: &StippleArgs) -> Result<()> {
    if let Some(out) = &a.out {
        check_out_dir(OUT, out)?;
    }
    let count = usize::try_from(a.count)
        .ok()
        .filter(|&n| n > 0)
        .ok_or_else(|| anyhow!("{COUNT} must be at least 1, got {}", a.count))?;
    let format = a
        .format
        .or_else(|| a.out.as_deref().and_then(OutFormat::from_path))
        .unwrap_or(OutFormat::Points(poisson_io::Format::Csv));
    if format == OutFormat::Ply {
        bail!("{FORMAT} ply writes sets on a mesh; stipples are 2D (csv, json, npy or svg)");
    }
    let page = a.plot.page()?;
    let sizes = a.dot_size.as_deref().map(dot_sizes).transpose()?;
    let luma = crate::flags::picture_file("IMAGE", &a.image)?;
    let bounds = match &a.bounds {
        Some(b) => {
            let b = crate::flags::parse_bounds(b, 2)?;
            [b[0], b[1]]
        }
        None => {
            let (w, h) = (luma.width() as f64, luma.height() as f64);
            [(0.0, w / w.max(h)), (0.0, h / w.max(h))]
        }
    };
    let opts = Stipple {
        count,
        iterations: if a.method == StippleMethod::Curve {
            0
        } else {
            a.iterations
        },
        gamma: a.gamma,
        threads: a.threads,
        capacity: a.method == StippleMethod::Capacity,
    };
    let t = Instant::now();
    let got = stipple(&luma, bounds, &opts).map_err(|e| match e.parameter() {
        Some("image") => anyhow!("IMAGE {:?}: {e}", a.image),
        _ => user_error(&e),
    })?;
    let secs = t.elapsed().as_secs_f64();
    match format {
        OutFormat::Svg => {
            let (x, y) = (bounds[0].1 - bounds[0].0, bounds[1].1 - bounds[1].0);
            // Output units (mm on a page, else the 1000-unit canvas) a unit of the bounds.
            let per_unit = match &page {
                Some(p) => fit(p, bounds).0,
                None => 1000.0 / x.max(y),
            };
            let (lo, hi) = sizes.unwrap_or(match page {
                Some(_) => (a.plot.pen_width, a.plot.pen_width),
                None => {
                    let d = 0.6 * (x * y / count as f64).sqrt() * per_unit;
                    (d, d)
                }
            });
            let circles: Vec<[f64; 3]> = got
                .points
                .chunks_exact(2)
                .zip(&got.tone)
                .map(|(p, &t)| [p[0], p[1], (lo + (hi - lo) * t) / 2.0 / per_unit])
                .collect();
            write(a, page, circles, &got.tone, bounds)?;
        }
        OutFormat::Points(f) => {
            let mut set = PointSet {
                dim: 2,
                coords: got.points.clone(),
            };
            super::plot::order_set(a.plot.order, a.threads, &mut set)?;
            let write = |w: &mut dyn std::io::Write| {
                poisson_io::write(&set, f, w).map_err(anyhow::Error::from)
            };
            match &a.out {
                Some(out) => write_atomic(OUT, out, write)?,
                None => write(&mut std::io::stdout().lock()).context("writing to stdout")?,
            }
        }
        OutFormat::Ply => unreachable!("refused above"),
    }
    let dev = &got.deviation;
    eprintln!(
        "stippled {count} dots from a {}x{} picture in {secs:.3} s ({} iterations, {}x{} \
         samples a pixel), capacity deviation {:.4} -> {:.4}",
        luma.width(),
        luma.height(),
        opts.iterations,
        got.supersample,
        got.supersample,
        dev[0],
        dev[dev.len() - 1]
    );
    Ok(())
}

/// The SVG: on the page (layers by tone), or circles over the bounds.
fn write(
    a: &StippleArgs,
    page: Option<Page>,
    circles: Vec<[f64; 3]>,
    tone: &[f64],
    bounds: [(f64, f64); 2],
) -> Result<()> {
    let Some(page) = page else {
        return super::plot::write_svg(&a.plot, a.threads, circles, bounds, 1.0, a.out.as_deref());
    };
    let (mut dots, layers) = poisson_plot::page::banded(&circles, tone, a.plot.layers, "tone");
    super::plot::order_dots(a.plot.order, a.threads, &mut dots)?;
    let plot = Plot {
        page,
        style: a.plot.style(),
        pen: a.plot.pen_width,
        layers,
    };
    let write = |w: &mut dyn std::io::Write| {
        poisson_plot::page::write_plot(&dots, bounds, &plot, w).context("cannot write the SVG")
    };
    match &a.out {
        Some(out) => write_atomic(OUT, out, write),
        None => write(&mut std::io::stdout().lock()).context("writing to stdout"),
    }
}

/// `MIN:MAX` dot diameters, finite, `0 <= MIN <= MAX`, MAX > 0.
fn dot_sizes(s: &str) -> Result<(f64, f64)> {
    let bad = || anyhow!("{DOT_SIZE} must be MIN:MAX with 0 <= MIN <= MAX and MAX > 0, got {s:?}");
    let (lo, hi) = s.split_once(':').ok_or_else(bad)?;
    let (lo, hi) = (
        lo.trim().parse::<f64>().map_err(|_| bad())?,
        hi.trim().parse::<f64>().map_err(|_| bad())?,
    );
    if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo <= hi && hi > 0.0) {
        return Err(bad());
    }
    Ok((lo, hi))
}
