//! Point files: CSV (header `x0,x1,...`), JSON (`{"dim": D, "points": [[..], ..]}`) and
//! NumPy `.npy` (float64, shape `(N, D)`), written and read; atomic writes (SVG pictures of a
//! set are `poisson-plot`'s). One file a format (`csv.rs`, `json.rs`, `npy.rs`), the streamed writer
//! (`writer.rs`) and the atomic write (`atomic.rs`); every item is reached as
//! `poisson_io::NAME`; GeoJSON polygons (`geojson.rs`, [`read_geojson`]) density
//! pictures (`picture.rs`, [`read_picture`]) triangle meshes (`mesh.rs`, [`read_mesh`]:
//! OBJ, PLY, STL) and sets on them (`surface.rs`, [`write_surface`]); multi-class sets with a class column
//! (`classed.rs`, [`write_classed`], [`read_classed`]). Its own crate,
//! beside the sampler: nothing in `poisson-core` reads or writes a file or parses one.

mod about;
mod atomic;
mod classed;
mod csv;
mod geojson;
mod json;
mod mask;
mod mesh;
mod npy;
mod picture;
mod surface;
mod writer;

pub use about::{CSV_PROVENANCE, Provenance};
pub use atomic::{write_atomic, write_atomic_file, write_file_atomic};
pub use classed::{
    CLASS_COLUMN, read_classed, split_class_column, write_classed, write_classed_ply,
};
pub use geojson::read_geojson;
pub use mask::{float_npy, mask_npy, read_mask_npy};
pub use mesh::{MeshFile, MeshFormat, read_mesh, read_mesh_file};
pub use npy::{
    NpyLayout, npy_bounding_box, npy_dim, npy_header, npy_layout, npy_value, read_npy_head,
};
pub use picture::{MAX_PICTURE_SIDE, read_picture};
pub use surface::{SurfaceFormat, read_ply_points, write_surface};
pub use writer::{Writer, write_streamed};

use poisson_core::{Error, PointSet, Result};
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
    write_described(set, format, None, w)
}

/// Writes `set` in `format` with the run's [`Provenance`] (CSV and JSON hold it; `.npy` has
/// no room for it).
///
/// # Errors
/// Whatever the writer returns.
pub fn write_described(
    set: &PointSet,
    format: Format,
    about: Option<&Provenance>,
    w: &mut dyn Write,
) -> std::io::Result<()> {
    let mut out = Writer::described(w, format, set.dim, Some(set.len() as u64), about)?;
    out.push(&set.coords)?;
    out.finish()?;
    Ok(())
}

/// Reads a point set; `format` `None` guesses it from the bytes.
///
/// # Errors
/// [`Error::Parse`] with the line (CSV) or the field at fault.
pub fn read(bytes: &[u8], format: Option<Format>) -> Result<PointSet> {
    read_described(bytes, format).map(|(set, _)| set)
}

/// Reads a point set and what the file says of the run that made it, if it says anything
/// (`.npy` never does).
///
/// # Errors
/// [`Error::Parse`] with the line (CSV) or the field at fault.
pub fn read_described(
    bytes: &[u8],
    format: Option<Format>,
) -> Result<(PointSet, Option<Provenance>)> {
    match format.unwrap_or_else(|| Format::sniff(bytes)) {
        Format::Csv => csv::read(bytes),
        Format::Json => json::read(bytes),
        Format::Npy => npy::read(bytes).map(|set| (set, None)),
    }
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
    fn a_described_file_reads_back_its_provenance() {
        let about = Provenance {
            radius: Some(vec![0.01]),
            bounds: Some(vec![(0.0, 1.0); 3]),
            shape: Some("box".into()),
            seed: Some(7),
            periodic: Some(vec![]),
            polygon: None,
        };
        for f in [Format::Csv, Format::Json, Format::Npy] {
            let mut buf = Vec::new();
            write_described(&set(), f, Some(&about), &mut buf).unwrap();
            let (got, said) = read_described(&buf, Some(f)).unwrap();
            assert_eq!(got, set(), "{f:?}");
            assert_eq!(said, (f != Format::Npy).then(|| about.clone()), "{f:?}");
            // The header stays the first line, for readers that skip one line.
            if f == Format::Csv {
                assert!(buf.starts_with(b"x0,x1,x2\n# poisson-lab radius=0.01 "));
            }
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
                None,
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
                None,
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
    fn a_failed_atomic_write_leaves_no_file() {
        // (The PNG writer's test before it moved to `poisson-plot`, which leaves the file
        // write to this function.)
        let dir = std::env::temp_dir().join(format!("poisson-atomic-{}", std::process::id()));
        let path = dir.join("missing-dir").join("x.png");
        assert!(write_file_atomic(&path, b"png").is_err());
        assert!(!path.exists());
        assert!(!dir.join("missing-dir").exists());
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
