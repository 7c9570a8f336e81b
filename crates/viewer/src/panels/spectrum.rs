//! The spectrum of the current set, as `poisson-lab spectrum` measures it (the same
//! analysis: square crops inside the domain under a Hann window, or a small periodic box
//! whole; white noise gives 1), computed off the UI thread on the GPU when the wgpu renderer
//! runs. Shown in its own window so the plots are large enough to read: the periodogram, the
//! radial power against frequency in units of 1/r with the white level and the effective
//! Nyquist frequency, the anisotropy, and on request the radial curves of the other
//! algorithms and of random and jittered points at the same density.

use crate::background::spawn;
use crate::error::ViewerError;
use crate::settings::{Settings, ShapeChoice};
use poisson_core::{Algorithm, Params, ShapeKind, Spacing};
use poisson_gpu::Gpu;
use poisson_gpu::spectrum::analyse;
use poisson_measure::psa::{Analysis, Domain, Request};
use poll_promise::Promise;
use std::sync::Arc;

/// A radial curve: (frequency times r, power) points.
type Curve = Vec<[f64; 2]>;
/// Named curves to compare with.
type Curves = Vec<(String, Curve)>;

/// What one analysis gives the panel.
struct Computed {
    image: egui::ColorImage,
    radial: Curve,
    anisotropy: Curve,
    nyquist: f64,
    oscillation: f64,
    squares: usize,
    windowed: bool,
}

/// The spectrum panel.
#[derive(Default)]
pub struct SpectrumPanel {
    /// Whether the spectrum window is open.
    pub show: bool,
    /// Whether the comparison curves are wanted.
    compare: bool,
    pending: Option<(u64, Promise<Result<Computed, ViewerError>>)>,
    shown: Option<(u64, egui::TextureHandle, Computed)>,
    error: Option<String>,
    pending_cmp: Option<(u64, Promise<Curves>)>,
    shown_cmp: Option<(u64, Curves)>,
}

impl core::fmt::Debug for SpectrumPanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("SpectrumPanel")
            .field("show", &self.show)
            .field("compare", &self.compare)
            .finish_non_exhaustive()
    }
}

/// The analysed domain of the viewer's settings (a mask is analysed in its unit box).
fn domain(s: &Settings) -> Domain {
    Domain {
        bounds: [(0.0, 1.0), (0.0, 1.0)],
        disk: s.shape == ShapeChoice::Circle,
        periodic: s.periodic && s.shape == ShapeChoice::Rectangle,
    }
}

fn curve(an: &Analysis, values: &[f64], r: f64) -> Curve {
    an.frequencies
        .iter()
        .zip(values)
        .filter(|(_, v)| v.is_finite())
        .map(|(f, v)| [f * r, *v])
        .collect()
}

fn compute(
    points: &[[f64; 2]],
    d: Domain,
    r: f64,
    gpu: Option<&Gpu>,
) -> Result<Computed, ViewerError> {
    let req = Request {
        domain: d,
        radius: Some(r),
        frequencies: None,
    };
    let an = analyse(&[points.to_vec()], &req, gpu)?;
    let img = an.image();
    Ok(Computed {
        image: egui::ColorImage::from_rgba_unmultiplied(
            [img.width() as usize, img.height() as usize],
            img.as_raw(),
        ),
        radial: curve(&an, &an.radial, r),
        anisotropy: curve(&an, &an.anisotropy_db, r),
        nyquist: an.effective_nyquist * r,
        oscillation: an.oscillation,
        squares: an.squares,
        windowed: an.windowed,
    })
}

/// The radial curves of the other algorithms and of random and jittered points, at the
/// radius and density of the current set, each in the unit box (CPU twin: the GPU is the
/// canvas's).
fn comparison(s: &Settings, n: usize) -> Curves {
    let r = s.radius;
    let d = Domain {
        bounds: [(0.0, 1.0), (0.0, 1.0)],
        disk: false,
        periodic: false,
    };
    let req = Request {
        domain: d,
        radius: Some(r),
        frequencies: None,
    };
    let mut out = Vec::new();
    let mut push = |name: String, pts: Vec<[f64; 2]>| {
        if let Ok(an) = analyse(&[pts], &req, None) {
            out.push((name, curve(&an, &an.radial, r)));
        }
    };
    for a in [Algorithm::Bridson, Algorithm::Surface, Algorithm::Dart] {
        let mut p = Params::new(2, Spacing::Radius(r));
        p = p.with_k(s.k);
        p = p.with_seed(s.seed);
        p = p.with_algorithm(a);
        p = p.with_shape(ShapeKind::Box);
        if let Ok(set) = p.build().and_then(|s| s.generate(&mut |_| {}, None)) {
            let pts = set.iter().map(|p| [p[0], p[1]]).collect();
            push(a.name().to_string(), pts);
        }
    }
    // References at the density of the current set's domain.
    let area = if s.shape == ShapeChoice::Circle {
        core::f64::consts::PI * 0.25
    } else {
        1.0
    };
    let m = ((n as f64 / area).round() as usize).max(2);
    for reference in [
        poisson_measure::reference::Reference::Random,
        poisson_measure::reference::Reference::Jittered,
    ] {
        let flat = reference.points(m, s.seed);
        let pts = flat.chunks_exact(2).map(|c| [c[0], c[1]]).collect();
        push(reference.name().to_string(), pts);
    }
    out
}

