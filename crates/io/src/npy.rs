//! NumPy `.npy` files: the header written and read, the layout of a file's data.

use poisson_core::PointSet;
use poisson_core::{Error, Result};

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

/// Where a .npy file's data lies and how it is laid out, from its first bytes (the header
/// whole; the data need not follow).
pub struct NpyLayout {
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
pub fn npy_value(b: &[u8]) -> f64 {
    if let Ok(b8) = <[u8; 8]>::try_from(b) {
        f64::from_le_bytes(b8)
    } else {
        f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
}

/// The bounding box of a .npy file's points, `(min, max)` per column, read in pieces of
/// about a MiB (a file larger than memory is fine); `None` for a file of no points.
///
/// # Errors
/// Read errors and a file that is not a .npy of '<f8' or '<f4' values, as
/// [`Error::Parse`].
pub fn npy_bounding_box(path: &std::path::Path) -> Result<Option<Vec<(f64, f64)>>> {
    use std::io::{Read, Seek, SeekFrom};
    let io = |e: std::io::Error| Error::Parse(format!("cannot read {}: {e}", path.display()));
    let mut f = std::fs::File::open(path).map_err(io)?;
    let layout = npy_layout(&read_npy_head(&mut f).map_err(io)?)?;
    if layout.rows == 0 || layout.cols == 0 {
        return Ok(None);
    }
    f.seek(SeekFrom::Start(layout.start as u64)).map_err(io)?;
    let mut r = std::io::BufReader::with_capacity(1 << 20, f);
    let mut bbox = vec![(f64::INFINITY, f64::NEG_INFINITY); layout.cols];
    let mut value = vec![0u8; layout.size];
    for i in 0..layout.rows * layout.cols {
        r.read_exact(&mut value).map_err(io)?;
        let col = if layout.fortran {
            i / layout.rows
        } else {
            i % layout.cols
        };
        let x = npy_value(&value);
        let b = &mut bbox[col];
        *b = (b.0.min(x), b.1.max(x));
    }
    Ok(Some(bbox))
}

/// The layout of a .npy file from its first bytes, which must hold the whole header.
pub fn npy_layout(bytes: &[u8]) -> Result<NpyLayout> {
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

/// Reads a `.npy` point set.
pub(super) fn read(bytes: &[u8]) -> Result<PointSet> {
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
