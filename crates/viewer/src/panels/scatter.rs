//! The Scatter window: several classes at once ([`poisson_core::classes`]), a colour a
//! class, and a density brush: painting on the canvas makes the classes denser under the
//! brush, and only a window around each dab is run again and spliced in
//! ([`respliced`]), so the set changes where it is painted and nowhere else.

use poisson_core::classes::{
    ClassRule, RMatrix, ScaleField, Scatter, Scattered, respliced, scatter, violations,
};
use poisson_plot::svg::CLASS_COLOURS;
use std::sync::Arc;
use std::time::Instant;

/// Painted cells an axis.
const PAINT_CELLS: usize = 256;

/// The least scale the brush paints: the grid of the classes is cut for it, so that every
/// edit keeps the same cells (and the same hashes).
pub const LEAST_SCALE: f64 = 0.6;

/// The Scatter window's state.
pub struct ScatterPanel {
    /// Whether the window is open.
    pub show: bool,
    /// Each class's radius, comma-separated.
    pub radii: String,
    /// The rule of the cross radii.
    pub rule: ClassRule,
    /// The seed.
    pub seed: u64,
    /// The brush's radius, in the unit square's units.
    pub brush: f64,
    /// The scale of the radii the brush paints, from the least (0.6) to 1 (1 erases).
    pub strength: f64,
    paint: Arc<Vec<f32>>,
    made: Option<(String, Scattered, RMatrix)>,
    last_ms: Option<f64>,
    /// The violations of the set shown, checked once a change.
    checked: Option<usize>,
    status: Option<String>,
}

impl Default for ScatterPanel {
    fn default() -> Self {
        Self {
            show: false,
            radii: "0.024,0.016,0.012".into(),
            rule: ClassRule::Optimal,
            seed: 0,
            brush: 0.06,
            strength: LEAST_SCALE,
            paint: Arc::new(vec![1.0; PAINT_CELLS * PAINT_CELLS]),
            made: None,
            last_ms: None,
            checked: None,
            status: None,
        }
    }
}

impl core::fmt::Debug for ScatterPanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("ScatterPanel")
            .field("show", &self.show)
            .field("radii", &self.radii)
            .field("rule", &self.rule)
            .field("samples", &self.set().map(|s| s.class.len()))
            .finish_non_exhaustive()
    }
}

impl ScatterPanel {
    /// The set shown, once made.
    #[must_use]
    pub fn set(&self) -> Option<&Scattered> {
        self.made.as_ref().map(|m| &m.1)
    }

    /// The radii between the classes of the set shown.
    #[must_use]
    pub fn matrix(&self) -> Option<&RMatrix> {
        self.made.as_ref().map(|m| &m.2)
    }

    /// Milliseconds the last brush dab's update took.
    #[must_use]
    pub fn last_update_ms(&self) -> Option<f64> {
        self.last_ms
    }

    /// The pairs of the set shown nearer than their radius (checked after every change by
    /// the independent sweep, [`violations`]).
    #[must_use]
    pub fn violations(&self) -> Option<usize> {
        self.checked
    }

    /// The message of a bad radius list, if any.
    #[must_use]
    pub fn status(&self) -> Option<&str> {
        self.status.as_deref()
    }

    /// The options of a run with the paint as it is.
    fn options(&self, matrix: RMatrix) -> Scatter {
        let paint = Arc::clone(&self.paint);
        let field: ScaleField = Arc::new(move |p: &[f64], _: usize| {
            let cell = |x: f64| ((x * PAINT_CELLS as f64) as usize).min(PAINT_CELLS - 1);
            f64::from(paint[cell(p[1]) * PAINT_CELLS + cell(p[0])])
        });
        Scatter::new(matrix)
            .with_seed(self.seed)
            .with_field(field, LEAST_SCALE)
    }

    /// The set made again from scratch when the radii, the rule or the seed changed.
    fn ensure(&mut self) {
        let key = format!("{}|{}|{}", self.radii, self.rule.name(), self.seed);
        if self.made.as_ref().is_some_and(|m| m.0 == key) {
            return;
        }
        let radii: Result<Vec<f64>, _> = self
            .radii
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect();
        let matrix = radii
            .map_err(|_| "radii: write numbers separated by commas".to_string())
            .and_then(|r| RMatrix::from_rule(2, &r, self.rule).map_err(|e| e.to_string()));
        match matrix.and_then(|m| {
            scatter(&[(0.0, 1.0); 2], &self.options(m.clone()))
                .map(|s| (s, m))
                .map_err(|e| e.to_string())
        }) {
            Ok((set, m)) => {
                self.checked = Some(violations(&set, &m));
                self.made = Some((key, set, m));
                self.status = None;
            }
            Err(e) => {
                self.status = Some(e);
                self.made = None;
            }
        }
    }

