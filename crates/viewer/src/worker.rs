//! Generation off the UI thread: one run at a time, cancelled when the settings change.

use crate::error::ViewerError;
pub use crate::generated::{Generated, Measured};
use crate::mask::Mask;
use crate::settings::{DensityChoice, Settings, ShapeChoice};
use crate::surface::SurfaceJob;
use poisson_core::{
    Algorithm, Params, PointSet, Polygon, Sampler, Shape, ShapeKind, Spacing, field::Density,
    field::DensitySource, field::Luma, field::RadiusMap,
};
use poisson_gpu::Gpu;
use poisson_run::{Device as RunDevice, GPU_ALGORITHM, Run};
use poll_promise::Promise;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

/// The pictures shipped in `assets/images/`, for the density.
pub const PICTURES: [(&str, &[u8]); 3] = [
    (
        "sphere",
        include_bytes!("../../../assets/images/sphere.png"),
    ),
    ("ramp", include_bytes!("../../../assets/images/ramp.png")),
    (
        "everything",
        include_bytes!("../../../assets/images/everything.png"),
    ),
];

/// A built-in picture of [`PICTURES`] by name.
///
/// # Errors
/// No such picture.
pub fn builtin_picture(name: &str) -> Result<Luma, ViewerError> {
    let bytes = PICTURES
        .iter()
        .find(|(n, _)| *n == name)
        .ok_or_else(|| ViewerError::NoBuiltin {
            what: "picture",
            name: name.to_string(),
        })?
        .1;
    Ok(poisson_io::read_picture(bytes)?)
}

/// A picture file (any format [`poisson_io::read_picture`] reads).
///
/// # Errors
/// It cannot be read or decoded, naming its path.
pub fn picture_file(path: &str) -> Result<Luma, ViewerError> {
    let bytes = std::fs::read(path).map_err(|e| read_error("picture", path, e))?;
    poisson_io::read_picture(&bytes).map_err(|e| content("picture ", path, e))
}

/// The density of the settings, `None` for one radius.
///
/// # Errors
/// A picture that cannot be read or decoded, and bad radii or gamma.
pub fn density(s: &Settings) -> Result<Option<Density>, ViewerError> {
    let source = match &s.density {
        // The curvature is the mesh's: `mesh_of` carries it.
        DensityChoice::None | DensityChoice::Curvature => return Ok(None),
        DensityChoice::Gradient => DensitySource::Gradient { axis: 0 },
        DensityChoice::Image(name) => DensitySource::Image(Arc::new(builtin_picture(name)?)),
        DensityChoice::ImageFile(path) => DensitySource::Image(Arc::new(picture_file(path)?)),
    };
    Ok(Some(Density {
        source,
        map: radius_map(s)?,
    }))
}

/// The settings' radius map: r min and r max (either order), gamma and invert.
fn radius_map(s: &Settings) -> Result<RadiusMap, ViewerError> {
    let map = RadiusMap {
        r_min: s.r_min.min(s.r_max),
        r_max: s.r_max.max(s.r_min),
        gamma: s.gamma,
        invert: s.invert,
    };
    map.validate()?;
    Ok(map)
}

/// The built-in polygon (`assets/polygons/outline.geojson`, inside the unit square).
pub const OUTLINE: &str = include_str!("../../../assets/polygons/outline.geojson");

/// The polygon of a [`ShapeChoice::Polygon`]: `outline`, or a GeoJSON file fitted to the
/// unit square (its aspect kept, a 5% margin).
///
/// # Errors
/// A file that cannot be read, or is not a polygon.
pub fn polygon(name: &str) -> Result<Polygon, ViewerError> {
    if name == "outline" {
        return Ok(poisson_io::read_geojson(OUTLINE)?);
    }
    let text = std::fs::read_to_string(name).map_err(|e| read_error("polygon", name, e))?;
    let poly = poisson_io::read_geojson(&text).map_err(|e| content("", name, e))?;
    let b = poisson_core::Domain::<2>::bounds(&poly);
    let side = (b.max[0] - b.min[0]).max(b.max[1] - b.min[1]);
    let fit = |p: &[f64; 2]| {
        [
            0.05 + 0.9 * (p[0] - b.min[0]) / side,
            0.05 + 0.9 * (p[1] - b.min[1]) / side,
        ]
    };
    Polygon::new(
        poly.parts()
            .iter()
            .map(|part| part.iter().map(|r| r.iter().map(fit).collect()).collect())
            .collect(),
    )
    .map_err(|e| content("", name, e))
}

