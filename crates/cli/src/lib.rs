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

use clap::{CommandFactory, FromArgMatches};
use std::process::ExitCode;

/// Parses the process arguments and runs the command.
#[must_use]
pub fn main() -> ExitCode {
    // A negative number after a flag is its value (refused by the flag's own parser, as
    // `--radius -1` is), never an unknown argument.
    let command = Cli::command().mut_subcommands(|s| {
        s.mut_args(|a| {
            let takes = a.get_action().takes_values();
            a.allow_negative_numbers(takes)
        })
    });
    let parsed = command
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            // clap's message on one line, its suggestion kept, without the usage block.
            let text = e.render().to_string();
            let line: Vec<&str> = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
                .filter(|l| !l.is_empty())
                .collect();
            eprintln!("{}", line.join("; "));
            return ExitCode::from(2);
        }
    };
    match cmd::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that stopped reading (`| head`) ends the run quietly, as it expects.
        Err(e) if closed_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            let msg = format!("{e:#}");
            eprintln!("error: {}", msg.replace('\n', " "));
            ExitCode::from(2)
        }
    }
}

/// Whether `e` comes from writing to a pipe whose reader has gone.
fn closed_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}
