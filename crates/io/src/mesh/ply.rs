//! PLY meshes through ply-rs-bw (ASCII and both binary byte orders): the `vertex` element's
//! `x`, `y`, `z` of any numeric type and in any order among other properties (and `s`/`t`,
//! `u`/`v` or `texture_u`/`texture_v` as UVs when present), `face` lists of any size and
//! index type (fanned), and `tristrips` lists with `-1` restarts (as several classic scans
//! are stored).
//!
//! Triangles are numbered faces first, each polygon's fan in order, then the strips, each
//! strip's triangles in order: triangle `i` of a strip is its corners `i, i + 1, i + 2`, the
//! first two swapped when `i` is odd so every triangle keeps the strip's winding. A strip's
//! degenerate triangles (a repeated corner, used to join strips) stay in the numbering and
//! have no area, so they are never sampled.

use super::{Soup, fan, parse, strip};
use ply_rs_bw::parser::{Parser, Reader};
use ply_rs_bw::ply::{DefaultElement, Encoding, Property};
use poisson_core::Result;
use std::io::Cursor;

/// The vertices, triangles and (when the vertices carry them) per-corner UVs of a PLY file.
pub(crate) fn read(bytes: &[u8]) -> Result<Soup> {
    let parser = Parser::<DefaultElement>::new();
    let invalid =
        |e: ply_rs_bw::parser::ParseError| parse(format!("is not a valid PLY file ({e})"));
    let mut reader = Reader::new(Cursor::new(bytes));
    let header = parser.read_header(&mut reader).map_err(invalid)?;
    let payload = parser.read_payload(&mut reader, &header).map_err(invalid)?;
    check_sizes(bytes, &reader, &header, &payload)?;
    let empty = Vec::new();
    let vertex_elements = payload.get("vertex").unwrap_or(&empty);
    let mut vertices = Vec::with_capacity(vertex_elements.len());
    let mut vertex_uv = Vec::new();
    let uv_names = [("s", "t"), ("u", "v"), ("texture_u", "texture_v")];
    let uv_keys = vertex_elements.first().and_then(|v| {
        uv_names
            .into_iter()
            .find(|(u, w)| v.contains_key(*u) && v.contains_key(*w))
    });
    for (i, v) in vertex_elements.iter().enumerate() {
        let xyz = ["x", "y", "z"].map(|k| number(v.get(k)));
        let [Some(x), Some(y), Some(z)] = xyz else {
            return Err(parse(format!("vertex {i} lacks a numeric x, y or z")));
        };
        vertices.push([x, y, z]);
        if let Some((u, w)) = uv_keys {
            vertex_uv.push([
                number(v.get(u)).unwrap_or(0.0),
                number(v.get(w)).unwrap_or(0.0),
            ]);
        }
    }
    let count = vertices.len();
    let mut triangles = Vec::new();
    let mut corners = Vec::new();
    for (f, face) in payload.get("face").unwrap_or(&empty).iter().enumerate() {
        list_of(face, "face", f, &mut corners)?;
        if let Some(&c) = corners.iter().find(|&&c| c < 0 || c as usize >= count) {
            return Err(parse(format!(
                "face {f} uses vertex {c}, but there are {count} vertices"
            )));
        }
        let as_u32: Vec<u32> = corners.iter().map(|&c| c as u32).collect();
        fan(&as_u32, &mut triangles);
    }
    for (s, element) in payload
        .get("tristrips")
        .unwrap_or(&empty)
        .iter()
        .enumerate()
    {
        list_of(element, "tristrip", s, &mut corners)?;
        if let Some(&c) = corners.iter().find(|&&c| c < -1 || c >= count as i64) {
            return Err(parse(format!(
                "tristrip {s} uses vertex {c}, but there are {count} vertices (-1 restarts a \
                 strip)"
            )));
        }
        for run in corners.split(|&c| c == -1) {
            let as_u32: Vec<u32> = run.iter().map(|&c| c as u32).collect();
            strip(&as_u32, &mut triangles);
        }
    }
    let uvs = (!vertex_uv.is_empty()).then(|| {
        triangles
            .iter()
            .map(|t| t.map(|i| vertex_uv[i as usize]))
            .collect()
    });
    Ok(Soup {
        vertices,
        triangles,
        uvs,
    })
}

