//! Writing files safely: a temporary file beside the target, then a rename, so a failed run
//! never leaves a partial file.

use anyhow::{Context, Result};
use std::io::Write;
use std::path::Path;

/// Writes `path` through `fill`, atomically.
///
/// # Errors
/// When the directory is not writable or `fill` fails; the temporary file is removed.
pub fn write_atomic(path: &str, fill: impl FnOnce(&mut dyn Write) -> Result<()>) -> Result<()> {
    let target = Path::new(path);
    let dir = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = target
        .file_name()
        .with_context(|| format!("--out {path:?}: not a file name"))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| -> Result<()> {
        let mut file = std::fs::File::create(&tmp)
            .with_context(|| format!("--out {path:?}: cannot write in {}", dir.display()))?;
        fill(&mut file)?;
        file.flush()?;
        file.sync_all().ok();
        std::fs::rename(&tmp, target).with_context(|| format!("--out {path:?}: cannot rename"))
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
