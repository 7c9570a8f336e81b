//! Sets on a mesh, written: the point files' CSV, JSON and `.npy` (x, y, z, then with faces
//! `face`, `u`, `v`), or a binary PLY point cloud; and PLY point clouds read back.
//!
//! The PLY writer is written by hand rather than through ply-rs-bw's: its writer takes one
//! key-value map per vertex, a heap map for each of a million samples, for a header and
//! fixed-size little-endian rows.

use super::{Format, Writer, write};
use poisson_core::mesh::MeshSamples;
use poisson_core::{PointSet, Result};
use std::io::Write;

/// How a set on a mesh is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SurfaceFormat {
    /// A point file (CSV, JSON, `.npy`).
    Points(Format),
    /// A binary little-endian PLY point cloud.
    Ply,
}

impl SurfaceFormat {
    /// The format for an output path's extension.
    #[must_use]
    pub fn from_path(path: &str) -> Option<Self> {
        if path.to_ascii_lowercase().ends_with(".ply") {
            return Some(Self::Ply);
        }
        Format::from_path(path).map(Self::Points)
    }
}

/// Writes a set on a mesh. Without faces a point file is the 3D point file of the samples,
/// byte for byte; with faces the CSV header is `x0,x1,x2,face,u,v`, a `.npy` has shape
/// `(N, 6)` in that order, JSON adds `"faces"` and `"barycentric"` arrays, and a PLY adds the
/// vertex properties `face` (uint), `u` and `v` (double).
///
/// # Errors
/// Whatever the writer returns.
pub fn write_surface(
    set: &MeshSamples,
    format: SurfaceFormat,
    with_faces: bool,
    w: &mut dyn Write,
) -> std::io::Result<()> {
    let n = set.points.len();
    let rows = || {
        set.points
            .iter()
            .zip(&set.faces)
            .zip(&set.barycentric)
            .map(|((p, &f), uv)| (p, f, uv))
    };
    let mut w = std::io::BufWriter::with_capacity(1 << 16, w);
    match format {
        SurfaceFormat::Points(f) if !with_faces => {
            let flat: Vec<f64> = set.points.iter().flatten().copied().collect();
            let points = PointSet::new(3, flat).map_err(std::io::Error::other)?;
            write(&points, f, &mut w)?;
        }
        SurfaceFormat::Points(Format::Csv) => {
            writeln!(w, "x0,x1,x2,face,u,v")?;
            for (p, f, uv) in rows() {
                // `{}` prints the shortest decimal that reads back to the same f64.
                writeln!(w, "{},{},{},{f},{},{}", p[0], p[1], p[2], uv[0], uv[1])?;
            }
        }
        SurfaceFormat::Points(Format::Npy) => {
            let mut out = Writer::new(&mut w, Format::Npy, 6, Some(n as u64))?;
            for (p, f, uv) in rows() {
                out.push(&[p[0], p[1], p[2], f64::from(f), uv[0], uv[1]])?;
            }
            out.finish()?;
        }
        SurfaceFormat::Points(Format::Json) => {
            let json = serde_json::json!({
                "dim": 3,
                "points": set.points,
                "faces": set.faces,
                "barycentric": set.barycentric,
            });
            serde_json::to_writer(&mut w, &json).map_err(std::io::Error::other)?;
            writeln!(w)?;
        }
        SurfaceFormat::Ply => {
            write!(
                w,
                "ply\nformat binary_little_endian 1.0\ncomment poisson-lab samples on a mesh\n\
                 element vertex {n}\nproperty double x\nproperty double y\nproperty double z\n"
            )?;
            if with_faces {
                write!(
                    w,
                    "property uint face\nproperty double u\nproperty double v\n"
                )?;
            }
            writeln!(w, "end_header")?;
            for (p, f, uv) in rows() {
                for x in p {
                    w.write_all(&x.to_le_bytes())?;
                }
                if with_faces {
                    w.write_all(&f.to_le_bytes())?;
                    w.write_all(&uv[0].to_le_bytes())?;
                    w.write_all(&uv[1].to_le_bytes())?;
                }
            }
        }
    }
    w.flush()
}

/// The vertices of a PLY file (a point cloud, or a mesh's vertices) as a 3D point set.
///
/// # Errors
/// [`poisson_core::Error::Parse`]: not a PLY file, or a vertex without numeric x, y, z.
pub fn read_ply_points(bytes: &[u8]) -> Result<PointSet> {
    let vertices = super::mesh::ply_vertices(bytes)?;
    PointSet::new(3, vertices.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set() -> MeshSamples {
        MeshSamples {
            points: vec![[0.5, 0.25, 0.0], [0.125, 1.0 / 3.0, 2.0]],
            faces: vec![0, 7],
            barycentric: vec![[0.5, 0.25], [0.0, 1.0]],
            achieved: poisson_core::Achieved::uniform(0.1, 3, 1),
            darts: 10,
        }
    }

    fn bytes(format: SurfaceFormat, faces: bool) -> Vec<u8> {
        let mut out = Vec::new();
        write_surface(&set(), format, faces, &mut out).unwrap();
        out
    }

    #[test]
    fn the_columns_are_x_y_z_then_face_u_v() {
        let csv = String::from_utf8(bytes(SurfaceFormat::Points(Format::Csv), true)).unwrap();
        assert_eq!(
            csv,
            "x0,x1,x2,face,u,v\n0.5,0.25,0,0,0.5,0.25\n0.125,0.3333333333333333,2,7,0,1\n"
        );
        let npy = crate::read(&bytes(SurfaceFormat::Points(Format::Npy), true), None).unwrap();
        assert_eq!(npy.dim, 6);
        assert_eq!(npy.coords[6..], [0.125, 1.0 / 3.0, 2.0, 7.0, 0.0, 1.0]);
        let plain = crate::read(&bytes(SurfaceFormat::Points(Format::Npy), false), None).unwrap();
        assert_eq!(plain.dim, 3);
        let json: serde_json::Value =
            serde_json::from_slice(&bytes(SurfaceFormat::Points(Format::Json), true)).unwrap();
        assert_eq!(json["faces"], serde_json::json!([0, 7]));
    }

    #[test]
    fn a_ply_cloud_reads_back_bit_for_bit() {
        for faces in [false, true] {
            let cloud = read_ply_points(&bytes(SurfaceFormat::Ply, faces)).unwrap();
            let want: Vec<f64> = set().points.iter().flatten().copied().collect();
            assert_eq!(cloud.coords, want);
        }
    }
}
