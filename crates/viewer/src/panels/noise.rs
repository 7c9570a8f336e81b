//! The Noise window: a blue-noise mask made with sliders (size, sigma, kind, seed), shown
//! with the binary pattern at any threshold, its spectrum at that level and a gradient
//! dithered with it; exported as PNG.

use poisson_measure::mask::{LevelSpectrum, mask_levels};
use poisson_noise::{Grey, Kind, Mask, Settings, Thresholds, dither};
use poll_promise::Promise;

/// The levels whose low-band energy the window lists.
const LEVELS: [f64; 5] = [0.05, 0.25, 0.5, 0.75, 0.95];

/// What the window's settings make, computed off the UI thread.
struct Made {
    key: Key,
    mask: Mask,
    /// Low-band energy at each of [`LEVELS`].
    bands: Vec<f64>,
    secs: f64,
}

/// The settings a mask is made from.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key {
    side: usize,
    depth: usize,
    sigma: f64,
    stbn: bool,
    seed: u64,
}

/// Pictures shown, remade when the mask or the threshold changes.
struct Shown {
    at: (Key, f32, usize),
    mask: egui::TextureHandle,
    pattern: egui::TextureHandle,
    dithered: egui::TextureHandle,
    level: LevelSpectrum,
}

/// The Noise window's state.
pub struct NoisePanel {
    /// Whether the window is open.
    pub show: bool,
    /// The mask's side in pixels.
    pub side: usize,
    /// The energy kernel's sigma.
    pub sigma: f64,
    /// Spatiotemporal (8 slices) instead of void-and-cluster.
    pub stbn: bool,
    /// The seed.
    pub seed: u64,
    /// The threshold shown, a share of the pixels.
    pub threshold: f32,
    /// The slice shown of a spatiotemporal mask.
    pub slice: usize,
    /// Where "export PNG" writes.
    pub path: String,
    job: Option<Promise<Result<Made, crate::error::ViewerError>>>,
    made: Option<Made>,
    shown: Option<Shown>,
    status: Option<String>,
}

impl Default for NoisePanel {
    fn default() -> Self {
        Self {
            show: false,
            side: 64,
            sigma: poisson_noise::DEFAULT_SIGMA,
            stbn: false,
            seed: 0,
            threshold: 0.25,
            slice: 0,
            path: "noise.png".into(),
            job: None,
            made: None,
            shown: None,
            status: None,
        }
    }
}

impl core::fmt::Debug for NoisePanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("NoisePanel")
            .field("show", &self.show)
            .field("side", &self.side)
            .finish_non_exhaustive()
    }
}

fn make(key: Key) -> Result<Made, crate::error::ViewerError> {
    let t = std::time::Instant::now();
    let (dims, kind) = if key.stbn {
        (vec![key.side, key.side, key.depth], Kind::Stbn)
    } else {
        (vec![key.side, key.side], Kind::VoidCluster)
    };
    let settings = Settings::new(&dims, kind)
        .and_then(|s| s.with_sigma(key.sigma))?
        .with_seed(key.seed);
    let mask = poisson_noise::generate(&settings, 2)?;
    let secs = t.elapsed().as_secs_f64();
    let first = slice_ranks(&mask, 0);
    let bands = mask_levels(&[key.side, key.side], &first, &LEVELS)?
        .iter()
        .map(|s| s.low_band)
        .collect();
    Ok(Made {
        key,
        mask,
        bands,
        secs,
    })
}

/// The ranks of slice `z` of a mask (the mask itself in 2D), re-ranked within the slice.
fn slice_ranks(mask: &Mask, z: usize) -> Vec<u32> {
    let s = mask.shape();
    let n = s.len(0) * s.len(1);
    poisson_measure::mask::ranks_of(&mask.ranks()[z * n..(z + 1) * n])
}

fn grey(ctx: &egui::Context, name: &str, w: usize, h: usize, px: &[u8]) -> egui::TextureHandle {
    ctx.load_texture(
        name,
        egui::ColorImage::from_gray([w, h], px),
        egui::TextureOptions::NEAREST,
    )
}

impl NoisePanel {
    fn key(&self) -> Key {
        Key {
            side: self.side,
            depth: 8,
            sigma: self.sigma,
            stbn: self.stbn,
            seed: self.seed,
        }
    }

    /// Starts a new mask when the settings changed, takes a finished one.
    fn update(&mut self, ctx: &egui::Context) {
        if let Some(done) = self.job.take_if(|p| p.ready().is_some()) {
            match done.block_and_take() {
                Ok(m) => {
                    self.made = Some(m);
                    self.status = None;
                }
                Err(e) => self.status = Some(e.to_string()),
            }
        }
        let key = self.key();
        if self.job.is_none() && self.made.as_ref().is_none_or(|m| m.key != key) {
            self.job = Some(crate::background::spawn(ctx, move || make(key)));
        }
        if self.job.is_some() {
            ctx.request_repaint();
        }
    }

