//! The viewer's state and UI.

use crate::canvas::{CanvasCallback, CanvasResources};
use crate::mask::BUILTIN;
use crate::settings::{Settings, ShapeChoice};
use crate::worker::{self, Generated, Worker};
use poisson_core::{Aabb, Ball, Sampler, Samples, Shape, io};
use poisson_gpu::render::{Instance, Uniforms};
use poisson_gpu::{PointRenderer, RenderOptions, Style, Theme, View};
use std::sync::{Arc, Mutex};

/// Animated growth: a lazy 2D run stepped a few samples per frame.
struct Growth {
    run: Samples<2>,
    playing: bool,
}

/// A result computed in the background for one set.
type Slot<T> = Arc<Mutex<Option<(u64, T)>>>;

/// The viewer.
pub struct ViewerApp {
    /// The user's settings (persisted).
    pub settings: Settings,
    render_state: Option<egui_wgpu::RenderState>,
    worker: Worker,
    run_key: String,
    /// The latest finished set.
    pub current: Option<Generated>,
    set_id: u64,
    /// The last error or status message.
    pub message: Option<String>,
    /// Show timings as fixed text, so UI snapshots do not depend on the clock.
    pub hide_timings: bool,
    instances: Arc<Vec<Instance>>,
    zoom: f32,
    center: [f32; 2],
    growth: Option<Growth>,
    show_spectrum: bool,
    spectrum: Slot<(egui::ColorImage, Vec<f64>)>,
    spectrum_tex: Option<(u64, egui::TextureHandle, Vec<f64>)>,
    spectrum_requested: u64,
    show_accuracy: bool,
    accuracy: Slot<Vec<(usize, f64, f64)>>,
    mask_path: String,
    shared_status: Arc<Mutex<Option<String>>>,
    auto_screenshot: Option<(String, u32)>,
    shots: u32,
    /// When the settings last changed, and the seconds from then to the first frame of the
    /// new set.
    changed_at: Option<std::time::Instant>,
    latency: Option<f64>,
}

impl ViewerApp {
    /// The app inside eframe: settings restored from storage, the wgpu canvas installed.
    pub fn new(cc: &eframe::CreationContext<'_>, start: Option<Settings>) -> Self {
        let settings = start.unwrap_or_else(|| {
            cc.storage
                .and_then(|s| eframe::get_value::<Settings>(s, eframe::APP_KEY))
                .unwrap_or_default()
        });
        let rs = cc.wgpu_render_state.clone();
        if let Some(rs) = &rs {
            CanvasResources::install(rs);
        }
        let mut app = Self::with_settings(settings, rs);
        // For the real-window test: save a screenshot once the first set is on screen, then quit.
        app.auto_screenshot = std::env::var("POISSON_LAB_SCREENSHOT").ok().map(|p| (p, 0));
        app
    }

    /// An app without eframe (UI tests): the canvas falls back to egui's painter when
    /// `render_state` is `None`.
    #[must_use]
    pub fn with_settings(settings: Settings, render_state: Option<egui_wgpu::RenderState>) -> Self {
        Self {
            settings,
            render_state,
            worker: Worker::default(),
            run_key: String::new(),
            current: None,
            set_id: 0,
            message: None,
            hide_timings: false,
            instances: Arc::new(Vec::new()),
            zoom: 1.0,
            center: [0.5, 0.5],
            growth: None,
            show_spectrum: false,
            spectrum: Arc::default(),
            spectrum_tex: None,
            spectrum_requested: 0,
            show_accuracy: false,
            accuracy: Arc::default(),
            mask_path: String::new(),
            shared_status: Arc::default(),
            auto_screenshot: None,
            shots: 0,
            changed_at: None,
            latency: None,
        }
    }

    /// Identifies the current set: it grows by one with every finished run.
    #[must_use]
    pub fn set_id(&self) -> u64 {
        self.set_id
    }

    /// Samples and active samples of the growth animation, when one runs.
    #[must_use]
    pub fn growth_state(&self) -> Option<(usize, usize)> {
        self.growth
            .as_ref()
            .map(|g| (g.run.points().len(), g.run.active().len()))
    }

