//! Point files: CSV (header `x0,x1,...`), JSON (`{"dim": D, "points": [[..], ..]}`) and
//! NumPy `.npy` (float64, shape `(N, D)`), written and read.

use crate::{Error, Params, PointSet, Result};
use std::io::Write;

/// A point-file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// Comma-separated values with a header line `x0,x1,...`.
    Csv,
    /// `{"dim": D, "points": [[x0, x1, ...], ...]}`.
    Json,
    /// NumPy `.npy`, little-endian float64, C order, shape `(N, D)`.
    Npy,
}

impl Format {
    /// The format for a file name's extension, if it has a known one.
    #[must_use]
    pub fn from_path(path: &str) -> Option<Self> {
        let ext = path.rsplit('.').next()?.to_ascii_lowercase();
        match ext.as_str() {
            "csv" | "txt" => Some(Self::Csv),
            "json" => Some(Self::Json),
            "npy" => Some(Self::Npy),
            _ => None,
        }
    }

    /// Guesses the format of file contents.
    #[must_use]
    pub fn sniff(bytes: &[u8]) -> Self {
        if bytes.starts_with(b"\x93NUMPY") {
            Self::Npy
        } else if bytes.iter().find(|b| !b.is_ascii_whitespace()) == Some(&b'{')
            || bytes.iter().find(|b| !b.is_ascii_whitespace()) == Some(&b'[')
        {
            Self::Json
        } else {
            Self::Csv
        }
    }
}

impl core::str::FromStr for Format {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "csv" => Ok(Self::Csv),
            "json" => Ok(Self::Json),
            "npy" => Ok(Self::Npy),
            _ => Err(Error::parameter_error(
                "format",
                format!("must be csv, json or npy, got {s:?}"),
            )),
        }
    }
}

/// Writes `set` in `format`.
///
/// # Errors
/// Whatever the writer returns.
pub fn write(set: &PointSet, format: Format, w: &mut dyn Write) -> std::io::Result<()> {
    let mut out = Writer::new(w, format, set.dim, Some(set.len() as u64))?;
    out.push(&set.coords)?;
    out.finish()?;
    Ok(())
}

/// Writes a 2D `set` as SVG: one `<circle>` per sample, in sample order, of radius
/// `dot_scale` times the sample's own radius ([`Params::radius_at`]: the field's, or the
/// uniform radius), which each circle also carries in `data-r`. 0.5 gives each sample's disk;
/// disks of half the minimum distance never overlap. The bounds of `params` map to a canvas
/// 1000 units on its longer side, y up as in the data (row 0 of a density picture on top),
/// black circles on a white rectangle: ready for a pen plotter or a vector editor.
///
/// # Errors
/// [`Error::DimensionMismatch`] for a set that is not 2D, [`Error::Parameter`]
/// (`dot_scale`) for a scale that is not finite and positive; the writer's errors as
/// [`Error::Parse`].
pub fn write_svg(set: &PointSet, params: &Params, dot_scale: f64, w: &mut dyn Write) -> Result<()> {
    if set.dim != 2 {
        return Err(Error::DimensionMismatch {
            what: "an SVG set",
            expected: 2,
            got: set.dim,
        });
    }
    if !(dot_scale.is_finite() && dot_scale > 0.0) {
        return Err(Error::parameter_error(
            "dot_scale",
            format!("must be a finite number > 0, got {dot_scale}"),
        ));
    }
    let b = params.bounds();
    if b.len() != 2 {
        return Err(Error::DimensionMismatch {
            what: "bounds",
            expected: 2,
            got: b.len(),
        });
    }
    let (ex, ey) = (b[0].1 - b[0].0, b[1].1 - b[1].0);
    let scale = 1000.0 / ex.max(ey);
    let (width, height) = (ex * scale, ey * scale);
    let io = |e: std::io::Error| Error::Parse(format!("cannot write the SVG: {e}"));
    let mut out = std::io::BufWriter::new(w);
    writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.3}\" height=\"{height:.3}\" \
         viewBox=\"0 0 {width:.3} {height:.3}\">"
    )
    .map_err(io)?;
    writeln!(
        out,
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g fill=\"black\">"
    )
    .map_err(io)?;
    for p in set.iter() {
        let r = params.radius_at(p).unwrap_or(params.radius);
        writeln!(
            out,
            "<circle cx=\"{:.4}\" cy=\"{:.4}\" r=\"{:.4}\" data-r=\"{r:e}\"/>",
            (p[0] - b[0].0) * scale,
            (b[1].1 - p[1]) * scale,
            r * dot_scale * scale
        )
        .map_err(io)?;
    }
    writeln!(out, "</g>\n</svg>").map_err(io)?;
    out.flush().map_err(io)?;
    Ok(())
}

