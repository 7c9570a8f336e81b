//! # poisson-run: the one place that starts a run on a device (CPU or GPU), in memory or streamed
//!
//! The one place that starts a run on a device. A front end (the CLI, the viewer, Python)
//! describes the run ([`poisson_core::Params`]) and where it goes ([`Device`]); [`Run::new`]
//! plans it there and [`Run::generate`] or [`Run::stream`] makes the set. This crate alone
//! implies the phases algorithm for a GPU ([`algorithm_for`], [`GPU_ALGORITHM`]), opens an
//! adapter, checks a plan against the device's limits, runs the plan on the device, and
//! chooses a set made in memory against one streamed ([`Run::in_memory`]).
//!
//! ```
//! use poisson_core::{Params, Spacing};
//! use poisson_run::{Device, Run};
//! let run = Run::new(&Params::new(2, Spacing::Count(300)), &Device::Cpu).unwrap();
//! let out = run.generate(&mut |_| {}, None).unwrap();
//! assert_eq!(out.set.len(), 300);
//! assert!(out.achieved.radius > 0.0 && out.dispatches.is_none());
//! ```

use poisson_core::classes::RMatrix;
use poisson_core::phases::PhasePlan;
use poisson_core::{Achieved, AnySampler, Params, PointSet, Progress, RunKind, Spacing};
#[cfg(feature = "gpu")]
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

pub use poisson_core::Algorithm;

/// The algorithm a GPU runs: exact and maximal by phase groups on an integer lattice, the
/// same set as on the CPU, byte for byte.
pub const GPU_ALGORITHM: Algorithm = Algorithm::Phases;

/// Where a run makes its set.
#[derive(Debug, Clone, Default)]
pub enum Device {
    /// The CPU, on the threads the parameters allow.
    #[default]
    Cpu,
    /// The [`GPU_ALGORITHM`] on the first adapter whose name contains `adapter` (the first
    /// usable one when `None`).
    Gpu {
        /// Part of the adapter's name, or `None` for any.
        adapter: Option<String>,
    },
    /// The [`GPU_ALGORITHM`] on a device already open (the viewer's window device).
    #[cfg(feature = "gpu")]
    Open(Arc<poisson_gpu::Gpu>),
}

impl Device {
    /// Whether the set is made on a GPU.
    #[must_use]
    pub fn is_gpu(&self) -> bool {
        !matches!(self, Self::Cpu)
    }
}

/// Why a run could not start or finish. Each names what it is about; a front end spells the
/// parameter its own way (a flag, a keyword).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The parameters: the core's error, naming its parameter.
    #[error(transparent)]
    Core(#[from] poisson_core::Error),
    /// A GPU was asked for another algorithm than [`GPU_ALGORITHM`].
    #[error("device gpu runs algorithm phases only, got algorithm {0}")]
    GpuAlgorithm(Algorithm),
    /// The adapter could not be opened (`adapter`: the name asked for, if one was).
    #[cfg(feature = "gpu")]
    #[error("device gpu: {error}")]
    Open {
        /// The name asked for.
        adapter: Option<String>,
        /// The device's error.
        error: poisson_gpu::GpuError,
    },
    /// The device cannot take the plan: a limit it has (checked before any work).
    #[cfg(feature = "gpu")]
    #[error(transparent)]
    Limits(poisson_gpu::GpuError),
    /// The device failed while running the plan.
    #[cfg(feature = "gpu")]
    #[error("device gpu: {0}")]
    Gpu(poisson_gpu::GpuError),
    /// A GPU was asked for in a build without the `gpu` feature.
    #[error("device gpu: this build has no GPU support")]
    NoGpu,
}

impl RunError {
    /// The error as the core's: a CPU run fails only with [`RunError::Core`]; a device's
    /// failure becomes an [`poisson_core::Error::Parameter`] naming `device`, with its message.
    #[must_use]
    pub fn into_core(self) -> poisson_core::Error {
        match self {
            Self::Core(e) => e,
            other => poisson_core::Error::parameter_error("device", other.to_string()),
        }
    }

    /// The device's own message where the device failed (opening the adapter, a limit it
    /// has, the run), without the words this crate puts around it; `None` otherwise.
    #[must_use]
    pub fn device_message(&self) -> Option<String> {
        match self {
            #[cfg(feature = "gpu")]
            Self::Open { error, .. } | Self::Limits(error) | Self::Gpu(error) => {
                Some(error.to_string())
            }
            _ => None,
        }
    }
}

