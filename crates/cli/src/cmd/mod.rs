//! One module per subcommand, each a `run` over its parsed arguments.

pub mod bench;
pub mod bench_gpu;
pub mod classes;
pub mod demo;
pub mod dither;
pub mod generate;
pub mod mask_file;
pub mod mesh;
pub mod noise;
pub mod plot;
pub mod relax;
pub mod render;
pub mod spectrum;
pub mod stats;
pub mod stipple;
pub mod sweep;
pub mod trace;
pub mod trace_study;
pub mod view;

use crate::flags::{Cli, Command};
use anyhow::Result;

/// Runs a parsed command line.
///
/// # Errors
/// Any failure, as a message for the user.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        None => view::run(None),
        Some(Command::View(a)) => view::run(Some(&a)),
        Some(Command::Generate(a)) => generate::run(&a),
        Some(Command::Stats(a)) => stats::run(&a),
        Some(Command::Bench(a)) => bench::run(&a),
        Some(Command::Render(a)) => render::run(&a),
        Some(Command::Demo(a)) => demo::run(&a),
        Some(Command::BenchGpu(a)) => bench_gpu::run(&a),
        Some(Command::Sweep(a)) => sweep::run(&a),
        Some(Command::Trace(a)) => trace::run(&a),
        Some(Command::TraceStudy(a)) => trace_study::run(&a),
        Some(Command::Spectrum(a)) => spectrum::run(&a),
        Some(Command::Noise(a)) => noise::run(&a),
        Some(Command::Dither(a)) => dither::run(&a),
        Some(Command::Relax(a)) => relax::run(&a),
        Some(Command::Stipple(a)) => stipple::run(&a),
    }
}
