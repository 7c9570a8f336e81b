//! Sampling and display settings.

use crate::mask::BUILTIN;
use crate::settings::{DensityChoice, Settings, ShapeChoice};
use crate::worker::PICTURES;

/// The settings panel: what defines the set and how it is drawn.
#[derive(Debug, Default)]
pub struct ControlsPanel {
    /// The path typed for "open mask".
    pub mask_path: String,
    /// The path typed for "open picture".
    pub picture_path: String,
    /// The path typed for "open GeoJSON".
    pub polygon_path: String,
    /// The path typed for "initial points".
    pub initial_path: String,
    /// The path typed for "open mesh".
    pub mesh_path: String,
}

impl ControlsPanel {
    /// Draws the sampling and display controls; true when "reset view" was clicked.
    pub fn ui(&mut self, ui: &mut egui::Ui, s: &mut Settings) -> bool {
        ui.heading("Sampling");
        // Under a density the radius comes from the Density section.
        ui.add_enabled(
            s.density == DensityChoice::None,
            egui::Slider::new(&mut s.radius, 0.0005..=0.2)
                .logarithmic(true)
                .text("radius"),
        );
        ui.add(
            egui::Slider::new(&mut s.k, 1..=120)
                .logarithmic(true)
                .text("k"),
        );
        self.shape_ui(ui, s);
        ui.add_enabled_ui(!s.gpu, |ui| {
            egui::ComboBox::from_label("algorithm")
                .selected_text(s.algorithm.clone())
                .show_ui(ui, |ui| {
                    for a in poisson_core::Algorithm::ALL {
                        ui.selectable_value(&mut s.algorithm, a.name().to_string(), a.name());
                    }
                });
        });
        let gpu = ui
            .checkbox(&mut s.gpu, "generate on the GPU")
            .on_hover_text(
                "The phases algorithm on this window's device (a box or a periodic box, \
                 1 to 3 dimensions): the same set as phases on the CPU, byte for byte.",
            );
        if gpu.changed() && s.gpu {
            s.algorithm = poisson_run::GPU_ALGORITHM.name().to_string();
        }
        ui.horizontal(|ui| {
            ui.add(egui::DragValue::new(&mut s.seed).prefix("seed "));
            if ui.button("re-roll").clicked() {
                s.seed = s
                    .seed
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407)
                    >> 16;
            }
        });
        ui.add_enabled(
            s.shape == ShapeChoice::Rectangle,
            egui::Checkbox::new(&mut s.periodic, "periodic"),
        );
        ui.add(egui::Slider::new(&mut s.dim, 1..=poisson_core::limits::MAX_DIM).text("dimension"));
        if s.dim > 2 {
            ui.horizontal(|ui| {
                ui.label("axes");
                ui.add(egui::DragValue::new(&mut s.axes.0).range(0..=s.dim - 1));
                ui.add(egui::DragValue::new(&mut s.axes.1).range(0..=s.dim - 1));
            });
        }
        ui.separator();
        self.density_ui(ui, s);
        ui.separator();
        ui.heading("Display");
        ui.checkbox(&mut s.disks, "disks of radius r/2");
        ui.checkbox(&mut s.light, "light theme");
        ui.checkbox(&mut s.by_order, "colour by order");
        ui.checkbox(&mut s.grid, "grid when zoomed in");
        ui.add_enabled(
            s.dim == 3 && !matches!(s.shape, ShapeChoice::Mesh(_)),
            egui::Checkbox::new(&mut s.view3d, "3D view (drag to orbit, scroll to zoom)"),
        );
        ui.button("reset view").clicked()
    }

    /// The shape: the built-ins, a mask or GeoJSON file typed in, and initial points.
    fn shape_ui(&mut self, ui: &mut egui::Ui, s: &mut Settings) {
        egui::ComboBox::from_label("shape")
            .selected_text(match &s.shape {
                ShapeChoice::Rectangle => "rectangle".to_string(),
                ShapeChoice::Circle => "circle".to_string(),
                ShapeChoice::Mask(n) => format!("mask: {n}"),
                ShapeChoice::MaskFile(p) => format!("file: {p}"),
                ShapeChoice::Polygon(p) => format!("polygon: {p}"),
                ShapeChoice::Mesh(p) => format!("mesh: {p}"),
            })
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut s.shape, ShapeChoice::Rectangle, "rectangle");
                ui.selectable_value(&mut s.shape, ShapeChoice::Circle, "circle");
                for (name, _) in BUILTIN {
                    ui.selectable_value(
                        &mut s.shape,
                        ShapeChoice::Mask(name.into()),
                        format!("mask: {name}"),
                    );
                }
                ui.selectable_value(
                    &mut s.shape,
                    ShapeChoice::Polygon("outline".into()),
                    "polygon: outline",
                );
                ui.selectable_value(
                    &mut s.shape,
                    ShapeChoice::Mesh("bunny".into()),
                    "mesh: bunny",
                );
            });
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut self.mask_path)
                    .hint_text("mask.png")
                    .desired_width(120.0),
            );
            if ui.button("open mask").clicked() && !self.mask_path.is_empty() {
                s.shape = ShapeChoice::MaskFile(self.mask_path.clone());
            }
        });
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut self.polygon_path)
                    .hint_text("shape.geojson")
                    .desired_width(120.0),
            );
            if ui.button("open GeoJSON").clicked() && !self.polygon_path.is_empty() {
                s.shape = ShapeChoice::Polygon(self.polygon_path.clone());
            }
        });
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut self.mesh_path)
                    .hint_text("mesh.obj / .ply / .stl / .glb")
                    .desired_width(120.0),
            );
            if ui.button("open mesh").clicked() && !self.mesh_path.is_empty() {
                s.shape = ShapeChoice::Mesh(self.mesh_path.clone());
            }
        });
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut self.initial_path)
                    .hint_text("initial points .csv")
                    .desired_width(120.0),
            );
            if ui.button("place").clicked() && !self.initial_path.is_empty() {
                s.initial = Some(self.initial_path.clone());
            }
            if s.initial.is_some() && ui.button("clear").clicked() {
                s.initial = None;
            }
        });
    }

    /// The Density section: none, a gradient or a picture (built in, typed or dropped), the
    /// radii at black and white, gamma and invert.
    fn density_ui(&mut self, ui: &mut egui::Ui, s: &mut Settings) {
        ui.heading("Density");
        egui::ComboBox::from_label("density")
            .selected_text(match &s.density {
                DensityChoice::None => "none".to_string(),
                DensityChoice::Gradient => "gradient".to_string(),
                DensityChoice::Image(n) => format!("picture: {n}"),
                DensityChoice::ImageFile(p) => format!("file: {p}"),
                DensityChoice::Curvature => "curvature (mesh)".to_string(),
            })
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut s.density, DensityChoice::None, "none");
                ui.selectable_value(&mut s.density, DensityChoice::Gradient, "gradient");
                for (name, _) in PICTURES {
                    ui.selectable_value(
                        &mut s.density,
                        DensityChoice::Image(name.into()),
                        format!("picture: {name}"),
                    );
                }
                ui.selectable_value(&mut s.density, DensityChoice::Curvature, "curvature (mesh)");
            });
        ui.horizontal(|ui| {
            ui.add(
                egui::TextEdit::singleline(&mut self.picture_path)
                    .hint_text("picture.png")
                    .desired_width(120.0),
            );
            if ui.button("open picture").clicked() && !self.picture_path.is_empty() {
                s.density = DensityChoice::ImageFile(self.picture_path.clone());
            }
        });
        if s.density == DensityChoice::None {
            return;
        }
        ui.add(
            egui::Slider::new(&mut s.r_min, 0.0005..=0.1)
                .logarithmic(true)
                .text("r min (black)"),
        );
        ui.add(
            egui::Slider::new(&mut s.r_max, 0.0005..=0.1)
                .logarithmic(true)
                .text("r max (white)"),
        );
        ui.add(
            egui::Slider::new(&mut s.gamma, 0.2..=5.0)
                .logarithmic(true)
                .text("gamma"),
        );
        ui.checkbox(&mut s.invert, "invert (light is dense)");
    }

    /// A file dropped on the window: a GeoJSON or a mesh (OBJ, PLY, STL, glTF, GLB) becomes the shape, a
    /// point file (CSV, JSON, .npy) the initial points; a picture becomes the density picture while a picture is
    /// the density, the mask otherwise.
    pub fn dropped_files(&mut self, ctx: &egui::Context, s: &mut Settings) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        if let Some(path) = dropped
            .into_iter()
            .map(|f| f.path().to_path_buf())
            .find(|p| !p.as_os_str().is_empty())
        {
            let p = path.to_string_lossy().into_owned();
            let ext = path
                .extension()
                .map(|e| e.to_string_lossy().to_ascii_lowercase())
                .unwrap_or_default();
            if ext == "geojson"
                || ext == "json"
                    && std::fs::read_to_string(&path).is_ok_and(|t| t.contains("\"coordinates\""))
            {
                self.polygon_path = p.clone();
                s.shape = ShapeChoice::Polygon(p);
            } else if matches!(ext.as_str(), "obj" | "ply" | "stl" | "gltf" | "glb") {
                self.mesh_path = p.clone();
                s.shape = ShapeChoice::Mesh(p);
            } else if matches!(ext.as_str(), "csv" | "npy" | "json" | "txt") {
                self.initial_path = p.clone();
                s.initial = Some(p);
            } else if matches!(
                s.density,
                DensityChoice::Image(_) | DensityChoice::ImageFile(_)
            ) {
                self.picture_path = p.clone();
                s.density = DensityChoice::ImageFile(p);
            } else {
                self.mask_path = p.clone();
                s.shape = ShapeChoice::MaskFile(p);
            }
        }
    }
}
