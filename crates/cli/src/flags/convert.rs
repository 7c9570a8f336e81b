//! The conversion: flags become library values (`Params`, bounds, point files, polygons).

use super::defs::SampleArgs;
use anyhow::anyhow;
use poisson_core::{Params, ShapeKind, Spacing};

/// Parses `MIN:MAX[,MIN:MAX...]`; one pair is repeated for every axis.
///
/// # Errors
/// A message naming `--bounds`, the bad part and the expected form.
pub fn parse_bounds(s: &str, dim: usize) -> anyhow::Result<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for part in s.split(',') {
        let (a, b) = part
            .split_once(':')
            .ok_or_else(|| anyhow!("--bounds: expected MIN:MAX, got {part:?}"))?;
        let parse = |x: &str| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| anyhow!("--bounds: {x:?} is not a number (in {part:?})"))
        };
        out.push((parse(a)?, parse(b)?));
    }
    if out.len() == 1 && dim > 1 {
        out = vec![out[0]; dim];
    }
    if out.len() != dim {
        return Err(anyhow!(
            "--bounds: got {} MIN:MAX pairs for --dim {dim}; give one per axis (or one for all)",
            out.len()
        ));
    }
    Ok(out)
}

/// The spacing the flags ask for in `dim` dimensions (one of `--density`, `--radius`,
/// `--count`), and the `--count` given beside another spacing.
///
/// # Errors
/// A bad `--count` or `--density`, or no spacing at all.
pub fn spacing(a: &SampleArgs, dim: usize) -> anyhow::Result<(Spacing, Option<usize>)> {
    let density = a.field.density(dim)?;
    let count = match a.count {
        Some(n) if n < 1 => {
            return Err(anyhow!(
                "--count must be a whole number of samples, at least 1, got {n}"
            ));
        }
        Some(n) => Some(usize::try_from(n).map_err(|_| anyhow!("--count: {n} is too large"))?),
        None => None,
    };
    let spacing = match (density, &a.radius, count) {
        (Some(d), _, _) => Spacing::Field(d),
        (None, Some(r), _) if r.0.len() > 1 => Spacing::AxisRadii(r.0.clone()),
        (None, Some(r), _) => Spacing::Radius(r.smallest()),
        (None, None, Some(n)) => Spacing::Count(n),
        (None, None, None) => {
            return Err(anyhow!(
                "--radius is required: the minimum distance between samples, a \
                        number > 0 (or --count N, or --density with --rmin and --rmax)"
            ));
        }
    };
    Ok((spacing, count))
}

/// The core parameters of the sampling flags (`SampleArgs`): the spacing through
/// [`Params::new`], then every other flag.
///
/// # Errors
/// A bad `--bounds`.
pub fn sample_params(a: &SampleArgs) -> anyhow::Result<Params> {
    let bounds = match &a.bounds {
        Some(b) => parse_bounds(b, a.dim)?,
        None => Vec::new(),
    };
    let classes = a.classes.classes(a.dim)?;
    let (spacing, count) = match &classes {
        Some(c) => {
            if a.radius.is_some() || a.count.is_some() || a.field.density.is_some() {
                return Err(anyhow!(
                    "--classes sets each class's radius: give --class-count or \
                     --class-density in place of --count, --radius or --density"
                ));
            }
            let least = c.radii().iter().copied().fold(f64::INFINITY, f64::min);
            (Spacing::Radius(least), None)
        }
        None => spacing(a, a.dim)?,
    };
    let initial = match &a.start.initial {
        // With classes, the file's class column gives each point's class.
        Some(_) if classes.is_some() => None,
        Some(file) => Some(read_points("--initial", file)?),
        None => None,
    };
    let classes = match (classes, &a.start.initial) {
        (Some(c), Some(file)) => Some(
            c.with_initial(super::classes::read_placed(file)?)
                .map_err(|e| anyhow!(super::names::message(&e)))?,
        ),
        (c, _) => c,
    };
    let (shape, polygon) = polygon_shape(a.shape, a.polygon.as_deref(), a.dim)?;
    let mut p = Params::new(a.dim, spacing);
    if let (Some(n), None) = (count, p.count()) {
        // A count over per-axis radii or a field: their shape kept, the scale searched.
        p = p.with_count(n);
    }
    if let Some(a) = a.algorithm.and_then(super::Method::sampler) {
        p = p.with_algorithm(a);
    }
    p = p
        .with_k(a.k.unwrap_or(poisson_core::limits::DEFAULT_K))
        .with_seed(a.seed)
        .with_shape(shape)
        .with_bounds(bounds)
        .with_memory_budget(a.memory_mib.saturating_mul(1 << 20))
        .with_threads(a.threads)
        .with_tile_size(a.tile_size)
        .with_progressive(a.start.progressive)
        .with_initial(initial)
        .with_polygon(polygon);
    p = match &a.periodic {
        None => p,
        Some(super::values::Periodic::All) => p.with_periodic(true),
        Some(super::values::Periodic::Axes(axes)) => p.with_periodic_axes(axes.clone()),
    };
    if let Some(c) = classes {
        p = p.with_classes(c);
    }
    Ok(p.with_stable(a.classes.stable))
}

/// Reads a point file (CSV, JSON or .npy, by extension or by sniffing) for `flag`.
///
/// # Errors
/// A message naming `flag` and the file: unreadable or not a point file.
pub fn read_points(flag: &str, file: &str) -> anyhow::Result<poisson_core::PointSet> {
    let bytes = std::fs::read(file).map_err(|e| anyhow!("{flag} {file:?}: cannot read: {e}"))?;
    poisson_io::read(&bytes, poisson_io::Format::from_path(file))
        .map_err(|e| anyhow!("{flag} {file:?}: {e}"))
}

/// The shape and its polygon: `--polygon FILE` implies `--shape polygon`, which needs it.
///
/// # Errors
/// A message naming `--polygon` and the file: unreadable, malformed, degenerate, or not 2D.
pub fn polygon_shape(
    shape: ShapeKind,
    file: Option<&str>,
    dim: usize,
) -> anyhow::Result<(ShapeKind, Option<std::sync::Arc<poisson_core::Polygon>>)> {
    let Some(file) = file else {
        if shape == ShapeKind::Polygon {
            return Err(anyhow!("--shape polygon needs --polygon FILE.geojson"));
        }
        return Ok((shape, None));
    };
    if !matches!(shape, ShapeKind::Polygon | ShapeKind::Box) {
        return Err(anyhow!(
            "--polygon: the shape is the polygon, not --shape {shape:?}"
        ));
    }
    if dim != 2 {
        return Err(anyhow!(
            "--polygon {file:?}: polygons are 2D, got --dim {dim}"
        ));
    }
    let text = std::fs::read_to_string(file)
        .map_err(|e| anyhow!("--polygon {file:?}: cannot read: {e}"))?;
    let poly = poisson_io::read_geojson(&text).map_err(|e| {
        anyhow!(
            "--polygon {file:?}: {}",
            e.to_string().trim_start_matches("polygon ")
        )
    })?;
    Ok((ShapeKind::Polygon, Some(std::sync::Arc::new(poly))))
}
