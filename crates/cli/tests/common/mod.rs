//! Helpers shared by the command-line tests: the binary, a run, temporary paths and text.
//! Each test file uses some of them.
#![allow(dead_code, reason = "each test file uses a different subset")]

use std::path::PathBuf;
use std::process::{Command, Output};

/// The `poisson-lab` binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_poisson-lab"))
}

/// Runs the binary with `args` and waits for it.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

/// A path in this test file's own temporary directory (one per test binary and process).
pub fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "poisson-lab-{}-{}",
        env!("CARGO_CRATE_NAME"),
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

/// Bytes of output as text.
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// A run's standard error as text.
pub fn stderr(o: &Output) -> String {
    text(&o.stderr)
}

/// Runs `args` and checks the contract for bad input: exit status 2, one line `error: ...`
/// that contains `name`, and no file at `out`.
pub fn fails_cleanly(args: &[&str], name: &str, out: &std::path::Path) {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    assert!(
        err.starts_with("error") && err.contains(name),
        "{args:?}: {err}"
    );
    assert!(!out.exists(), "{args:?} left a file");
}
