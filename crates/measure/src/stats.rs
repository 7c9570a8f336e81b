//! Every measure of one point set, in one place: what `poisson-lab stats` prints and the
//! Python package returns.

use crate::cover::{covering_radius_2d, covering_radius_polygon};
use crate::field_stats::FieldStats;
use crate::metrics::{count_close_pairs, coverage, min_distance, rho};
use poisson_core::{Error, Params, PointSet, Result, ShapeKind, Spacing, limits::check_radius};

/// The measures of a set against a radius and a domain.
#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    /// Points.
    pub count: usize,
    /// Dimension.
    pub dim: usize,
    /// The exact minimum distance (toroidal when periodic); `None` below two points.
    pub min_distance: Option<f64>,
    /// Pairs closer than the radius.
    pub pairs_closer_than_radius: u64,
    /// Lagae and Dutre's normalised radius, where the dimension has a known packing.
    pub rho: Option<f64>,
    /// The fraction of random probes farther than the radius from every point.
    pub uncovered_fraction: f64,
    /// Its standard error.
    pub uncovered_std_error: f64,
    /// Probes used.
    pub probes: usize,
    /// The exact covering radius (2D only; `None` elsewhere or where infinite).
    pub covering_radius: Option<f64>,
    /// Whether the 2D set is maximal (covering radius at most the radius).
    pub maximal: Option<bool>,
    /// Under a radius field: how closely the density follows it. Then
    /// `pairs_closer_than_radius` counts pairs closer than the larger of their two radii,
    /// `uncovered_fraction` is the share of probes where one more sample would fit, and
    /// `rho` and the covering radius are `None`.
    pub density: Option<FieldStats>,
}

impl Stats {
    /// The object `poisson-lab stats --json` prints and the Python package returns (non-finite
    /// numbers become null).
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "count": self.count,
            "covering_radius": self.covering_radius,
            "maximal": self.maximal,
            "dim": self.dim,
            "min_distance": self.min_distance,
            "pairs_closer_than_radius": self.pairs_closer_than_radius,
            "rho": self.rho,
            "uncovered_fraction": self.uncovered_fraction,
            "uncovered_std_error": self.uncovered_std_error,
            "probes": self.probes,
            "density_fidelity": self.density.as_ref().map(FieldStats::to_json),
        })
    }
}

/// The parameters are for sets of dimension `dim`.
pub(crate) fn check_dim(params: &Params, dim: usize) -> Result<()> {
    if params.dim() != dim {
        return Err(Error::DimensionMismatch {
            what: "dim",
            expected: dim,
            got: params.dim(),
        });
    }
    Ok(())
}

/// The domain of `params` is valid and its bounds finite and non-empty on every axis.
pub(crate) fn check_domain(params: &Params) -> Result<()> {
    params.validate()?;
    for (axis, &(min, max)) in params.bounds().iter().enumerate() {
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(Error::InvalidBounds { axis, min, max });
        }
    }
    Ok(())
}

/// The one radius a set is measured against. The parameters of a count name none until its
/// run has found it, so they are measured with the spacing the run achieved
/// ([`Spacing::achieved`]).
///
/// # Errors
/// [`Error::Parameter`] (`radius`) for a count's parameters, and [`check_radius`]'s.
pub(crate) fn measured_radius(params: &Params) -> Result<f64> {
    let r = params.radius().ok_or_else(|| {
        Error::parameter_error(
            "radius",
            "is not known before a count's run: measure the set with the spacing the run \
             achieved (Spacing::achieved)",
        )
    })?;
    check_radius(r)?;
    Ok(r)
}