    /// The pictures of the current mask at the current threshold.
    fn pictures(&mut self, ctx: &egui::Context) {
        let Some(m) = &self.made else { return };
        let z = if m.key.stbn {
            self.slice.min(m.key.depth - 1)
        } else {
            0
        };
        let at = (m.key, self.threshold, z);
        if self.shown.as_ref().is_some_and(|s| s.at == at) {
            return;
        }
        let side = m.key.side;
        let ranks = slice_ranks(&m.mask, z);
        let n = ranks.len();
        let mask_px: Vec<u8> = ranks
            .iter()
            .map(|&r| ((u64::from(r) * 256) / n as u64) as u8)
            .collect();
        let ones = ((f64::from(self.threshold) * n as f64).round() as usize).clamp(1, n - 1);
        let pattern: Vec<u8> = ranks
            .iter()
            .map(|&r| if (r as usize) < ones { 0 } else { 255 })
            .collect();
        let plane = Thresholds {
            width: side,
            height: side,
            values: ranks
                .iter()
                .map(|&r| ((u64::from(r) << 16) / n as u64) as u16)
                .collect(),
        };
        let (gw, gh) = (side * 4, side);
        let ramp = Grey {
            width: gw,
            height: gh,
            values: (0..gw * gh)
                .map(|i| ((i % gw) * 255 / (gw - 1)) as u8)
                .collect(),
        };
        let Ok(dithered) = dither(&ramp, &plane, 2) else {
            return;
        };
        let Ok(mut level) = mask_levels(&[side, side], &ranks, &[ones as f64 / n as f64]) else {
            return;
        };
        self.shown = Some(Shown {
            at,
            mask: grey(ctx, "noise-mask", side, side, &mask_px),
            pattern: grey(ctx, "noise-pattern", side, side, &pattern),
            dithered: grey(ctx, "noise-dithered", gw, gh, &dithered),
            level: level.remove(0),
        });
    }

    /// The window, when open; `hide_timings` shows the time as fixed text (for snapshots).
    pub fn ui(&mut self, ctx: &egui::Context, hide_timings: bool) {
        if !self.show {
            return;
        }
        self.update(ctx);
        self.pictures(ctx);
        let mut open = self.show;
        egui::Window::new("Noise")
            .open(&mut open)
            .default_size([560.0, 600.0])
            .default_pos(egui::pos2(320.0, 40.0))
            .show(ctx, |ui| self.contents(ui, hide_timings));
        self.show = open;
    }

    fn contents(&mut self, ui: &mut egui::Ui, hide_timings: bool) {
        ui.horizontal(|ui| {
            ui.label("size");
            for side in [32usize, 64, 128, 256] {
                ui.selectable_value(&mut self.side, side, format!("{side}"));
            }
            ui.checkbox(&mut self.stbn, "spatiotemporal (8 slices)");
        });
        ui.add(egui::Slider::new(&mut self.sigma, 0.5..=4.0).text("sigma"));
        ui.add(egui::Slider::new(&mut self.seed, 0..=99).text("seed"));
        ui.add(egui::Slider::new(&mut self.threshold, 0.01..=0.99).text("threshold"));
        if self.stbn {
            ui.add(egui::Slider::new(&mut self.slice, 0..=7).text("slice"));
        }
        if let Some(s) = &self.status {
            ui.colored_label(egui::Color32::from_rgb(230, 120, 60), s);
        }
        let Some(m) = &self.made else {
            ui.label("making the mask...");
            return;
        };
        let secs = if hide_timings {
            "--".to_string()
        } else {
            format!("{:.3}", m.secs)
        };
        ui.label(format!(
            "{}x{} {} mask in {secs} s",
            m.key.side,
            m.key.side,
            if m.key.stbn { "stbn" } else { "void-cluster" }
        ));
        let bands: Vec<String> = LEVELS
            .iter()
            .zip(&m.bands)
            .map(|(l, b)| format!("{:.0}%: {b:.3}", l * 100.0))
            .collect();
        ui.label(format!("low band (white noise 1): {}", bands.join(", ")));
        let Some(s) = &self.shown else { return };
        let size = egui::vec2(160.0, 160.0);
        ui.horizontal(|ui| {
            ui.vertical(|ui| {
                ui.label("mask");
                ui.add(egui::Image::new(&s.mask).fit_to_exact_size(size));
            });
            ui.vertical(|ui| {
                ui.label(format!("pattern below {:.0}%", self.threshold * 100.0));
                ui.add(egui::Image::new(&s.pattern).fit_to_exact_size(size));
            });
        });
        ui.label("a gradient dithered with the mask (tiled)");
        ui.add(egui::Image::new(&s.dithered).fit_to_exact_size(egui::vec2(480.0, 120.0)));
        ui.label(format!(
            "spectrum of the pattern: low band {:.3}",
            s.level.low_band
        ));
        let pts: Vec<[f64; 2]> = s
            .level
            .radial
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, &p)| [i as f64, p])
            .collect();
        egui_plot::Plot::new("noise_radial")
            .height(140.0)
            .x_axis_label("frequency (cycles per tile)")
            .y_axis_label("power (white = 1)")
            .show(ui, |p| {
                p.line(egui_plot::Line::new(
                    "radial",
                    egui_plot::PlotPoints::from(pts),
                ))
            });
        ui.horizontal(|ui| {
            let label = ui.label("export to");
            ui.text_edit_singleline(&mut self.path)
                .labelled_by(label.id);
            if ui.button("export PNG").clicked() {
                self.status = Some(self.export());
            }
        });
    }

    /// Writes the current mask (slice 0 of an stbn mask) as an 8-bit grey PNG, atomically.
    fn export(&self) -> String {
        let Some(m) = &self.made else {
            return "no mask yet".into();
        };
        let side = m.key.side as u32;
        let q = m.mask.quantised(8);
        let px: Vec<u8> = q[..(side * side) as usize]
            .iter()
            .map(|&v| v as u8)
            .collect();
        let Some(img) = image::GrayImage::from_raw(side, side, px) else {
            return "bad size".into();
        };
        match poisson_io::write_atomic(
            std::path::Path::new(&self.path),
            poisson_plot::png::fill(&img),
        ) {
            Ok(()) => format!("wrote {}", self.path),
            Err(e) => format!("cannot write {}: {e}", self.path),
        }
    }
}