/// The algorithm a run on `device` uses when `asked` was asked for (`None`: none was): on a
/// GPU the [`GPU_ALGORITHM`], implied when none was asked; on the CPU what was asked.
///
/// ```
/// use poisson_run::{Algorithm, Device, GPU_ALGORITHM, algorithm_for};
/// let gpu = Device::Gpu { adapter: None };
/// assert_eq!(algorithm_for(&gpu, None).unwrap(), Some(GPU_ALGORITHM));
/// assert!(algorithm_for(&gpu, Some(Algorithm::Bridson)).is_err());
/// assert_eq!(algorithm_for(&Device::Cpu, None).unwrap(), None);
/// ```
///
/// # Errors
/// [`RunError::GpuAlgorithm`] for another algorithm on a GPU.
pub fn algorithm_for(
    device: &Device,
    asked: Option<Algorithm>,
) -> Result<Option<Algorithm>, RunError> {
    match (device.is_gpu(), asked) {
        (false, asked) => Ok(asked),
        (true, None) => Ok(Some(GPU_ALGORITHM)),
        (true, Some(a)) if a == GPU_ALGORITHM => Ok(Some(a)),
        (true, Some(other)) => Err(RunError::GpuAlgorithm(other)),
    }
}

/// A finished run.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The samples (initial points first).
    pub set: PointSet,
    /// What the run achieved: under a count the radius searched, otherwise the radius asked.
    pub achieved: Achieved,
    /// The spacing the set keeps ([`Spacing::achieved`]): under a count at one radius, the
    /// radius found; what every later use of the set (its circles, rho, a render's disks)
    /// measures it with.
    pub spacing: Spacing,
    /// Dispatches made on the device (`None` on the CPU).
    pub dispatches: Option<usize>,
    /// Seconds the run took (on a GPU the readback and the host's finish included).
    pub secs: f64,
    /// A multi-class run's classes ([`Params::with_classes`]); `None` for one class (a
    /// stable run's too).
    pub classes: Option<ClassSet>,
}

/// The classes of a multi-class set, sample by sample, and the radii it keeps.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassSet {
    /// Each sample's class.
    pub class: Vec<u32>,
    /// Each sample's scale of its radii (1 without densities).
    pub scale: Vec<f64>,
    /// The radii between classes the set keeps (under counts, those the search found).
    pub matrix: RMatrix,
}

/// A run planned on its device ([`Run::new`]); it can be made more than once (a benchmark's
/// repetitions), the same set each time.
#[derive(Debug)]
pub struct Run {
    params: Params,
    on: On,
    /// [`Run::in_memory`], decided once in [`Run::new`].
    in_memory: bool,
}

#[derive(Debug)]
enum On {
    Cpu(Box<dyn AnySampler>),
    /// A multi-class run, or a stable one-class run (on the CPU).
    Classes,
    #[cfg(feature = "gpu")]
    Gpu {
        gpu: Arc<poisson_gpu::Gpu>,
        plan: Box<PhasePlan>,
    },
}

