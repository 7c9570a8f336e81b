//! `--algorithm gbn` and its flags: the value of `--algorithm` (a sampler of the core, or
//! `gbn`: a Poisson set relaxed to Gaussian blue noise) and `generate`'s `--iterations` and
//! `--keep-radius`.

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
