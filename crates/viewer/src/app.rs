//! The viewer app: it owns the settings, the background run and the panels, and lays them
//! out: controls on the left, statistics and analyses on the right, the canvas between.

use crate::canvas::{Canvas, CanvasResources, Frame};
use crate::panels::accuracy::AccuracyPanel;
use crate::panels::controls::ControlsPanel;
use crate::panels::export::{ExportPanel, Exported};
use crate::panels::growth::GrowthPanel;
use crate::panels::noise::NoisePanel;
use crate::panels::relax::RelaxPanel;
use crate::panels::scatter::ScatterPanel;
use crate::panels::spectrum::SpectrumPanel;
use crate::panels::stats;
use crate::panels::stipple::StipplePanel;
use crate::settings::{DensityChoice, Settings, ShapeChoice};
use crate::surface::View3d;
use crate::worker::{self, Generated, Worker};
use poisson_gpu::{Gpu, PointRenderer, RenderOptions, Style, Theme, View};
use std::sync::Arc;

/// The viewer's panels.
#[derive(Default)]
struct Panels {
    controls: ControlsPanel,
    growth: GrowthPanel,
    relax: RelaxPanel,
    export: ExportPanel,
    spectrum: SpectrumPanel,
    accuracy: AccuracyPanel,
    noise: NoisePanel,
    stipple: StipplePanel,
    scatter: ScatterPanel,
}

