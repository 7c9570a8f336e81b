//! `generate`: the Python arguments become core [`Params`], as the CLI's flags do in
//! `poisson_cli::flags::convert` (the same spacing rules, so the same options give the same
//! points), then one run on the CPU or the GPU.

use crate::bridge::{aligned, array, cancellable, value_error};
use numpy::{PyArray2, PyReadonlyArray2, PyReadonlyArray3};
use poisson_core::field::{Density, DensitySource, Luma, RadiusMap};
use poisson_core::{Algorithm, Params, PointSet, ShapeKind, Spacing};
use poisson_run::{Device, Run, RunError};
use pyo3::prelude::*;
use std::sync::Arc;

/// The keyword arguments that describe a set, as the Python layer passes them: one dict
/// with every key present (`None` where not given), the domain and the field in dicts of
/// their own.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub(crate) struct Spec {
    /// Dimension.
    pub(crate) dim: usize,
    /// One minimum distance.
    radius: Option<f64>,
    /// One minimum distance per axis.
    axis_radii: Option<Vec<f64>>,
    /// Exactly this many samples.
    count: Option<usize>,
    /// Candidates per active sample.
    k: usize,
    /// Seed.
    seed: u64,
    /// The candidate scheme's name.
    algorithm: Option<String>,
    /// Prefix-spread order.
    progressive: bool,
    /// A locally stable set (the multi-class sampler's one class).
    stable: bool,
    /// Threads (0: every core).
    threads: usize,
    /// Expected samples per tile of a tiled run (`None`: the core's default).
    tile_size: Option<usize>,
    /// Where the samples go.
    domain: DomainArgs,
    /// A radius field in place of the radius.
    field: FieldArgs,
}

/// The domain's keyword arguments.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub(crate) struct DomainArgs {
    /// `box`, `ball` or `polygon`.
    shape: String,
    /// `(min, max)` per axis.
    bounds: Option<Vec<(f64, f64)>>,
    /// The periodic axes, numbered from 0.
    periodic: Vec<usize>,
    /// GeoJSON text of the polygon domain.
    polygon: Option<String>,
}

/// The radius field's keyword arguments (the picture itself comes as an array).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub(crate) struct FieldArgs {
    /// A gradient field along this axis (`density="gradient:AXIS"`).
    gradient: Option<usize>,
    /// The radius where the field's value is 0.
    rmin: Option<f64>,
    /// The radius where the field's value is 1.
    rmax: Option<f64>,
    /// The exponent on the field's value.
    gamma: f64,
    /// Use `1 - v`.
    invert: bool,
}

/// The set `spec` describes, with a picture's values (`density`, row 0 at the top, in
/// `[0, 1]`) and points already placed (`initial`).
pub(crate) fn params(
    spec: &Spec,
    density: Option<&PyReadonlyArray2<'_, f64>>,
    initial: Option<&PyReadonlyArray2<'_, f64>>,
) -> PyResult<Params> {
    let spacing = spacing(spec, density)?;
    described(spec, spacing, initial)
}

/// The radius map of `spec`'s `rmin`, `rmax`, `gamma` and `invert`: a density's, and the
/// densities a mesh takes outside `Spacing` (curvature, a picture through the UVs).
pub(crate) fn radius_map(spec: &Spec) -> PyResult<RadiusMap> {
    let (Some(r_min), Some(r_max)) = (spec.field.rmin, spec.field.rmax) else {
        return Err(value_error(
            "density needs rmin and rmax: the radii where the field's value is 0 and 1",
        ));
    };
    let map = RadiusMap {
        r_min,
        r_max,
        gamma: spec.field.gamma,
        invert: spec.field.invert,
    };
    map.validate().map_err(|e| {
        value_error(
            e.to_string()
                .replace("r_min", "rmin")
                .replace("r_max", "rmax"),
        )
    })?;
    Ok(map)
}

/// The spacing `spec` names of its own, if it names one (a field aside).
pub(crate) fn spacing_of(spec: &Spec) -> Option<Spacing> {
    spacing(spec, None).ok()
}

/// Whether `spec` names a spacing of its own (a radius, per-axis radii or a count).
pub(crate) fn names_a_spacing(spec: &Spec) -> bool {
    spec.radius.is_some() || spec.axis_radii.is_some() || spec.count.is_some()
}

