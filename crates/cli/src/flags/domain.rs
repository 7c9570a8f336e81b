//! `stats`' domain: each part from its flag, else from what the file says of its run
//! ([`poisson_io::Provenance`]), else the unit box when every point lies in it, else the
//! points' bounding box with a warning. Points outside the bounds given are an error naming
//! `--bounds`; a radius wider than the domain is said so.

use super::convert::{parse_bounds, polygon_shape};
use super::defs::StatsArgs;
use anyhow::anyhow;
use poisson_core::{Params, ShapeKind, Spacing};
use poisson_io::Provenance;

fn span(b: &[(f64, f64)]) -> String {
    let axes: Vec<String> = b.iter().map(|(lo, hi)| format!("{lo}:{hi}")).collect();
    axes.join(",")
}

/// Whether every axis of `inner` lies in `outer`.
fn holds(outer: &[(f64, f64)], inner: &[(f64, f64)]) -> bool {
    outer.len() == inner.len()
        && outer
            .iter()
            .zip(inner)
            .all(|(o, i)| o.0 <= i.0 && i.1 <= o.1)
}

/// The bounds: `--bounds`, else the file's, else the unit box or the points' box.
fn bounds(
    a: &StatsArgs,
    dim: usize,
    said: Option<&Provenance>,
    points: Option<&[(f64, f64)]>,
) -> anyhow::Result<Vec<(f64, f64)>> {
    if let Some(b) = &a.bounds {
        let b = parse_bounds(b, dim)?;
        if let Some(p) = points.filter(|p| !holds(&b, p)) {
            return Err(anyhow!(
                "--bounds {}: points of {:?} lie outside them (the points span {}); give \
                 bounds that hold every point",
                span(&b),
                a.file,
                span(p)
            ));
        }
        return Ok(b);
    }
    if let Some(b) = said
        .and_then(|s| s.bounds.clone())
        .filter(|b| b.len() == dim)
    {
        if let Some(p) = points.filter(|p| !holds(&b, p)) {
            eprintln!(
                "warning: {:?} says its bounds are {}, but its points span {}; measuring in \
                 the file's bounds (give --bounds to choose)",
                a.file,
                span(&b),
                span(p)
            );
        }
        return Ok(b);
    }
    let unit = vec![(0.0, 1.0); dim];
    match points {
        Some(p) if !holds(&unit, p) => {
            eprintln!(
                "warning: {:?} does not say its bounds and its points lie outside 0:1 \
                 (they span {}); measuring in their bounding box (give --bounds to choose)",
                a.file,
                span(p)
            );
            // A box of no width on an axis (points on a line) has no volume: widen it to
            // the points' widest side, so rho and the coverage stay numbers.
            let widest = p.iter().map(|(lo, hi)| hi - lo).fold(0.0, f64::max);
            let grow = if widest > 0.0 { widest } else { 1.0 };
            Ok(p.iter()
                .map(|&(lo, hi)| if hi > lo { (lo, hi) } else { (lo, lo + grow) })
                .collect())
        }
        _ => Ok(unit),
    }
}

/// The spacing: `--density` or `--radius`, else the file's radius.
fn spacing(a: &StatsArgs, dim: usize, said: Option<&Provenance>) -> anyhow::Result<Spacing> {
    if let Some(d) = a.field.density(dim)? {
        return Ok(Spacing::Field(d));
    }
    let radii = a
        .radius
        .as_ref()
        .map(|r| r.0.clone())
        .or_else(|| said.and_then(|s| s.radius.clone()));
    match radii {
        Some(r) if r.len() > 1 => Ok(Spacing::AxisRadii(r)),
        Some(r) if r.len() == 1 => Ok(Spacing::Radius(r[0])),
        _ => Err(anyhow!(
            "--radius is required: the radius to test against (or --density with --rmin and \
             --rmax); {:?} does not say one",
            a.file
        )),
    }
}

/// `stats`' parameters for a `dim`-dimensional file: each part from its flag, else from what
/// the file says (`said`), else the defaults above. `points`: the points' bounding box.
///
/// # Errors
/// A message naming the flag: bad values, points outside `--bounds`, no radius to test.
pub fn stats_params(
    a: &StatsArgs,
    dim: usize,
    said: Option<&Provenance>,
    points: Option<&[(f64, f64)]>,
) -> anyhow::Result<Params> {
    let bounds = bounds(a, dim, said, points)?;
    let spacing = spacing(a, dim, said)?;
    let shape = match (a.shape, said.and_then(|s| s.shape.as_deref())) {
        (Some(s), _) => s,
        (None, Some(s)) => s.parse().map_err(|e| anyhow!("{:?}: {e}", a.file))?,
        (None, None) => ShapeKind::Box,
    };
    let polygon = a.polygon.clone().or_else(|| {
        said.and_then(|s| s.polygon.clone())
            .filter(|_| a.shape.is_none())
    });
    if shape == ShapeKind::Polygon && polygon.is_none() {
        return Err(anyhow!(
            "--polygon: {:?} was made in a polygon; give --polygon FILE.geojson (or --shape box)",
            a.file
        ));
    }
    let (shape, polygon) = polygon_shape(shape, polygon.as_deref(), dim)?;
    let axes = said.and_then(|s| s.periodic.as_ref());
    let periodic = a.periodic || axes.is_some_and(|p| dim > 0 && p.len() == dim);
    if !a.periodic && axes.is_some_and(|p| !p.is_empty() && p.len() < dim) {
        eprintln!(
            "warning: {:?} is periodic on some axes only ({axes:?}); stats measures every axis \
             or none, and measures it on none (--periodic for all)",
            a.file
        );
    }
    let params = Params::new(dim, spacing)
        .with_shape(shape)
        .with_polygon(polygon)
        .with_bounds(bounds)
        .with_periodic(periodic)
        .with_memory_budget(a.memory_mib.saturating_mul(1 << 20));
    let narrowest = params
        .bounds()
        .iter()
        .map(|(lo, hi)| hi - lo)
        .fold(f64::INFINITY, f64::min);
    if let Some(r) = params.spacing().min_radius().filter(|&r| r > narrowest) {
        eprintln!(
            "warning: the radius {r} is wider than the domain ({}, {narrowest} across at its \
             narrowest): such a set holds a few points, and rho and the coverage say little",
            span(&params.bounds())
        );
    }
    Ok(params)
}
