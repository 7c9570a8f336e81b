//! Point files written as the points come: CSV and JSON as they go, `.npy` patched at the end.

use super::{Format, Provenance, npy_header, write_atomic_file};
use std::io::Write;

/// A point file written as the points come, tile by tile: CSV and JSON as they go; `.npy`
/// with the count given up front, or patched afterwards with [`npy_header`] at offset 0
/// (what [`write_streamed`] does). The bytes are those [`write()`](super::write) gives for the whole set.
pub struct Writer<W: Write> {
    w: std::io::BufWriter<W>,
    format: Format,
    dim: usize,
    count: u64,
}

impl<W: Write> Writer<W> {
    /// Starts a file of `dim`-dimensional points; `count` is needed up front only by a
    /// `.npy` that cannot be patched afterwards.
    ///
    /// # Errors
    /// Whatever the writer returns.
    pub fn new(w: W, format: Format, dim: usize, count: Option<u64>) -> std::io::Result<Self> {
        Self::described(w, format, dim, count, None)
    }

    /// [`new`](Self::new), with the run's [`Provenance`] in the file: a `#` line under a
    /// CSV's header, keys before a JSON object's `points` (`.npy` has no room for it).
    ///
    /// # Errors
    /// Whatever the writer returns.
    pub fn described(
        w: W,
        format: Format,
        dim: usize,
        count: Option<u64>,
        about: Option<&Provenance>,
    ) -> std::io::Result<Self> {
        let mut w = std::io::BufWriter::with_capacity(1 << 16, w);
        match format {
            Format::Csv => {
                let header: Vec<String> = (0..dim).map(|i| format!("x{i}")).collect();
                writeln!(w, "{}", header.join(","))?;
                if let Some(about) = about {
                    writeln!(w, "{}", about.csv_line())?;
                }
            }
            Format::Json => {
                let keys = about.map(Provenance::json_keys).unwrap_or_default();
                write!(w, "{{\"dim\":{dim},{keys}\"points\":[")?;
            }
            Format::Npy => w.write_all(&npy_header(count.unwrap_or(0), dim))?,
        }
        Ok(Self {
            w,
            format,
            dim,
            count: 0,
        })
    }

    /// Appends points, `dim` coordinates each.
    ///
    /// # Errors
    /// Whatever the writer returns.
    pub fn push(&mut self, coords: &[f64]) -> std::io::Result<()> {
        let w = &mut self.w;
        for p in coords.chunks_exact(self.dim.max(1)) {
            match self.format {
                Format::Csv => {
                    for (i, x) in p.iter().enumerate() {
                        if i > 0 {
                            w.write_all(b",")?;
                        }
                        // `{}` prints the shortest decimal that reads back to the same f64.
                        write!(w, "{x}")?;
                    }
                    w.write_all(b"\n")?;
                }
                Format::Json => {
                    w.write_all(if self.count > 0 { b",[" } else { b"[" })?;
                    for (i, x) in p.iter().enumerate() {
                        if i > 0 {
                            w.write_all(b",")?;
                        }
                        write!(w, "{x:?}")?;
                    }
                    w.write_all(b"]")?;
                }
                Format::Npy => {
                    for x in p {
                        w.write_all(&x.to_le_bytes())?;
                    }
                }
            }
            self.count += 1;
        }
        Ok(())
    }

    /// Ends the file (JSON's closing brackets) and returns the writer and the point count.
    ///
    /// # Errors
    /// Whatever the writer returns.
    pub fn finish(mut self) -> std::io::Result<(W, u64)> {
        if self.format == Format::Json {
            self.w.write_all(b"]}\n")?;
        }
        let count = self.count;
        let w = self
            .w
            .into_inner()
            .map_err(std::io::IntoInnerError::into_error)?;
        Ok((w, count))
    }
}

/// Writes a point file at `path` as `produce` hands over points, atomically (a temporary file
/// beside it, renamed at the end; removed if `produce` or a write fails), and returns
/// `produce`'s value and the point count. `produce` calls its argument with flat coordinates;
/// `about`, when given, goes into the file as [`Writer::described`] puts it.
///
/// # Errors
/// The first write error, or `produce`'s own (converted by `from_io`).
pub fn write_streamed<T, E>(
    path: &std::path::Path,
    format: Format,
    dim: usize,
    about: Option<&Provenance>,
    from_io: impl Fn(std::io::Error) -> E,
    produce: impl FnOnce(&mut dyn FnMut(&[f64]) -> std::io::Result<()>) -> core::result::Result<T, E>,
) -> core::result::Result<(T, u64), E> {
    use std::io::{Seek, SeekFrom};
    let mut done = None;
    let mut produced = None;
    write_atomic_file(path, |file| {
        let mut out = Writer::described(&mut *file, format, dim, None, about)?;
        let mut failed = None;
        let value = produce(&mut |coords| {
            out.push(coords).inspect_err(|e| {
                failed.get_or_insert_with(|| std::io::Error::new(e.kind(), e.to_string()));
            })
        });
        if let Some(e) = failed {
            return Err(e);
        }
        let v = match value {
            Ok(v) => v,
            Err(e) => {
                produced = Some(e);
                return Err(std::io::Error::other("stopped"));
            }
        };
        let (w, count) = out.finish()?;
        if format == Format::Npy {
            w.seek(SeekFrom::Start(0))?;
            w.write_all(&npy_header(count, dim))?;
        }
        done = Some((v, count));
        Ok(())
    })
    .map_err(|e| produced.take().unwrap_or_else(|| from_io(e)))?;
    Ok(done.expect("set when the write succeeded"))
}
