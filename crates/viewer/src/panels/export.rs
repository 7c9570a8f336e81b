//! Export: screenshots of the window, the canvas as a PNG at any size, and point files.

use crate::settings::Settings;
use poisson_core::PointSet;
use poisson_gpu::{Gpu, PointRenderer, RenderOptions, View};
use poisson_io as io;
use poisson_plot::png;
use std::path::PathBuf;
use std::sync::mpsc;

/// The export panel, and the screenshot that the real-window test asks for.
#[derive(Debug)]
pub struct ExportPanel {
    shots: u32,
    /// Messages from screenshot callbacks, which run after the frame.
    status_tx: mpsc::Sender<String>,
    status_rx: mpsc::Receiver<String>,
    /// `POISSON_LAB_SCREENSHOT`: the path to save once the first set is on screen, and the
    /// frames counted since.
    pub auto_screenshot: Option<(String, u32)>,
}

impl Default for ExportPanel {
    fn default() -> Self {
        let (status_tx, status_rx) = mpsc::channel();
        Self {
            shots: 0,
            status_tx,
            status_rx,
            auto_screenshot: None,
        }
    }
}

/// What an export needs from the app.
pub struct Exported<'a> {
    /// The current set.
    pub set: Option<&'a PointSet>,
    /// The parameters it was made with (for the SVG's radii and bounds).
    pub params: Option<poisson_core::Params>,
    /// Its 2D projection.
    pub points: &'a [[f64; 2]],
    /// The canvas's drawing options.
    pub options: RenderOptions,
    /// The device, when the wgpu renderer runs.
    pub gpu: Option<&'a Gpu>,
}

impl ExportPanel {
    /// The latest message of a screenshot callback, if one arrived.
    pub fn status(&mut self) -> Option<String> {
        self.status_rx.try_iter().last()
    }

    /// The controls; a finished export leaves its message in `message`.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        s: &mut Settings,
        what: &Exported<'_>,
        message: &mut Option<String>,
    ) {
        ui.heading("Export");
        ui.horizontal(|ui| {
            let label = ui.label("folder");
            ui.text_edit_singleline(&mut s.export_dir)
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            ui.add(
                egui::DragValue::new(&mut s.export_size.0)
                    .range(16..=16384)
                    .suffix(" px"),
            );
            ui.label("x");
            ui.add(
                egui::DragValue::new(&mut s.export_size.1)
                    .range(16..=16384)
                    .suffix(" px"),
            );
        });
        ui.horizontal_wrapped(|ui| {
            if ui.button("screenshot (F12)").clicked() {
                let ctx = ui.ctx().clone();
                self.screenshot(&ctx, s, None);
            }
            if ui.button("PNG").clicked() {
                *message = Some(export_png(s, what));
            }
            for (label, fmt) in [
                ("CSV", io::Format::Csv),
                ("JSON", io::Format::Json),
                ("NPY", io::Format::Npy),
            ] {
                if ui.button(label).clicked() {
                    *message = Some(export_points(s, what.set, fmt));
                }
            }
            if ui.button("SVG").clicked() {
                *message = Some(export_svg(s, what));
            }
        });
    }

    /// Saves the window as `path` (or a numbered file in the export folder) after this frame.
    pub fn screenshot(&mut self, ctx: &egui::Context, s: &Settings, path: Option<String>) {
        self.shots += 1;
        let path = path.unwrap_or_else(|| {
            export_path(s, &format!("poisson-lab-screenshot-{}.png", self.shots))
                .to_string_lossy()
                .into_owned()
        });
        let status = self.status_tx.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |img| {
            let [w, h] = img.size;
            let bytes: Vec<u8> = img.pixels.iter().flat_map(|c| c.to_array()).collect();
            let msg = match image::RgbaImage::from_raw(w as u32, h as u32, bytes) {
                Some(rgba) => match io::write_atomic(std::path::Path::new(&path), png::fill(&rgba))
                {
                    Ok(()) => format!("screenshot saved to {path}"),
                    Err(e) => format!("cannot write {path}: {e}"),
                },
                None => "screenshot had a bad size".into(),
            };
            let _ = status.send(msg);
            repaint.request_repaint();
        });
    }

    /// The real-window test's screenshot: a few frames after the first set is on screen, then
    /// close once it is saved. `message` is the app's latest message.
    pub fn auto_screenshot(
        &mut self,
        ctx: &egui::Context,
        s: &Settings,
        has_set: bool,
        message: Option<&str>,
    ) {
        let Some((path, frames)) = self.auto_screenshot.take() else {
            return;
        };
        if !has_set {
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
                self.screenshot(ctx, s, Some(path.clone()));
                self.auto_screenshot = Some((path, 5));
                ctx.request_repaint();
            }
            _ => {
                let done =
                    message.is_some_and(|m| m.contains("screenshot") || m.contains("cannot"));
                if done {
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                } else {
                    self.auto_screenshot = Some((path, frames + 1));
                    ctx.request_repaint();
                }
            }
        }
    }
}