/// A file that could not be read, for `what`.
fn read_error(what: &'static str, path: &str, source: std::io::Error) -> ViewerError {
    ViewerError::Read {
        what,
        path: path.to_string(),
        source,
    }
}

/// A file read whose content is wrong for its use.
fn content(prefix: &'static str, path: &str, e: impl Into<ViewerError>) -> ViewerError {
    ViewerError::Content {
        prefix,
        path: path.to_string(),
        source: Box::new(e.into()),
    }
}

/// Resolves the shape to core parameters or a mask.
///
/// # Errors
/// A message for a bad mask file or algorithm.
pub fn plan(s: &Settings) -> Result<(Params, Option<Arc<Mask>>), ViewerError> {
    let algorithm: Algorithm = s.algorithm.parse()?;
    let field = density(s)?;
    // A picture covers the plane.
    let picture = matches!(&field, Some(d) if matches!(d.source, DensitySource::Image(_)));
    let spacing = match field {
        Some(d) => Spacing::Field(d),
        None => Spacing::Radius(s.radius),
    };
    let (mut shape, mut poly, mut mask) = (ShapeKind::Box, None, None);
    match &s.shape {
        ShapeChoice::Rectangle | ShapeChoice::Mesh(_) => {}
        ShapeChoice::Circle => shape = ShapeKind::Ball,
        ShapeChoice::Mask(name) => {
            mask = Some(Arc::new(Mask::builtin(name).ok_or_else(|| {
                ViewerError::NoBuiltin {
                    what: "mask",
                    name: name.clone(),
                }
            })?));
        }
        ShapeChoice::MaskFile(path) => {
            let bytes = std::fs::read(path).map_err(|e| read_error("mask", path, e))?;
            mask = Some(Arc::new(
                Mask::decode(&bytes).map_err(|e| content("", path, e))?,
            ));
        }
        ShapeChoice::Polygon(name) => {
            shape = ShapeKind::Polygon;
            poly = Some(Arc::new(polygon(name)?));
        }
    }
    let initial = match &s.initial {
        Some(path) => {
            let bytes = std::fs::read(path).map_err(|e| read_error("initial points", path, e))?;
            Some(
                poisson_io::read(&bytes, poisson_io::Format::from_path(path))
                    .map_err(|e| content("initial points ", path, e))?,
            )
        }
        None => None,
    };
    // A picture or a mask is 2D; else the initial points' dimension; a surface run's set is
    // 3D (it reads the spacing, seed and k); a polygon is 2D.
    let dim = match (&initial, &s.shape) {
        (_, ShapeChoice::Mesh(_)) => 3,
        _ if picture || mask.is_some() => 2,
        (Some(set), _) => set.dim,
        (None, ShapeChoice::Polygon(_)) => 2,
        (None, _) => s.dim,
    };
    let params = Params::new(dim, spacing)
        .with_k(s.k)
        .with_seed(s.seed)
        .with_periodic(s.periodic && s.shape == ShapeChoice::Rectangle)
        // The GPU runs the phases algorithm only (as the CLI's `--device gpu` implies it).
        .with_algorithm(if s.gpu { GPU_ALGORITHM } else { algorithm })
        .with_shape(shape)
        .with_polygon(poly)
        .with_initial(initial);
    Ok((params, mask))
}

/// The mesh job of the settings' shape, `None` unless it is a mesh.
///
/// # Errors
/// A mesh file that cannot be read or is not a mesh; a bad radius map for the curvature.
pub fn mesh_of(s: &Settings) -> Result<Option<SurfaceJob>, ViewerError> {
    match &s.shape {
        ShapeChoice::Mesh(name) => {
            let file = crate::surface::mesh(name)?;
            let curvature = match s.density {
                DensityChoice::Curvature => Some(radius_map(s)?),
                _ => None,
            };
            Ok(Some(SurfaceJob {
                mesh: Arc::new(file.mesh),
                uvs: file.uvs.map(Into::into),
                curvature,
            }))
        }
        _ => Ok(None),
    }
}

