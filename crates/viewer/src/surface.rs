//! Sets on a mesh and the 3D view: the built-in mesh, a run on a mesh's surface, its
//! measures, and the orbiting view that draws any 3D set (on its mesh, when it has one) with
//! the surface renderer.

use crate::error::ViewerError;
use crate::generated::Generated;
use poisson_core::Algorithm;
use poisson_core::field::RadiusMap;
use poisson_core::field::{Density, DensitySource};
use poisson_core::mesh::{Mesh, MeshSampler, curvature_radii, picture_radii};
use poisson_core::{Params, PointSet, Spacing};
use poisson_gpu::render::surface::{Camera, SurfaceOptions, SurfaceRenderer};
use poisson_gpu::{Gpu, Theme};
use poisson_io::MeshFile;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// The built-in mesh (`assets/meshes/bunny.obj`, made by `scripts/make_bunny.py`).
pub const BUNNY: &[u8] = include_bytes!("../../../assets/meshes/bunny.obj");

/// The mesh of a [`ShapeChoice::Mesh`](crate::ShapeChoice::Mesh): `bunny`, or an OBJ, PLY,
/// STL, glTF or GLB file.
///
/// # Errors
/// A file that cannot be read, or is not a mesh.
pub fn mesh(name: &str) -> Result<MeshFile, ViewerError> {
    if name == "bunny" {
        return Ok(poisson_io::read_mesh_file(BUNNY, "bunny.obj")?);
    }
    let bytes = std::fs::read(name).map_err(|source| ViewerError::Read {
        what: "mesh",
        path: name.to_string(),
        source,
    })?;
    Ok(poisson_io::read_mesh_file(&bytes, name)?)
}

/// What a run on a mesh needs besides its `Params`: the mesh, its UVs (a picture density
/// follows them), and the curvature's radius map when the density is the curvature.
#[derive(Clone)]
pub struct SurfaceJob {
    /// The mesh.
    pub mesh: Arc<Mesh>,
    /// Per triangle, its corners' UVs, when the file has them.
    pub uvs: Option<Arc<[[[f64; 2]; 3]]>>,
    /// The radii at the most and least curved places, for the curvature density.
    pub curvature: Option<RadiusMap>,
}

/// One run on the job's surface with the spacing, seed, k (darts per sample placed) and
/// algorithm (maximal, or dart throwing for any other) of `params`; the curvature density
/// from the job, a picture density through the mesh's UVs.
///
/// # Errors
/// Core errors and cancellation; a picture density on a mesh without UVs.
pub fn generate(
    params: &Params,
    job: &SurfaceJob,
    cancel: &AtomicBool,
) -> Result<Generated, ViewerError> {
    let mesh = &job.mesh;
    let t = Instant::now();
    // A surface throws darts, or fills every gap with the maximal algorithm; the others
    // (the GPU's phases among them) have no surface form, and mean darts here.
    let algorithm = match params.algorithm() {
        Algorithm::Maximal => Algorithm::Maximal,
        _ => Algorithm::Dart,
    };
    let mut run = params.clone().with_threads(0).with_algorithm(algorithm);
    if let Some(map) = &job.curvature {
        run = run.with_spacing(Spacing::VertexRadii(curvature_radii(mesh, map)?));
    }
    let mut sampler = MeshSampler::new(mesh, &run)?;
    if let Some(Density {
        source: DensitySource::Image(luma),
        map,
    }) = params.density()
    {
        let Some(uvs) = &job.uvs else {
            return Err(ViewerError::NoUvs);
        };
        let field = picture_radii(mesh, Arc::clone(luma), Arc::clone(uvs), *map)?;
        sampler = sampler.with_surface_field(field, map.r_min, map.r_max);
    }
    let set = sampler.with_cancel(cancel).generate()?;
    let secs = t.elapsed().as_secs_f64();
    let n = set.points.len();
    let points = PointSet::new(3, set.points.into_iter().flatten().collect())?;
    Ok(Generated {
        rho: (params.density().is_none() && job.curvature.is_none())
            .then(|| poisson_measure::rho(set.achieved.radius, n, mesh.area(), 2))
            .flatten(),
        set: points,
        secs,
        min_distance: None,
        coverage: None,
        radius: set.achieved.radius,
        scales: Vec::new(),
        field: None,
        params: params.clone(),
        mesh: Some(Arc::clone(mesh)),
    })
}

