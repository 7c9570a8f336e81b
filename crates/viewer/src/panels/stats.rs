//! The statistics of the current set.

use crate::worker::{Generated, Worker};

/// Draws the statistics grid: count, time, rho, minimum distance, coverage, the frame time
/// and the latency of the last change. With `hide_timings` (for snapshots) every clock
/// reading is left out, so a picture of the panel does not depend on the machine's speed.
pub fn ui(
    ui: &mut egui::Ui,
    worker: &Worker,
    current: Option<&Generated>,
    latency: Option<f64>,
    hide_timings: bool,
) {
    ui.heading("Statistics");
    if worker.busy() {
        ui.horizontal(|ui| {
            ui.spinner();
            if worker.generating() {
                ui.label(format!(
                    "generating… {} samples",
                    worker.progress.load(std::sync::atomic::Ordering::Relaxed)
                ));
            } else {
                ui.label("measuring statistics…");
            }
        });
    }
    let Some(g) = current else {
        return;
    };
    egui::Grid::new("stats").num_columns(2).show(ui, |ui| {
        let row = |ui: &mut egui::Ui, k: &str, v: String| {
            ui.label(k);
            ui.label(v);
            ui.end_row();
        };
        row(ui, "count", g.set.len().to_string());
        if hide_timings {
            row(ui, "time", "(hidden)".into());
            row(ui, "samples/s", "(hidden)".into());
        } else {
            row(ui, "time", format!("{:.4} s", g.secs));
            row(
                ui,
                "samples/s",
                format!("{:.3e}", g.set.len() as f64 / g.secs.max(1e-9)),
            );
        }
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
        match (&g.field, g.scales.is_empty()) {
            (_, true) => row(ui, "radius", format!("{:.6}", g.radius)),
            (None, false) => row(ui, "rule", "measuring…".into()),
            (Some((pairs, f)), false) => {
                row(
                    ui,
                    "radius",
                    format!("{:.5} to {:.5}", f.radius_range.0, f.radius_range.1),
                );
                row(ui, "pairs < max(r)", pairs.to_string());
                row(
                    ui,
                    "density error",
                    format!(
                        "{:.1}% max, {:.1}% rms",
                        100.0 * f.max_relative_error,
                        100.0 * f.rms_relative_error
                    ),
                );
            }
        }
        row(
            ui,
            "uncovered",
            g.coverage.map_or("measuring…".into(), |c| {
                format!("{:.5} ± {:.5}", c.0, c.1)
            }),
        );
        if !hide_timings {
            let dt = ui.input(|i| i.unstable_dt) * 1e3;
            row(ui, "frame", format!("{dt:.1} ms"));
            if let Some(l) = latency {
                row(ui, "change to frame", format!("{l:.3} s"));
            }
        }
    });
}
