//! Writing files safely: a temporary file beside the target, then a rename, so a failed run
//! never leaves a partial file ([`poisson_core::io::write_atomic`]), with messages that name
//! `--out`.

use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// Writes `path` through `fill`, atomically.
///
/// # Errors
/// When the directory is not writable or `fill` fails; the temporary file is removed.
pub fn write_atomic(path: &str, fill: impl FnOnce(&mut dyn Write) -> Result<()>) -> Result<()> {
    let target = Path::new(path);
    if target.file_name().is_none() {
        anyhow::bail!("--out {path:?}: not a file name");
    }
    let mut inner = None;
    let result = poisson_core::io::write_atomic(target, |w| {
        fill(w).map_err(|e| {
            let msg = e.to_string();
            inner = Some(e);
            std::io::Error::other(msg)
        })
    });
    if let Some(e) = inner {
        return Err(e);
    }
    let dir = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    result.with_context(|| format!("--out {path:?}: cannot write in {}", dir.display()))
}
