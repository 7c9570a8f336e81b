//! The periodogram of the current set and its radial profile, computed off the UI thread
//! (on the GPU when the wgpu renderer runs, else with the CPU twin).

use poisson_gpu::Gpu;
use poll_promise::Promise;
use std::sync::Arc;

/// The periodogram as a picture, and its radial mean.
type Computed = Option<(egui::ColorImage, Vec<f64>)>;

/// The spectrum panel.
#[derive(Default)]
pub struct SpectrumPanel {
    /// Whether the panel is open.
    pub show: bool,
    /// The computation for a set id.
    pending: Option<(u64, Promise<Computed>)>,
    /// The texture and radial mean of a set id.
    shown: Option<(u64, egui::TextureHandle, Vec<f64>)>,
}

impl core::fmt::Debug for SpectrumPanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("SpectrumPanel")
            .field("show", &self.show)
            .finish_non_exhaustive()
    }
}

impl SpectrumPanel {
    /// Draws the spectrum of set `id` (its 2D projection `points`), starting its computation
    /// when it is not the one shown.
    pub fn ui(&mut self, ui: &mut egui::Ui, id: u64, points: &[[f64; 2]], gpu: Option<&Arc<Gpu>>) {
        if let Some((got, promise)) = self.pending.take() {
            match promise.try_take() {
                Ok(Some((img, radial))) => {
                    let tex = ui
                        .ctx()
                        .load_texture("spectrum", img, egui::TextureOptions::NEAREST);
                    self.shown = Some((got, tex, radial));
                }
                Ok(None) => {}
                Err(promise) => self.pending = Some((got, promise)),
            }
        }
        let shown = self.shown.as_ref().map(|s| s.0);
        let pending = self.pending.as_ref().map(|p| p.0);
        if shown != Some(id) && pending != Some(id) && !points.is_empty() {
            let pts = points.to_vec();
            let gpu = gpu.cloned();
            let ctx = ui.ctx().clone();
            let (sender, promise) = Promise::new();
            std::thread::spawn(move || {
                let set = vec![poisson_gpu::spectrum::to_fixed(
                    &pts,
                    [(0.0, 1.0), (0.0, 1.0)],
                )];
                let spec = match &gpu {
                    Some(g) => poisson_gpu::spectrum::periodogram_gpu(g, &set, 128),
                    None => poisson_gpu::spectrum::periodogram(&set, 128),
                };
                sender.send(spec.ok().map(|spec| {
                    let img = spec.image();
                    let color = egui::ColorImage::from_rgba_unmultiplied(
                        [img.width() as usize, img.height() as usize],
                        img.as_raw(),
                    );
                    (color, spec.radial_mean())
                }));
                // After the send, so the frame it asks for finds the result.
                ctx.request_repaint();
            });
            self.pending = Some((id, promise));
        }
        if let Some((_, tex, radial)) = &self.shown {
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
}
