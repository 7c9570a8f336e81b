//! The one growth driver. Every run steps from sample to sample the same way: a parent's turn
//! of growth, and once no sample is active, darts to reseed it (dart throwing: darts alone;
//! maximal mode: gap filling in place of darts); progress every [`PROGRESS_STEPS`] steps and
//! the cancel flag read every [`CANCEL_STEPS`]. The uniform run (`Samples`: `run.rs`,
//! `candidates.rs`, `fill.rs`) and the radius-field run (`radius_field.rs`) implement [`Grow`];
//! every loop over a run, whole-domain, tile or field, is [`drive`].

use super::{Algorithm, Progress};
use crate::limits::DART_FAILS_PER_K;
use poisson_geom::error::{Error, Result};
use std::sync::atomic::{AtomicBool, Ordering};

/// Steps between progress reports.
pub(super) const PROGRESS_STEPS: u32 = 4096;
/// Steps between reads of the cancel flag.
pub(super) const CANCEL_STEPS: u32 = 256;
/// Points drawn for a first sample before the domain counts as empty.
pub(super) const FIRST_TRIES: usize = 1_000_000;

/// A run that grows one step at a time.
pub(super) trait Grow {
    /// What a step can fail with (nothing, for the uniform run).
    type Error: Into<Error>;
    /// The algorithm that chooses the step.
    fn algorithm(&self) -> Algorithm;
    /// Candidates per parent.
    fn k(&self) -> usize;
    /// One parent's turn of growth: `Some` while the run goes on (for the uniform run, the
    /// index of the sample placed), `None` once no sample is active.
    fn parent_turn(&mut self) -> core::result::Result<Option<usize>, Self::Error>;
    /// Darts until one is accepted (`Some`, as for [`Grow::parent_turn`]) or `limit` in a row
    /// fail.
    fn throw_darts(&mut self, limit: usize) -> core::result::Result<Option<usize>, Self::Error>;
    /// Darts in a row that may fail before growth that ran dry is over (0: it is over).
    fn reseed_fails(&self) -> usize;
    /// Maximal mode's gap filling: the next sample placed in a gap, `None` once none is left.
    fn fill_gap(&mut self) -> core::result::Result<Option<usize>, Self::Error>;
    /// The run's progress.
    fn progress(&self) -> Progress;
    /// One step of the run, false once it is over: [`step`], unless a run has more to do
    /// around it (a first sample still to place, a check after each sample).
    fn advance(&mut self) -> core::result::Result<bool, Self::Error> {
        Ok(step(self)?.is_some())
    }
}

/// One step of any run: a parent's turn of growth, then the reseeding darts (or gap
/// filling, for maximal mode); darts alone for dart throwing, which stops after
/// `DART_FAILS_PER_K * k` rejections in a row.
#[inline]
pub(super) fn step<G: Grow + ?Sized>(g: &mut G) -> core::result::Result<Option<usize>, G::Error> {
    match g.algorithm() {
        Algorithm::Dart => g.throw_darts(DART_FAILS_PER_K.saturating_mul(g.k())),
        Algorithm::Bridson | Algorithm::Surface => match g.parent_turn()? {
            None => g.throw_darts(g.reseed_fails()),
            found => Ok(found),
        },
        // Gap filling hands each new sample to Bridson's growth, which fills around it.
        Algorithm::Maximal => match g.parent_turn()? {
            None => g.fill_gap(),
            found => Ok(found),
        },
        // Never grown: the plan runs it apart (`plan.rs`); a growth run of it ends at once.
        Algorithm::Phases => Ok(None),
    }
}

/// Runs `g` to its end: `progress` (when given) every [`PROGRESS_STEPS`] steps and once at
/// the end, and [`Error::Cancelled`] within [`CANCEL_STEPS`] steps of `cancel` becoming true.
///
/// # Errors
/// The run's own errors, and [`Error::Cancelled`].
pub(super) fn drive<G: Grow>(
    g: &mut G,
    mut progress: Option<&mut dyn FnMut(&Progress)>,
    cancel: Option<&AtomicBool>,
) -> Result<()> {
    let mut steps = 0u32;
    while g.advance().map_err(Into::into)? {
        steps = steps.wrapping_add(1);
        if steps.is_multiple_of(PROGRESS_STEPS)
            && let Some(p) = progress.as_mut()
        {
            p(&g.progress());
        }
        if steps.is_multiple_of(CANCEL_STEPS) && cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(Error::Cancelled);
        }
    }
    if let Some(p) = progress {
        p(&g.progress());
    }
    Ok(())
}

/// A run's first sample: points from `draw` until one is `inside`, at most [`FIRST_TRIES`].
///
/// # Errors
/// [`Error::EmptyDomain`] when none of them is.
pub(super) fn first_point<const N: usize>(
    mut draw: impl FnMut() -> [f64; N],
    inside: impl Fn(&[f64; N]) -> bool,
) -> Result<[f64; N]> {
    for _ in 0..FIRST_TRIES {
        let p = draw();
        if inside(&p) {
            return Ok(p);
        }
    }
    Err(Error::EmptyDomain { tries: FIRST_TRIES })
}
