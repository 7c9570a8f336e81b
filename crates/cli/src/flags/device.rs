//! `--device` and `--adapter`: where `generate` and `bench` make a set.

use anyhow::anyhow;
use clap::Args;

/// Where a set is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Device {
    /// On the CPU.
    #[default]
    Cpu,
    /// On a GPU: the phases algorithm.
    Gpu,
}

/// Parses `--device`.
///
/// # Errors
/// Anything but cpu or gpu.
pub fn parse_device(s: &str) -> anyhow::Result<Device> {
    match s {
        "cpu" => Ok(Device::Cpu),
        "gpu" => Ok(Device::Gpu),
        _ => Err(anyhow!("must be cpu or gpu, got {s:?}")),
    }
}

/// `--device` and `--adapter`.
#[derive(Debug, Clone, Args)]
pub struct DeviceArgs {
    /// cpu, or gpu: the work as compute shaders, the same bytes as on the CPU (generate: the
    /// phases algorithm, implied; relax and --algorithm gbn: gbn's iterations, 1 to 6 axes;
    /// noise: the void-and-cluster loop, scalar masks).
    #[arg(long, default_value = "cpu", value_parser = parse_device)]
    pub device: Device,
    /// With --device gpu: the first adapter whose name contains NAME.
    #[arg(long)]
    pub adapter: Option<String>,
}
