//! The Stipple window: a photo stippled live ([`poisson_relax::stipple::StippleRun`], a few
//! iterations a frame, the CLI's `stipple` bytes after as many), the pen's tour drawn over the
//! dots with its pen-up length on the page, and the page exported as a plotter's SVG.

use crate::settings::Settings;
use poisson_core::field::Luma;
use poisson_core::tour::{TourOptions, path_length, tour};
use poisson_plot::page::{DotStyle, Page, Plot, banded, fit, write_plot};
use poisson_relax::stipple::{Stipple, StippleRun};
use std::sync::Arc;

/// What defines a run: the picture, the count and whether the shares are evened.
type RunKey = (String, usize, bool);

/// The tour of the dots after some iterations, and the pen-up lengths (the data's units) of
/// the tour and of the dots' own order.
struct Toured {
    iterations: usize,
    order: Vec<usize>,
    tour: f64,
    generated: f64,
}

/// The Stipple window's state.
pub struct StipplePanel {
    /// Whether the window is open.
    pub show: bool,
    /// A built-in picture's name (`sphere`, `ramp`, `everything`) or a picture file's path.
    pub picture: String,
    /// Dots, exactly.
    pub count: usize,
    /// Even the cells' shares (`capacity`); off: weighted Voronoi stippling (`lloyd`).
    pub capacity: bool,
    /// Iterations per frame while playing.
    pub per_frame: usize,
    /// Draw the tour over the dots, and export the dots in its order.
    pub tour: bool,
    /// The page (`a4`, `letter`, `WxHmm`, `-landscape`), as `stipple --page` takes it.
    pub page: String,
    /// The page's margin, mm.
    pub margin: f64,
    /// The pen's width, mm (the dots' diameter on the page).
    pub pen: f64,
    /// The file name of the export, in the settings' export folder.
    pub file: String,
    /// The path typed for "open photo".
    pub typed: String,
    luma: Option<(String, Arc<Luma>)>,
    run: Option<(RunKey, StippleRun)>,
    toured: Option<Toured>,
    playing: bool,
    status: Option<String>,
}

impl Default for StipplePanel {
    fn default() -> Self {
        Self {
            show: false,
            picture: "sphere".into(),
            count: 2000,
            capacity: true,
            per_frame: 1,
            tour: true,
            page: "a4".into(),
            margin: 10.0,
            pen: 0.5,
            file: "poisson-lab-stipple.svg".into(),
            typed: String::new(),
            luma: None,
            run: None,
            toured: None,
            playing: false,
            status: None,
        }
    }
}

impl core::fmt::Debug for StipplePanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("StipplePanel")
            .field("picture", &self.picture)
            .field("count", &self.count)
            .field("iterations", &self.iterations())
            .finish_non_exhaustive()
    }
}

impl StipplePanel {
    /// Iterations run on the current stipples, when there are some.
    #[must_use]
    pub fn iterations(&self) -> Option<usize> {
        self.run.as_ref().map(|(_, r)| r.iterations())
    }

    /// The dots now, `x, y` each.
    #[must_use]
    pub fn points(&self) -> Option<&[f64]> {
        self.run.as_ref().map(|(_, r)| r.points())
    }

    /// The capacity deviation before each iteration run.
    #[must_use]
    pub fn deviations(&self) -> Option<&[f64]> {
        self.run.as_ref().map(|(_, r)| r.deviations())
    }

    /// The pen-up lengths (the data's units) of the tour and of the dots' own order, for
    /// the dots now, once the tour is drawn.
    #[must_use]
    pub fn pen_up(&self) -> Option<(f64, f64)> {
        self.fresh_tour().map(|t| (t.tour, t.generated))
    }

    /// The tour of the dots now, when it is drawn and was made for them.
    fn fresh_tour(&self) -> Option<&Toured> {
        self.toured
            .as_ref()
            .filter(|t| self.tour && Some(t.iterations) == self.iterations())
    }

    /// The last status or error of the window.
    #[must_use]
    pub fn status(&self) -> Option<&str> {
        self.status.as_deref()
    }

    /// Whether the relaxation plays (and so asks for the next frame).
    #[must_use]
    pub fn playing(&self) -> bool {
        self.show && self.playing
    }