    /// Whether a generation is in flight.
    #[must_use]
    pub fn busy(&self) -> bool {
        self.worker.busy()
    }

    fn bounds2(&self) -> ([f64; 2], [f64; 2]) {
        ([0.0, 0.0], [1.0, 1.0])
    }

    fn points2(&self) -> Vec<[f64; 2]> {
        self.current
            .as_ref()
            .and_then(|g| poisson_gpu::project(&g.set, self.axes()).ok())
            .unwrap_or_default()
    }

    fn axes(&self) -> (usize, usize) {
        let d = self.settings.dim;
        let (i, j) = self.settings.axes;
        if d < 2 || i >= d || j >= d || i == j {
            (0, 1.min(d.saturating_sub(1)))
        } else {
            (i, j)
        }
    }

    /// Starts a new run when the settings that define the set changed.
    fn maybe_start(&mut self, ctx: &egui::Context) {
        let key = self.settings.run_key();
        if key == self.run_key {
            return;
        }
        self.run_key = key;
        self.changed_at = Some(std::time::Instant::now());
        match worker::plan(&self.settings) {
            Ok((params, mask)) => {
                self.message = None;
                self.worker.start(ctx, params, mask);
            }
            Err(e) => self.message = Some(e),
        }
    }

    fn collect(&mut self) {
        if let Some(result) = self.worker.take() {
            match result {
                Ok(g) => {
                    self.set_id += 1;
                    self.current = Some(g);
                    let (lo, hi) = self.bounds2();
                    let view = View::fit(lo, hi, 1, 1, 0.02);
                    self.instances = Arc::new(PointRenderer::instances(&self.points2(), &view));
                }
                Err(e) => self.message = Some(e),
            }
        }
        if let Some(m) = self.worker.take_measured()
            && let Some(g) = &mut self.current
        {
            g.min_distance = m.min_distance;
            g.coverage = Some(m.coverage);
        }
    }

    fn render_options(&self) -> RenderOptions {
        RenderOptions {
            style: if self.settings.disks {
                Style::Disks
            } else {
                Style::Dots
            },
            theme: if self.settings.light {
                Theme::Light
            } else {
                Theme::Dark
            },
            radius: self.settings.radius,
            dot_px: 1.6,
            grid: None,
            grid_origin: [0.0, 0.0],
            by_order: self.settings.by_order,
            ..RenderOptions::default()
        }
    }

    fn gpu(&self) -> Option<poisson_gpu::Gpu> {
        self.render_state.as_ref().map(|rs| poisson_gpu::Gpu {
            device: rs.device.clone(),
            queue: rs.queue.clone(),
            info: rs.adapter.get_info(),
            limits: rs.device.limits(),
            msaa4: false,
        })
    }

