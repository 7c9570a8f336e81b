//! Relaxation's flags: the value of `--algorithm` (a sampler of the core, or `gbn`: a Poisson
//! set relaxed to Gaussian blue noise), `generate`'s `--iterations` and `--keep-radius`, and
//! the `relax` command's.

use anyhow::anyhow;
use clap::Args;
use poisson_core::Algorithm;

/// `--algorithm`: a sampler, or `gbn`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// One of the core's samplers.
    Sample(Algorithm),
    /// The default sampler's set, relaxed to Gaussian blue noise (`poisson_relax`).
    Gbn,
}

impl Method {
    /// The sampler that makes the set (`None` for gbn: the default one starts it).
    #[must_use]
    pub fn sampler(self) -> Option<Algorithm> {
        match self {
            Self::Sample(a) => Some(a),
            Self::Gbn => None,
        }
    }
}

/// Parses `--algorithm`.
///
/// # Errors
/// A name that is neither gbn nor one of the core's algorithms.
pub fn parse_method(s: &str) -> anyhow::Result<Method> {
    if s == "gbn" {
        return Ok(Method::Gbn);
    }
    s.parse()
        .map(Method::Sample)
        .map_err(|e: poisson_core::Error| {
            anyhow!("{e} (or gbn: the set relaxed to Gaussian blue noise)")
        })
}

/// `generate`'s flags for `--algorithm gbn`.
#[derive(Debug, Clone, Args)]
pub struct GbnArgs {
    /// With --algorithm gbn: iterations of the relaxation (at least 1; default 100).
    #[arg(long, allow_negative_numbers = true, value_parser = parse_iterations)]
    pub iterations: Option<usize>,
    /// With --algorithm gbn: afterwards no pair nearer than R (the flag alone: the run's
    /// radius, so the relaxed set is a Poisson-disk set of it again).
    #[arg(long, num_args = 0..=1, default_missing_value = "run", value_name = "R",
          allow_negative_numbers = true, value_parser = parse_keep)]
    pub keep_radius: Option<Keep>,
}

/// `--keep-radius`: the run's radius, or one given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Keep {
    /// The flag alone.
    RunRadius,
    /// `--keep-radius R`.
    Radius(f64),
}

fn parse_iterations(s: &str) -> anyhow::Result<usize> {
    s.trim()
        .parse::<usize>()
        .ok()
        .filter(|&n| n > 0)
        .ok_or_else(|| anyhow!("must be a whole number, at least 1, got {s:?}"))
}

fn parse_keep(s: &str) -> anyhow::Result<Keep> {
    if s == "run" {
        return Ok(Keep::RunRadius);
    }
    s.trim()
        .parse::<f64>()
        .map(Keep::Radius)
        .map_err(|_| anyhow!("must be a number > 0 (or nothing: the run's radius), got {s:?}"))
}

/// `relax`'s flags.
#[derive(Debug, Args)]
pub struct RelaxArgs {
    /// The point file (CSV, JSON or .npy) to relax; every point inside the bounds.
    pub file: String,
    /// The relaxation: gbn (Gaussian blue noise, Ahmed, Ren and Wonka 2022, on the cell grid;
    /// any dimension, CPU or GPU) or lloyd (each point to its Voronoi cell's centroid; 2 or 3
    /// axes, the CPU; --sigma and --step do not apply).
    #[arg(long, default_value = "gbn", value_parser = parse_relax_method)]
    pub method: poisson_relax::Method,
    /// Iterations (at least 1).
    #[arg(long, default_value_t = poisson_relax::DEFAULT_ITERATIONS, allow_negative_numbers = true, value_parser = parse_count)]
    pub iterations: usize,
    /// The kernel's width in mean spacings (V / N)^(1/d).
    #[arg(long, default_value_t = poisson_relax::DEFAULT_SIGMA, allow_negative_numbers = true)]
    pub sigma: f64,
    /// The step, as in 2D (scaled for the dimension).
    #[arg(long, default_value_t = poisson_relax::DEFAULT_STEP, allow_negative_numbers = true)]
    pub step: f64,
    /// After relaxing, no pair nearer than this (pairs are pushed apart until none is).
    #[arg(long, allow_negative_numbers = true)]
    pub keep_radius: Option<f64>,
    /// With --density: afterwards no pair nearer than the larger of the field's radii at its
    /// points (the rule of every set drawn under a field).
    #[arg(long, requires = "density", conflicts_with = "keep_radius")]
    pub keep_field: bool,
    /// A radius field the kernel follows (adaptive Gaussian blue noise, the CPU): the set
    /// keeps its density.
    #[command(flatten)]
    pub field: super::DensityArgs,
    /// Every axis periodic (toroidal); otherwise the bounds are walls.
    #[arg(long)]
    pub periodic: bool,
    /// Bounds, one MIN:MAX per axis, comma-separated (one pair applies to every axis); default
    /// 0:1. Use `--bounds=-2:3,...` for negative values.
    #[arg(long, allow_hyphen_values = true)]
    pub bounds: Option<String>,
    /// Threads (0: every core); the set does not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// The device (`--device`, `--adapter`).
    #[command(flatten)]
    pub device: super::device::DeviceArgs,
    /// Output file: CSV, JSON or .npy by extension.
    #[arg(long)]
    pub out: String,
}

fn parse_relax_method(s: &str) -> anyhow::Result<poisson_relax::Method> {
    s.parse()
        .map_err(|_| anyhow!("must be gbn or lloyd, got {s:?}"))
}

fn parse_count(s: &str) -> anyhow::Result<usize> {
    s.trim()
        .parse::<usize>()
        .map_err(|_| anyhow!("must be a whole number, at least 1, got {s:?}"))
}
