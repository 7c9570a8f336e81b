//! The output's order and the plotter's page, shared by `generate` and `stipple`: a tour
//! through the points (any format), and SVG dots on a page in layers of size.

use crate::common::write_atomic;
use crate::flags::names::OUT;
use crate::flags::{PlotArgs, SetOrder, user_error};
use anyhow::{Context, Result};
use poisson_core::PointSet;
use poisson_core::tour::{TourOptions, tour};
use poisson_plot::page::{Dot, Plot, banded};

/// The tour through `coords` (`dim` numbers a point) on `threads` threads (0: all).
///
/// # Errors
/// Coordinates that are not finite.
pub fn tour_order(coords: &[f64], dim: usize, threads: usize) -> Result<Vec<usize>> {
    let opts = TourOptions {
        threads,
        ..TourOptions::default()
    };
    tour(coords, dim, &opts).map_err(|e| user_error(&e))
}

/// `set` in the order asked for.
///
/// # Errors
/// As [`tour_order`].
pub fn order_set(order: SetOrder, threads: usize, set: &mut PointSet) -> Result<()> {
    if order == SetOrder::Generated {
        return Ok(());
    }
    let idx = tour_order(&set.coords, set.dim, threads)?;
    set.coords = idx
        .iter()
        .flat_map(|&i| set.coords[i * set.dim..(i + 1) * set.dim].iter().copied())
        .collect();
    Ok(())
}

/// `dots` grouped by layer (in layer order), each layer in the order asked for.
///
/// # Errors
/// As [`tour_order`].
pub fn order_dots(order: SetOrder, threads: usize, dots: &mut Vec<Dot>) -> Result<()> {
    dots.sort_by_key(|d| d.layer);
    if order == SetOrder::Generated {
        return Ok(());
    }
    let mut out = Vec::with_capacity(dots.len());
    for layer in dots.chunk_by(|a, b| a.layer == b.layer) {
        let coords: Vec<f64> = layer.iter().flat_map(|d| [d.x, d.y]).collect();
        out.extend(
            tour_order(&coords, 2, threads)?
                .into_iter()
                .map(|i| layer[i]),
        );
    }
    *dots = out;
    Ok(())
}

/// Something that writes a file's bytes.
type Writes = dyn Fn(&mut dyn std::io::Write) -> Result<()>;

/// Writes `circles` as SVG: on the `--page` when given (dots in layers, the order asked
/// for), else as filled circles over the bounds; to `out` atomically, or stdout.
///
/// # Errors
/// A bad page, margin, pen or layer count; an unwritable output.
pub fn write_svg(
    a: &PlotArgs,
    threads: usize,
    circles: Vec<[f64; 3]>,
    bounds: [(f64, f64); 2],
    dot_scale: f64,
    out: Option<&str>,
) -> Result<()> {
    let page = a.page()?;
    let write: Box<Writes> = match page {
        Some(page) => {
            let scaled: Vec<[f64; 3]> = circles
                .iter()
                .map(|&[x, y, r]| [x, y, r * dot_scale])
                .collect();
            let radii: Vec<f64> = circles.iter().map(|c| c[2]).collect();
            let (mut dots, layers) = banded(&scaled, &radii, a.layers, "radius");
            order_dots(a.order, threads, &mut dots)?;
            let plot = Plot {
                page,
                style: a.style(),
                pen: a.pen_width,
                layers,
            };
            Box::new(move |w| {
                poisson_plot::page::write_plot(&dots, bounds, &plot, w)
                    .context("cannot write the SVG")
            })
        }
        None => {
            let mut order: Vec<usize> = (0..circles.len()).collect();
            if a.order == SetOrder::Tour {
                let coords: Vec<f64> = circles.iter().flat_map(|c| [c[0], c[1]]).collect();
                order = tour_order(&coords, 2, threads)?;
            }
            Box::new(move |w| {
                poisson_plot::svg::write_circles(
                    order.iter().map(|&i| circles[i]),
                    bounds,
                    dot_scale,
                    w,
                )
                .context("cannot write the SVG")
            })
        }
    };
    match out {
        Some(out) => write_atomic(OUT, out, |w| write(w)),
        None => write(&mut std::io::stdout().lock()).context("writing to stdout"),
    }
}