/// Measures `set` against `params.radius` in the domain of `params` (its dimension must be
/// the set's), with `probes` random probes for the coverage.
///
/// # Errors
/// A bad radius or bounds, a periodic domain that is not a box, a dimension mismatch.
pub fn stats(set: &PointSet, params: &Params, probes: usize) -> Result<Stats> {
    if params.partly_periodic() {
        return Err(Error::parameter_error(
            "periodic",
            format!(
                "sets periodic on every axis or on none are measured; axes {:?} of {} are",
                params.periodic_axes(),
                params.dim()
            ),
        ));
    }
    if !params.axis_radii().is_empty() {
        return scaled(set, params, probes);
    }
    let radius = match params.density() {
        None => measured_radius(params)?,
        Some(d) => d.map.r_min,
    };
    let dim = set.dim;
    check_dim(params, dim)?;
    check_domain(params)?;
    let bounds = params.bounds();
    if params.periodic() && params.shape_kind() != ShapeKind::Box {
        return Err(Error::PeriodicNeedsBox { shape: "ball" });
    }
    let periodic = params.periodic().then_some(bounds.as_slice());
    let min_distance = min_distance(&set.coords, dim, periodic);
    if params.density().is_some() {
        let m = crate::field_stats::measure(&set.coords, params, probes)?;
        let u = if m.probes == 0 {
            0.0
        } else {
            m.uncovered as f64 / m.probes as f64
        };
        return Ok(Stats {
            count: set.len(),
            dim,
            min_distance,
            pairs_closer_than_radius: m.pairs,
            rho: None,
            uncovered_fraction: u,
            uncovered_std_error: if m.probes == 0 {
                0.0
            } else {
                (u * (1.0 - u) / m.probes as f64).sqrt()
            },
            probes: m.probes,
            covering_radius: None,
            maximal: None,
            density: Some(m.field),
        });
    }
    let pairs = count_close_pairs(&set.coords, dim, radius, periodic);
    let rho = rho(radius, set.len(), params.volume(), dim);
    let cov = coverage(
        &set.coords,
        dim,
        radius,
        &bounds,
        params.periodic(),
        &|p| params.contains(p),
        probes,
        0x5eed,
    );
    // In 2D the covering radius is exact: the set is maximal when it is <= r.
    let cover = if let (ShapeKind::Polygon, Some(poly)) = (params.shape_kind(), params.polygon()) {
        Some(covering_radius_polygon(&set.coords, poly)?)
    } else if dim == 2 {
        Some(covering_radius_2d(
            &set.coords,
            &params.shape::<2>()?,
            [params.periodic(); 2],
        )?)
    } else {
        None
    };
    Ok(Stats {
        count: set.len(),
        dim,
        min_distance,
        pairs_closer_than_radius: pairs,
        rho,
        uncovered_fraction: cov.uncovered,
        uncovered_std_error: cov.std_error,
        probes: cov.probes,
        covering_radius: cover.filter(|c| c.is_finite()),
        maximal: cover.map(|c| c <= radius),
        density: None,
    })
}

/// The radius on every axis once each coordinate is divided by its axis's radius.
const STRETCHED_RADIUS: f64 = 1.0;

/// [`stats`] with per-axis radii: every measure in the space where each coordinate is
/// divided by its axis's radius (the radius there is 1, `min_distance` is in those units).
fn scaled(set: &PointSet, params: &Params, probes: usize) -> Result<Stats> {
    let radii = params.axis_radii();
    if radii.len() != set.dim {
        return Err(Error::parameter_error(
            "radius",
            format!(
                "got {} per-axis radii for {} dimensions; give one per axis (or one for all)",
                radii.len(),
                set.dim
            ),
        ));
    }
    for (i, &r) in radii.iter().enumerate() {
        check_radius(r).map_err(|_| {
            Error::parameter_error(
                "radius",
                format!("axis {i} radius must be positive and finite, got {r}"),
            )
        })?;
    }
    if params.shape_kind() != ShapeKind::Box || params.density().is_some() {
        return Err(Error::parameter_error(
            "radius",
            "per-axis radii are measured over a box without a density",
        ));
    }
    let coords = set
        .coords
        .iter()
        .enumerate()
        .map(|(j, x)| x / radii[j % set.dim])
        .collect();
    let bounds = params
        .bounds()
        .iter()
        .zip(radii)
        .map(|(&(lo, hi), r)| (lo / r, hi / r))
        .collect();
    // The stretched set keeps the parameters, now at radius 1 on every axis.
    let inner = params
        .clone()
        .with_spacing(Spacing::Radius(STRETCHED_RADIUS))
        .with_bounds(bounds);
    stats(&PointSet::new(set.dim, coords)?, &inner, probes)
}
