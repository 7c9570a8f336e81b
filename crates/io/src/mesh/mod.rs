//! Triangle meshes from Wavefront OBJ (tobj), PLY in ASCII and binary (ply-rs-bw, `ply.rs`),
//! STL in ASCII and binary (stl_io) and glTF 2.0 / GLB (the gltf crate, `gltf.rs`).
//!
//! A face index (`--with-faces`, `MeshSamples::faces`) counts the triangles in this order:
//! - OBJ: the objects in file order, each object's faces in order, a polygon of `n` corners
//!   as its fan `0, i, i + 1` (`n - 2` triangles); negative (relative) indices are read.
//! - PLY: the `face` element (fans, as OBJ), then the `tristrips` element (`ply.rs`).
//! - STL: its facets in order.
//! - glTF / GLB: the default scene's primitives, depth first (`gltf.rs`).
//!
//! Normals, colours and materials are ignored; UVs (OBJ `vt`, PLY `s`/`t` or `u`/`v`, glTF
//! `TEXCOORD_0`) are kept per triangle corner ([`MeshFile::uvs`]).

mod gltf;
mod ply;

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
    /// glTF 2.0: `.gltf` (JSON) or `.glb` (binary).
    Gltf,
}

impl MeshFormat {
    /// The format of a file: by its extension (`.obj`, `.ply`, `.stl`, `.gltf`, `.glb`),
    /// else by its first bytes.
    #[must_use]
    pub fn of(name: &str, bytes: &[u8]) -> Option<Self> {
        let ext = name.rsplit('.').next().unwrap_or("").to_ascii_lowercase();
        match ext.as_str() {
            "obj" => return Some(Self::Obj),
            "ply" => return Some(Self::Ply),
            "stl" => return Some(Self::Stl),
            "gltf" | "glb" => return Some(Self::Gltf),
            _ => {}
        }
        if bytes.starts_with(b"ply") {
            Some(Self::Ply)
        } else if bytes.starts_with(b"glTF") {
            Some(Self::Gltf)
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

/// A mesh as read from a file, with what the file says beyond the triangles.
#[derive(Debug, Clone)]
pub struct MeshFile {
    /// The mesh.
    pub mesh: Mesh,
    /// Per triangle (as [`Mesh::triangles`] numbers them), the UVs of its three corners,
    /// when the file gives every corner one; in OBJ's convention, `(0, 0)` the picture's
    /// lower left corner and `v` up (glTF's `v`, which runs down, is turned: `1 - v`).
    pub uvs: Option<Vec<[[f64; 2]; 3]>>,
}

/// Reads a mesh from a file's bytes; `name` (the path) gives the format by its extension and
/// names the file in errors.
///
/// # Errors
/// [`Error::Parameter`] named `mesh`: an unknown format, a file its parser refuses (truncated,
/// malformed, a header that lies about its size, a missing glTF buffer), a face with an
/// index out of range, and [`Mesh::new`]'s.
pub fn read_mesh(bytes: &[u8], name: &str) -> Result<Mesh> {
    read_mesh_file(bytes, name).map(|f| f.mesh)
}

/// [`read_mesh`] with the file's UVs.
///
/// # Errors
/// As [`read_mesh`].
pub fn read_mesh_file(bytes: &[u8], name: &str) -> Result<MeshFile> {
    let bad = |m: String| Error::parameter_error("mesh", format!("{name}: {m}"));
    let soup = match MeshFormat::of(name, bytes) {
        Some(MeshFormat::Obj) => obj(bytes),
        Some(MeshFormat::Ply) => ply::read(bytes),
        Some(MeshFormat::Stl) => stl(bytes),
        Some(MeshFormat::Gltf) => gltf::read(bytes, name),
        None => {
            return Err(bad(
                "is not a mesh file: expected OBJ, PLY, STL, glTF or GLB (by extension or \
                 contents)"
                    .into(),
            ));
        }
    };
    let Soup {
        vertices,
        triangles,
        uvs,
    } = soup.map_err(|e| match e {
        Error::Parse(m) => bad(m),
        other => other,
    })?;
    let mesh = Mesh::new(vertices, triangles).map_err(|e| match e {
        Error::Parameter { message, .. } => bad(message),
        other => other,
    })?;
    Ok(MeshFile { mesh, uvs })
}

/// What a format's reader found wrong, before the file's name is put in front.
fn parse(message: String) -> Error {
    Error::Parse(message)
}

/// What a format's reader gives: vertices, triangles and per-corner UVs.
#[derive(Default)]
pub(crate) struct Soup {
    pub(crate) vertices: Vec<[f64; 3]>,
    pub(crate) triangles: Vec<[u32; 3]>,
    pub(crate) uvs: Option<Vec<[[f64; 2]; 3]>>,
}

/// The vertices of a PLY file (the point clouds `read_ply_points` reads).
pub(crate) fn ply_vertices(bytes: &[u8]) -> Result<Vec<[f64; 3]>> {
    ply::read(bytes).map(|s| s.vertices)
}

/// Corners `0, i, i + 1` of a polygon: its fan of triangles.
fn fan(corners: &[u32], out: &mut Vec<[u32; 3]>) {
    for i in 1..corners.len().saturating_sub(1) {
        out.push([corners[0], corners[i], corners[i + 1]]);
    }
}

/// The triangles of one strip (PLY's between `-1` restarts, glTF's `TRIANGLE_STRIP`):
/// corners `i, i + 1, i + 2`, the first two swapped for odd `i` so every triangle keeps the
/// strip's winding.
fn strip(corners: &[u32], out: &mut Vec<[u32; 3]>) {
    for (i, w) in corners.windows(3).enumerate() {
        let [a, b, c] = [w[0], w[1], w[2]];
        out.push(if i % 2 == 0 { [a, b, c] } else { [b, a, c] });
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
    let mut soup = Soup::default();
    let mut uvs = Some(Vec::new());
    for model in models {
        let m = model.mesh;
        let base = soup.vertices.len() as u32;
        let count = (m.positions.len() / 3) as u32;
        soup.vertices
            .extend(m.positions.chunks_exact(3).map(|p| [p[0], p[1], p[2]]));
        for t in m.indices.chunks_exact(3) {
            if let Some(&i) = t.iter().find(|&&i| i >= count) {
                return Err(parse(format!(
                    "a face uses vertex {i}, but there are {count} vertices"
                )));
            }
            soup.triangles.push([base + t[0], base + t[1], base + t[2]]);
        }
        let tex = |i: u32| {
            let i = 2 * i as usize;
            m.texcoords.get(i..i + 2).map(|uv| [uv[0], uv[1]])
        };
        let corners: Option<Vec<[[f64; 2]; 3]>> = if m.texcoord_indices.len() == m.indices.len() {
            m.texcoord_indices
                .chunks_exact(3)
                .map(|t| Some([tex(t[0])?, tex(t[1])?, tex(t[2])?]))
                .collect()
        } else {
            None
        };
        match (uvs.as_mut(), corners) {
            (Some(out), Some(c)) => out.extend(c),
            _ => uvs = None,
        }
    }
    soup.uvs = uvs.filter(|u| !u.is_empty());
    Ok(soup)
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
    Ok(Soup {
        vertices,
        triangles,
        uvs: None,
    })
}

#[cfg(test)]
mod tests;