    /// The UI, inside any `Ui` (eframe's root or a test harness).
    pub fn ui_content(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.collect();
        self.maybe_start(&ctx);
        self.dropped_files(&ctx);
        if ctx.input(|i| i.key_pressed(egui::Key::F12)) {
            self.screenshot(&ctx, None);
        }
        if let Some(s) = self.shared_status.lock().ok().and_then(|mut s| s.take()) {
            self.message = Some(s);
        }
        egui::Panel::left("controls")
            .resizable(false)
            .exact_size(270.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui));
            });
        egui::Panel::right("stats")
            .resizable(false)
            .exact_size(240.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.stats(ui));
            });
        egui::CentralPanel::default_margins().show(ui, |ui| self.canvas(ui));
        if self.busy() || self.growth.as_ref().is_some_and(|g| g.playing) {
            ctx.request_repaint();
        }
        self.auto_screenshot(&ctx);
    }

    fn controls(&mut self, ui: &mut egui::Ui) {
        let s = &mut self.settings;
        ui.heading("Sampling");
        ui.add(
            egui::Slider::new(&mut s.radius, 0.0005..=0.2)
                .logarithmic(true)
                .text("radius"),
        );
        ui.add(
            egui::Slider::new(&mut s.k, 1..=120)
                .logarithmic(true)
                .text("k"),
        );
        egui::ComboBox::from_label("shape")
            .selected_text(match &s.shape {
                ShapeChoice::Rectangle => "rectangle".to_string(),
                ShapeChoice::Circle => "circle".to_string(),
                ShapeChoice::Mask(n) => format!("mask: {n}"),
                ShapeChoice::MaskFile(p) => format!("file: {p}"),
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
        egui::ComboBox::from_label("algorithm")
            .selected_text(s.algorithm.clone())
            .show_ui(ui, |ui| {
                for a in poisson_core::Algorithm::ALL {
                    ui.selectable_value(&mut s.algorithm, a.name().to_string(), a.name());
                }
            });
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
        ui.add(egui::Slider::new(&mut s.dim, 1..=poisson_core::MAX_DIM).text("dimension"));
        if s.dim > 2 {
            ui.horizontal(|ui| {
                ui.label("axes");
                ui.add(egui::DragValue::new(&mut s.axes.0).range(0..=s.dim - 1));
                ui.add(egui::DragValue::new(&mut s.axes.1).range(0..=s.dim - 1));
            });
        }
        ui.separator();
        ui.heading("Display");
        ui.checkbox(&mut s.disks, "disks of radius r/2");
        ui.checkbox(&mut s.light, "light theme");
        ui.checkbox(&mut s.by_order, "colour by order");
        ui.checkbox(&mut s.grid, "grid when zoomed in");
        if ui.button("reset view").clicked() {
            self.zoom = 1.0;
            self.center = [0.5, 0.5];
        }
        ui.separator();
        self.growth_controls(ui);
        ui.separator();
        self.export_controls(ui);
    }

    fn growth_controls(&mut self, ui: &mut egui::Ui) {
        ui.heading("Growth");
        ui.horizontal(|ui| {
            let playing = self.growth.as_ref().is_some_and(|g| g.playing);
            if ui.button(if playing { "pause" } else { "play" }).clicked() {
                if self.growth.is_none() {
                    self.growth = self.new_growth();
                }
                if let Some(g) = &mut self.growth {
                    g.playing = !playing;
                }
            }
            if ui.button("step").clicked() {
                if self.growth.is_none() {
                    self.growth = self.new_growth();
                }
                if let Some(g) = &mut self.growth {
                    g.playing = false;
                    g.run.advance();
                }
            }
            if ui.button("stop").clicked() {
                self.growth = None;
            }
        });
        ui.add(
            egui::Slider::new(&mut self.settings.speed, 1..=2000)
                .logarithmic(true)
                .text("samples/frame"),
        );
    }

    fn new_growth(&mut self) -> Option<Growth> {
        let s = &self.settings;
        let (params, mask) = match worker::plan(s) {
            Ok(p) => p,
            Err(e) => {
                self.message = Some(e);
                return None;
            }
        };
        let shape = match (&mask, &s.shape) {
            (Some(m), _) => Shape::Custom(m.clone()),
            (None, ShapeChoice::Circle) => Shape::Ball(Ball::inscribed(&Aabb::UNIT)),
            _ => Shape::Box(Aabb::UNIT),
        };
        let sampler = Sampler::<2>::new(params.radius)
            .with_shape(shape)
            .with_periodic(params.periodic)
            .with_k(params.k)
            .with_seed(params.seed)
            .with_algorithm(params.algorithm);
        match sampler.iter() {
            Ok(run) => Some(Growth {
                run,
                playing: false,
            }),
            Err(e) => {
                self.message = Some(e.to_string());
                None
            }
        }
    }

    fn export_controls(&mut self, ui: &mut egui::Ui) {
        ui.heading("Export");
        ui.horizontal(|ui| {
            let label = ui.label("folder");
            ui.text_edit_singleline(&mut self.settings.export_dir)
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            ui.add(
                egui::DragValue::new(&mut self.settings.export_size.0)
                    .range(16..=16384)
                    .suffix(" px"),
            );
            ui.label("x");
            ui.add(
                egui::DragValue::new(&mut self.settings.export_size.1)
                    .range(16..=16384)
                    .suffix(" px"),
            );
        });
        ui.horizontal_wrapped(|ui| {
            if ui.button("screenshot (F12)").clicked() {
                let ctx = ui.ctx().clone();
                self.screenshot(&ctx, None);
            }
            if ui.button("PNG").clicked() {
                self.message = Some(self.export_png());
            }
            for (label, fmt) in [
                ("CSV", io::Format::Csv),
                ("JSON", io::Format::Json),
                ("NPY", io::Format::Npy),
            ] {
                if ui.button(label).clicked() {
                    self.message = Some(self.export_points(fmt));
                }
            }
        });
    }

    fn export_path(&self, name: &str) -> std::path::PathBuf {
        std::path::Path::new(&self.settings.export_dir).join(name)
    }

    fn export_points(&self, fmt: io::Format) -> String {
        let Some(g) = &self.current else {
            return "nothing to export yet".into();
        };
        let ext = match fmt {
            io::Format::Csv => "csv",
            io::Format::Json => "json",
            io::Format::Npy => "npy",
        };
        let path = self.export_path(&format!("poisson-lab-points.{ext}"));
        let mut buf = Vec::new();
        if let Err(e) = io::write(&g.set, fmt, &mut buf) {
            return format!("export failed: {e}");
        }
        match poisson_core::io::write_file_atomic(&path, &buf) {
            Ok(()) => format!("wrote {} points to {}", g.set.len(), path.display()),
            Err(e) => format!("cannot write {}: {e}", path.display()),
        }
    }

    fn export_png(&self) -> String {
        let Some(gpu) = self.gpu() else {
            return "PNG export needs the wgpu renderer".into();
        };
        let (w, h) = self.settings.export_size;
        let (lo, hi) = self.bounds2();
        let mut opts = self.render_options();
        opts.width = w;
        opts.height = h;
        let view = View::fit(lo, hi, w, h, 0.02);
        match PointRenderer::render(&gpu, &self.points2(), &view, &opts) {
            Ok(img) => {
                let path = self.export_path("poisson-lab-canvas.png");
                let mut buf = std::io::Cursor::new(Vec::new());
                if let Err(e) = img.write_to(&mut buf, image::ImageFormat::Png) {
                    return format!("PNG encoding failed: {e}");
                }
                match poisson_core::io::write_file_atomic(&path, buf.get_ref()) {
                    Ok(()) => format!("wrote {w}x{h} PNG to {}", path.display()),
                    Err(e) => format!("cannot write {}: {e}", path.display()),
                }
            }
            Err(e) => format!("render failed: {e}"),
        }
    }

    fn screenshot(&mut self, ctx: &egui::Context, path: Option<String>) {
        self.shots += 1;
        let path = path.unwrap_or_else(|| {
            self.export_path(&format!("poisson-lab-screenshot-{}.png", self.shots))
                .to_string_lossy()
                .into_owned()
        });
        let status = self.shared_status.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |img| {
            let [w, h] = img.size;
            let bytes: Vec<u8> = img.pixels.iter().flat_map(|c| c.to_array()).collect();
            let msg = match image::RgbaImage::from_raw(w as u32, h as u32, bytes) {
                Some(rgba) => {
                    let mut buf = std::io::Cursor::new(Vec::new());
                    match rgba.write_to(&mut buf, image::ImageFormat::Png) {
                        Ok(()) => match poisson_core::io::write_file_atomic(
                            std::path::Path::new(&path),
                            buf.get_ref(),
                        ) {
                            Ok(()) => format!("screenshot saved to {path}"),
                            Err(e) => format!("cannot write {path}: {e}"),
                        },
                        Err(e) => format!("screenshot encoding failed: {e}"),
                    }
                }
                None => "screenshot had a bad size".into(),
            };
            if let Ok(mut s) = status.lock() {
                *s = Some(msg);
            }
            repaint.request_repaint();
        });
    }

    fn auto_screenshot(&mut self, ctx: &egui::Context) {
        let Some((path, frames)) = self.auto_screenshot.take() else {
            return;
        };
        if self.current.is_none() {
            self.auto_screenshot = Some((path, 0));
            ctx.request_repaint();
            return;
        }
        match frames {
            0..=3 => {
                self.auto_screenshot = Some((path, frames + 1));
                ctx.request_repaint();
            }
            4 => {
                self.screenshot(ctx, Some(path.clone()));
                self.auto_screenshot = Some((path, 5));
                ctx.request_repaint();
            }
            _ => {
                let done = self
                    .message
                    .as_deref()
                    .is_some_and(|m| m.contains("screenshot") || m.contains("cannot"));
                if done {
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                } else {
                    self.auto_screenshot = Some((path, frames + 1));
                    ctx.request_repaint();
                }
            }
        }
    }

    fn dropped_files(&mut self, ctx: &egui::Context) {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        if let Some(path) = dropped
            .into_iter()
            .map(|f| f.path().to_path_buf())
            .find(|p| !p.as_os_str().is_empty())
        {
            let p = path.to_string_lossy().into_owned();
            self.mask_path = p.clone();
            self.settings.shape = ShapeChoice::MaskFile(p);
        }
    }

    fn stats(&mut self, ui: &mut egui::Ui) {
        ui.heading("Statistics");
        if self.busy() {
            ui.horizontal(|ui| {
                ui.spinner();
                if self.worker.generating() {
                    ui.label(format!(
                        "generating… {} samples",
                        self.worker
                            .progress
                            .load(std::sync::atomic::Ordering::Relaxed)
                    ));
                } else {
                    ui.label("measuring statistics…");
                }
            });
        }
        if let Some(g) = &self.current {
            egui::Grid::new("stats").num_columns(2).show(ui, |ui| {
                let row = |ui: &mut egui::Ui, k: &str, v: String| {
                    ui.label(k);
                    ui.label(v);
                    ui.end_row();
                };
                row(ui, "count", g.set.len().to_string());
                row(ui, "time", format!("{:.4} s", g.secs));
                row(
                    ui,
                    "samples/s",
                    format!("{:.3e}", g.set.len() as f64 / g.secs.max(1e-9)),
                );
                row(ui, "rho", g.rho.map_or("n/a".into(), |r| format!("{r:.4}")));
                row(
                    ui,
                    "min distance",
                    match (g.min_distance, g.coverage) {
                        (Some(d), _) => format!("{d:.6}"),
                        (None, None) => "measuring…".into(),
                        (None, Some(_)) => "n/a".into(),
                    },
                );
                row(ui, "radius", format!("{:.6}", g.radius));
                row(
                    ui,
                    "uncovered",
                    g.coverage.map_or("measuring…".into(), |c| {
                        format!("{:.5} ± {:.5}", c.0, c.1)
                    }),
                );
                if !self.hide_timings {
                    let dt = ui.input(|i| i.unstable_dt) * 1e3;
                    row(ui, "frame", format!("{dt:.1} ms"));
                    if let Some(l) = self.latency {
                        row(ui, "change to frame", format!("{l:.3} s"));
                    }
                }
            });
        }
        if let Some(m) = &self.message {
            ui.colored_label(egui::Color32::from_rgb(230, 120, 60), m);
        }
        ui.separator();
        ui.checkbox(&mut self.show_spectrum, "spectrum (GPU)");
        if self.show_spectrum {
            self.spectrum_panel(ui);
        }
        ui.checkbox(&mut self.show_accuracy, "accuracy vs time");
        if self.show_accuracy {
            self.accuracy_panel(ui);
        }
    }

    fn spectrum_panel(&mut self, ui: &mut egui::Ui) {
        let id = self.set_id;
        if let Some((got, (img, radial))) = self.spectrum.lock().ok().and_then(|mut s| s.take()) {
            let tex = ui
                .ctx()
                .load_texture("spectrum", img, egui::TextureOptions::NEAREST);
            self.spectrum_tex = Some((got, tex, radial));
        }
        let stale = self
            .spectrum_tex
            .as_ref()
            .is_none_or(|(got, _, _)| *got != id);
        if stale && self.current.is_some() && self.spectrum_requested != id {
            self.spectrum_requested = id;
            let pts = self.points2();
            let slot = self.spectrum.clone();
            let gpu = self.gpu();
            let ctx = ui.ctx().clone();
            std::thread::spawn(move || {
                let set = vec![poisson_gpu::spectrum::to_fixed(
                    &pts,
                    [(0.0, 1.0), (0.0, 1.0)],
                )];
                let spec = match &gpu {
                    Some(g) => poisson_gpu::spectrum::periodogram_gpu(g, &set, 128),
                    None => poisson_gpu::spectrum::periodogram(&set, 128),
                };
                if let Ok(spec) = spec {
                    let img = spec.image();
                    let color = egui::ColorImage::from_rgba_unmultiplied(
                        [img.width() as usize, img.height() as usize],
                        img.as_raw(),
                    );
                    if let Ok(mut s) = slot.lock() {
                        *s = Some((id, (color, spec.radial_mean())));
                    }
                }
                ctx.request_repaint();
            });
        }
        if let Some((_, tex, radial)) = &self.spectrum_tex {
            ui.image((tex.id(), egui::vec2(200.0, 200.0)));
            let pts: Vec<[f64; 2]> = radial
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, &p)| [i as f64, p])
                .collect();
            egui_plot::Plot::new("radial").height(120.0).show(ui, |p| {
                p.line(egui_plot::Line::new(
                    "radial power",
                    egui_plot::PlotPoints::from(pts),
                ));
            });
        } else {
            ui.spinner();
        }
    }

    fn accuracy_panel(&mut self, ui: &mut egui::Ui) {
        if ui.button("measure rho and time against k").clicked()
            && let Ok((params, mask)) = worker::plan(&self.settings)
        {
            let slot = self.accuracy.clone();
            let ctx = ui.ctx().clone();
            std::thread::spawn(move || {
                let mut rows = Vec::new();
                let never = std::sync::atomic::AtomicBool::new(false);
                for k in [1, 2, 4, 8, 15, 30, 60, 120] {
                    let p = poisson_core::Params {
                        k,
                        ..params.clone()
                    };
                    let progress = std::sync::atomic::AtomicUsize::new(0);
                    if let Ok(g) = worker::generate(&p, mask.as_deref(), &progress, &never) {
                        rows.push((k, g.rho.unwrap_or(0.0), g.secs * 1e3));
                    }
                }
                if let Ok(mut s) = slot.lock() {
                    *s = Some((0, rows));
                }
                ctx.request_repaint();
            });
        }
        let rows = self
            .accuracy
            .lock()
            .ok()
            .and_then(|s| s.as_ref().map(|(_, r)| r.clone()));
        if let Some(rows) = rows {
            let rho: Vec<[f64; 2]> = rows.iter().map(|&(k, r, _)| [k as f64, r]).collect();
            let ms: Vec<[f64; 2]> = rows.iter().map(|&(k, _, t)| [k as f64, t]).collect();
            ui.label("rho against k");
            egui_plot::Plot::new("rho_k").height(110.0).show(ui, |p| {
                p.line(egui_plot::Line::new(
                    "rho",
                    egui_plot::PlotPoints::from(rho),
                ))
            });
            ui.label("generation ms against k");
            egui_plot::Plot::new("ms_k").height(110.0).show(ui, |p| {
                p.line(egui_plot::Line::new("ms", egui_plot::PlotPoints::from(ms)))
            });
        }
    }

    fn canvas(&mut self, ui: &mut egui::Ui) {
        let rect = ui.available_rect_before_wrap();
        let resp = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let side = rect.width().min(rect.height()).max(1.0);
        if resp.dragged() {
            let d = resp.drag_delta();
            self.center[0] -= d.x / (side * self.zoom);
            self.center[1] -= d.y / (side * self.zoom);
        }
        if resp.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.zoom = (self.zoom * (scroll * 0.003).exp()).clamp(0.2, 2000.0);
            }
        }
        let [bg, ..] = self.render_options().theme.palette();
        ui.painter()
            .rect_filled(rect, 0.0, egui::Color32::from_rgb(bg[0], bg[1], bg[2]));
        // Domain position (0..1 of the square view) to screen.
        let view = View::fit([0.0, 0.0], [1.0, 1.0], 1, 1, 0.02);
        let to_screen = |p: [f64; 2]| {
            let c = [
                ((p[0] - view.min[0]) / (view.max[0] - view.min[0])) as f32,
                ((view.max[1] - p[1]) / (view.max[1] - view.min[1])) as f32,
            ];
            egui::pos2(
                rect.center().x + (c[0] - self.center[0]) * side * self.zoom,
                rect.center().y + (c[1] - self.center[1]) * side * self.zoom,
            )
        };
        if let Some(g) = &mut self.growth {
            if g.playing {
                for _ in 0..self.settings.speed {
                    if !g.run.advance() {
                        g.playing = false;
                        break;
                    }
                }
            }
            let painter = ui.painter_at(rect);
            let scale = side * self.zoom / (view.max[0] - view.min[0]) as f32;
            let active: std::collections::HashSet<u32> = g.run.active().iter().copied().collect();
            for (i, p) in g.run.points().iter().enumerate() {
                let color = if active.contains(&(i as u32)) {
                    egui::Color32::from_rgb(255, 170, 60)
                } else {
                    egui::Color32::from_gray(150)
                };
                painter.circle_filled(to_screen(*p), 1.8, color);
            }
            if let Some(parent) = g.run.parent().and_then(|i| g.run.points().get(i)) {
                let c = to_screen(*parent);
                let r = self.settings.radius as f32 * scale;
                painter.circle_stroke(
                    c,
                    r,
                    egui::Stroke::new(1.0, egui::Color32::from_rgb(90, 170, 255)),
                );
                painter.circle_stroke(
                    c,
                    2.0 * r,
                    egui::Stroke::new(1.0, egui::Color32::from_rgb(90, 170, 255)),
                );
                painter.circle_filled(c, 3.0, egui::Color32::from_rgb(90, 170, 255));
            }
            painter.text(
                rect.left_top() + egui::vec2(8.0, 8.0),
                egui::Align2::LEFT_TOP,
                format!(
                    "growth: {} samples, {} active{}",
                    g.run.points().len(),
                    g.run.active().len(),
                    if g.run.is_done() { " (done)" } else { "" }
                ),
                egui::FontId::proportional(14.0),
                egui::Color32::from_gray(200),
            );
            return;
        }
        let ppp = ui.ctx().pixels_per_point();
        let mut opts = self.render_options();
        let cell = self.settings.radius / (self.settings.dim as f64).sqrt();
        let cell_px = cell as f32 * side * self.zoom / (view.max[0] - view.min[0]) as f32;
        if self.settings.grid && cell_px >= 6.0 {
            opts.grid = Some(cell);
        }
        match &self.render_state {
            Some(_) => {
                // Dots keep their size in points on high-DPI screens (disks ignore dot_px).
                opts.dot_px = 1.6 * ppp;
                let uniforms = Uniforms::canvas(
                    &opts,
                    &view,
                    rect.width() * ppp,
                    rect.height() * ppp,
                    [rect.min.x * ppp, rect.min.y * ppp],
                    self.zoom,
                    self.center,
                );
                if let Some(t) = self
                    .changed_at
                    .take_if(|_| self.current.is_some() && !self.worker.generating())
                {
                    self.latency = Some(t.elapsed().as_secs_f64());
                }
                let cb = CanvasCallback {
                    id: self.set_id,
                    instances: self.instances.clone(),
                    uniforms,
                    grid: opts.grid.is_some(),
                };
                ui.painter_at(rect)
                    .add(egui_wgpu::Callback::new_paint_callback(rect, cb));
            }
            None => {
                // Painter fallback (UI tests without a wgpu render state).
                let painter = ui.painter_at(rect);
                let [_, fg, ..] = opts.theme.palette();
                let color = egui::Color32::from_rgb(fg[0], fg[1], fg[2]);
                let scale = side * self.zoom / (view.max[0] - view.min[0]) as f32;
                let radius = if self.settings.disks {
                    (0.5 * self.settings.radius) as f32 * scale
                } else {
                    1.6
                };
                for p in self.points2() {
                    painter.circle_filled(to_screen(p), radius, color);
                }
            }
        }
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.ui_content(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, eframe::APP_KEY, &self.settings);
    }
}
