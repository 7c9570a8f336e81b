//! What accuracy costs in time, live: rho and generation time against k for the current
//! settings, measured off the UI thread.

use crate::settings::Settings;
use crate::worker;
use poll_promise::Promise;

/// (k, rho, milliseconds) per k.
type Rows = Vec<(usize, f64, f64)>;

/// The values of k measured.
pub const KS: [usize; 8] = [1, 2, 4, 8, 15, 30, 60, 120];

/// The accuracy panel.
#[derive(Default)]
pub struct AccuracyPanel {
    /// Whether the panel is open.
    pub show: bool,
    rows: Option<Promise<Rows>>,
}

impl core::fmt::Debug for AccuracyPanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("AccuracyPanel")
            .field("show", &self.show)
            .finish_non_exhaustive()
    }
}

impl AccuracyPanel {
    /// The button that starts a measurement, and the plots of the last one.
    pub fn ui(&mut self, ui: &mut egui::Ui, settings: &Settings) {
        if ui.button("measure rho and time against k").clicked()
            && let Ok((params, mask)) = worker::plan(settings)
        {
            let promise = crate::background::spawn(ui.ctx(), move || {
                let mut rows = Vec::new();
                let never = std::sync::atomic::AtomicBool::new(false);
                for k in KS {
                    let mut p = params.clone();
                    p = p.with_k(k);
                    let progress = std::sync::atomic::AtomicUsize::new(0);
                    if let Ok(g) =
                        worker::generate(&p, mask.as_ref(), &worker::Device::Cpu, &progress, &never)
                    {
                        rows.push((k, g.rho.unwrap_or(0.0), g.secs * 1e3));
                    }
                }
                rows
            });
            self.rows = Some(promise);
        }
        let Some(rows) = self.rows.as_ref().and_then(Promise::ready) else {
            return;
        };
        let rho: Vec<[f64; 2]> = rows.iter().map(|&(k, r, _)| [k as f64, r]).collect();
        let ms: Vec<[f64; 2]> = rows.iter().map(|&(k, _, t)| [k as f64, t]).collect();
        let k = settings.k as f64;
        egui_plot::Plot::new("rho_k")
            .height(150.0)
            .x_axis_label("k (candidates per active sample)")
            .y_axis_label("rho")
            .show(ui, |p| {
                p.line(egui_plot::Line::new(
                    "rho",
                    egui_plot::PlotPoints::from(rho),
                ));
                p.vline(egui_plot::VLine::new("current k", k));
            });
        egui_plot::Plot::new("ms_k")
            .height(150.0)
            .x_axis_label("k (candidates per active sample)")
            .y_axis_label("generation (ms)")
            .show(ui, |p| {
                p.line(egui_plot::Line::new("ms", egui_plot::PlotPoints::from(ms)));
                p.vline(egui_plot::VLine::new("current k", k));
            });
    }
}
