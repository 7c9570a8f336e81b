//! Generation off the UI thread: one run at a time, cancelled when the settings change.

use crate::mask::Mask;
use crate::settings::{Settings, ShapeChoice};
use poisson_core::{Algorithm, Params, PointSet, Sampler, ShapeKind};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// A finished run and its statistics.
#[derive(Debug, Clone)]
pub struct Generated {
    /// The samples.
    pub set: PointSet,
    /// Generation time in seconds.
    pub secs: f64,
    /// Normalized radius.
    pub rho: Option<f64>,
    /// Exact minimum distance (measured after the set is shown).
    pub min_distance: Option<f64>,
    /// Uncovered fraction and its standard error (measured after the set is shown).
    pub coverage: Option<(f64, f64)>,
    /// The radius used.
    pub radius: f64,
}

/// The slower statistics, computed after the set is on screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    /// Exact minimum distance.
    pub min_distance: Option<f64>,
    /// Uncovered fraction and its standard error.
    pub coverage: (f64, f64),
}

/// Resolves the shape to core parameters or a mask.
///
/// # Errors
/// A message for a bad mask file or algorithm.
pub fn plan(s: &Settings) -> Result<(Params, Option<Arc<Mask>>), String> {
    let algorithm: Algorithm = s
        .algorithm
        .parse()
        .map_err(|e: poisson_core::Error| e.to_string())?;
    let mut params = Params {
        dim: s.dim,
        radius: s.radius,
        k: s.k,
        seed: s.seed,
        periodic: s.periodic && s.shape == ShapeChoice::Rectangle,
        algorithm,
        ..Params::default()
    };
    let mask = match &s.shape {
        ShapeChoice::Rectangle => None,
        ShapeChoice::Circle => {
            params.shape = ShapeKind::Ball;
            None
        }
        ShapeChoice::Mask(name) => Some(Arc::new(
            Mask::builtin(name).ok_or(format!("no built-in mask {name:?}"))?,
        )),
        ShapeChoice::MaskFile(path) => {
            let bytes = std::fs::read(path).map_err(|e| format!("mask {path:?}: {e}"))?;
            Some(Arc::new(
                Mask::decode(&bytes).map_err(|e| format!("{path:?}: {e}"))?,
            ))
        }
    };
    if mask.is_some() {
        params.dim = 2;
    }
    Ok((params, mask))
}

/// Runs one generation; `Err` carries the message to show.
///
/// # Errors
/// Core errors and cancellation, as messages.
pub fn generate(
    params: &Params,
    mask: Option<&Mask>,
    progress: &AtomicUsize,
    cancel: &AtomicBool,
) -> Result<Generated, String> {
    let t = Instant::now();
    let report = |p: &poisson_core::Progress| progress.store(p.samples, Ordering::Relaxed);
    let set = match mask {
        Some(m) => Sampler::<2>::new(params.radius)
            .with_domain(m.clone())
            .with_k(params.k)
            .with_seed(params.seed)
            .with_algorithm(params.algorithm)
            .generate_with(report, Some(cancel))
            .map(|p| PointSet::from_points(&p)),
        None => poisson_core::generate_dyn(params, report, Some(cancel)),
    }
    .map_err(|e| e.to_string())?;
    let secs = t.elapsed().as_secs_f64();
    let volume = mask.map_or_else(
        || params.volume(),
        |m| poisson_core::Domain::volume(m).unwrap_or(1.0),
    );
    Ok(Generated {
        rho: poisson_core::rho(params.radius, set.len(), volume, set.dim),
        set,
        secs,
        min_distance: None,
        coverage: None,
        radius: params.radius,
    })
}

/// The exact minimum distance and the coverage (100,000 probes) of a generated set.
#[must_use]
pub fn measure(g: &Generated, params: &Params, mask: Option<&Mask>) -> Measured {
    let bounds = params.bounds();
    let periodic = params.periodic.then_some(bounds.as_slice());
    let min_distance = poisson_core::min_distance(&g.set.coords, g.set.dim, periodic);
    let inside = |p: &[f64]| match mask {
        Some(m) => poisson_core::Domain::contains(m, &[p[0], p[1]]),
        None => params.contains(p),
    };
    let cov = poisson_core::coverage(
        &g.set.coords,
        g.set.dim,
        params.radius,
        &bounds,
        params.periodic,
        &inside,
        100_000,
        1,
    );
    Measured {
        min_distance,
        coverage: (cov.uncovered, cov.std_error),
    }
}

/// Where a finished run lands: its id and its outcome.
type Landing = Arc<Mutex<Option<(u64, Result<Generated, String>)>>>;
/// Where its statistics land.
type MeasuredLanding = Arc<Mutex<Option<(u64, Measured)>>>;

/// The state of the background run.
#[derive(Debug, Default)]
pub struct Worker {
    cancel: Option<Arc<AtomicBool>>,
    /// Samples accepted so far by the run in flight.
    pub progress: Arc<AtomicUsize>,
    result: Landing,
    measured: MeasuredLanding,
    next_id: u64,
    running: Option<u64>,
    measuring: Option<u64>,
}

impl Worker {
    /// Cancels the run in flight and starts `params` (with `mask`).
    pub fn start(&mut self, ctx: &egui::Context, params: Params, mask: Option<Arc<Mask>>) -> u64 {
        if let Some(c) = self.cancel.take() {
            c.store(true, Ordering::Relaxed);
        }
        self.next_id += 1;
        let id = self.next_id;
        let cancel = Arc::new(AtomicBool::new(false));
        self.cancel = Some(cancel.clone());
        self.progress = Arc::new(AtomicUsize::new(0));
        self.running = Some(id);
        self.measuring = Some(id);
        let (progress, result, measured, ctx) = (
            self.progress.clone(),
            self.result.clone(),
            self.measured.clone(),
            ctx.clone(),
        );
        std::thread::spawn(move || {
            let out = generate(&params, mask.as_deref(), &progress, &cancel);
            // The set goes on screen first; the slower statistics follow.
            let done = out.as_ref().ok().cloned();
            if !cancel.load(Ordering::Relaxed)
                && let Ok(mut slot) = result.lock()
            {
                *slot = Some((id, out));
            }
            ctx.request_repaint();
            if let Some(g) = done
                && !cancel.load(Ordering::Relaxed)
            {
                let m = measure(&g, &params, mask.as_deref());
                if let Ok(mut slot) = measured.lock() {
                    *slot = Some((id, m));
                }
                ctx.request_repaint();
            }
        });
        id
    }

    /// The finished result of the latest run, once.
    pub fn take(&mut self) -> Option<Result<Generated, String>> {
        let mut slot = self.result.lock().ok()?;
        match slot.take() {
            Some((id, r)) if Some(id) == self.running => {
                self.running = None;
                if r.is_err() {
                    self.measuring = None;
                }
                Some(r)
            }
            _ => None,
        }
    }

    /// The statistics of the latest run, once.
    pub fn take_measured(&mut self) -> Option<Measured> {
        let mut slot = self.measured.lock().ok()?;
        match slot.take() {
            Some((id, m)) if Some(id) == self.measuring => {
                self.measuring = None;
                Some(m)
            }
            _ => None,
        }
    }

    /// Whether a run is generating.
    #[must_use]
    pub fn generating(&self) -> bool {
        self.running.is_some()
    }

    /// Whether a run is generating or measuring.
    #[must_use]
    pub fn busy(&self) -> bool {
        self.running.is_some() || self.measuring.is_some()
    }
}