/// The viewer.
pub struct ViewerApp {
    /// The user's settings (persisted).
    pub settings: Settings,
    /// The device of the wgpu canvas, when there is one (exports and the spectrum use it).
    gpu: Option<Arc<Gpu>>,
    worker: Worker,
    run_key: String,
    /// The latest finished set.
    pub current: Option<Generated>,
    set_id: u64,
    /// The last error or status message.
    pub message: Option<String>,
    /// Show timings as fixed text, so UI snapshots do not depend on the clock.
    pub hide_timings: bool,
    canvas: Canvas,
    /// The 3D view, for sets on a mesh and (when chosen) 3D sets.
    view3d: View3d,
    /// The current set projected on the shown axes, with the set id and axes it was made
    /// for: made once per set (or change of axes), not on every frame.
    projected: (u64, (usize, usize), Vec<[f64; 2]>),
    /// The panels, one file each in `panels/`.
    panels: Panels,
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
        let mut app = Self::with_settings(settings, cc.wgpu_render_state.clone());
        // For the real-window test: save a screenshot once the first set is on screen, then quit.
        app.panels.export.auto_screenshot =
            std::env::var("POISSON_LAB_SCREENSHOT").ok().map(|p| (p, 0));
        app
    }

    /// An app over any egui host. With a wgpu `render_state` (eframe's, or a test harness's)
    /// the canvas draws with the point renderer; with `None` it falls back to egui's painter.
    #[must_use]
    pub fn with_settings(settings: Settings, render_state: Option<egui_wgpu::RenderState>) -> Self {
        let gpu = render_state.map(|rs| {
            CanvasResources::install(&rs);
            Arc::new(Gpu::from_parts(
                rs.device.clone(),
                rs.queue.clone(),
                rs.adapter.get_info(),
                rs.device.limits(),
                false,
            ))
        });
        Self {
            settings,
            gpu,
            worker: Worker::default(),
            run_key: String::new(),
            current: None,
            set_id: 0,
            message: None,
            hide_timings: false,
            canvas: Canvas::default(),
            view3d: View3d::default(),
            projected: (0, (0, 1), Vec::new()),
            panels: Panels::default(),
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
        self.panels.growth.state()
    }

    /// Seconds from the last change of the settings to the frame that first drew its set
    /// (what the statistics panel shows as the latency); `None` until one was drawn.
    #[must_use]
    pub fn latency(&self) -> Option<f64> {
        self.latency
    }

    /// Iterations the relaxation panel has run on the shown set, when one is under way.
    #[must_use]
    pub fn relax_iterations(&self) -> Option<usize> {
        self.panels.relax.iterations()
    }

    /// The relaxation panel's settings, for tests and scripted sessions.
    pub fn relax_panel(&mut self) -> &mut RelaxPanel {
        &mut self.panels.relax
    }

    /// The Stipple window's state, for tests and scripted sessions.
    pub fn stipple_panel(&mut self) -> &mut StipplePanel {
        &mut self.panels.stipple
    }

    /// The Scatter window (several classes and the density brush), for tests and front ends.
    pub fn scatter_panel(&mut self) -> &mut ScatterPanel {
        &mut self.panels.scatter
    }

    /// Shows `coords` (a relaxation's step of the current set) as the current set: a new set
    /// id, its projection and instances, and its minimum distance and rho measured again.
    fn show_relaxed(&mut self, coords: Vec<f64>) {
        let Some(g) = &mut self.current else {
            return;
        };
        g.set.coords = coords;
        let bounds = g.params.bounds();
        let periodic = g.params.periodic().then_some(bounds.as_slice());
        g.min_distance = poisson_measure::min_distance(&g.set.coords, g.set.dim, periodic);
        let volume: f64 = bounds.iter().map(|(lo, hi)| hi - lo).product();
        g.rho = g
            .min_distance
            .and_then(|m| poisson_measure::rho(m, g.set.len(), volume, g.set.dim));
        g.coverage = None;
        self.set_id += 1;
        self.panels.relax.adopt(self.set_id);
        self.refresh_instances();
    }

    /// The projection and the canvas's instances of the current set, made again.
    fn refresh_instances(&mut self) {
        self.refresh_projection();
        let view = View::fit([0.0, 0.0], [1.0, 1.0], 1, 1, 0.02);
        let scales = self.current.as_ref().map_or(&[][..], |g| &g.scales[..]);
        self.canvas.instances = Arc::new(PointRenderer::instances_scaled(
            &self.projected.2,
            scales,
            &view,
        ));
    }

    /// Whether a generation is in flight.
    #[must_use]
    pub fn busy(&self) -> bool {
        self.worker.busy()
    }

    /// Whether the canvas draws with the wgpu point renderer.
    #[must_use]
    pub fn uses_wgpu(&self) -> bool {
        self.gpu.is_some()
    }

    /// Projects the current set on the shown axes when the set or the axes changed.
    fn refresh_projection(&mut self) {
        let key = (self.set_id, self.axes());
        if (self.projected.0, self.projected.1) == key {
            return;
        }
        let points = self
            .current
            .as_ref()
            .and_then(|g| poisson_gpu::project(&g.set, key.1).ok())
            .unwrap_or_default();
        self.projected = (key.0, key.1, points);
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
        match worker::plan(&self.settings)
            .and_then(|(params, mask)| Ok((params, mask, worker::mesh_of(&self.settings)?)))
        {
            Ok((params, mask, mesh)) => {
                self.message = None;
                let device = if self.settings.gpu {
                    worker::Device::Gpu(self.gpu.clone())
                } else {
                    worker::Device::Cpu
                };
                self.worker.start(ctx, params, mask, mesh, device);
            }
            Err(e) => self.message = Some(e.to_string()),
        }
    }

    /// Takes what the background run finished: the set, then its statistics.
    fn collect(&mut self) {
        if let Some(result) = self.worker.take() {
            match result {
                Ok(g) => {
                    self.set_id += 1;
                    self.current = Some(g);
                    self.refresh_instances();
                }
                Err(e) => self.message = Some(e.to_string()),
            }
        }
        if let Some(m) = self.worker.take_measured()
            && let Some(g) = &mut self.current
        {
            g.min_distance = m.min_distance;
            g.coverage = Some(m.coverage);
            g.field = m.field;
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
            radius: match self.settings.density {
                DensityChoice::None => self.settings.radius,
                _ => self.settings.r_min.min(self.settings.r_max),
            },
            dot_px: 1.6,
            grid: None,
            grid_origin: [0.0, 0.0],
            by_order: self.settings.by_order,
            ..RenderOptions::default()
        }
    }

    /// The UI, inside any `Ui` (eframe's root or a test harness).
    pub fn ui_content(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.collect();
        self.refresh_projection();
        self.maybe_start(&ctx);
        self.panels.controls.dropped_files(&ctx, &mut self.settings);
        if ctx.input(|i| i.key_pressed(egui::Key::F12)) {
            self.panels.export.screenshot(&ctx, &self.settings, None);
        }
        if let Some(s) = self.panels.export.status() {
            self.message = Some(s);
        }
        // The animation steps here, once per update, not while the canvas paints.
        self.panels.growth.step(self.settings.speed);
        if let Some(coords) = self.panels.relax.step(self.set_id, &mut self.message) {
            self.show_relaxed(coords);
        }
        egui::Panel::left("controls")
            .resizable(false)
            .exact_size(270.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.left(ui));
            });
        egui::Panel::right("stats")
            .resizable(false)
            .exact_size(240.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.right(ui));
            });
        let outline: Vec<Vec<[f64; 2]>> = self
            .current
            .as_ref()
            .and_then(|g| g.params.polygon())
            .map(|p| p.parts().iter().flatten().cloned().collect())
            .unwrap_or_default();
        let in_3d = self
            .current
            .as_ref()
            .filter(|g| g.mesh.is_some() || (self.settings.view3d && g.set.dim == 3));
        if let Some(g) = in_3d {
            let (id, light) = (self.set_id, self.settings.light);
            let view = &mut self.view3d;
            let gpu = self.gpu.as_deref();
            egui::CentralPanel::default_margins().show(ui, |ui| {
                view.show(ui, g, id, gpu, light);
            });
            if self.changed_at.is_some() && !self.worker.generating() {
                self.latency = self.changed_at.take().map(|t| t.elapsed().as_secs_f64());
            }
        } else {
            self.central(ui, &outline);
        }
        self.panels.spectrum.ui(
            &ctx,
            self.set_id,
            &self.projected.2,
            &self.settings,
            self.gpu.as_ref(),
        );
        self.panels.noise.ui(&ctx, self.hide_timings);
        self.panels.stipple.ui(&ctx, &self.settings);
        self.panels.scatter.ui(&ctx, self.hide_timings);
        if self.busy()
            || self.panels.growth.playing()
            || self.panels.relax.playing()
            || self.panels.stipple.playing()
        {
            ctx.request_repaint();
        }
        self.panels.export.auto_screenshot(
            &ctx,
            &self.settings,
            self.current.is_some(),
            self.message.as_deref(),
        );
    }

    /// The 2D canvas in the central panel (the point renderer, pan and zoom).
    fn central(&mut self, ui: &mut egui::Ui, outline: &[Vec<[f64; 2]>]) {
        egui::CentralPanel::default_margins().show(ui, |ui| {
            let frame = Frame {
                outline,
                id: self.set_id,
                options: self.render_options(),
                dim: self.settings.dim,
                grid: self.settings.grid,
                wgpu: self.gpu.is_some(),
                points: &self.projected.2,
                growth: &self.panels.growth,
            };
            let drew_set = self.canvas.show(ui, &frame);
            if drew_set
                && let Some(t) = self
                    .changed_at
                    .take_if(|_| self.current.is_some() && !self.worker.generating())
            {
                self.latency = Some(t.elapsed().as_secs_f64());
            }
        });
    }

    /// The left column: settings, growth and export.
    fn left(&mut self, ui: &mut egui::Ui) {
        if self.panels.controls.ui(ui, &mut self.settings) {
            self.canvas.reset();
            self.view3d.reset();
        }
        ui.separator();
        self.panels
            .growth
            .ui(ui, &mut self.settings, &mut self.message);
        ui.separator();
        let masked = matches!(
            self.settings.shape,
            ShapeChoice::Mask(_) | ShapeChoice::MaskFile(_)
        );
        if let Some(coords) = self.panels.relax.ui(
            ui,
            self.current.as_ref(),
            (self.set_id, masked),
            &mut self.message,
        ) {
            self.show_relaxed(coords);
        }
        ui.separator();
        let what = Exported {
            set: self.current.as_ref().map(|g| &g.set),
            params: self.current.as_ref().map(|g| g.params.clone()),
            points: &self.projected.2,
            options: self.render_options(),
            gpu: self.gpu.as_deref(),
        };
        self.panels
            .export
            .ui(ui, &mut self.settings, &what, &mut self.message);
    }

    /// The right column: statistics, the message, the spectrum and the accuracy panel.
    fn right(&mut self, ui: &mut egui::Ui) {
        stats::ui(
            ui,
            &self.worker,
            self.current.as_ref(),
            self.latency,
            self.hide_timings,
        );
        if let Some(m) = &self.message {
            ui.colored_label(egui::Color32::from_rgb(230, 120, 60), m);
        }
        ui.separator();
        ui.checkbox(&mut self.panels.spectrum.show, "spectrum (window)");
        ui.checkbox(&mut self.panels.accuracy.show, "accuracy vs time");
        ui.checkbox(&mut self.panels.noise.show, "noise masks (window)");
        ui.checkbox(&mut self.panels.stipple.show, "stipple a photo (window)");
        ui.checkbox(&mut self.panels.scatter.show, "scatter classes (window)");
        if self.panels.accuracy.show {
            self.panels.accuracy.ui(ui, &self.settings);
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