    /// The window, when open: a step of the relaxation while playing, the controls, the
    /// dots and the tour.
    pub fn ui(&mut self, ctx: &egui::Context, settings: &Settings) {
        if !self.show {
            return;
        }
        self.ensure();
        if self.playing
            && let Some((_, run)) = &mut self.run
        {
            for _ in 0..self.per_frame {
                run.step();
            }
        }
        // The tour waits for a pause: at tens of thousands of dots it takes longer than a frame.
        if !self.playing {
            self.refresh_tour();
        }
        let mut open = self.show;
        egui::Window::new("Stipple")
            .open(&mut open)
            .default_size([460.0, 640.0])
            .show(ctx, |ui| self.contents(ui, settings));
        self.show = open;
    }

    /// The picture read (once a name), and a run started when the picture, the count or the
    /// method changed.
    fn ensure(&mut self) {
        if self.picture.is_empty() {
            return;
        }
        if self.luma.as_ref().is_none_or(|(p, _)| *p != self.picture) {
            let read = if crate::worker::PICTURES
                .iter()
                .any(|(n, _)| *n == self.picture)
            {
                crate::worker::builtin_picture(&self.picture)
            } else {
                crate::worker::picture_file(&self.picture)
            };
            match read {
                Ok(l) => self.luma = Some((self.picture.clone(), Arc::new(l))),
                Err(e) => {
                    self.status = Some(format!("stipple: {e}"));
                    self.picture = self.luma.as_ref().map_or_else(String::new, |l| l.0.clone());
                    return;
                }
            }
        }
        let Some((name, luma)) = &self.luma else {
            return;
        };
        let key = (name.clone(), self.count, self.capacity);
        if self.run.as_ref().is_some_and(|(k, _)| *k == key) {
            return;
        }
        let mut opts = Stipple::new(self.count);
        opts.capacity = self.capacity;
        let (w, h) = (luma.width() as f64, luma.height() as f64);
        let bounds = [(0.0, w / w.max(h)), (0.0, h / w.max(h))];
        match StippleRun::new(luma, bounds, &opts) {
            Ok(run) => {
                self.run = Some((key, run));
                self.toured = None;
            }
            Err(e) => {
                self.status = Some(format!("stipple: {e}"));
                self.run = None;
                self.playing = false;
            }
        }
    }

    /// The tour of the dots now, when it is drawn and the dots moved since.
    fn refresh_tour(&mut self) {
        let Some((_, run)) = &self.run else {
            return;
        };
        if !self.tour || self.toured.as_ref().map(|t| t.iterations) == Some(run.iterations()) {
            return;
        }
        let points = run.points();
        match tour(points, 2, &TourOptions::default()) {
            Ok(order) => {
                let identity: Vec<usize> = (0..points.len() / 2).collect();
                self.toured = Some(Toured {
                    iterations: run.iterations(),
                    tour: path_length(points, 2, &order),
                    generated: path_length(points, 2, &identity),
                    order,
                });
            }
            Err(e) => self.status = Some(format!("tour: {e}")),
        }
    }

    fn contents(&mut self, ui: &mut egui::Ui, settings: &Settings) {
        self.picture_row(ui);
        ui.add(
            egui::Slider::new(&mut self.count, 100..=50_000)
                .logarithmic(true)
                .text("stipples"),
        );
        ui.horizontal(|ui| {
            ui.radio_value(&mut self.capacity, true, "capacity");
            ui.radio_value(&mut self.capacity, false, "lloyd");
            ui.add(egui::Slider::new(&mut self.per_frame, 1..=10).text("iterations/frame"));
        });
        ui.horizontal(|ui| {
            let label = if self.playing {
                "pause stippling"
            } else {
                "relax stipples"
            };
            if ui.button(label).clicked() {
                self.playing = !self.playing;
            }
            if ui.button("stipple once").clicked()
                && let Some((_, run)) = &mut self.run
            {
                self.playing = false;
                run.step();
            }
            if ui.button("restart").clicked() {
                self.run = None;
            }
        });
        let page = Page::parse(&self.page, self.margin);
        if let Some((_, run)) = &self.run {
            let dev = run.deviations().last().copied().unwrap_or(f64::NAN);
            ui.label(format!(
                "{} dots, {} iterations, capacity deviation {dev:.4}",
                run.points().len() / 2,
                run.iterations()
            ));
        }
        ui.checkbox(&mut self.tour, "tour");
        if self.tour
            && let Some((t, g)) = self.pen_up()
            && let (Ok(p), Some((_, run))) = (&page, &self.run)
        {
            let mm = fit(p, run.bounds()).0;
            ui.label(format!(
                "pen-up {:.0} mm on the page ({:.0} mm in the dots' own order)",
                t * mm,
                g * mm
            ));
        }
        self.page_row(ui, settings, page);
        if let Some(s) = &self.status {
            ui.colored_label(egui::Color32::from_rgb(230, 120, 60), s);
        }
        self.paint(ui);
    }