impl SpectrumPanel {
    /// Polls the computations and starts the one for set `id` when it is not shown.
    fn update(
        &mut self,
        ctx: &egui::Context,
        id: u64,
        points: &[[f64; 2]],
        settings: &Settings,
        gpu: Option<&Arc<Gpu>>,
    ) {
        if let Some((got, promise)) = self.pending.take() {
            match promise.try_take() {
                Ok(Ok(c)) => {
                    let tex = ctx.load_texture(
                        "spectrum",
                        c.image.clone(),
                        egui::TextureOptions::NEAREST,
                    );
                    self.shown = Some((got, tex, c));
                    self.error = None;
                }
                Ok(Err(e)) => self.error = Some(e.to_string()),
                Err(promise) => self.pending = Some((got, promise)),
            }
        }
        if let Some((got, promise)) = self.pending_cmp.take() {
            match promise.try_take() {
                Ok(curves) => self.shown_cmp = Some((got, curves)),
                Err(promise) => self.pending_cmp = Some((got, promise)),
            }
        }
        let shown = self.shown.as_ref().map(|s| s.0);
        let pending = self.pending.as_ref().map(|p| p.0);
        if shown != Some(id) && pending != Some(id) && points.len() >= 2 {
            let (pts, d, r) = (points.to_vec(), domain(settings), settings.radius);
            let gpu = gpu.cloned();
            let promise = spawn(ctx, move || compute(&pts, d, r, gpu.as_deref()));
            self.pending = Some((id, promise));
        }
        let cmp_shown = self.shown_cmp.as_ref().map(|s| s.0);
        let cmp_pending = self.pending_cmp.as_ref().map(|p| p.0);
        if self.compare && cmp_shown != Some(id) && cmp_pending != Some(id) && points.len() >= 2 {
            let (s, n) = (settings.clone(), points.len());
            self.pending_cmp = Some((id, spawn(ctx, move || comparison(&s, n))));
        }
    }

    /// The spectrum window of set `id` (its 2D projection `points`).
    pub fn ui(
        &mut self,
        ctx: &egui::Context,
        id: u64,
        points: &[[f64; 2]],
        settings: &Settings,
        gpu: Option<&Arc<Gpu>>,
    ) {
        if !self.show {
            return;
        }
        self.update(ctx, id, points, settings, gpu);
        let mut open = self.show;
        egui::Window::new("Spectrum")
            .open(&mut open)
            .default_size([560.0, 640.0])
            .default_pos(egui::pos2(300.0, 30.0))
            .show(ctx, |ui| self.contents(ui));
        self.show = open;
    }

    fn contents(&mut self, ui: &mut egui::Ui) {
        if let Some(e) = &self.error {
            ui.colored_label(egui::Color32::from_rgb(230, 120, 60), e);
        }
        let Some((_, tex, c)) = &self.shown else {
            ui.spinner();
            return;
        };
        ui.horizontal(|ui| {
            ui.image((tex.id(), egui::vec2(200.0, 200.0)));
            ui.vertical(|ui| {
                ui.label(format!(
                    "{} square(s), {}",
                    c.squares,
                    if c.windowed {
                        "Hann-windowed crops inside the domain"
                    } else {
                        "the whole periodic box"
                    }
                ));
                ui.label(format!("effective Nyquist: {:.3} / r", c.nyquist));
                ui.label(format!("oscillation: {:.3}", c.oscillation));
                ui.checkbox(&mut self.compare, "compare algorithms and references");
            });
        });
        let cmp = self.shown_cmp.as_ref().map(|s| &s.1);
        egui_plot::Plot::new("radial")
            .height(240.0)
            .x_axis_label("frequency (cycles per r)")
            .y_axis_label("radial power (white = 1)")
            .legend(egui_plot::Legend::default())
            .show(ui, |p| {
                p.line(egui_plot::Line::new(
                    "this set",
                    egui_plot::PlotPoints::from(c.radial.clone()),
                ));
                if self.compare
                    && let Some(cmp) = cmp
                {
                    for (name, curve) in cmp {
                        p.line(egui_plot::Line::new(
                            name.clone(),
                            egui_plot::PlotPoints::from(curve.clone()),
                        ));
                    }
                }
                p.hline(egui_plot::HLine::new("white noise", 1.0));
                p.vline(egui_plot::VLine::new("effective Nyquist", c.nyquist));
            });
        egui_plot::Plot::new("anisotropy")
            .height(140.0)
            .x_axis_label("frequency (cycles per r)")
            .y_axis_label("anisotropy (dB)")
            .show(ui, |p| {
                p.line(egui_plot::Line::new(
                    "anisotropy",
                    egui_plot::PlotPoints::from(c.anisotropy.clone()),
                ));
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comparison_curves_tell_the_samplers_apart() {
        let s = Settings {
            radius: 0.02,
            ..Settings::default()
        };
        let curves = comparison(&s, 1900);
        let names: Vec<&str> = curves.iter().map(|c| c.0.as_str()).collect();
        assert_eq!(names, ["bridson", "surface", "dart", "random", "jittered"]);
        let low = |name: &str| {
            let c = &curves.iter().find(|c| c.0 == name).expect("a curve").1;
            let band: Vec<f64> = c
                .iter()
                .filter(|p| p[0] >= 0.05 && p[0] <= 0.3)
                .map(|p| p[1])
                .collect();
            band.iter().sum::<f64>() / band.len() as f64
        };
        // Random points are white; Poisson-disk sets are blue; a jittered grid in between.
        assert!((low("random") - 1.0).abs() < 0.35, "{}", low("random"));
        assert!(low("bridson") < 0.25, "{}", low("bridson"));
        assert!(low("jittered") < low("random"));
    }
}
