//! Triangle meshes from Wavefront OBJ (tobj), PLY in ASCII and binary (ply-rs-bw) and STL in
//! ASCII and binary (stl_io). Polygons of more than three corners become fans of triangles;
//! what a format carries beyond positions and faces (normals, colours, materials) is ignored.

use poisson_core::mesh::Mesh;
use poisson_core::{Error, Result};
use std::io::Cursor;

/// A mesh file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// Wavefront OBJ.
    Obj,
    /// PLY, ASCII or binary.
    Ply,
    /// STL, ASCII or binary.
    Stl,
}

impl MeshFormat {
    /// The format of a file: by its extension (`.obj`, `.ply`, `.stl`), else by its first bytes.
    #[must_use]
    pub fn of(name: &str, bytes: &[u8]) -> Option<Self> {
        let ext = name.rsplit('.').next().unwrap_or("").to_ascii_lowercase();
        match ext.as_str() {
            "obj" => return Some(Self::Obj),
            "ply" => return Some(Self::Ply),
            "stl" => return Some(Self::Stl),
            _ => {}
        }
        if bytes.starts_with(b"ply") {
            Some(Self::Ply)
        } else if bytes.starts_with(b"solid") || binary_stl_size(bytes) == Some(bytes.len()) {
            Some(Self::Stl)
        } else if bytes.starts_with(b"v ") || bytes.starts_with(b"#") {
            Some(Self::Obj)
        } else {
            None
        }
    }
}

/// The size a binary STL with this header's triangle count has.
fn binary_stl_size(bytes: &[u8]) -> Option<usize> {
    let count = u32::from_le_bytes(bytes.get(80..84)?.try_into().ok()?);
    Some(84 + 50 * count as usize)
}

/// Reads a mesh from a file's bytes; `name` (the path) gives the format by its extension and
/// names the file in errors.
///
/// # Errors
/// [`Error::Parameter`] named `mesh`: an unknown format, a file its parser refuses (truncated,
/// malformed), a face with an index out of range, and [`Mesh::new`]'s.
pub fn read_mesh(bytes: &[u8], name: &str) -> Result<Mesh> {
    let bad = |m: String| Error::parameter_error("mesh", format!("{name}: {m}"));
    let soup = match MeshFormat::of(name, bytes) {
        Some(MeshFormat::Obj) => obj(bytes),
        Some(MeshFormat::Ply) => ply(bytes),
        Some(MeshFormat::Stl) => stl(bytes),
        None => {
            return Err(bad(
                "is not a mesh file: expected OBJ, PLY or STL (by extension or contents)".into(),
            ));
        }
    };
    let (vertices, triangles) = soup.map_err(|e| match e {
        Error::Parse(m) => bad(m),
        other => other,
    })?;
    Mesh::new(vertices, triangles).map_err(|e| match e {
        Error::Parameter { message, .. } => bad(message),
        other => other,
    })
}

/// What a format's reader found wrong, before the file's name is put in front.
fn parse(message: String) -> Error {
    Error::Parse(message)
}

type Soup = (Vec<[f64; 3]>, Vec<[u32; 3]>);

/// Corners `0, i, i + 1` of a polygon: its fan of triangles.
fn fan(corners: &[u32], out: &mut Vec<[u32; 3]>) {
    for i in 1..corners.len().saturating_sub(1) {
        out.push([corners[0], corners[i], corners[i + 1]]);
    }
}

fn obj(bytes: &[u8]) -> Result<Soup> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ..Default::default()
    };
    let (models, _) = tobj::load_obj_buf(&mut Cursor::new(bytes), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| parse(format!("is not a valid OBJ file ({e})")))?;
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for model in models {
        let m = model.mesh;
        let base = vertices.len() as u32;
        let count = (m.positions.len() / 3) as u32;
        vertices.extend(m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        for t in m.indices.chunks_exact(3) {
            if let Some(&i) = t.iter().find(|&&i| i >= count) {
                return Err(parse(format!(
                    "a face uses vertex {i}, but there are {count} vertices"
                )));
            }
            triangles.push([base + t[0], base + t[1], base + t[2]]);
        }
    }
    Ok((vertices, triangles))
}