/// The exact minimum distance and the uncovered fraction (100,000 surface probes).
#[must_use]
pub fn measure(g: &Generated, mesh: &Mesh) -> (Option<f64>, (f64, f64)) {
    let points: Vec<[f64; 3]> = g.set.iter().map(|p| [p[0], p[1], p[2]]).collect();
    match poisson_measure::mesh_stats(mesh, &points, g.radius, 100_000) {
        Ok(st) => {
            let f = st.uncovered_fraction;
            let se = (f * (1.0 - f) / 100_000.0).sqrt();
            (st.min_distance, (f, se))
        }
        Err(_) => (None, (f64::NAN, 0.0)),
    }
}

/// The 3D view: an orbiting camera over the current set, and the last picture drawn.
#[derive(Default)]
pub struct View3d {
    camera: Option<Camera>,
    /// The set id, picture size and camera the texture was drawn for.
    drawn: Option<(u64, [u32; 2], [f32; 3], bool)>,
    texture: Option<egui::TextureHandle>,
}

impl View3d {
    /// Forgets the camera: the next set is seen whole again.
    pub fn reset(&mut self) {
        self.camera = None;
        self.drawn = None;
    }

    /// The camera (made for `g` the first time), drag to orbit, scroll to zoom.
    fn camera(&mut self, g: &Generated, response: &egui::Response, ui: &egui::Ui) -> Camera {
        let camera = self.camera.get_or_insert_with(|| {
            let (lo, hi) = match &g.mesh {
                Some(m) => (m.bounds().min, m.bounds().max),
                None => {
                    let b = g.set.bounding_box();
                    let at =
                        |i: usize, hi: bool| b.get(i).map_or(0.0, |r| if hi { r.1 } else { r.0 });
                    (
                        [0, 1, 2].map(|i| at(i, false)),
                        [0, 1, 2].map(|i| at(i, true)),
                    )
                }
            };
            Camera::fit(lo, hi)
        });
        let drag = response.drag_delta();
        camera.orbit(-drag.x * 0.01, drag.y * 0.01);
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                camera.zoom((-scroll * 0.002).exp());
            }
        }
        *camera
    }

    /// Draws `g` in 3D filling the space left in `ui`: on the GPU when there is one, as an
    /// egui texture; a line of text otherwise.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        g: &Generated,
        id: u64,
        gpu: Option<&Gpu>,
        light: bool,
    ) {
        let size = ui.available_size();
        let (rect, response) = ui.allocate_exact_size(size, egui::Sense::drag());
        let camera = self.camera(g, &response, ui);
        let Some(gpu) = gpu else {
            ui.painter().text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "the 3D view draws on the wgpu canvas",
                egui::FontId::proportional(14.0),
                ui.visuals().text_color(),
            );
            return;
        };
        let ppp = ui.ctx().pixels_per_point();
        let px = [
            ((rect.width() * ppp) as u32).clamp(16, 4096),
            ((rect.height() * ppp) as u32).clamp(16, 4096),
        ];
        let key = (id, px, [camera.yaw, camera.pitch, camera.distance], light);
        if self.drawn != Some(key) || self.texture.is_none() {
            let empty: (&[[f64; 3]], &[[u32; 3]]) = (&[], &[]);
            let (vertices, triangles) = g
                .mesh
                .as_ref()
                .map_or(empty, |m| (m.vertices(), m.triangles()));
            let dots: Vec<[f64; 3]> = g.set.iter().map(|p| [p[0], p[1], p[2]]).collect();
            // A sample's disk (r / 2) at the target's distance, a little smaller.
            let disk =
                0.5 * g.radius as f32 * px[1] as f32 / (2.0 * camera.distance * 0.35f32.tan());
            let opts = SurfaceOptions {
                width: px[0],
                height: px[1],
                theme: if light { Theme::Light } else { Theme::Dark },
                dot_px: (0.55 * disk).clamp(1.0, 8.0),
            };
            match SurfaceRenderer::render(gpu, vertices, triangles, &dots, &camera, &opts) {
                Ok(img) => {
                    let image = egui::ColorImage::from_rgba_unmultiplied(
                        [img.width() as usize, img.height() as usize],
                        img.as_raw(),
                    );
                    self.texture = Some(ui.ctx().load_texture(
                        "3d view",
                        image,
                        egui::TextureOptions::LINEAR,
                    ));
                    self.drawn = Some(key);
                }
                Err(e) => {
                    ui.painter().text(
                        rect.center(),
                        egui::Align2::CENTER_CENTER,
                        e.to_string(),
                        egui::FontId::proportional(14.0),
                        egui::Color32::from_rgb(230, 120, 60),
                    );
                    return;
                }
            }
        }
        if let Some(t) = &self.texture {
            let uv = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
            ui.painter().image(t.id(), rect, uv, egui::Color32::WHITE);
        }
    }
}
