//! Sets on the user's terms: an exact count, a progressive order, points already placed and
//! a radius per axis. Each wraps the plain run: per-axis radii sample a scaled domain at
//! radius 1, a count searches the radius and trims the surplus by weighted sample
//! elimination, a progressive order reverses an elimination in halving stages.

mod streamed;

use super::{Algorithm, Progress, Sampler};
use crate::achieved::Achieved;
use crate::eliminate::{Space, eliminate, progressive_order};
use poisson_geom::domain::{Aabb, Domain, Shape};
use poisson_geom::error::{Error, Result};
use poisson_geom::rng::Rng;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// The most runs a count's radius search makes before it settles for the closest count above.
const MAX_RUNS: usize = 40;
/// A count's first run aims this far above the count; any run that lands between the count
/// and [`ACCEPT`] above it is kept (the surplus is eliminated).
const OVERSHOOT: f64 = 0.03;
/// The largest surplus a count's run may have, as a fraction of the count.
const ACCEPT: f64 = 0.08;
/// A bracket this narrow (relative) stops the search: the count jumps there (a sliver thinner
/// than r, where growth hardly moves along it, gave 528 samples on one side of 5.0876e-81 and
/// 340 on the other, and 1e-12 took all 40 runs), so more runs cannot land in the window and
/// the surplus of the closest count above is eliminated. A smooth count changes by only
/// d x 1e-4 over such a bracket, far inside [`ACCEPT`].
const BRACKET_EPS: f64 = 1e-4;
/// Per-axis radii sample the scaled domain at a radius this much over 1, so that the
/// output's own scaled distances, rounded once more on the way back, stay at least 1.
const SCALED_RADIUS: f64 = 1.0 + 1e-12;

/// A finished run with what it achieved: the samples, the radius every pair keeps (per
/// axis where [`Sampler::with_axis_radii`] was used) and the runs it took.
#[derive(Debug, Clone, PartialEq)]
pub struct Counted<const N: usize> {
    /// The samples, the initial points first.
    pub points: Vec<[f64; N]>,
    /// What the run achieved: the minimum distance every pair keeps (with per-axis radii,
    /// the factor applied to them, 1 when no count was asked for), the radius of each axis,
    /// and the plain runs it took.
    pub achieved: Achieved,
}