    fn picture_row(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let label = ui.label("photo");
            ui.add(
                egui::TextEdit::singleline(&mut self.typed)
                    .hint_text("photo.jpg")
                    .desired_width(200.0),
            )
            .labelled_by(label.id);
            if ui.button("open photo").clicked() && !self.typed.is_empty() {
                self.picture = self.typed.clone();
                self.status = None;
            }
        });
        ui.horizontal(|ui| {
            for (name, _) in crate::worker::PICTURES {
                if ui.selectable_label(self.picture == name, name).clicked() {
                    self.picture = name.to_string();
                    self.status = None;
                }
            }
        });
    }

    fn page_row(
        &mut self,
        ui: &mut egui::Ui,
        settings: &Settings,
        page: Result<Page, poisson_plot::page::PageError>,
    ) {
        ui.horizontal(|ui| {
            let label = ui.label("page");
            ui.add(egui::TextEdit::singleline(&mut self.page).desired_width(90.0))
                .labelled_by(label.id);
            ui.add(
                egui::DragValue::new(&mut self.margin)
                    .range(0.0..=100.0)
                    .suffix(" mm margin"),
            );
            ui.add(
                egui::DragValue::new(&mut self.pen)
                    .range(0.05..=5.0)
                    .speed(0.01)
                    .suffix(" mm pen"),
            );
        });
        ui.horizontal(|ui| {
            let label = ui.label("file");
            ui.add(egui::TextEdit::singleline(&mut self.file).desired_width(180.0))
                .labelled_by(label.id);
            if ui.button("export page SVG").clicked() {
                // The tour of the dots written, also when it waited for a pause.
                self.refresh_tour();
                self.status = Some(match page {
                    Ok(p) => self.export(settings, p),
                    Err(e) => format!("page: {e}"),
                });
            }
        });
    }

    /// Writes the dots on the page (in the tour's order when it is drawn), atomically, as
    /// `stipple --page ... --format svg` does with one layer; returns the message to show.
    fn export(&self, settings: &Settings, page: Page) -> String {
        let Some((_, run)) = &self.run else {
            return "nothing to export yet".into();
        };
        let bounds = run.bounds();
        let r = self.pen / 2.0 / fit(&page, bounds).0;
        let circles: Vec<[f64; 3]> = run
            .points()
            .chunks_exact(2)
            .map(|p| [p[0], p[1], r])
            .collect();
        let keys = vec![0.0; circles.len()];
        let (mut dots, layers) = banded(&circles, &keys, 1, "tone");
        if let Some(t) = self.fresh_tour() {
            dots = t.order.iter().map(|&i| dots[i]).collect();
        }
        let plot = Plot {
            page,
            style: DotStyle::Circle,
            pen: self.pen,
            layers,
        };
        let path = crate::panels::export::export_path(settings, &self.file);
        match poisson_io::write_atomic(&path, |w| write_plot(&dots, bounds, &plot, w)) {
            Ok(()) => format!(
                "{} dots on the page saved to {}",
                dots.len(),
                path.display()
            ),
            Err(e) => format!("cannot write {}: {e}", path.display()),
        }
    }

    /// The dots on white paper, the tour in red over them.
    fn paint(&self, ui: &mut egui::Ui) {
        let Some((_, run)) = &self.run else {
            return;
        };
        let [(x0, x1), (y0, y1)] = run.bounds();
        let side = ui.available_width().clamp(200.0, 640.0);
        let scale = side / (x1 - x0).max(y1 - y0) as f32;
        let size = egui::vec2((x1 - x0) as f32 * scale, (y1 - y0) as f32 * scale);
        let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, egui::Color32::WHITE);
        let at = |p: &[f64]| {
            egui::pos2(
                rect.left() + (p[0] - x0) as f32 * scale,
                rect.bottom() - (p[1] - y0) as f32 * scale,
            )
        };
        let points = run.points();
        let n = points.len() / 2;
        let r = (0.35 * size.x * size.y / n.max(1) as f32)
            .sqrt()
            .clamp(0.6, 3.0);
        for p in points.chunks_exact(2) {
            painter.circle_filled(at(p), r, egui::Color32::BLACK);
        }
        if let Some(t) = self.fresh_tour() {
            let line: Vec<egui::Pos2> = t
                .order
                .iter()
                .map(|&i| at(&points[2 * i..2 * i + 2]))
                .collect();
            painter.add(egui::Shape::line(
                line,
                egui::Stroke::new(0.6, egui::Color32::from_rgb(220, 40, 40)),
            ));
        }
    }
}