/// The spacing of `spec`, by the CLI's rule (a field, else per-axis radii, else a radius,
/// else a count; a count over per-axis radii or a field keeps their form).
fn spacing(spec: &Spec, density: Option<&PyReadonlyArray2<'_, f64>>) -> PyResult<Spacing> {
    if spec.count.is_some() && (spec.radius.is_some() || spec.axis_radii.is_some()) {
        return Err(value_error("count and radius are exclusive: give one"));
    }
    let field = field(spec, density)?;
    let spacing = match (field, &spec.axis_radii, spec.radius, spec.count) {
        (Some(d), _, _, _) => Spacing::Field(d),
        (None, Some(v), _, _) => Spacing::AxisRadii(v.clone()),
        (None, None, Some(r), _) => Spacing::Radius(r),
        (None, None, None, Some(n)) => Spacing::Count(n),
        (None, None, None, None) => {
            return Err(value_error(
                "radius is required: the minimum distance, a number > 0 (or count, or density \
                 with rmin and rmax)",
            ));
        }
    };
    // A count over per-axis radii or a field: their shape kept, the scale searched.
    Ok(match spec.count {
        Some(n) if spacing.count().is_none() => spacing.counted(n),
        _ => spacing,
    })
}

/// The description of `spec`'s run with this `spacing`: the one builder every Python entry
/// (`generate`, `dask.generate`, `sample_mesh`) forwards to.
pub(crate) fn described(
    spec: &Spec,
    spacing: Spacing,
    initial: Option<&PyReadonlyArray2<'_, f64>>,
) -> PyResult<Params> {
    let mut p = Params::new(spec.dim, spacing);
    if let Some(a) = &spec.algorithm {
        p = p.with_algorithm(a.parse::<Algorithm>().map_err(value_error)?);
    }
    p = p.with_shape(
        spec.domain
            .shape
            .parse::<ShapeKind>()
            .map_err(value_error)?,
    );
    if let Some(text) = &spec.domain.polygon {
        if !matches!(p.shape_kind(), ShapeKind::Box | ShapeKind::Polygon) {
            return Err(value_error(format!(
                "polygon: the shape is the polygon, not shape {:?}",
                spec.domain.shape
            )));
        }
        if spec.dim != 2 {
            return Err(value_error(format!(
                "polygon: polygons are 2D, got dim {}",
                spec.dim
            )));
        }
        let poly = poisson_io::read_geojson(text).map_err(|e| {
            value_error(format!(
                "polygon: {}",
                e.to_string().trim_start_matches("polygon ")
            ))
        })?;
        p = p
            .with_shape(ShapeKind::Polygon)
            .with_polygon(Some(Arc::new(poly)));
    } else if p.shape_kind() == ShapeKind::Polygon {
        return Err(value_error(
            "shape \"polygon\" needs polygon= (a GeoJSON mapping)",
        ));
    }
    p = p
        .with_k(spec.k)
        .with_seed(spec.seed)
        .with_bounds(spec.domain.bounds.clone().unwrap_or_default())
        .with_periodic_axes(spec.domain.periodic.clone())
        .with_progressive(spec.progressive)
        .with_stable(spec.stable)
        .with_threads(spec.threads);
    if let Some(t) = spec.tile_size {
        p = p.with_tile_size(t);
    }
    p = p.with_initial(initial.map(points).transpose()?);
    p.validate().map_err(value_error)?;
    Ok(p)
}

/// The radius field of `spec`: a picture or a gradient mapped through `rmin..rmax`.
fn field(spec: &Spec, density: Option<&PyReadonlyArray2<'_, f64>>) -> PyResult<Option<Density>> {
    let source = match (density, spec.field.gradient) {
        (None, None) => return Ok(None),
        (Some(values), _) => {
            if spec.dim != 2 {
                return Err(value_error(format!(
                    "density: a picture (or a callable) sets the density in 2D only, got dim \
                     {}; use density=\"gradient:AXIS\" in other dimensions",
                    spec.dim
                )));
            }
            let values = aligned(values)?;
            let a = values.as_array();
            let (h, w) = a.dim();
            let luma = Luma::new(w, h, a.iter().copied().collect())
                .map_err(|e| value_error(format!("density: {e}")))?;
            DensitySource::Image(Arc::new(luma))
        }
        (None, Some(axis)) => {
            if axis >= spec.dim {
                return Err(value_error(format!(
                    "density: the gradient axis must be below dim {}, got {axis}",
                    spec.dim
                )));
            }
            DensitySource::Gradient { axis }
        }
    };
    if spec.radius.is_some() || spec.axis_radii.is_some() {
        return Err(value_error(
            "density and radius are exclusive: the field gives the radius (give rmin and rmax)",
        ));
    }
    let map = radius_map(spec)?;
    Ok(Some(Density { source, map }))
}

/// Flat row-major coordinates of an `(n, d)` array.
pub(crate) fn points(a: &PyReadonlyArray2<'_, f64>) -> PyResult<PointSet> {
    let a = aligned(a)?;
    let a = a.as_array();
    let coords: Vec<f64> = match a.as_slice() {
        Some(s) => s.to_vec(),
        None => a.iter().copied().collect(),
    };
    Ok(PointSet {
        dim: a.ncols(),
        coords,
    })
}