impl Run {
    /// Plans `params` on `device`: the sampler of their dimension on the CPU; on a GPU the
    /// phases plan (the parameters must ask for [`GPU_ALGORITHM`]: [`algorithm_for`]), the
    /// adapter opened and the plan checked against its limits, before any work.
    ///
    /// # Errors
    /// The parameters' errors, [`RunError::GpuAlgorithm`], no adapter, a plan past the
    /// device's limits, and [`RunError::NoGpu`] in a build without the `gpu` feature.
    pub fn new(params: &Params, device: &Device) -> Result<Self, RunError> {
        if params.classes().is_some() || params.stable() {
            if device.is_gpu() {
                return Err(RunError::Core(poisson_core::Error::parameter_error(
                    "device",
                    "a multi-class or stable run is made on the CPU (device cpu)",
                )));
            }
            params.validate()?;
            return Ok(Self {
                params: params.clone(),
                on: On::Classes,
                in_memory: true,
            });
        }
        if device.is_gpu() && params.algorithm() != GPU_ALGORITHM {
            return Err(RunError::GpuAlgorithm(params.algorithm()));
        }
        let on = match device {
            Device::Cpu => On::Cpu(params.build()?),
            #[cfg(feature = "gpu")]
            Device::Gpu { adapter } => {
                let plan = params.phase_plan()?;
                let gpu =
                    poisson_gpu::Gpu::new(adapter.as_deref()).map_err(|error| RunError::Open {
                        adapter: adapter.clone(),
                        error,
                    })?;
                gpu_run(Arc::new(gpu), plan)?
            }
            #[cfg(feature = "gpu")]
            Device::Open(gpu) => gpu_run(Arc::clone(gpu), params.phase_plan()?)?,
            #[cfg(not(feature = "gpu"))]
            Device::Gpu { .. } => return Err(RunError::NoGpu),
        };
        let in_memory = match &on {
            On::Cpu(s) => {
                matches!(s.run_kind(), Ok(RunKind::Counted)) || params.initial().is_some()
            }
            On::Classes => true,
            #[cfg(feature = "gpu")]
            On::Gpu { .. } => true,
        };
        Ok(Self {
            params: params.clone(),
            on,
            in_memory,
        })
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The phases plan of a GPU run (`None` on the CPU).
    #[must_use]
    pub fn plan(&self) -> Option<&PhasePlan> {
        match &self.on {
            On::Cpu(_) | On::Classes => None,
            #[cfg(feature = "gpu")]
            On::Gpu { plan, .. } => Some(plan),
        }
    }

    /// The adapter a GPU run uses, in words (`None` on the CPU).
    #[must_use]
    pub fn adapter(&self) -> Option<String> {
        match &self.on {
            On::Cpu(_) | On::Classes => None,
            #[cfg(feature = "gpu")]
            On::Gpu { gpu, .. } => Some(poisson_gpu::adapter_summary(&gpu.info)),
        }
    }

    /// Whether the set is made whole in memory rather than streamed tile by tile: a GPU run,
    /// a counted run ([`RunKind::Counted`]: a count, a progressive order, per-axis radii) and
    /// a run with initial points (its close pairs are reported). A large count alone streams
    /// ([`RunKind::CountStream`]).
    #[must_use]
    pub fn in_memory(&self) -> bool {
        self.in_memory
    }

    /// Makes the set, calling `progress` as it goes (on the CPU) and stopping when `cancel`
    /// becomes true.
    ///
    /// # Errors
    /// The core's and the device's errors; [`poisson_core::Error::Cancelled`] on a cancel.
    pub fn generate(
        &self,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<Outcome, RunError> {
        let t = Instant::now();
        match &self.on {
            On::Cpu(s) => {
                let (set, achieved) = s.generate_counted(progress, cancel)?;
                Ok(Outcome {
                    set,
                    spacing: self.params.spacing().achieved(&achieved),
                    achieved,
                    dispatches: None,
                    secs: t.elapsed().as_secs_f64(),
                    classes: None,
                })
            }
            On::Classes => {
                let (made, matrix) = self.params.scatter()?;
                let stable = self.params.classes().is_none();
                // A stable run keeps its spacing's radius, or the one its count found (with a
                // density, its least scale over the set).
                let radius = match self.params.spacing().min_radius() {
                    Some(r) if stable => r,
                    _ if stable => matrix.min() * made.scale.iter().copied().fold(1.0, f64::min),
                    _ => matrix.min(),
                };
                let achieved = Achieved {
                    radius,
                    axis_radii: vec![radius; self.params.dim()],
                    runs: 1,
                };
                let spacing = if stable {
                    self.params.spacing().achieved(&achieved)
                } else {
                    Spacing::Radius(radius)
                };
                Ok(Outcome {
                    set: made.set,
                    spacing,
                    achieved,
                    dispatches: None,
                    secs: t.elapsed().as_secs_f64(),
                    // A stable run's one class is plain points.
                    classes: self.params.classes().map(|_| ClassSet {
                        class: made.class,
                        scale: made.scale,
                        matrix,
                    }),
                })
            }
            #[cfg(feature = "gpu")]
            On::Gpu { gpu, plan } => {
                let run = poisson_gpu::phases::run(gpu, plan).map_err(RunError::Gpu)?;
                let set = plan.set(&run.grid);
                // The phases algorithm takes one radius, never a count (its plan refuses one).
                let radius = self.params.radius().unwrap_or_default();
                Ok(Outcome {
                    set,
                    spacing: self.params.spacing().clone(),
                    achieved: Achieved {
                        radius,
                        axis_radii: vec![radius; self.params.dim()],
                        runs: 1,
                    },
                    dispatches: Some(run.dispatches),
                    secs: t.elapsed().as_secs_f64(),
                    classes: None,
                })
            }
        }
    }

    /// Makes the set and hands it to `sink` as it is made, flat (`dim` coordinates a sample):
    /// tile by tile as the tiles finish on the CPU, in [`Run::generate`]'s order; a set made
    /// in memory ([`Run::in_memory`]) in one piece. Returns the count and what the run
    /// achieved.
    ///
    /// # Errors
    /// As [`Run::generate`], and whatever `sink` returns.
    pub fn stream(
        &self,
        sink: &mut dyn FnMut(&[f64]) -> poisson_core::Result<()>,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(usize, Achieved), RunError> {
        match &self.on {
            On::Cpu(s) => Ok(s.stream(sink, progress, cancel)?),
            #[cfg(feature = "gpu")]
            On::Gpu { .. } => {
                let out = self.generate(progress, cancel)?;
                sink(&out.set.coords)?;
                Ok((out.set.len(), out.achieved))
            }
            On::Classes => {
                let out = self.generate(progress, cancel)?;
                sink(&out.set.coords)?;
                Ok((out.set.len(), out.achieved))
            }
        }
    }
}

#[cfg(feature = "gpu")]
fn gpu_run(gpu: Arc<poisson_gpu::Gpu>, plan: PhasePlan) -> Result<On, RunError> {
    poisson_gpu::phases::check_limits(&gpu, &plan).map_err(RunError::Limits)?;
    Ok(On::Gpu {
        gpu,
        plan: Box::new(plan),
    })
}
