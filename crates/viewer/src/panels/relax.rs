//! Relaxation played on screen: the current set relaxed by Gaussian blue noise or Lloyd's
//! ([`poisson_relax::Session`]) a few iterations per frame, as growth plays, with the energy
//! and the time per iteration; the app shows each step as the current set, so rho, the
//! statistics and the spectrum follow it.

use crate::generated::Generated;
use poisson_core::ShapeKind;
use poisson_relax::{Bounds, Method, Relax, Session};
use std::time::Instant;

/// A relaxation under way, of the set the app showed as `set_id`.
struct Live {
    session: Session,
    set_id: u64,
    playing: bool,
    seconds_per_iteration: Option<f64>,
    energy: Option<f64>,
}

/// The relaxation panel: method, iterations per frame, the spacing guarantee; `relax` (play
/// and pause), `relax once`, `stop relaxing`.
pub struct RelaxPanel {
    /// gbn or lloyd.
    pub method: Method,
    /// Iterations per frame while playing.
    pub per_frame: usize,
    /// Keep the run's radius (no pair nearer than it on screen).
    pub keep: bool,
    live: Option<Live>,
}

impl Default for RelaxPanel {
    fn default() -> Self {
        Self {
            method: Method::Gbn,
            per_frame: 1,
            keep: false,
            live: None,
        }
    }
}

impl core::fmt::Debug for RelaxPanel {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("RelaxPanel")
            .field("iterations", &self.iterations())
            .finish()
    }
}

impl RelaxPanel {
    /// Iterations run on the shown set, when a relaxation is under way.
    #[must_use]
    pub fn iterations(&self) -> Option<usize> {
        self.live.as_ref().map(|l| l.session.iterations())
    }

    /// Whether it is playing (and so asks for the next frame).
    #[must_use]
    pub fn playing(&self) -> bool {
        self.live.as_ref().is_some_and(|l| l.playing)
    }

    /// The controls, for the set `current` shown as `set_id`. Returns the set to show when a
    /// step was asked for here; a set that cannot relax leaves its error in `message`.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        current: Option<&Generated>,
        (set_id, masked): (u64, bool),
        message: &mut Option<String>,
    ) -> Option<Vec<f64>> {
        ui.heading("Relaxation");
        let mut shown = None;
        ui.horizontal(|ui| {
            for m in Method::ALL {
                ui.radio_value(&mut self.method, m, m.name());
            }
            ui.checkbox(&mut self.keep, "keep r");
        });
        ui.horizontal(|ui| {
            let playing = self.playing();
            let label = if playing { "pause relaxing" } else { "relax" };
            if ui.button(label).clicked() {
                self.ensure(current, (set_id, masked), message);
                if let Some(l) = &mut self.live {
                    l.playing = !playing;
                }
            }
            if ui.button("relax once").clicked() {
                self.ensure(current, (set_id, masked), message);
                if let Some(l) = &mut self.live {
                    l.playing = false;
                }
                shown = self.advance(1, message);
            }
            if ui.button("stop relaxing").clicked() {
                self.live = None;
            }
        });
        ui.add(egui::Slider::new(&mut self.per_frame, 1..=50).text("iterations/frame"));
        if let Some(l) = &self.live {
            let time = l.seconds_per_iteration.map_or(String::new(), |s| {
                format!(", {:.1} ms an iteration", s * 1e3)
            });
            let energy = l
                .energy
                .map_or(String::new(), |e| format!(", energy {e:.4e}"));
            ui.label(format!(
                "{} iterations{energy}{time}",
                l.session.iterations()
            ));
        }
        shown
    }

    /// Starts a relaxation of `current` unless one of `set_id` runs.
    fn ensure(
        &mut self,
        current: Option<&Generated>,
        (set_id, masked): (u64, bool),
        message: &mut Option<String>,
    ) {
        if self.live.as_ref().is_some_and(|l| l.set_id == set_id) {
            return;
        }
        self.live = None;
        let Some(g) = current else {
            *message = Some("relaxation: no set yet".into());
            return;
        };
        match session(g, self.method, self.keep, masked) {
            Ok(session) => {
                self.live = Some(Live {
                    session,
                    set_id,
                    playing: false,
                    seconds_per_iteration: None,
                    energy: None,
                });
            }
            Err(e) => *message = Some(format!("relaxation: {e}")),
        }
    }

    /// The app now shows the last step as `set_id`.
    pub fn adopt(&mut self, set_id: u64) {
        if let Some(l) = &mut self.live {
            l.set_id = set_id;
        }
    }

    /// Advances a playing relaxation of the set shown as `set_id` by its iterations per frame
    /// (called once per update); returns the set to show. A new set stops it.
    pub fn step(&mut self, set_id: u64, message: &mut Option<String>) -> Option<Vec<f64>> {
        if self.live.as_ref().is_some_and(|l| l.set_id != set_id) {
            self.live = None;
        }
        if !self.playing() {
            return None;
        }
        self.advance(self.per_frame, message)
    }

    fn advance(&mut self, iterations: usize, message: &mut Option<String>) -> Option<Vec<f64>> {
        let l = self.live.as_mut()?;
        let t = Instant::now();
        l.energy = l.session.step(iterations);
        l.seconds_per_iteration = Some(t.elapsed().as_secs_f64() / iterations.max(1) as f64);
        match l.session.finish() {
            Ok(points) => Some(points),
            Err(e) => {
                l.playing = false;
                *message = Some(format!("relaxation: {e}"));
                None
            }
        }
    }
}

/// The session of a generated set (`masked`: drawn under a mask): its box and periodic axes,
/// the method, and its radius kept when asked.
///
/// # Errors
/// A set not in a box (a ball, a polygon, a mask, a mesh), or the relaxation's own.
pub fn session(
    g: &Generated,
    method: Method,
    keep: bool,
    masked: bool,
) -> Result<Session, poisson_core::Error> {
    let p = &g.params;
    if masked || g.mesh.is_some() || p.shape_kind() != ShapeKind::Box || p.polygon().is_some() {
        return Err(poisson_core::Error::parameter_error(
            "shape",
            "must be a box to relax (no ball, polygon, mask or mesh)",
        ));
    }
    let dim = g.set.dim;
    let periodic: Vec<bool> = (0..dim).map(|k| p.periodic_axes().contains(&k)).collect();
    let bounds = Bounds::new(&p.bounds(), &periodic)?;
    let keep = (keep && g.radius.is_finite()).then_some(g.radius);
    let options = Relax::new().with_method(method).with_keep_radius(keep);
    Session::new(&g.set.coords, &bounds, &options)
}
