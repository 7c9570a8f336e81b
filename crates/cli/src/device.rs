//! `--device gpu`: the phases algorithm on a GPU, for `generate`, `bench` and `bench-gpu`.
//! The set is the one `--algorithm phases` makes on the CPU, byte for byte.

use crate::flags::names::{ADAPTER, ALGORITHM, DEVICE};
use crate::flags::{SampleArgs, sample_params, user_error};
use anyhow::{Result, anyhow, bail};
use poisson_core::phases::PhasePlan;
use poisson_core::{Algorithm, Params, PointSet};
use std::time::Instant;

/// The parameters of a GPU run: `--algorithm phases`, implied when absent.
///
/// # Errors
/// Another `--algorithm`, and the flags' own errors.
pub fn params(sample: &SampleArgs) -> Result<Params> {
    let mut sample = sample.clone();
    match sample.algorithm {
        None => sample.algorithm = Some(Algorithm::Phases),
        Some(Algorithm::Phases) => {}
        Some(other) => bail!("{DEVICE} gpu runs {ALGORITHM} phases only, got {ALGORITHM} {other}"),
    }
    sample_params(&sample)
}

/// Opens the adapter `--device gpu` runs on: errors name `--device` (and `--adapter`).
///
/// # Errors
/// No adapter, or none matching `adapter`.
pub fn open(adapter: Option<&str>) -> Result<poisson_gpu::Gpu> {
    poisson_gpu::Gpu::new(adapter).map_err(|e| match adapter {
        Some(a) => anyhow!("{DEVICE} gpu {ADAPTER} {a:?}: {e}"),
        None => anyhow!("{DEVICE} gpu: {e}"),
    })
}

/// An open device and a plan to run on it.
pub struct OnGpu {
    /// The device.
    pub gpu: poisson_gpu::Gpu,
    /// The plan.
    pub plan: PhasePlan,
}

impl OnGpu {
    /// Plans `params` and opens the adapter: errors name `--device` (and `--adapter`).
    ///
    /// # Errors
    /// The plan's parameter errors, no adapter, an adapter whose limits the grid passes.
    pub fn open(params: &Params, adapter: Option<&str>) -> Result<Self> {
        let plan = params.phase_plan().map_err(|e| user_error(&e))?;
        let gpu = open(adapter)?;
        poisson_gpu::phases::check_limits(&gpu, &plan).map_err(|e| user_error(&e))?;
        Ok(Self { gpu, plan })
    }

    /// One run: the set, the dispatches made and the seconds it took (readback included).
    ///
    /// # Errors
    /// The device's errors, naming `--device`.
    pub fn run(&self) -> Result<(PointSet, usize, f64)> {
        let t = Instant::now();
        let run = poisson_gpu::phases::run(&self.gpu, &self.plan)
            .map_err(|e| anyhow!("{DEVICE} gpu: {}", crate::flags::message(&e)))?;
        let set = self.plan.set(&run.grid);
        Ok((set, run.dispatches, t.elapsed().as_secs_f64()))
    }

    /// The adapter, for summaries.
    #[must_use]
    pub fn adapter(&self) -> String {
        poisson_gpu::adapter_summary(&self.gpu.info)
    }
}
