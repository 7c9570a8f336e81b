//! Multi-class sets: each sample's class beside its coordinates. CSV gains a last column
//! `class` (`x0,x1,...,class`), JSON a `"class"` array, a `.npy` a last column (shape
//! `(N, D + 1)`, the class as a float64 whole number), and a binary PLY point cloud the
//! vertex property `class` (uint), its coordinates x, y, z (a 2D set at z = 0).

use super::{Format, Writer};
use poisson_core::{Error, PointSet, Result};
use std::io::Write;

/// The name of the class column (CSV's header, JSON's key, PLY's property).
pub const CLASS_COLUMN: &str = "class";

/// Writes `set` and each sample's `class` in `format`.
///
/// # Errors
/// Whatever the writer returns; an [`std::io::Error`] when `class` is not one a sample.
pub fn write_classed(
    set: &PointSet,
    class: &[u32],
    format: Format,
    w: &mut dyn Write,
) -> std::io::Result<()> {
    if class.len() != set.len() {
        return Err(std::io::Error::other(format!(
            "{} classes for {} samples",
            class.len(),
            set.len()
        )));
    }
    let dim = set.dim;
    let mut w = std::io::BufWriter::with_capacity(1 << 16, w);
    match format {
        Format::Csv => {
            let header: Vec<String> = (0..dim).map(|i| format!("x{i}")).collect();
            writeln!(w, "{},{CLASS_COLUMN}", header.join(","))?;
            for (p, c) in set.iter().zip(class) {
                for x in p {
                    // `{}` prints the shortest decimal that reads back to the same f64.
                    write!(w, "{x},")?;
                }
                writeln!(w, "{c}")?;
            }
        }
        Format::Json => {
            write!(w, "{{\"dim\":{dim},\"points\":[")?;
            for (i, p) in set.iter().enumerate() {
                w.write_all(if i > 0 { b",[" } else { b"[" })?;
                for (k, x) in p.iter().enumerate() {
                    if k > 0 {
                        w.write_all(b",")?;
                    }
                    write!(w, "{x:?}")?;
                }
                w.write_all(b"]")?;
            }
            write!(w, "],\"{CLASS_COLUMN}\":[")?;
            for (i, c) in class.iter().enumerate() {
                if i > 0 {
                    w.write_all(b",")?;
                }
                write!(w, "{c}")?;
            }
            writeln!(w, "]}}")?;
        }
        Format::Npy => {
            let mut out = Writer::new(&mut w, Format::Npy, dim + 1, Some(set.len() as u64))?;
            let mut row = vec![0.0; dim + 1];
            for (p, &c) in set.iter().zip(class) {
                row[..dim].copy_from_slice(p);
                row[dim] = f64::from(c);
                out.push(&row)?;
            }
            out.finish()?;
        }
    }
    w.flush()
}

/// Writes `set` (2D or 3D) and each sample's `class` as a binary little-endian PLY point
/// cloud: double x, y, z (z = 0 for a 2D set), uint class.
///
/// # Errors
/// Whatever the writer returns; an [`std::io::Error`] for a set that is not 2D or 3D.
pub fn write_classed_ply(set: &PointSet, class: &[u32], w: &mut dyn Write) -> std::io::Result<()> {
    if !(set.dim == 2 || set.dim == 3) || class.len() != set.len() {
        return Err(std::io::Error::other(format!(
            "a PLY point cloud holds 2D or 3D samples, one class each; got {}D, {} classes \
             for {} samples",
            set.dim,
            class.len(),
            set.len()
        )));
    }
    let mut w = std::io::BufWriter::with_capacity(1 << 16, w);
    write!(
        w,
        "ply\nformat binary_little_endian 1.0\ncomment poisson-lab multi-class samples\n\
         element vertex {}\nproperty double x\nproperty double y\nproperty double z\n\
         property uint {CLASS_COLUMN}\nend_header\n",
        set.len()
    )?;
    for (p, c) in set.iter().zip(class) {
        for k in 0..3 {
            w.write_all(&p.get(k).copied().unwrap_or(0.0).to_le_bytes())?;
        }
        w.write_all(&c.to_le_bytes())?;
    }
    w.flush()
}

