//! The `poisson-lab` command line: argument parsing and the subcommands.
//!
//! Every subcommand reports bad input as one line on stderr, `error: ...`, naming the
//! parameter, and exits with status 2; nothing panics and no partial file is left behind.

mod args;
mod commands;
mod output;

pub use args::Cli;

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
            // clap's message, first line only: the parameter and what is wrong with it.
            let text = e.render().to_string();
            let line = text.lines().next().unwrap_or("error: bad arguments");
            eprintln!("{line}");
            return ExitCode::from(2);
        }
    };
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let msg = format!("{e:#}");
            eprintln!("error: {}", msg.replace('\n', " "));
            ExitCode::from(2)
        }
    }
}
