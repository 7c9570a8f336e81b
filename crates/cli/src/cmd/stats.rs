//! `stats`: count, exact minimum distance, close pairs, rho, coverage and (2D) the exact
//! covering radius of any point file.

use crate::args::{StatsArgs, parse_bounds};
use crate::common::{check_radius, fmt_opt};
use crate::flags::user_error;
use anyhow::{Context, Result, anyhow, bail};
use poisson_core::{Params, ShapeKind, io, rho};

/// Measures a point file.
///
/// # Errors
/// Bad parameters, an unreadable file.
pub fn run(a: &StatsArgs) -> Result<()> {
    check_radius(a.radius)?;
    let bytes = std::fs::read(&a.file).with_context(|| format!("cannot read {:?}", a.file))?;
    let set = io::read(&bytes, io::Format::from_path(&a.file))
        .map_err(|e| anyhow!("{:?}: {e}", a.file))?;
    let dim = set.dim;
    let bounds = match &a.bounds {
        Some(b) => parse_bounds(b, dim).map_err(|e| anyhow!(e))?,
        None => vec![(0.0, 1.0); dim],
    };
    for (axis, &(lo, hi)) in bounds.iter().enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            bail!("--bounds: axis {axis} must be finite with min < max, got {lo}:{hi}");
        }
    }
    let params = Params {
        dim,
        radius: a.radius,
        shape: a.shape,
        bounds: bounds.clone(),
        periodic: a.periodic,
        ..Params::default()
    };
    let periodic = a.periodic.then_some(bounds.as_slice());
    if a.periodic && a.shape != ShapeKind::Box {
        bail!("--periodic: periodic boundaries need a box domain");
    }
    let min = poisson_core::min_distance(&set.coords, dim, periodic);
    let close = poisson_core::count_close_pairs(&set.coords, dim, a.radius, periodic);
    let rho = rho(params.radius, set.len(), params.volume(), dim);
    let cov = poisson_core::coverage(
        &set.coords,
        dim,
        a.radius,
        &bounds,
        a.periodic,
        &|p| params.contains(p),
        a.probes,
        0x5eed,
    );
    // In 2D the covering radius is exact: the set is maximal when it is <= r.
    let cover = if dim == 2 {
        let shape = params.shape::<2>().map_err(|e| user_error(&e))?;
        Some(poisson_core::covering_radius_2d(
            &set.coords,
            &shape,
            [a.periodic; 2],
        )?)
    } else {
        None
    };
    if a.json {
        let v = serde_json::json!({
            "count": set.len(),
            "covering_radius": cover.filter(|c| c.is_finite()),
            "maximal": cover.map(|c| c <= a.radius),
            "dim": dim,
            "min_distance": min,
            "pairs_closer_than_radius": close,
            "rho": rho,
            "uncovered_fraction": cov.uncovered,
            "uncovered_std_error": cov.std_error,
            "probes": cov.probes,
        });
        println!("{v}");
    } else {
        println!("count: {}", set.len());
        println!("dim: {dim}");
        println!(
            "min_distance: {}",
            min.map_or_else(|| "n/a (fewer than 2 points)".into(), |m| format!("{m}"))
        );
        println!("pairs_closer_than_radius: {close}");
        println!("rho: {}", fmt_opt(rho));
        println!(
            "uncovered_fraction: {:.6} (+/- {:.6}, {} probes)",
            cov.uncovered, cov.std_error, cov.probes
        );
        if let Some(c) = cover {
            let verdict = if c <= a.radius {
                "maximal"
            } else {
                "not maximal"
            };
            println!("covering_radius: {c} ({verdict}: exact, 2D)");
        }
    }
    Ok(())
}
