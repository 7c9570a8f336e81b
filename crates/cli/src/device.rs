//! `--device`: where `generate` and `bench` make a set. The run itself starts in
//! `poisson_run` (a GPU runs the phases algorithm, the CPU's set byte for byte); this module
//! turns the flags into its `Device` and its errors into messages that name the flags.

use crate::flags::names::{ADAPTER, ALGORITHM, DEVICE};
use crate::flags::{self, DeviceArgs, SampleArgs, sample_params, user_error};
use anyhow::{Result, anyhow};
use poisson_core::Params;
use poisson_run::{Device, Run, RunError};

/// The device of `--device` and `--adapter`.
#[must_use]
pub fn device(a: &DeviceArgs) -> Device {
    match a.device {
        flags::Device::Cpu => Device::Cpu,
        flags::Device::Gpu => Device::Gpu {
            adapter: a.adapter.clone(),
        },
    }
}

/// The parameters of the sampling flags for a run on `device`: on a GPU its algorithm,
/// implied when `--algorithm` is absent ([`poisson_run::algorithm_for`]).
///
/// # Errors
/// Another `--algorithm` on a GPU, and the flags' own errors.
pub fn params(sample: &SampleArgs, device: &Device) -> Result<Params> {
    let mut sample = sample.clone();
    // gbn relaxes the set the device makes by default.
    let start = sample.algorithm.and_then(flags::Method::sampler);
    sample.algorithm = poisson_run::algorithm_for(device, start)
        .map_err(|e| run_error(&e))?
        .map(flags::Method::Sample);
    sample_params(&sample)
}

/// The run of `params` planned on `device` ([`Run::new`]).
///
/// # Errors
/// As [`Run::new`], in [`run_error`]'s words.
pub fn plan(params: &Params, device: &Device) -> Result<Run> {
    Run::new(params, device).map_err(|e| run_error(&e))
}

/// A run's error as the command line says it: the parameters' errors name their flags, the
/// device's name `--device` (and `--adapter`).
#[must_use]
pub fn run_error(e: &RunError) -> anyhow::Error {
    match e {
        RunError::Core(e) => user_error(e),
        RunError::GpuAlgorithm(other) => {
            anyhow!("{DEVICE} gpu runs {ALGORITHM} phases only, got {ALGORITHM} {other}")
        }
        RunError::Open {
            adapter: Some(a),
            error,
        } => anyhow!("{DEVICE} gpu {ADAPTER} {a:?}: {error}"),
        RunError::Open {
            adapter: None,
            error,
        } => anyhow!("{DEVICE} gpu: {error}"),
        RunError::Limits(e) => user_error(e),
        RunError::Gpu(e) => anyhow!("{DEVICE} gpu: {}", flags::message(e)),
        RunError::NoGpu => anyhow!("{DEVICE} gpu: this build has no GPU support"),
    }
}

/// Opens the adapter `--device gpu` runs on (for the noise masks): errors name `--device`
/// (and `--adapter`).
///
/// # Errors
/// No adapter, or none matching `adapter`.
pub fn open(adapter: Option<&str>) -> Result<poisson_gpu::Gpu> {
    poisson_gpu::Gpu::new(adapter).map_err(|e| match adapter {
        Some(a) => anyhow!("{DEVICE} gpu {ADAPTER} {a:?}: {e}"),
        None => anyhow!("{DEVICE} gpu: {e}"),
    })
}
