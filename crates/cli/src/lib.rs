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
    quiet_on_a_closed_pipe();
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
    if !matches!(cli.command, None | Some(flags::Command::View(_))) {
        headless_runtime_dir();
    }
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

/// On a machine with no session (`XDG_RUNTIME_DIR` unset or not a folder), Mesa's Vulkan
/// driver prints `error: XDG_RUNTIME_DIR is invalid or not set` twice for every device a
/// headless command opens. Such a command gets a private folder of its own (0700, in the
/// temporary folder, one a user), as `shared/HEADLESS.md` advises; the viewer keeps the
/// session's.
#[cfg(unix)]
#[allow(unsafe_code, reason = "std::env::set_var, before any thread exists")]
fn headless_runtime_dir() {
    use std::os::unix::fs::{DirBuilderExt, PermissionsExt};
    let valid =
        std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|d| std::path::Path::new(&d).is_dir());
    if valid {
        return;
    }
    let user = std::env::var("USER").unwrap_or_else(|_| "user".into());
    let dir = std::env::temp_dir().join(format!("poisson-lab-runtime-{user}"));
    let made = std::fs::DirBuilder::new().mode(0o700).create(&dir);
    let private =
        std::fs::metadata(&dir).is_ok_and(|m| m.is_dir() && m.permissions().mode() & 0o077 == 0);
    if (made.is_ok() || dir.is_dir()) && private {
        // SAFETY: called first thing in `main`, before this process starts any thread, so
        // no other thread reads or writes the environment meanwhile.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
    }
}

/// Elsewhere there is no `XDG_RUNTIME_DIR` to mend.
#[cfg(not(unix))]
fn headless_runtime_dir() {}

/// A `println!` to a pipe whose reader has gone (`stats FILE | head -3`) panics in std; that
/// panic ends the run quietly with exit status 0, as a closed pipe's error does, and every
/// other panic keeps std's report.
fn quiet_on_a_closed_pipe() {
    let report = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let text = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or_default();
        if text.starts_with("failed printing to std") && text.contains("Broken pipe") {
            std::process::exit(0);
        }
        report(info);
    }));
}

/// Whether `e` comes from writing to a pipe whose reader has gone.
fn closed_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}