/// The 2D sampler of `params` over a mask: the one place a mask becomes a domain.
///
/// # Errors
/// As [`Params::sampler`].
pub fn mask_sampler(params: &Params, mask: Arc<Mask>) -> poisson_core::Result<Sampler<2>> {
    Ok(params.sampler::<2>()?.with_shape(Shape::Custom(mask)))
}

/// Where a run generates its set.
#[derive(Debug, Clone, Default)]
pub enum Device {
    /// On the CPU, every core.
    #[default]
    Cpu,
    /// The phases algorithm on this device ("generate on the GPU"); `None` when the window
    /// has none, which is an error, never a quiet run on the CPU.
    Gpu(Option<Arc<Gpu>>),
}

/// The phases set of `params` on `gpu`: the bytes of the CPU twin
/// ([`poisson_core::phases::PhasePlan::run`]). A box or periodic box in 1 to 3 dimensions;
/// the plan's errors name the parameter, the device's its limit.
///
/// # Errors
/// No device, a mask, and the plan's and the device's errors.
pub fn generate_on_gpu(
    params: &Params,
    mask: Option<&Arc<Mask>>,
    gpu: Option<&Arc<Gpu>>,
) -> Result<PointSet, ViewerError> {
    let gpu = gpu.ok_or(ViewerError::OnGpu(
        "this window has no wgpu device (start it with the wgpu renderer)",
    ))?;
    if mask.is_some() {
        return Err(ViewerError::OnGpu(
            "the phases algorithm takes a box or a periodic box, not a mask",
        ));
    }
    let run = Run::new(params, &RunDevice::Open(Arc::clone(gpu)))?;
    Ok(run.generate(&mut |_| {}, None)?.set)
}

/// Runs one generation; `Err` carries the message to show.
///
/// # Errors
/// Core and GPU errors and cancellation, as messages.
pub fn generate(
    params: &Params,
    mask: Option<&Arc<Mask>>,
    device: &Device,
    progress: &AtomicUsize,
    cancel: &AtomicBool,
) -> Result<Generated, ViewerError> {
    let t = Instant::now();
    let report = |p: &poisson_core::Progress| progress.store(p.samples, Ordering::Relaxed);
    let set = match (device, mask) {
        (Device::Gpu(gpu), _) => generate_on_gpu(params, mask, gpu.as_ref())?,
        (Device::Cpu, Some(m)) => mask_sampler(params, Arc::clone(m)).and_then(|s| {
            s.generate_with(report, Some(cancel))
                .map(|p| PointSet::from_points(&p))
        })?,
        (Device::Cpu, None) => {
            Run::new(params, &RunDevice::Cpu)?
                .generate(&mut |p| report(p), Some(cancel))?
                .set
        }
    };
    let secs = t.elapsed().as_secs_f64();
    let volume = mask.map_or_else(
        || params.volume(),
        |m| poisson_core::Domain::volume(&**m).unwrap_or(1.0),
    );
    let radius = settings_radius(params);
    let scales = if params.density().is_some() {
        set.iter()
            .map(|p| (params.radius_at(p).unwrap_or(radius) / radius) as f32)
            .collect()
    } else {
        Vec::new()
    };
    Ok(Generated {
        rho: params
            .density()
            .is_none()
            .then(|| poisson_measure::rho(radius, set.len(), volume, set.dim))
            .flatten(),
        set,
        secs,
        min_distance: None,
        coverage: None,
        radius,
        scales,
        field: None,
        params: params.clone(),
        mesh: None,
    })
}

/// The radius of the viewer's parameters: its settings give a slider's radius or a field's
/// smallest, never a count (whose radius only a run finds: NaN would show it).
fn settings_radius(params: &Params) -> f64 {
    params.radius().unwrap_or(f64::NAN)
}