/// The `.npy` header of an `(n, dim)` float64 array: 128 bytes for every `n` up to u64::MAX
/// and `dim` up to 99, so a streamed file's header is rewritten in place once `n` is known.
#[must_use]
pub fn npy_header(n: u64, dim: usize) -> Vec<u8> {
    let dict = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({n}, {dim}), }}");
    // Magic (6) + version (2) + header length (2) + dict + padding + '\n', a multiple of 64
    // bytes (NEP 1).
    let unpadded = 10 + dict.len() + 1;
    let pad = (64 - unpadded % 64) % 64;
    let hlen = dict.len() + pad + 1;
    let mut h = Vec::with_capacity(10 + hlen);
    h.extend_from_slice(b"\x93NUMPY\x01\x00");
    h.extend_from_slice(&(hlen as u16).to_le_bytes());
    h.extend_from_slice(dict.as_bytes());
    h.resize(h.len() + pad, b' ');
    h.push(b'\n');
    h
}

/// A point file written as the points come, tile by tile: CSV and JSON as they go; `.npy`
/// with the count given up front, or patched afterwards with [`npy_header`] at offset 0
/// (what [`write_streamed`] does). The bytes are those [`write()`] gives for the whole set.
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
        let mut w = std::io::BufWriter::with_capacity(1 << 16, w);
        match format {
            Format::Csv => {
                let header: Vec<String> = (0..dim).map(|i| format!("x{i}")).collect();
                writeln!(w, "{}", header.join(","))?;
            }
            Format::Json => write!(w, "{{\"dim\":{dim},\"points\":[")?,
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
/// `produce`'s value and the point count. `produce` calls its argument with flat coordinates.
///
/// # Errors
/// The first write error, or `produce`'s own (converted by `from_io`).
pub fn write_streamed<T, E>(
    path: &std::path::Path,
    format: Format,
    dim: usize,
    from_io: impl Fn(std::io::Error) -> E,
    produce: impl FnOnce(&mut dyn FnMut(&[f64]) -> std::io::Result<()>) -> core::result::Result<T, E>,
) -> core::result::Result<(T, u64), E> {
    use std::io::{Seek, SeekFrom};
    let mut done = None;
    let mut produced = None;
    write_atomic_file(path, |file| {
        let mut out = Writer::new(&mut *file, format, dim, None)?;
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

/// Reads a point set; `format` `None` guesses it from the bytes.
///
/// # Errors
/// [`Error::Parse`] with the line (CSV) or the field at fault.
pub fn read(bytes: &[u8], format: Option<Format>) -> Result<PointSet> {
    match format.unwrap_or_else(|| Format::sniff(bytes)) {
        Format::Csv => read_csv(bytes),
        Format::Json => read_json(bytes),
        Format::Npy => read_npy(bytes),
    }
}

fn read_csv(bytes: &[u8]) -> Result<PointSet> {
    let text =
        core::str::from_utf8(bytes).map_err(|e| Error::Parse(format!("CSV is not UTF-8: {e}")))?;
    let mut dim = 0usize;
    let mut coords = Vec::new();
    for (no, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .collect();
        let values: core::result::Result<Vec<f64>, _> =
            fields.iter().map(|f| f.parse::<f64>()).collect();
        let Ok(values) = values else {
            if dim == 0 && coords.is_empty() {
                // A header line.
                continue;
            }
            return Err(Error::Parse(format!(
                "CSV line {}: expected numbers, got {line:?}",
                no + 1
            )));
        };
        if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
            return Err(Error::Parse(format!(
                "CSV line {}: coordinates must be finite, got {bad}",
                no + 1
            )));
        }
        if dim == 0 {
            dim = values.len();
        } else if values.len() != dim {
            return Err(Error::Parse(format!(
                "CSV line {}: expected {dim} values, got {}",
                no + 1,
                values.len()
            )));
        }
        coords.extend(values);
    }
    if dim == 0 {
        return Err(Error::Parse("CSV file has no points".into()));
    }
    PointSet::new(dim, coords)
}

fn read_json(bytes: &[u8]) -> Result<PointSet> {
    let v: serde_json::Value =
        serde_json::from_slice(bytes).map_err(|e| Error::Parse(format!("JSON: {e}")))?;
    let points = match &v {
        serde_json::Value::Array(_) => &v,
        serde_json::Value::Object(o) => o
            .get("points")
            .ok_or_else(|| Error::Parse("JSON: missing field \"points\"".into()))?,
        _ => return Err(Error::Parse("JSON: expected an object or an array".into())),
    };
    let rows = points
        .as_array()
        .ok_or_else(|| Error::Parse("JSON: \"points\" must be an array".into()))?;
    let mut dim = 0;
    let mut coords = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let row = row
            .as_array()
            .ok_or_else(|| Error::Parse(format!("JSON: points[{i}] must be an array")))?;
        if dim == 0 {
            dim = row.len();
        }
        if row.len() != dim || dim == 0 {
            return Err(Error::Parse(format!(
                "JSON: points[{i}] has {} values, expected {dim}",
                row.len()
            )));
        }
        for x in row {
            let x = x
                .as_f64()
                .filter(|x| x.is_finite())
                .ok_or_else(|| Error::Parse(format!("JSON: points[{i}] holds a non-number")))?;
            coords.push(x);
        }
    }
    if let Some(d) = v.get("dim").and_then(serde_json::Value::as_u64)
        && dim != 0
        && d as usize != dim
    {
        return Err(Error::Parse(format!(
            "JSON: \"dim\" is {d} but points have {dim} values"
        )));
    }
    if dim == 0 {
        return Err(Error::Parse("JSON file has no points".into()));
    }
    PointSet::new(dim, coords)
}

/// Where a .npy file's data lies and how it is laid out, from its first bytes (the header
/// whole; the data need not follow).
pub(crate) struct NpyLayout {
    /// The data's offset in the file.
    pub start: usize,
    /// Rows (points).
    pub rows: usize,
    /// Columns (the dimension).
    pub cols: usize,
    /// Bytes per value: 8 for '<f8', 4 for '<f4'.
    pub size: usize,
    /// Column-major data.
    pub fortran: bool,
}

/// The dimension (columns) of a .npy file, from bytes that hold its header ([`read_npy_head`]).
///
/// # Errors
/// [`Error::Parse`] for a file that is not a .npy of '<f8' or '<f4' values.
pub fn npy_dim(head: &[u8]) -> Result<usize> {
    npy_layout(head).map(|l| l.cols)
}

/// The header's version field: (header length, where the header starts), `None` for a
/// version this reader does not know or too few bytes to tell.
fn npy_header_span(bytes: &[u8]) -> Option<(usize, usize)> {
    match bytes.get(6)? {
        1 if bytes.len() >= 10 => Some((usize::from(u16::from_le_bytes([bytes[8], bytes[9]])), 10)),
        2 | 3 if bytes.len() >= 12 => Some((
            u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]) as usize,
            12,
        )),
        _ => None,
    }
}