/// An `(h, w, 3)` uint8 RGB picture's values in `[0, 1]` through the core's Rec. 709
/// weights ([`Luma::from_rgb8`]), as the CLI reads an RGB file: an `(h, w)` float64 array.
#[pyfunction]
pub(crate) fn rec709<'py>(
    py: Python<'py>,
    rgb: PyReadonlyArray3<'py, u8>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rgb = aligned(&rgb)?;
    let a = rgb.as_array();
    let (h, w, c) = a.dim();
    if c != 3 {
        return Err(value_error(format!(
            "density: an RGB picture has 3 channels, got shape ({h}, {w}, {c})"
        )));
    }
    let luma = Luma::from_rgb8(w, h, &a.iter().copied().collect::<Vec<u8>>())
        .map_err(|e| value_error(format!("density: {e}")))?;
    luma_array(py, &luma)
}

/// A picture file's bytes (PNG, JPEG, TIFF, WebP, BMP, OpenEXR) decoded as the CLI's
/// `--density FILE` reads them ([`poisson_io::read_picture`]): an `(h, w)` float64 array of
/// values in `[0, 1]`, row 0 at the top.
#[pyfunction]
pub(crate) fn read_picture<'py>(
    py: Python<'py>,
    bytes: &[u8],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let luma = poisson_io::read_picture(bytes).map_err(|e| value_error(format!("density: {e}")))?;
    luma_array(py, &luma)
}

/// A picture's values as an `(h, w)` array.
fn luma_array<'py>(py: Python<'py>, luma: &Luma) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let (w, h) = (luma.width(), luma.height());
    let values = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| luma.pixel(x, y))
        .collect();
    array(
        py,
        PointSet {
            dim: w,
            coords: values,
        },
    )
}

/// Generates one set; see `poisson_lab.generate`.
#[pyfunction]
#[pyo3(signature = (spec, density, initial, device, adapter))]
pub(crate) fn generate<'py>(
    py: Python<'py>,
    spec: Spec,
    density: Option<PyReadonlyArray2<'py, f64>>,
    initial: Option<PyReadonlyArray2<'py, f64>>,
    device: &str,
    adapter: Option<&str>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let device = match device {
        "cpu" => Device::Cpu,
        "gpu" => Device::Gpu {
            adapter: adapter.map(str::to_string),
        },
        _ => {
            return Err(value_error(format!(
                "device must be \"cpu\" or \"gpu\", got {device:?}"
            )));
        }
    };
    let mut p = params(&spec, density.as_ref(), initial.as_ref())?;
    let asked = spec.algorithm.is_some().then_some(p.algorithm());
    if let Some(a) = poisson_run::algorithm_for(&device, asked).map_err(run_error)? {
        p = p.with_algorithm(a);
    }
    if device.is_gpu() {
        let set = on_gpu(py, &p, &device)?;
        return array(py, set);
    }
    let run = Run::new(&p, &device).map_err(run_error)?;
    let made =
        cancellable(py, |cancel| run.generate(&mut |_| {}, Some(cancel)))?.map_err(run_error)?;
    array(py, made.set)
}

/// A run's error as Python says it: the parameters' errors as they are, the device's after
/// `device: `.
fn run_error(e: RunError) -> PyErr {
    match e {
        RunError::Core(e) => value_error(e),
        RunError::GpuAlgorithm(other) => value_error(format!(
            "device \"gpu\" runs algorithm \"phases\" only, got algorithm {:?}",
            other.name()
        )),
        other => match other.device_message() {
            Some(m) => value_error(format!("device: {m}")),
            None => value_error(other),
        },
    }
}

/// `device="gpu"`: the phases algorithm on the adapter (the first whose name contains
/// `adapter`), the CPU's points; refused, naming the feature, in a build without `gpu`.
fn on_gpu(py: Python<'_>, p: &Params, device: &Device) -> PyResult<PointSet> {
    #[cfg(feature = "gpu")]
    {
        let run = Run::new(p, device).map_err(run_error)?;
        py.detach(|| run.generate(&mut |_| {}, None))
            .map(|made| made.set)
            .map_err(run_error)
    }
    #[cfg(not(feature = "gpu"))]
    {
        let _ = (py, p, device);
        Err(no_gpu())
    }
}

/// The error of `device="gpu"` in a build without the `gpu` feature.
#[cfg(not(feature = "gpu"))]
pub(crate) fn no_gpu() -> PyErr {
    value_error(
        "device must be \"cpu\": this build of poisson_lab has no GPU support (build it with \
         `maturin develop --features gpu`)",
    )
}