/// The exact minimum distance and the coverage (100,000 probes) of a generated set.
#[must_use]
pub fn measure(g: &Generated, params: &Params, mask: Option<&Mask>) -> Measured {
    let bounds = params.bounds();
    let periodic = params.periodic().then_some(bounds.as_slice());
    let min_distance = poisson_measure::min_distance(&g.set.coords, g.set.dim, periodic);
    if params.density().is_some()
        && let Ok(st) = poisson_measure::stats(&g.set, params, 100_000)
        && let Some(f) = st.density
    {
        return Measured {
            min_distance,
            coverage: (st.uncovered_fraction, st.uncovered_std_error),
            field: Some((st.pairs_closer_than_radius, f)),
        };
    }
    let inside = |p: &[f64]| match mask {
        Some(m) => poisson_core::Domain::contains(m, &[p[0], p[1]]),
        None => params.contains(p),
    };
    let cov = poisson_measure::coverage(
        &g.set.coords,
        g.set.dim,
        settings_radius(params),
        &bounds,
        params.periodic(),
        &inside,
        100_000,
        1,
    );
    Measured {
        min_distance,
        coverage: (cov.uncovered, cov.std_error),
        field: None,
    }
}

/// The state of the background run: the promises of its set and of its statistics.
#[derive(Default)]
pub struct Worker {
    cancel: Option<Arc<AtomicBool>>,
    /// Samples accepted so far by the run in flight.
    pub progress: Arc<AtomicUsize>,
    result: Option<Promise<Result<Generated, ViewerError>>>,
    measured: Option<Promise<Option<Measured>>>,
}

impl core::fmt::Debug for Worker {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Worker")
            .field("generating", &self.generating())
            .field("busy", &self.busy())
            .finish_non_exhaustive()
    }
}

impl Worker {
    /// Cancels the run in flight and starts `params` (with `mask`). The promises of the old
    /// run are dropped, so whatever it still sends is lost.
    pub fn start(
        &mut self,
        ctx: &egui::Context,
        params: Params,
        mask: Option<Arc<Mask>>,
        mesh: Option<SurfaceJob>,
        device: Device,
    ) {
        if let Some(c) = self.cancel.take() {
            c.store(true, Ordering::Relaxed);
        }
        let cancel = Arc::new(AtomicBool::new(false));
        self.cancel = Some(cancel.clone());
        self.progress = Arc::new(AtomicUsize::new(0));
        let (result, result_promise) = Promise::new();
        let (measured, measured_promise) = Promise::new();
        self.result = Some(result_promise);
        self.measured = Some(measured_promise);
        let (progress, ctx) = (self.progress.clone(), ctx.clone());
        std::thread::spawn(move || {
            let out = match &mesh {
                Some(m) => crate::surface::generate(&params, m, &cancel),
                None => generate(&params, mask.as_ref(), &device, &progress, &cancel),
            };
            // The set goes on screen first; the slower statistics follow. Both promises get
            // a value on every path: a sender dropped unsent would panic the poll.
            let done = out.as_ref().ok().cloned();
            result.send(out);
            ctx.request_repaint();
            let m = done
                .filter(|_| !cancel.load(Ordering::Relaxed))
                .map(|g| match &mesh {
                    Some(m) => {
                        let (min_distance, coverage) = crate::surface::measure(&g, &m.mesh);
                        Measured {
                            min_distance,
                            coverage,
                            field: None,
                        }
                    }
                    None => measure(&g, &params, mask.as_deref()),
                });
            measured.send(m);
            ctx.request_repaint();
        });
    }

    /// The finished result of the latest run, once.
    pub fn take(&mut self) -> Option<Result<Generated, ViewerError>> {
        match self.result.take()?.try_take() {
            Ok(r) => {
                if r.is_err() {
                    self.measured = None;
                }
                Some(r)
            }
            Err(pending) => {
                self.result = Some(pending);
                None
            }
        }
    }

    /// The statistics of the latest run, once.
    pub fn take_measured(&mut self) -> Option<Measured> {
        if self.result.is_some() {
            return None;
        }
        match self.measured.take()?.try_take() {
            Ok(m) => m,
            Err(pending) => {
                self.measured = Some(pending);
                None
            }
        }
    }

    /// Whether a run is generating.
    #[must_use]
    pub fn generating(&self) -> bool {
        self.result.is_some()
    }

    /// Whether a run is generating or measuring.
    #[must_use]
    pub fn busy(&self) -> bool {
        self.result.is_some() || self.measured.is_some()
    }
}