impl<const N: usize> Sampler<N> {
    /// The run of [`Sampler::generate_counted`]: the plain run wrapped by `s`'s terms.
    pub(super) fn run_counted(
        &self,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<Counted<N>> {
        if let Some(radii) = self.axis_radii {
            return self.scaled_count(radii, progress, cancel);
        }
        if let Some(n) = self.count
            && self.count_streams()
        {
            let mut points = Vec::new();
            let mut keep = |tile: &[[f64; N]]| {
                points.extend_from_slice(tile);
                Ok(())
            };
            let (_, radius, runs) = self.stream_count(n, &mut keep, progress, cancel)?;
            return Ok(Counted {
                points,
                achieved: Achieved::uniform(radius, N, runs),
            });
        }
        let (mut points, radius, runs) = match self.count {
            Some(n) => self.search_count(n, progress, cancel)?,
            None => (
                self.plain().generate_with(progress, cancel)?,
                self.radius,
                1,
            ),
        };
        if self.progressive {
            let (bounds, volume) = self.measure();
            let order =
                progressive_order(&points, &self.space(bounds, volume), self.initial().len());
            points = order.into_iter().map(|i| points[i]).collect();
        }
        Ok(Counted {
            points,
            achieved: Achieved::uniform(radius, N, runs),
        })
    }

    /// Whether a run needs [`Sampler::generate_counted`]'s wrapping.
    pub(super) fn has_terms(&self) -> bool {
        self.count.is_some() || self.progressive || self.axis_radii.is_some()
    }

    /// The plain run a count's search makes at `r`: the uniform radius `r`, or under a field
    /// the field scaled so that its smallest radius is `r` (its shape kept, as
    /// [`Params::new`](crate::Params::new) promises for a count over a field).
    fn at_radius(&self, r: f64) -> Sampler<N> {
        let mut run = self.plain();
        run.radius = r;
        if let Some(f) = &self.field {
            let k = r / f.r_min;
            let (inner, r_max) = (f.field.clone(), f.r_max * k);
            let scaled = move |p: &[f64; N]| (inner.radius(p) * k).clamp(r, r_max);
            run.field = Some(super::radius_field::FieldSpec {
                field: Arc::new(scaled),
                r_min: r,
                r_max,
            });
        }
        run
    }

    /// This sampler without the wrapping: a plain run at its radius.
    pub(super) fn plain(&self) -> Sampler<N> {
        let mut run = self.clone();
        run.count = None;
        run.progressive = false;
        run.axis_radii = None;
        run
    }

    /// Where this sampler's eliminations run: `bounds` and `volume`, its periodic axes and
    /// threads.
    fn space(&self, bounds: Aabb<N>, volume: f64) -> Space<N> {
        Space {
            bounds,
            periodic: self.periodic,
            volume,
            threads: self.threads,
        }
    }

    /// The bounding box and the volume of the domain (estimated from 4096 fixed probes of
    /// its bounding box where the domain does not know it).
    fn measure(&self) -> (Aabb<N>, f64) {
        let bounds = self.shape.bounds();
        let volume = self.shape.volume().unwrap_or_else(|| {
            const PROBES: usize = 4096;
            let mut rng = Rng::new(0x005E_ED0F_C0DE);
            let inside = (0..PROBES)
                .filter(|_| {
                    let p = core::array::from_fn(|i| {
                        bounds.min[i] + rng.next_f64() * (bounds.max[i] - bounds.min[i])
                    });
                    self.shape.contains(&p)
                })
                .count();
            bounds.volume() * (inside.max(1) as f64 / PROBES as f64)
        });
        (bounds, volume)
    }

    /// The radius that should give `overshoot` more than `n` samples, and the domain's
    /// volume: spacing over the densest packing's at a given radius, by algorithm, measured
    /// at 100k samples in 2D and 3D (`cargo run --release -p poisson-core --example count`);
    /// the search corrects the rest. At most twice the bounds' longest side.
    pub(super) fn count_guess(&self, n: usize, overshoot: f64) -> (f64, f64) {
        let (bounds, volume) = self.measure();
        let rho = match (self.algorithm, N) {
            (Algorithm::Surface, 3) => 0.81,
            (Algorithm::Surface, _) => 0.875,
            (Algorithm::Dart, _) => 0.62,
            (_, 3) => 0.747,
            _ => 0.73,
        };
        let goal = (n as f64 * (1.0 + overshoot)).ceil() as usize + 1;
        let r = crate::packing::r_max(goal, volume, N).map_or_else(
            || libm::pow(volume / goal as f64, 1.0 / N as f64),
            |m| m * rho,
        );
        let cap = bounds.extent().iter().fold(0.0f64, |m, &e| m.max(e)) * 2.0;
        if r.is_finite() && r > 0.0 && r <= cap {
            (r, volume)
        } else {
            (cap, volume)
        }
    }

    /// The radius search of [`Sampler::with_count`]: the trimmed set, its radius and the runs.
    fn search_count(
        &self,
        n: usize,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(Vec<[f64; N]>, f64, usize)> {
        let fixed = self.initial().len();
        if n == 0 || n < fixed {
            return Err(Error::parameter_error(
                "count",
                format!("must be at least 1 and at least the {fixed} initial points, got {n}"),
            ));
        }
        let bounds = self.shape.bounds();
        let (mut r, volume) = self.count_guess(n, OVERSHOOT);
        if let Some(f) = &self.field {
            // A field is first run as given: a caller who scaled it for the count (as
            // `poisson_lab.mri` does) pays one run; any other converges as a radius does.
            r = f.r_min;
        }
        let goal = (n as f64 * (1.0 + OVERSHOOT)).ceil() as usize + 1;
        let upto = (n as f64 * (1.0 + ACCEPT)).ceil() as usize + 2;
        // The largest radius known to give at least n, the smallest known to give fewer.
        let (mut enough, mut short): (Option<f64>, Option<f64>) = (None, None);
        let mut best: Option<(Vec<[f64; N]>, f64)> = None;
        let mut runs = 0;
        while runs < MAX_RUNS {
            let pts = self
                .at_radius(r)
                .generate_with(&mut *progress, cancel)
                .map_err(|e| match e {
                    Error::Cancelled => e,
                    other => Error::parameter_error(
                        "count",
                        format!(
                            "{n} samples need a radius near {r:e}, which cannot run here: {other}"
                        ),
                    ),
                })?;
            runs += 1;
            let c = pts.len();
            if c >= n {
                enough = Some(enough.map_or(r, |e: f64| e.max(r)));
                if best.as_ref().is_none_or(|(b, _)| c < b.len()) {
                    best = Some((pts, r));
                }
                if c <= upto {
                    break;
                }
            } else {
                short = Some(short.map_or(r, |e: f64| e.min(r)));
            }
            r = match (enough, short) {
                (Some(a), Some(b)) => {
                    if b / a - 1.0 < BRACKET_EPS {
                        break;
                    }
                    (a * b).sqrt()
                }
                _ => {
                    let f = libm::pow(c.max(1) as f64 / goal as f64, 1.0 / N as f64);
                    r * f.clamp(0.5, 2.0)
                }
            };
        }
        let Some((mut pts, r)) = best else {
            return Err(Error::parameter_error(
                "count",
                format!("no radius found for {n} samples in {runs} runs"),
            ));
        };
        if pts.len() > n {
            let mut alive = vec![true; pts.len()];
            eliminate(&pts, &mut alive, &self.space(bounds, volume), n, fixed);
            let mut keep = alive.iter();
            pts.retain(|_| keep.next().is_some_and(|&a| a));
        }
        Ok((pts, r, runs))
    }

    /// Per-axis radii: the run over the domain divided by the radii at radius 1, scaled back.
    fn scaled_count(
        &self,
        radii: [f64; N],
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<Counted<N>> {
        for (i, &r) in radii.iter().enumerate() {
            if !(r.is_finite() && r > 0.0) {
                return Err(Error::parameter_error(
                    "radius",
                    format!("axis {i} radius must be positive and finite, got {r}"),
                ));
            }
        }
        let down = |p: &[f64; N]| -> [f64; N] { core::array::from_fn(|i| p[i] / radii[i]) };
        let shape = match &self.shape {
            Shape::Box(b) => Shape::Box(Aabb::new(down(&b.min), down(&b.max))),
            other => Shape::Custom(Arc::new(Scaled {
                inner: other.clone(),
                radii,
            })),
        };
        let mut inner = self.clone();
        inner.axis_radii = None;
        inner.radius = SCALED_RADIUS;
        inner.shape = shape;
        inner.initial = self
            .initial
            .as_ref()
            .map(|v| Arc::new(v.iter().map(down).collect()));
        let run = inner.run_counted(progress, cancel)?;
        let bounds = self.shape.bounds();
        let fixed = self.initial();
        let points = run
            .points
            .iter()
            .enumerate()
            .map(|(j, p)| {
                fixed.get(j).copied().unwrap_or_else(|| {
                    core::array::from_fn(|i| {
                        // Rounding back may land on the open upper bound: keep it inside.
                        let x = p[i] * radii[i];
                        if x >= bounds.max[i] {
                            bounds.max[i].next_down()
                        } else {
                            x.max(bounds.min[i])
                        }
                    })
                })
            })
            .collect();
        let factor = if self.count.is_some() {
            run.achieved.radius / SCALED_RADIUS
        } else {
            1.0
        };
        Ok(Counted {
            points,
            achieved: Achieved {
                radius: factor,
                axis_radii: radii.iter().map(|r| r * factor).collect(),
                runs: run.achieved.runs,
            },
        })
    }
}

/// A domain seen through per-axis radii: `p` is inside when `p * radii` is inside `inner`.
struct Scaled<const N: usize> {
    inner: Shape<N>,
    radii: [f64; N],
}

impl<const N: usize> Domain<N> for Scaled<N> {
    fn contains(&self, p: &[f64; N]) -> bool {
        self.inner
            .contains(&core::array::from_fn(|i| p[i] * self.radii[i]))
    }
    fn bounds(&self) -> Aabb<N> {
        let b = self.inner.bounds();
        Aabb::new(
            core::array::from_fn(|i| b.min[i] / self.radii[i]),
            core::array::from_fn(|i| b.max[i] / self.radii[i]),
        )
    }
    fn volume(&self) -> Option<f64> {
        self.inner
            .volume()
            .map(|v| v / self.radii.iter().product::<f64>())
    }
}
