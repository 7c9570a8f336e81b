//! Stippling: `N` dots whose ink follows a picture's tone, each dot's Voronoi cell holding
//! about the same share of the picture's darkness (a capacity-constrained set).
//!
//! The darkness `d = (1 - v)^gamma` of the picture is read at a grid of samples (the pixels,
//! cut into `s x s` where there are fewer than [`SAMPLES_PER_DOT`] a dot). The start walks the
//! samples along a Hilbert curve and drops a dot each time the darkness passed reaches the
//! next `(k + 1/2) M` (`M` the total over `N`): exactly `N` dots, each holding `M` along the
//! curve. Each iteration then finds every dark sample's nearest dot and moves each dot to its
//! cell's centroid weighted by `d^2`, not `d`: Lloyd's centroids under a density `rho` settle
//! at a dot density `rho^(2/(d+2))` (Gersho's conjecture; `rho^(1/2)` in the plane), so their
//! cells hold shares that grow as `sqrt(rho)` (weighted Voronoi stippling's bias), and
//! under `rho^2` the dot density is `rho` and the shares even. What is left uneven at the
//! scale of a cell (an edge through it) is moved off by a balancing move (`BALANCE`): along
//! each boundary between two cells each dot moves toward the heavier one by its share's
//! difference, so the boundary shifts toward the heavier cell. With `capacity` off it is
//! Secord's weighted Voronoi stippling (2002). The samples are assigned on threads and summed
//! in sample order: the same bytes on any thread count.

mod cells;
mod curve;
mod nearest;

use poisson_geom::error::{Error, Result};
use poisson_geom::field::Luma;

/// Samples a dot the grid aims at, at least (the pixels are cut finer until there are).
pub const SAMPLES_PER_DOT: usize = 24;
/// The relaxation's iterations by default.
pub const DEFAULT_ITERATIONS: usize = 40;
/// The balancing moves' strength at the start: 1 evens the shares fastest of those measured
/// (0.5 and 1 converge, 1.5 and 2 diverge on a portrait at 20,000 dots); any rise of the
/// deviation by a tenth over its least halves it.
const BALANCE: f64 = 1.0;

/// What a stippling run is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct Stipple {
    /// Dots, exactly.
    pub count: usize,
    /// Iterations of the relaxation (0: the curve's start).
    pub iterations: usize,
    /// The exponent on the darkness `1 - v`.
    pub gamma: f64,
    /// Threads (0: every core); the dots do not depend on it.
    pub threads: usize,
    /// Even out the cells' shares (centroids under the squared darkness, and the balancing
    /// moves); `false` is weighted Voronoi stippling (Secord 2002), Lloyd's centroids alone.
    pub capacity: bool,
}

impl Stipple {
    /// `count` dots, [`DEFAULT_ITERATIONS`], gamma 1, every core.
    #[must_use]
    pub fn new(count: usize) -> Self {
        Self {
            count,
            iterations: DEFAULT_ITERATIONS,
            gamma: 1.0,
            threads: 0,
            capacity: true,
        }
    }
}

/// A stippling's dots and how even their shares are.
#[derive(Debug, Clone, PartialEq)]
pub struct Stippled {
    /// The dots, `x, y` each, in the bounds (y up: row 0 of the picture at the top).
    pub points: Vec<f64>,
    /// Each dot's darkness (`1 - v` at the dot, before `gamma`), for dot sizes and layers.
    pub tone: Vec<f64>,
    /// The capacity deviation (std / mean of the cells' darkness, on the samples) before each
    /// iteration and after the last.
    pub deviation: Vec<f64>,
    /// Samples a pixel side.
    pub supersample: usize,
}

/// Stipples `luma` stretched over `bounds` (x, then y): a [`StippleRun`] run for its
/// iterations.
///
/// # Errors
/// As [`StippleRun::new`].
pub fn stipple(luma: &Luma, bounds: [(f64, f64); 2], opts: &Stipple) -> Result<Stippled> {
    let mut run = StippleRun::new(luma, bounds, opts)?;
    for _ in 0..opts.iterations {
        run.step();
    }
    Ok(run.finish(luma))
}

/// A stippling under way, one iteration at a time (the viewer plays it): the curve's start
/// is ready at [`StippleRun::new`], each [`StippleRun::step`] is one iteration of
/// [`stipple`], whose bytes it gives after the same number of steps.
pub struct StippleRun {
    samples: cells::Samples,
    diagram: cells::Diagram,
    dots: Vec<f64>,
    bounds: [(f64, f64); 2],
    threads: usize,
    deviation: Vec<f64>,
    least: f64,
}