/// Reads a point file and its classes: CSV whose header's last column is `class`, JSON with
/// a `"class"` array; `None` for the classes when the file has none (a `.npy` never says:
/// [`split_class_column`] takes its last column when the caller knows it is one).
///
/// # Errors
/// [`super::read`]'s, and [`Error::Parse`] for classes that are not whole numbers >= 0 or
/// not one a point.
pub fn read_classed(bytes: &[u8], format: Option<Format>) -> Result<(PointSet, Option<Vec<u32>>)> {
    let format = format.unwrap_or_else(|| Format::sniff(bytes));
    let set = super::read(bytes, Some(format))?;
    match format {
        Format::Csv => {
            let text = core::str::from_utf8(bytes).unwrap_or("");
            let header = text
                .lines()
                .map(str::trim)
                .find(|l| !l.is_empty() && !l.starts_with('#'));
            let classed = header.is_some_and(|h| {
                h.rsplit([',', ';', ' ', '\t'])
                    .next()
                    .is_some_and(|last| last.trim() == CLASS_COLUMN)
            });
            if classed {
                let (set, class) = split_class_column(&set)?;
                return Ok((set, Some(class)));
            }
            Ok((set, None))
        }
        Format::Json => {
            let v: serde_json::Value =
                serde_json::from_slice(bytes).map_err(|e| Error::Parse(format!("JSON: {e}")))?;
            let Some(list) = v.get(CLASS_COLUMN) else {
                return Ok((set, None));
            };
            let class: Option<Vec<u32>> = list.as_array().and_then(|a| {
                a.iter()
                    .map(|c| c.as_u64().and_then(|c| u32::try_from(c).ok()))
                    .collect()
            });
            match class {
                Some(c) if c.len() == set.len() => Ok((set, Some(c))),
                _ => Err(Error::Parse(format!(
                    "JSON: \"{CLASS_COLUMN}\" must be one whole number >= 0 a point ({})",
                    set.len()
                ))),
            }
        }
        Format::Npy => Ok((set, None)),
    }
}

/// The set without its last column, and that column as classes.
///
/// # Errors
/// [`Error::Parse`]: a set of one column, or a last column that is not whole numbers >= 0.
pub fn split_class_column(set: &PointSet) -> Result<(PointSet, Vec<u32>)> {
    let d = set.dim;
    if d < 2 {
        return Err(Error::Parse(
            "a class column needs at least one coordinate beside it".into(),
        ));
    }
    let mut coords = Vec::with_capacity(set.len() * (d - 1));
    let mut class = Vec::with_capacity(set.len());
    for (i, p) in set.iter().enumerate() {
        let c = p[d - 1];
        if !(c >= 0.0 && c.fract() == 0.0 && c <= f64::from(u32::MAX)) {
            return Err(Error::Parse(format!(
                "point {i}: the class column holds {c}, not a whole number >= 0"
            )));
        }
        coords.extend_from_slice(&p[..d - 1]);
        class.push(c as u32);
    }
    Ok((PointSet::new(d - 1, coords)?, class))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_round_trip_in_every_format() {
        let set = PointSet::new(2, vec![0.1, 0.2, 1.0 / 3.0, 0.9, 0.5, 0.25]).unwrap();
        let class = vec![0, 2, 1];
        for f in [Format::Csv, Format::Json, Format::Npy] {
            let mut buf = Vec::new();
            write_classed(&set, &class, f, &mut buf).unwrap();
            let (got, c) = read_classed(&buf, Some(f)).unwrap();
            let (got, c) = match c {
                Some(c) => (got, c),
                None => split_class_column(&got).unwrap(),
            };
            assert_eq!((got, c), (set.clone(), class.clone()), "{f:?}");
        }
        let mut plain = Vec::new();
        super::super::write(&set, Format::Csv, &mut plain).unwrap();
        assert_eq!(read_classed(&plain, None).unwrap().1, None);
        let mut ply = Vec::new();
        write_classed_ply(&set, &class, &mut ply).unwrap();
        let head = String::from_utf8_lossy(&ply[..200]).to_string();
        assert!(head.contains("element vertex 3") && head.contains("property uint class"));
        assert_eq!(ply.len(), head.find("end_header\n").unwrap() + 11 + 3 * 28);
        let bad = PointSet::new(2, vec![0.1, 0.5]).unwrap();
        assert!(split_class_column(&bad).is_err());
    }
}