/// Reads a .npy file's magic, version and header, and no data: the bytes [`npy_dim`] needs
/// (fewer where the file ends first, or is not a .npy, which [`npy_dim`] then reports).
///
/// # Errors
/// Read errors.
pub fn read_npy_head(r: &mut impl std::io::Read) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let mut head = Vec::new();
    r.by_ref().take(12).read_to_end(&mut head)?;
    if let Some((hlen, start)) = npy_header_span(&head) {
        let more = (start + hlen).saturating_sub(head.len()) as u64;
        r.by_ref().take(more).read_to_end(&mut head)?;
    }
    Ok(head)
}

/// One stored value as f64: 8 bytes of '<f8' or 4 of '<f4'.
pub(crate) fn npy_value(b: &[u8]) -> f64 {
    if let Ok(b8) = <[u8; 8]>::try_from(b) {
        f64::from_le_bytes(b8)
    } else {
        f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
}

/// The layout of a .npy file from its first bytes, which must hold the whole header.
pub(crate) fn npy_layout(bytes: &[u8]) -> Result<NpyLayout> {
    let bad = |m: &str| Error::Parse(format!(".npy: {m}"));
    if bytes.len() < 10 || !bytes.starts_with(b"\x93NUMPY") {
        return Err(bad("not a NumPy file (bad magic)"));
    }
    let Some((hlen, start)) = npy_header_span(bytes) else {
        return Err(bad(&format!("unsupported version {}", bytes[6])));
    };
    let header = bytes
        .get(start..start.saturating_add(hlen))
        .ok_or_else(|| bad("truncated header"))?;
    let header = core::str::from_utf8(header).map_err(|_| bad("header is not text"))?;
    let field = |name: &str| -> Option<&str> {
        let at = header.find(&format!("'{name}'"))? + name.len() + 2;
        let rest = header[at..].trim_start().strip_prefix(':')?.trim_start();
        Some(rest)
    };
    let descr = field("descr").ok_or_else(|| bad("no 'descr'"))?;
    let size = if descr.starts_with("'<f8'") {
        8
    } else if descr.starts_with("'<f4'") {
        4
    } else {
        return Err(bad(&format!(
            "dtype must be '<f8' or '<f4', got {}",
            descr.split(',').next().unwrap_or("")
        )));
    };
    let fortran = field("fortran_order").is_some_and(|f| f.starts_with("True"));
    let shape = field("shape").ok_or_else(|| bad("no 'shape'"))?;
    let inner = shape
        .strip_prefix('(')
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| bad("bad 'shape'"))?;
    let dims: core::result::Result<Vec<usize>, _> = inner
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(str::parse)
        .collect();
    let dims = dims.map_err(|_| bad("bad 'shape'"))?;
    let (n, d) = match dims.as_slice() {
        [n] => (*n, 1),
        [n, d] => (*n, *d),
        _ => return Err(bad("shape must be (N,) or (N, D)")),
    };
    if d == 0 {
        return Err(bad("shape has zero columns"));
    }
    Ok(NpyLayout {
        start: start + hlen,
        rows: n,
        cols: d,
        size,
        fortran,
    })
}

