//! Mask arrays in NumPy `.npy` files: unsigned ranks of any shape ('<u4' written, '<u4' and
//! '<u2' read), C order, the shape as NumPy spells it (slowest axis first).

use poisson_core::{Error, Result};

/// The `.npy` bytes of a C-order '<u4' array of `shape` (slowest axis first).
#[must_use]
pub fn mask_npy(shape: &[usize], data: &[u32]) -> Vec<u8> {
    let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
    array_npy("<u4", shape, &bytes)
}

/// The `.npy` bytes of a C-order '<f4' array of `shape` (slowest axis first): a
/// unit-vector mask, the vector's components on the last axis.
#[must_use]
pub fn float_npy(shape: &[usize], data: &[f32]) -> Vec<u8> {
    let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
    array_npy("<f4", shape, &bytes)
}

fn array_npy(descr: &str, shape: &[usize], data: &[u8]) -> Vec<u8> {
    let dims: Vec<String> = shape.iter().map(ToString::to_string).collect();
    let tuple = if dims.len() == 1 {
        format!("({},)", dims[0])
    } else {
        format!("({})", dims.join(", "))
    };
    let dict = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {tuple}, }}");
    let unpadded = 10 + dict.len() + 1;
    let pad = (64 - unpadded % 64) % 64;
    let hlen = dict.len() + pad + 1;
    let mut out = Vec::with_capacity(10 + hlen + data.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&(hlen as u16).to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out.resize(out.len() + pad, b' ');
    out.push(b'\n');
    out.extend_from_slice(data);
    out
}

/// A mask array read back: its shape (slowest axis first) and values.
///
/// # Errors
/// [`Error::Parse`] for a file that is not a C-order '<u4' or '<u2' `.npy` whose data fills
/// its shape.
pub fn read_mask_npy(bytes: &[u8]) -> Result<(Vec<usize>, Vec<u32>)> {
    let bad = |m: String| Error::Parse(format!(".npy mask: {m}"));
    if bytes.len() < 10 || !bytes.starts_with(b"\x93NUMPY") || bytes[6] != 1 {
        return Err(bad("not a version-1 NumPy file".into()));
    }
    let hlen = usize::from(u16::from_le_bytes([bytes[8], bytes[9]]));
    let header = bytes
        .get(10..10 + hlen)
        .ok_or_else(|| bad("truncated header".into()))?;
    let header = std::str::from_utf8(header).map_err(|_| bad("header is not text".into()))?;
    let size = if header.contains("'<u4'") {
        4
    } else if header.contains("'<u2'") {
        2
    } else {
        return Err(bad(format!(
            "dtype must be '<u4' or '<u2', got {}",
            header.trim()
        )));
    };
    if header.contains("'fortran_order': True") {
        return Err(bad("Fortran order is not supported".into()));
    }
    let inner = header
        .split("'shape':")
        .nth(1)
        .and_then(|s| s.trim_start().strip_prefix('('))
        .and_then(|s| s.split(')').next())
        .ok_or_else(|| bad("no 'shape'".into()))?;
    let shape: std::result::Result<Vec<usize>, _> = inner
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(str::parse)
        .collect();
    let shape = shape.map_err(|_| bad(format!("bad shape ({inner})")))?;
    let n = shape
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .ok_or_else(|| bad("shape overflows".into()))?;
    let data = &bytes[10 + hlen..];
    if shape.is_empty() || data.len() != n * size {
        return Err(bad(format!(
            "shape {shape:?} needs {} bytes of data, got {}",
            n * size,
            data.len()
        )));
    }
    let values = data
        .chunks_exact(size)
        .map(|c| {
            if size == 4 {
                u32::from_le_bytes([c[0], c[1], c[2], c[3]])
            } else {
                u32::from(u16::from_le_bytes([c[0], c[1]]))
            }
        })
        .collect();
    Ok((shape, values))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_round_trip() {
        let data: Vec<u32> = (0..24).rev().collect();
        let bytes = mask_npy(&[2, 3, 4], &data);
        assert_eq!((bytes.len() - 4 * 24) % 64, 0);
        assert_eq!(read_mask_npy(&bytes).unwrap(), (vec![2, 3, 4], data));
        let one = mask_npy(&[5], &[0, 1, 2, 3, 4]);
        assert_eq!(read_mask_npy(&one).unwrap().0, vec![5]);
        assert!(read_mask_npy(&one[..one.len() - 1]).is_err());
    }
}
