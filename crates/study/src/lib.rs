//! # poisson-study: what accuracy costs in time (the sweep, integrands, its report)
//!
//! What accuracy costs in time. The sweep measures, for each dimension, algorithm, k, radius
//! and seed: generation time, samples per second, candidates tested per accepted sample,
//! sample count, rho, coverage (the uncovered fraction) and minimum-distance violations; and,
//! in 2D, the RMSE of Monte Carlo estimates of integrals with known values at matched sample
//! counts, against uniform random points, a jittered grid and an Owen-scrambled Sobol
//! sequence; and the relaxation study ([`relaxed`]): Gaussian blue noise's iterations against
//! time beside Bridson, maximal and phases, with the low band and effective Nyquist frequency.
//! [`report::write`] turns a [`Report`] into CSV, PNG plots and a markdown summary.

mod config;
pub mod integrate;
pub mod relaxed;
pub mod report;
mod rows;
pub mod sweep;

pub use sweep::{Config, Report, run};
