//! Atomic writes: a temporary file beside the target, renamed over it.

use std::io::Write;

/// Writes `path` through `fill` atomically: into a temporary file beside it, then renamed over
/// it, so a failed or interrupted write never leaves a partial file (the temporary file is
/// removed on failure).
///
/// # Errors
/// When the directory is not writable, `fill` fails or the rename fails.
pub fn write_atomic(
    path: &std::path::Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    write_atomic_file(path, |file| fill(file))
}

/// [`write_atomic`] with the temporary file itself, which `fill` may also seek in.
///
/// # Errors
/// As [`write_atomic`].
pub fn write_atomic_file(
    path: &std::path::Path,
    fill: impl FnOnce(&mut std::fs::File) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let Some(name) = path.file_name() else {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!("{}: not a file name", path.display()),
        ));
    };
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let mut file = std::fs::File::create(&tmp)?;
        fill(&mut file)?;
        file.flush()?;
        file.sync_all().ok();
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// [`write_atomic`] of a byte buffer.
///
/// # Errors
/// As [`write_atomic`].
pub fn write_file_atomic(path: &std::path::Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomic(path, |w| w.write_all(bytes))
}