/// The vertices and (fanned) faces of a PLY file.
pub(crate) fn ply(bytes: &[u8]) -> Result<Soup> {
    use ply_rs_bw::parser::Parser;
    use ply_rs_bw::ply::{DefaultElement, Property};
    let parsed = Parser::<DefaultElement>::new()
        .read_ply(&mut Cursor::new(bytes))
        .map_err(|e| parse(format!("is not a valid PLY file ({e})")))?;
    let number = |p: Option<&Property>| -> Option<f64> {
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
    };
    let empty = Vec::new();
    let vertex_elements = parsed.payload.get("vertex").unwrap_or(&empty);
    let mut vertices = Vec::with_capacity(vertex_elements.len());
    for (i, v) in vertex_elements.iter().enumerate() {
        let xyz = ["x", "y", "z"].map(|k| number(v.get(k)));
        let [Some(x), Some(y), Some(z)] = xyz else {
            return Err(parse(format!("vertex {i} lacks a numeric x, y or z")));
        };
        vertices.push([x, y, z]);
    }
    let count = vertices.len();
    let mut triangles = Vec::new();
    let mut corners = Vec::new();
    for (f, face) in parsed
        .payload
        .get("face")
        .unwrap_or(&empty)
        .iter()
        .enumerate()
    {
        let list = face
            .get("vertex_indices")
            .or_else(|| face.get("vertex_index"));
        corners.clear();
        let ok = match list {
            Some(Property::ListChar(l)) => {
                push_indices(l.iter().map(|&x| i64::from(x)), &mut corners)
            }
            Some(Property::ListUChar(l)) => {
                push_indices(l.iter().map(|&x| i64::from(x)), &mut corners)
            }
            Some(Property::ListShort(l)) => {
                push_indices(l.iter().map(|&x| i64::from(x)), &mut corners)
            }
            Some(Property::ListUShort(l)) => {
                push_indices(l.iter().map(|&x| i64::from(x)), &mut corners)
            }
            Some(Property::ListInt(l)) => {
                push_indices(l.iter().map(|&x| i64::from(x)), &mut corners)
            }
            Some(Property::ListUInt(l)) => {
                push_indices(l.iter().map(|&x| i64::from(x)), &mut corners)
            }
            _ => {
                return Err(parse(format!(
                    "face {f} has no integer list vertex_indices"
                )));
            }
        };
        if let Err(i) = ok.and_then(|()| match corners.iter().find(|&&c| c as usize >= count) {
            Some(&c) => Err(i64::from(c)),
            None => Ok(()),
        }) {
            return Err(parse(format!(
                "face {f} uses vertex {i}, but there are {count} vertices"
            )));
        }
        fan(&corners, &mut triangles);
    }
    Ok((vertices, triangles))
}

/// Appends indices as `u32`; the first negative or too large one is the error.
fn push_indices(
    values: impl Iterator<Item = i64>,
    out: &mut Vec<u32>,
) -> core::result::Result<(), i64> {
    for v in values {
        out.push(u32::try_from(v).map_err(|_| v)?);
    }
    Ok(())
}

fn stl(bytes: &[u8]) -> Result<Soup> {
    let mesh = stl_io::read_stl(&mut Cursor::new(bytes))
        .map_err(|e| parse(format!("is not a valid STL file ({e})")))?;
    let vertices = mesh
        .vertices
        .iter()
        .map(|v| v.0.map(f64::from))
        .collect::<Vec<_>>();
    let triangles = mesh
        .faces
        .iter()
        .map(|f| f.vertices.map(|i| i as u32))
        .collect();
    Ok((vertices, triangles))
}

#[cfg(test)]
mod tests {
    use super::*;

    const OBJ: &str = "# a square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

    fn ply_ascii() -> String {
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n\
         property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\
         0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"
            .into()
    }

    fn ply_binary() -> Vec<u8> {
        let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\n\
            property double y\nproperty double z\nelement face 2\n\
            property list uchar uint vertex_indices\nend_header\n"
            .to_vec();
        for p in [
            [0.0f64, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ] {
            for x in p {
                b.extend(x.to_le_bytes());
            }
        }
        for t in [[0u32, 1, 2], [0, 2, 3]] {
            b.push(3);
            for i in t {
                b.extend(i.to_le_bytes());
            }
        }
        b
    }

    fn stl_binary() -> Vec<u8> {
        let mut b = vec![0u8; 80];
        b.extend(2u32.to_le_bytes());
        for t in [
            [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
            [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
        ] {
            b.extend([0u8; 12]);
            for p in t {
                for x in p {
                    b.extend(x.to_le_bytes());
                }
            }
            b.extend([0u8; 2]);
        }
        b
    }

    #[test]
    fn every_format_reads_the_unit_square() {
        let stl_ascii = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n\
            vertex 1 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n\
            vertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n";
        let files: [(&str, Vec<u8>); 5] = [
            ("a.obj", OBJ.into()),
            ("a.ply", ply_ascii().into_bytes()),
            ("b.ply", ply_binary()),
            ("a.stl", stl_ascii.into()),
            ("b.stl", stl_binary()),
        ];
        for (name, bytes) in files {
            let mesh = read_mesh(&bytes, name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(mesh.triangles().len(), 2, "{name}");
            assert!((mesh.area() - 1.0).abs() < 1e-12, "{name}");
            // The contents alone tell the format too.
            assert!(read_mesh(&bytes, "no-extension").is_ok(), "{name}");
        }
    }

    #[test]
    fn broken_files_are_refused_with_the_files_name() {
        let ply = ply_binary();
        let stl = stl_binary();
        let cases: [(&str, &[u8], &str); 6] = [
            ("t.ply", &ply[..ply.len() - 7], "t.ply: is not a valid PLY"),
            ("t.stl", &stl[..stl.len() - 9], "t.stl: is not a valid STL"),
            ("x.txt", b"hello", "is not a mesh file"),
            ("o.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 9\n", "o.obj"),
            (
                "n.obj",
                b"v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                "n.obj: vertex 0",
            ),
            ("e.obj", b"# nothing\n", "no triangles"),
        ];
        for (name, bytes, want) in cases {
            let err = read_mesh(bytes, name).unwrap_err();
            assert_eq!(err.parameter(), Some("mesh"), "{name}");
            assert!(err.to_string().contains(want), "{name}: {err}");
        }
    }
}
