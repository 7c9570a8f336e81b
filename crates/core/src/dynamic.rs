//! The runtime-dimension entry point, for the CLI and the viewer: [`Params::dim`] picks one of the
//! compiled-in const-generic samplers.

use crate::dispatch::{WithDim, with_dim};
use crate::error::Result;
use crate::params::Params;
use crate::pointset::{Achieved, PointSet};
use crate::sampler::{Progress, Sampler};
use std::sync::atomic::AtomicBool;

/// Work done with a sampler whose dimension is a const parameter: [`with_sampler`] calls
/// [`WithSampler::run`] with `N = params.dim`.
pub trait WithSampler {
    /// What the work returns.
    type Output;
    /// Does the work with the sampler of the parameters.
    fn run<const N: usize>(self, sampler: Sampler<N>) -> Self::Output;
}

/// Builds the sampler of `params` in the dimension `params.dim` (1..=[`MAX_DIM`](crate::limits::MAX_DIM), through
/// [`with_dim`]) and hands it to `work`.
///
/// # Errors
/// [`Params::validate`]'s.
pub fn with_sampler<W: WithSampler>(params: &Params, work: W) -> Result<W::Output> {
    struct Build<'a, W>(&'a Params, W);
    impl<W: WithSampler> WithDim for Build<'_, W> {
        type Output = Result<W::Output>;
        fn run<const N: usize>(self) -> Self::Output {
            Ok(self.1.run(self.0.sampler::<N>()?))
        }
    }
    params.validate()?;
    with_dim(params.dim, Build(params, work))?
}

/// Generates a set in the dimension `params.dim`, calling `progress` as it goes and stopping
/// when `cancel` becomes true.
///
/// ```
/// let p = poisson_core::Params::new(5, poisson_core::Spacing::Radius(0.3));
/// let set = poisson_core::generate_dyn(&p, |_| {}, None).unwrap();
/// assert_eq!(set.dim, 5);
/// ```
///
/// # Errors
/// As [`Sampler::iter`], plus [`Params::validate`]'s.
pub fn generate_dyn(
    params: &Params,
    progress: impl FnMut(&Progress),
    cancel: Option<&AtomicBool>,
) -> Result<PointSet> {
    struct Generate<'a, F> {
        progress: F,
        cancel: Option<&'a AtomicBool>,
    }
    impl<F: FnMut(&Progress)> WithSampler for Generate<'_, F> {
        type Output = Result<PointSet>;
        fn run<const N: usize>(self, sampler: Sampler<N>) -> Result<PointSet> {
            sampler
                .generate_with(self.progress, self.cancel)
                .map(|p| PointSet::from_points(&p))
        }
    }
    with_sampler(params, Generate { progress, cancel })?
}

/// [`Sampler::stream_counted`] for a runtime dimension: `sink` receives each finished tile's
/// coordinates, flat (`dim` per sample), in [`generate_dyn`]'s order; returns the count and
/// what the run achieved (under a count, the radius searched).
///
/// # Errors
/// As [`generate_dyn`], and whatever `sink` returns.
pub fn stream_dyn(
    params: &Params,
    sink: impl FnMut(&[f64]) -> Result<()>,
    progress: impl FnMut(&Progress),
    cancel: Option<&AtomicBool>,
) -> Result<(usize, Achieved)> {
    struct Stream<'a, S, F> {
        sink: S,
        progress: F,
        cancel: Option<&'a AtomicBool>,
    }
    impl<S: FnMut(&[f64]) -> Result<()>, F: FnMut(&Progress)> WithSampler for Stream<'_, S, F> {
        type Output = Result<(usize, Achieved)>;
        fn run<const N: usize>(mut self, sampler: Sampler<N>) -> Self::Output {
            sampler.stream_counted(
                |tile| (self.sink)(tile.as_flattened()),
                self.progress,
                self.cancel,
            )
        }
    }
    with_sampler(
        params,
        Stream {
            sink,
            progress,
            cancel,
        },
    )?
}

/// [`generate_dyn`] that also reports the radius achieved ([`Sampler::generate_counted`]).
///
/// ```
/// let p = poisson_core::Params::new(2, poisson_core::Spacing::Count(500));
/// let (set, got) = poisson_core::generate_counted_dyn(&p, |_| {}, None).unwrap();
/// assert_eq!(set.len(), 500);
/// assert!(got.radius > 0.03 && got.radius < 0.05);
/// ```
///
/// # Errors
/// As [`generate_dyn`].
pub fn generate_counted_dyn(
    params: &Params,
    progress: impl FnMut(&Progress),
    cancel: Option<&AtomicBool>,
) -> Result<(PointSet, Achieved)> {
    struct Generate<'a, F> {
        progress: F,
        cancel: Option<&'a AtomicBool>,
    }
    impl<F: FnMut(&Progress)> WithSampler for Generate<'_, F> {
        type Output = Result<(PointSet, Achieved)>;
        fn run<const N: usize>(self, sampler: Sampler<N>) -> Self::Output {
            let run = sampler.generate_counted(self.progress, self.cancel)?;
            Ok((
                PointSet::from_points(&run.points),
                Achieved {
                    radius: run.radius,
                    axis_radii: run.axis_radii.to_vec(),
                    runs: run.runs,
                },
            ))
        }
    }
    with_sampler(params, Generate { progress, cancel })?
}
