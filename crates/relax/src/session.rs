//! [`Session`]: a relaxation a few iterations at a time, as the viewer plays it.

use crate::bounds::Bounds;
use crate::gbn::{self, plan_for};
use crate::options::{KEEP_ROUNDS, Method, Relax, check, lloyd_dims, resolve};
use crate::plan::Plan;
use crate::{keep, lloyd};
use poisson_geom::error::Result;

/// A relaxation run a few iterations at a time (the viewer's live relaxation): the positions
/// stay on gbn's lattice between calls, so `n` iterations in any number of [`Session::step`]s
/// and then [`Session::finish`] give [`crate::relax`]'s bytes for `n` iterations.
#[derive(Debug, Clone)]
pub struct Session {
    bounds: Bounds,
    options: Relax,
    state: State,
    iterations: usize,
    energy: Option<f64>,
}

#[derive(Debug, Clone)]
enum State {
    Gbn {
        plan: Box<Plan>,
        pos: Vec<i32>,
        before: Vec<i32>,
    },
    Lloyd {
        points: Vec<f64>,
    },
}

impl Session {
    /// A run of `options` over `points` (its iteration count is not used: steps say how
    /// many).
    ///
    /// # Errors
    /// As [`crate::relax`] for the options and the points.
    pub fn new(points: &[f64], bounds: &Bounds, options: &Relax) -> Result<Self> {
        let state = match options.method {
            Method::Gbn => {
                let (plan, _) = plan_for(points, bounds, options)?;
                let pos = plan.to_lattice(points);
                State::Gbn {
                    plan: Box::new(plan),
                    before: pos.clone(),
                    pos,
                }
            }
            Method::Lloyd => {
                check(points, bounds, options)?;
                lloyd_dims(bounds.dim())?;
                State::Lloyd {
                    points: points.to_vec(),
                }
            }
        };
        Ok(Self {
            bounds: bounds.clone(),
            options: options.clone(),
            state,
            iterations: 0,
            energy: None,
        })
    }

    /// Runs `iterations` more iterations; returns the energy before the last of them.
    pub fn step(&mut self, iterations: usize) -> Option<f64> {
        let threads = resolve(self.options.threads);
        for _ in 0..iterations {
            let e = match &mut self.state {
                State::Gbn { plan, pos, before } => {
                    // `before` goes in holding the positions a step ago and comes out holding
                    // the next ones.
                    let e = plan.energy(gbn::gbn_step(plan, pos, before, threads));
                    std::mem::swap(pos, before);
                    e
                }
                State::Lloyd { points } => {
                    let mut next = vec![0.0; points.len()];
                    let e = lloyd::lloyd_step(points, &self.bounds, threads, &mut next);
                    *points = next;
                    e
                }
            };
            self.energy = Some(e);
            self.iterations += 1;
        }
        self.energy
    }

    /// Iterations run so far.
    #[must_use]
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// The positions now, without the spacing guarantee (flat, as given).
    #[must_use]
    pub fn points(&self) -> Vec<f64> {
        match &self.state {
            State::Gbn { plan, pos, .. } => {
                let mut out = vec![0.0; pos.len()];
                plan.from_lattice(pos, &mut out);
                out
            }
            State::Lloyd { points } => points.clone(),
        }
    }

    /// The positions now with the options' radius kept ([`Relax::with_keep_radius`]).
    ///
    /// # Errors
    /// A radius the set cannot keep.
    pub fn finish(&self) -> Result<Vec<f64>> {
        let mut out = self.points();
        if let Some(r) = self.options.keep_radius {
            keep::keep_radius(&mut out, &self.bounds, r, KEEP_ROUNDS)?;
        }
        Ok(out)
    }
}