/// Refuses a header that lies about the body's size: element counts the body does not hold,
/// or bytes left over after the last element (whitespace aside in ASCII).
fn check_sizes(
    bytes: &[u8],
    reader: &Reader<Cursor<&[u8]>>,
    header: &ply_rs_bw::ply::Header,
    payload: &ply_rs_bw::ply::Payload<DefaultElement>,
) -> Result<()> {
    // A header that promises more than the body holds is caught by the parser; one that
    // promises less leaves bytes over, which is a lying header as well.
    let used = usize::try_from(reader.get_ref().position()).unwrap_or(usize::MAX);
    let rest = &bytes[used.min(bytes.len())..];
    let over = match header.encoding {
        Encoding::Ascii => rest.iter().any(|b| !b.is_ascii_whitespace()),
        _ => !rest.is_empty(),
    };
    for (name, element) in &header.elements {
        let got = payload.get(name).map_or(0, Vec::len);
        if got != element.count {
            return Err(parse(format!(
                "is not a valid PLY file: its header declares {} {name}, but the body holds {got}",
                element.count
            )));
        }
    }
    if over {
        let counts: Vec<String> = header
            .elements
            .iter()
            .map(|(name, e)| format!("{} {name}", e.count))
            .collect();
        return Err(parse(format!(
            "is not a valid PLY file: its header declares {}, but {} bytes follow them",
            counts.join(", "),
            rest.len()
        )));
    }
    Ok(())
}

/// Element `i`'s (a `face` or a `tristrip`) `vertex_indices` (or `vertex_index`) list into
/// `corners`, replacing what was there.
fn list_of(element: &DefaultElement, what: &str, i: usize, corners: &mut Vec<i64>) -> Result<()> {
    let list = element
        .get("vertex_indices")
        .or_else(|| element.get("vertex_index"));
    corners.clear();
    if indices(list, corners) {
        Ok(())
    } else {
        Err(parse(format!(
            "{what} {i} has no integer list vertex_indices"
        )))
    }
}

/// A scalar property as `f64`.
fn number(p: Option<&Property>) -> Option<f64> {
    Some(match p? {
        Property::Char(x) => f64::from(*x),
        Property::UChar(x) => f64::from(*x),
        Property::Short(x) => f64::from(*x),
        Property::UShort(x) => f64::from(*x),
        Property::Int(x) => f64::from(*x),
        Property::UInt(x) => f64::from(*x),
        Property::Float(x) => f64::from(*x),
        Property::Double(x) => *x,
        _ => return None,
    })
}

/// An integer list property's values into `out`; false when `p` is none.
fn indices(p: Option<&Property>, out: &mut Vec<i64>) -> bool {
    match p {
        Some(Property::ListChar(l)) => out.extend(l.iter().map(|&x| i64::from(x))),
        Some(Property::ListUChar(l)) => out.extend(l.iter().map(|&x| i64::from(x))),
        Some(Property::ListShort(l)) => out.extend(l.iter().map(|&x| i64::from(x))),
        Some(Property::ListUShort(l)) => out.extend(l.iter().map(|&x| i64::from(x))),
        Some(Property::ListInt(l)) => out.extend(l.iter().map(|&x| i64::from(x))),
        Some(Property::ListUInt(l)) => out.extend(l.iter().map(|&x| i64::from(x))),
        _ => return false,
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_strip_keeps_its_winding_and_restarts_at_minus_one() {
        let mut out = Vec::new();
        for run in [0u32, 1, 2, 3, 4, u32::MAX, 5, 6, 7].split(|&c| c == u32::MAX) {
            strip(run, &mut out);
        }
        assert_eq!(out, vec![[0, 1, 2], [2, 1, 3], [2, 3, 4], [5, 6, 7]]);
    }
}
