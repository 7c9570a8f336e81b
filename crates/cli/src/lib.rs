//! The `poisson-lab` command line: argument parsing and the subcommands.
//!
//! - `args`: the clap arguments, the only place flags are declared;
//! - `flags`: the one table from library parameter names to flags, and the user's message;
//! - `common`: what the subcommands share (timing, atomic output, PNGs, the GPU);
//! - `density`: the radius-field flags and SVG output;
//! - `device`: `--device gpu`, the phases algorithm on a GPU;
//! - `cmd`: one module per subcommand.
//!
//! Every subcommand reports bad input as one line on stderr, `error: ...`, naming the
//! parameter, and exits with status 2; nothing panics and no partial file is left behind.

mod cmd;
mod common;
mod device;
pub mod flags;

pub use flags::Cli;

use clap::Parser;
use std::process::ExitCode;

/// Parses the process arguments and runs the command.
#[must_use]
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            // clap's message on one line, without the usage block.
            let text = e.render().to_string();
            let line: Vec<&str> = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
                .filter(|l| !l.is_empty() && !l.starts_with("tip:"))
                .collect();
            eprintln!("{}", line.join(" "));
            return ExitCode::from(2);
        }
    };
    match cmd::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let msg = format!("{e:#}");
            eprintln!("error: {}", msg.replace('\n', " "));
            ExitCode::from(2)
        }
    }
}