fn read_npy(bytes: &[u8]) -> Result<PointSet> {
    let bad = |m: &str| Error::Parse(format!(".npy: {m}"));
    let NpyLayout {
        start,
        rows: n,
        cols: d,
        size,
        fortran,
    } = npy_layout(bytes)?;
    let count = n.checked_mul(d).ok_or_else(|| bad("shape too large"))?;
    let data = &bytes[start..];
    if data.len() < count.saturating_mul(size) {
        return Err(bad(&format!(
            "expected {} data bytes for shape ({n}, {d}), got {}",
            count * size,
            data.len()
        )));
    }
    let value = |i: usize| npy_value(&data[i * size..(i + 1) * size]);
    let mut coords = Vec::with_capacity(count);
    for row in 0..n {
        for col in 0..d {
            let i = if fortran {
                col * n + row
            } else {
                row * d + col
            };
            let x = value(i);
            if !x.is_finite() {
                return Err(bad(&format!("row {row} holds a non-finite value")));
            }
            coords.push(x);
        }
    }
    PointSet::new(d, coords)
}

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

#[cfg(test)]
mod tests {
    use super::*;

    fn set() -> PointSet {
        PointSet::new(3, vec![0.1, 0.2, 0.3, 1.0 / 3.0, -2.5e-300, 1e9]).unwrap()
    }

    #[test]
    fn round_trips_exactly() {
        for f in [Format::Csv, Format::Json, Format::Npy] {
            let mut buf = Vec::new();
            write(&set(), f, &mut buf).unwrap();
            assert_eq!(Format::sniff(&buf), f);
            assert_eq!(read(&buf, Some(f)).unwrap(), set(), "{f:?}");
        }
    }

    #[test]
    fn streamed_files_are_the_written_bytes() {
        let dir = std::env::temp_dir().join(format!("poisson-io-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for f in [Format::Csv, Format::Json, Format::Npy] {
            let path = dir.join("set.out");
            let ((), n) = write_streamed(
                &path,
                f,
                3,
                |e| e,
                |sink| {
                    sink(&set().coords[..3])?;
                    sink(&[])?;
                    sink(&set().coords[3..])
                },
            )
            .unwrap();
            assert_eq!(n, 2);
            let mut whole = Vec::new();
            write(&set(), f, &mut whole).unwrap();
            assert_eq!(std::fs::read(&path).unwrap(), whole, "{f:?}");
            // A producer that fails leaves no file, and its error comes back.
            let bad = dir.join("bad.out");
            let e = write_streamed(
                &bad,
                f,
                3,
                |e| e.to_string(),
                |sink| {
                    sink(&set().coords).map_err(|e| e.to_string())?;
                    Err::<(), _>("cancelled".to_string())
                },
            )
            .unwrap_err();
            assert_eq!(e, "cancelled");
            assert!(!bad.exists());
            assert_eq!(
                std::fs::read_dir(&dir).unwrap().count(),
                1,
                "a temporary file is left"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn npy_header_is_aligned() {
        let mut buf = Vec::new();
        write(&set(), Format::Npy, &mut buf).unwrap();
        let hlen = u16::from_le_bytes([buf[8], buf[9]]) as usize;
        assert_eq!((10 + hlen) % 64, 0);
        assert_eq!(buf.len(), 10 + hlen + 6 * 8);
    }

    #[test]
    fn bad_files_name_the_problem() {
        let e = read(b"x0,x1\n1,2\n3\n", Some(Format::Csv)).unwrap_err();
        assert!(e.to_string().contains("line 3"), "{e}");
        let e = read(b"x0\n1\nnan\n", Some(Format::Csv)).unwrap_err();
        assert!(e.to_string().contains("finite"), "{e}");
        assert!(read(b"\x93NUMPY\x01\x00\xff\xff", None).is_err());
        assert!(read(b"{\"points\": [[1, 2], [3]]}", None).is_err());
        assert!(read(b"", Some(Format::Csv)).is_err());
    }
}