pub(crate) fn export_path(s: &Settings, name: &str) -> PathBuf {
    std::path::Path::new(&s.export_dir).join(name)
}

/// Writes the set as a point file; returns the message to show.
fn export_points(s: &Settings, set: Option<&PointSet>, fmt: io::Format) -> String {
    let Some(set) = set else {
        return "nothing to export yet".into();
    };
    let ext = match fmt {
        io::Format::Csv => "csv",
        io::Format::Json => "json",
        io::Format::Npy => "npy",
    };
    let path = export_path(s, &format!("poisson-lab-points.{ext}"));
    match io::write_atomic(&path, |w| io::write(set, fmt, w)) {
        Ok(()) => format!("wrote {} points to {}", set.len(), path.display()),
        Err(e) => format!("cannot write {}: {e}", path.display()),
    }
}

/// Renders the canvas at the export size and writes it as a PNG; returns the message.
fn export_png(s: &Settings, what: &Exported<'_>) -> String {
    let Some(gpu) = what.gpu else {
        return "PNG export needs the wgpu renderer".into();
    };
    let (w, h) = s.export_size;
    let mut opts = what.options.clone();
    opts.width = w;
    opts.height = h;
    let view = View::fit([0.0, 0.0], [1.0, 1.0], w, h, 0.02);
    match PointRenderer::render(gpu, what.points, &view, &opts) {
        Ok(img) => {
            let path = export_path(s, "poisson-lab-canvas.png");
            match io::write_atomic(&path, png::fill(&img)) {
                Ok(()) => format!("wrote {w}x{h} PNG to {}", path.display()),
                Err(e) => format!("cannot write {}: {e}", path.display()),
            }
        }
        Err(e) => format!("render failed: {e}"),
    }
}

/// Writes the set as SVG circles at each sample's radius
/// ([`poisson_plot::svg::write_circles`]), atomically.
fn export_svg(s: &Settings, what: &Exported<'_>) -> String {
    let (Some(set), Some(params)) = (what.set, &what.params) else {
        return "nothing to export yet".into();
    };
    if set.dim != 2 {
        return format!("SVG needs a 2D set, this one is {}D", set.dim);
    }
    let circles = match params.circles(set) {
        Ok(c) => c,
        Err(e) => return format!("cannot write the SVG: {e}"),
    };
    let b = params.bounds();
    let bounds = [b[0], b[1]];
    let path = export_path(s, "poisson-lab.svg");
    match io::write_atomic(&path, |w| {
        poisson_plot::svg::write_circles(circles.iter().copied(), bounds, 0.5, w)
    }) {
        Ok(()) => format!("{} circles saved to {}", set.len(), path.display()),
        Err(e) => format!("cannot write {}: {e}", path.display()),
    }
}
