//! Bridson's growth animated: a lazy 2D run stepped a few samples per frame, with the active
//! samples and the current parent's shell drawn over the canvas.

use crate::settings::Settings;
use crate::worker;
use poisson_core::Samples;

/// A lazy 2D run.
struct Growth {
    run: Samples<2>,
    playing: bool,
}

/// The growth panel: play, step and stop, and the speed.
#[derive(Default)]
pub struct GrowthPanel {
    growth: Option<Growth>,
}

impl core::fmt::Debug for GrowthPanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("GrowthPanel")
            .field("state", &self.state())
            .finish()
    }
}

impl GrowthPanel {
    /// Samples and active samples, when a growth runs.
    #[must_use]
    pub fn state(&self) -> Option<(usize, usize)> {
        self.growth
            .as_ref()
            .map(|g| (g.run.points().len(), g.run.active().len()))
    }

    /// Whether the animation is playing (and so asks for the next frame).
    #[must_use]
    pub fn playing(&self) -> bool {
        self.growth.as_ref().is_some_and(|g| g.playing)
    }

    /// Whether a growth is shown instead of the finished set.
    #[must_use]
    pub fn active(&self) -> bool {
        self.growth.is_some()
    }

    /// The controls. A run that cannot start leaves its error in `message`.
    pub fn ui(&mut self, ui: &mut egui::Ui, settings: &mut Settings, message: &mut Option<String>) {
        ui.heading("Growth");
        ui.horizontal(|ui| {
            let playing = self.playing();
            if ui.button(if playing { "pause" } else { "play" }).clicked() {
                self.ensure(settings, message);
                if let Some(g) = &mut self.growth {
                    g.playing = !playing;
                }
            }
            if ui.button("step").clicked() {
                self.ensure(settings, message);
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
            egui::Slider::new(&mut settings.speed, 1..=2000)
                .logarithmic(true)
                .text("samples/frame"),
        );
    }

    /// Starts a growth of the current settings when none runs.
    fn ensure(&mut self, s: &Settings, message: &mut Option<String>) {
        if self.growth.is_some() {
            return;
        }
        let started = worker::plan(s).and_then(|(params, mask)| {
            let sampler = match mask {
                Some(m) => worker::mask_sampler(&params, m),
                None => params.sampler::<2>(),
            };
            Ok(sampler.and_then(|s| s.iter())?)
        });
        match started {
            Ok(run) => {
                self.growth = Some(Growth {
                    run,
                    playing: false,
                });
            }
            Err(e) => *message = Some(e.to_string()),
        }
    }

    /// Advances a playing growth by `speed` samples: called once per update, before drawing.
    pub fn step(&mut self, speed: usize) {
        if let Some(g) = &mut self.growth
            && g.playing
        {
            for _ in 0..speed {
                if !g.run.advance() {
                    g.playing = false;
                    break;
                }
            }
        }
    }

    /// Draws the growth: samples (active ones in orange), the current parent with its shell
    /// r..2r, and a caption. `to_screen` maps domain points; `scale` is pixels per unit.
    pub fn paint(
        &self,
        painter: &egui::Painter,
        rect: egui::Rect,
        to_screen: impl Fn([f64; 2]) -> egui::Pos2,
        scale: f32,
        radius: f64,
    ) {
        let Some(g) = &self.growth else {
            return;
        };
        let mut active = vec![false; g.run.points().len()];
        for &i in g.run.active() {
            active[i as usize] = true;
        }
        for (p, &a) in g.run.points().iter().zip(&active) {
            let color = if a {
                egui::Color32::from_rgb(255, 170, 60)
            } else {
                egui::Color32::from_gray(150)
            };
            painter.circle_filled(to_screen(*p), 1.8, color);
        }
        if let Some(parent) = g.run.parent().and_then(|i| g.run.points().get(i)) {
            let c = to_screen(*parent);
            let r = radius as f32 * scale;
            let blue = egui::Color32::from_rgb(90, 170, 255);
            painter.circle_stroke(c, r, egui::Stroke::new(1.0, blue));
            painter.circle_stroke(c, 2.0 * r, egui::Stroke::new(1.0, blue));
            painter.circle_filled(c, 3.0, blue);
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
    }
}