impl core::fmt::Debug for StippleRun {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("StippleRun")
            .field("dots", &(self.dots.len() / 2))
            .field("iterations", &self.iterations())
            .finish_non_exhaustive()
    }
}

impl StippleRun {
    /// The start of a stippling of `luma` over `bounds` (x, then y); `opts.iterations` is
    /// not used (the caller steps).
    ///
    /// # Errors
    /// [`Error::Parameter`] naming `count` (0, or more than the picture can hold: one a
    /// sample), `gamma` (not finite and > 0), `bounds` (empty or not finite), `image` (no
    /// dark pixel).
    pub fn new(luma: &Luma, bounds: [(f64, f64); 2], opts: &Stipple) -> Result<Self> {
        let [(x0, x1), (y0, y1)] = bounds;
        if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite())
            || x1 <= x0
            || y1 <= y0
        {
            return Err(Error::parameter_error(
                "bounds",
                format!("must be finite with min < max, got {bounds:?}"),
            ));
        }
        if !(opts.gamma.is_finite() && opts.gamma > 0.0) {
            return Err(Error::parameter_error(
                "gamma",
                format!("must be a finite number > 0, got {}", opts.gamma),
            ));
        }
        if opts.count == 0 {
            return Err(Error::parameter_error("count", "must be at least 1, got 0"));
        }
        let samples = cells::Samples::new(luma, bounds, opts.count, opts.gamma)?;
        if opts.count > samples.len() {
            return Err(Error::parameter_error(
                "count",
                format!(
                    "must be at most {} (one dot a dark sample of the picture), got {}",
                    samples.len(),
                    opts.count
                ),
            ));
        }
        let dots = curve::start(&samples, opts.count);
        let mut diagram = cells::Diagram::new(&samples, opts.count, bounds);
        if opts.capacity {
            diagram.exponent = 2;
            diagram.balance = BALANCE;
        }
        Ok(Self {
            samples,
            diagram,
            dots,
            bounds,
            threads: crate::options::resolve(opts.threads),
            deviation: Vec::new(),
            least: f64::INFINITY,
        })
    }

    /// One iteration: every dark sample to its nearest dot, each dot to its cell's
    /// centroid (and the balancing moves). Returns the capacity deviation before it.
    pub fn step(&mut self) -> f64 {
        let cells = self.cells();
        let now = cells.deviation();
        // A rise in the deviation is an overshoot: the balancing moves are halved.
        if now > 1.1 * self.least {
            self.diagram.balance *= 0.5;
        }
        self.least = self.least.min(now);
        self.deviation.push(now);
        self.diagram.step(&cells, &mut self.dots);
        now
    }

    /// The dots now, `x, y` each.
    #[must_use]
    pub fn points(&self) -> &[f64] {
        &self.dots
    }

    /// Iterations run.
    #[must_use]
    pub fn iterations(&self) -> usize {
        self.deviation.len()
    }

    /// The capacity deviation before each iteration run.
    #[must_use]
    pub fn deviations(&self) -> &[f64] {
        &self.deviation
    }

    /// The bounds the dots lie in.
    #[must_use]
    pub fn bounds(&self) -> [(f64, f64); 2] {
        self.bounds
    }

    /// The capacity deviation of the dots now (one assignment, no move).
    #[must_use]
    pub fn deviation_now(&self) -> f64 {
        self.cells().deviation()
    }

    /// The dots' cells now.
    fn cells(&self) -> cells::Cells {
        let owners =
            nearest::Grid::new(&self.diagram, &self.dots).owners(&self.samples, self.threads);
        self.diagram.assign(&self.samples, &self.dots, &owners)
    }

    /// Each dot's darkness in `luma` (`1 - v`, before gamma).
    #[must_use]
    pub fn tone(&self, luma: &Luma) -> Vec<f64> {
        self.dots
            .chunks_exact(2)
            .map(|p| self.samples.darkness_at(luma, self.bounds, p))
            .collect()
    }

    /// The result: the dots, their tone in `luma` (the picture it started from), the
    /// deviations with the one after the last step.
    #[must_use]
    pub fn finish(self, luma: &Luma) -> Stippled {
        let mut deviation = self.deviation.clone();
        deviation.push(self.deviation_now());
        let tone = self.tone(luma);
        Stippled {
            points: self.dots,
            tone,
            deviation,
            supersample: self.samples.supersample,
        }
    }
}

#[cfg(test)]
mod tests;