    /// Paints a dab of the brush at `p` (the unit square) and updates the set around it
    /// alone; returns the update's milliseconds.
    pub fn dab(&mut self, p: [f64; 2]) -> Option<f64> {
        self.ensure();
        let (b, s) = (self.brush, self.strength.clamp(LEAST_SCALE, 1.0) as f32);
        let paint = Arc::make_mut(&mut self.paint);
        let side = 1.0 / PAINT_CELLS as f64;
        for y in 0..PAINT_CELLS {
            for x in 0..PAINT_CELLS {
                let (cx, cy) = ((x as f64 + 0.5) * side, (y as f64 + 0.5) * side);
                if (cx - p[0]) * (cx - p[0]) + (cy - p[1]) * (cy - p[1]) < b * b {
                    paint[y * PAINT_CELLS + x] = s;
                }
            }
        }
        let (key, old, m) = self.made.take()?;
        let t = Instant::now();
        let r_max = (0..m.classes()).map(|c| m.reach(c)).fold(0.0, f64::max);
        // The painted cells the dab touched, a cell wider.
        let edit = [
            (p[0] - b - side, p[0] + b + side),
            (p[1] - b - side, p[1] + b + side),
        ];
        let opts = self.options(m.clone());
        let out = respliced(&old, &[(0.0, 1.0); 2], &opts, &edit, 8.0 * r_max);
        let ms = t.elapsed().as_secs_f64() * 1e3;
        match out {
            Ok(set) => {
                self.checked = Some(violations(&set, &m));
                self.made = Some((key, set, m));
            }
            Err(e) => {
                self.status = Some(e.to_string());
                self.made = Some((key, old, m));
            }
        }
        self.last_ms = Some(ms);
        Some(ms)
    }

    /// Clears the paint and makes the set again.
    pub fn clear(&mut self) {
        self.paint = Arc::new(vec![1.0; PAINT_CELLS * PAINT_CELLS]);
        self.made = None;
        self.ensure();
    }

    /// The window, when open (`hide_timings`: no milliseconds shown, for snapshots).
    pub fn ui(&mut self, ctx: &egui::Context, hide_timings: bool) {
        if !self.show {
            return;
        }
        self.ensure();
        let mut open = self.show;
        egui::Window::new("Scatter classes")
            .open(&mut open)
            .default_size([460.0, 600.0])
            .show(ctx, |ui| self.contents(ui, hide_timings));
        self.show = open;
    }

    fn contents(&mut self, ui: &mut egui::Ui, hide_timings: bool) {
        ui.horizontal(|ui| {
            let label = ui.label("radii");
            ui.text_edit_singleline(&mut self.radii)
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            for (name, rule) in ClassRule::ALL {
                ui.radio_value(&mut self.rule, rule, name);
            }
            ui.add(egui::DragValue::new(&mut self.seed).prefix("seed "));
        });
        ui.add(egui::Slider::new(&mut self.brush, 0.01..=0.25).text("brush"));
        ui.add(egui::Slider::new(&mut self.strength, LEAST_SCALE..=1.0).text("radius scale"));
        if ui.button("clear paint").clicked() {
            self.clear();
        }
        if let Some(s) = &self.status {
            ui.colored_label(egui::Color32::from_rgb(230, 120, 60), s);
        }
        if let (Some(set), Some(m)) = (self.set(), self.matrix()) {
            let mut counts = vec![0usize; m.classes()];
            for &c in &set.class {
                counts[c as usize] += 1;
            }
            let ms = match self.last_ms {
                Some(_) if hide_timings => ", last dab (hidden) ms".to_string(),
                Some(ms) => format!(", last dab {ms:.1} ms"),
                None => String::new(),
            };
            ui.label(format!(
                "{} samples ({}), {} violations{ms}",
                set.class.len(),
                counts
                    .iter()
                    .enumerate()
                    .map(|(i, n)| format!("class {i}: {n}"))
                    .collect::<Vec<_>>()
                    .join(", "),
                self.checked.unwrap_or(0)
            ));
        }
        self.canvas(ui);
    }

    /// The set, a colour a class; dragging paints.
    fn canvas(&mut self, ui: &mut egui::Ui) {
        let side = ui.available_width().clamp(200.0, 640.0);
        let (rect, response) =
            ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::click_and_drag());
        if (response.dragged() || response.clicked())
            && let Some(pos) = response.interact_pointer_pos()
        {
            let p = [
                f64::from((pos.x - rect.left()) / side),
                f64::from((rect.bottom() - pos.y) / side),
            ];
            self.dab(p);
        }
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, egui::Color32::WHITE);
        let Some(set) = self.set() else {
            return;
        };
        let n = set.class.len().max(1);
        let r = (0.3 * side * side / n as f32).sqrt().clamp(0.6, 3.0);
        for (p, &c) in set.set.coords.chunks_exact(2).zip(&set.class) {
            let hex = CLASS_COLOURS[c as usize % CLASS_COLOURS.len()];
            let colour = egui::Color32::from_hex(hex).unwrap_or(egui::Color32::BLACK);
            let at = egui::pos2(
                rect.left() + p[0] as f32 * side,
                rect.bottom() - p[1] as f32 * side,
            );
            painter.circle_filled(at, r, colour);
        }
    }
}
