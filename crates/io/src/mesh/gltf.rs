//! glTF 2.0 meshes, `.gltf` (JSON with its buffers in files beside it or in `data:` URIs) and
//! `.glb` (the binary container), through the gltf crate's parser and accessor readers.
//!
//! Every mesh primitive of the default scene (else the first scene; else every mesh once,
//! untransformed) is read with its node's world transform applied: the scene's root nodes in
//! order, each node before its children (depth first), each node's primitives in order.
//! Triangles keep that order, a primitive's in its index order (strips and fans as in the
//! PLY reader's strips: corner pairs swapped on odd triangles); point and line primitives
//! have no area and are skipped. `TEXCOORD_0` gives the UVs when every primitive has it,
//! turned to OBJ's convention (`v` up the picture: `1 - v`).

use super::{Soup, fan, parse, strip};
use gltf::mesh::Mode;
use gltf::{Document, Node};
use poisson_core::Result;
use std::path::Path;

/// Deeper node hierarchies than this are refused (a cycle, or a file built to exhaust the
/// stack).
const MAX_DEPTH: usize = 256;

/// The triangles of a glTF or GLB file; `name` is its path, which external buffers are
/// found beside.
pub(crate) fn read(bytes: &[u8], name: &str) -> Result<Soup> {
    let file = gltf::Gltf::from_slice(bytes)
        .map_err(|e| parse(format!("is not a valid glTF file ({e})")))?;
    let buffers = buffers(&file.document, file.blob, name)?;
    let mut soup = Soup::default();
    let mut uvs = Some(Vec::new());
    let mut read = Reading {
        buffers: &buffers,
        soup: &mut soup,
        uvs: &mut uvs,
    };
    let scene = file
        .document
        .default_scene()
        .or_else(|| file.document.scenes().next());
    match scene {
        Some(scene) => {
            for node in scene.nodes() {
                read.node(&node, &IDENTITY, 0)?;
            }
        }
        None => {
            for mesh in file.document.meshes() {
                read.mesh(&mesh, &IDENTITY)?;
            }
        }
    }
    soup.uvs = uvs.filter(|u| !u.is_empty());
    Ok(soup)
}

/// A 4x4 matrix in glTF's column-major order: `m[column][row]`.
type Matrix = [[f64; 4]; 4];

const IDENTITY: Matrix = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

fn multiply(a: &Matrix, b: &Matrix) -> Matrix {
    let mut m = [[0.0; 4]; 4];
    for col in 0..4 {
        for row in 0..4 {
            m[col][row] = (0..4).map(|k| a[k][row] * b[col][k]).sum();
        }
    }
    m
}

fn apply(m: &Matrix, p: [f32; 3]) -> [f64; 3] {
    let p = p.map(f64::from);
    let mut out = [0.0; 3];
    for (row, o) in out.iter_mut().enumerate() {
        *o = m[0][row] * p[0] + m[1][row] * p[1] + m[2][row] * p[2] + m[3][row];
    }
    out
}

/// The bytes of every buffer: the GLB's binary chunk, a `data:` URI's base64, or a file
/// beside `name`.
fn buffers(document: &Document, blob: Option<Vec<u8>>, name: &str) -> Result<Vec<Vec<u8>>> {
    let mut blob = blob;
    let dir = Path::new(name).parent().unwrap_or(Path::new(""));
    let mut out = Vec::new();
    for buffer in document.buffers() {
        let i = buffer.index();
        let data = match buffer.source() {
            gltf::buffer::Source::Bin => blob.take().ok_or_else(|| {
                parse(format!(
                    "buffer {i} is the binary chunk of a GLB file, but there is none"
                ))
            })?,
            gltf::buffer::Source::Uri(uri) => uri_bytes(uri, dir, i)?,
        };
        if data.len() < buffer.length() {
            return Err(parse(format!(
                "buffer {i} declares {} bytes, but {} are there",
                buffer.length(),
                data.len()
            )));
        }
        out.push(data);
    }
    Ok(out)
}

fn uri_bytes(uri: &str, dir: &Path, i: usize) -> Result<Vec<u8>> {
    use base64::Engine;
    if let Some(rest) = uri.strip_prefix("data:") {
        let Some((_, data)) = rest.split_once(";base64,") else {
            return Err(parse(format!(
                "buffer {i}'s data URI is not base64 (only `data:...;base64,` is read)"
            )));
        };
        return base64::engine::general_purpose::STANDARD
            .decode(data)
            .map_err(|e| parse(format!("buffer {i}'s data URI is not valid base64 ({e})")));
    }
    if uri.contains("://") {
        return Err(parse(format!(
            "buffer {i} is at {uri:?}; only files beside the glTF and data URIs are read"
        )));
    }
    let path = dir.join(percent_decoded(uri));
    std::fs::read(&path).map_err(|e| {
        parse(format!(
            "buffer {i}'s file {} cannot be read ({e})",
            path.display()
        ))
    })
}

/// A URI's `%XX` escapes decoded (glTF writers escape spaces in file names). By hand: a dozen
/// lines, where a crate would be a dependency for one call.
fn percent_decoded(uri: &str) -> String {
    let bytes = uri.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes
            .get(i + 1..i + 3)
            .and_then(|h| std::str::from_utf8(h).ok())
            .and_then(|h| u8::from_str_radix(h, 16).ok());
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The state of one read: the buffers, and the triangles so far.
struct Reading<'a> {
    buffers: &'a [Vec<u8>],
    soup: &'a mut Soup,
    /// Per-corner UVs while every primitive so far had `TEXCOORD_0`.
    uvs: &'a mut Option<Vec<[[f64; 2]; 3]>>,
}

impl Reading<'_> {
    fn node(&mut self, node: &Node<'_>, parent: &Matrix, depth: usize) -> Result<()> {
        if depth > MAX_DEPTH {
            return Err(parse(format!(
                "its node hierarchy is deeper than {MAX_DEPTH} (node {} is in a cycle?)",
                node.index()
            )));
        }
        let local = node.transform().matrix().map(|c| c.map(f64::from));
        let world = multiply(parent, &local);
        if let Some(mesh) = node.mesh() {
            self.mesh(&mesh, &world)?;
        }
        for child in node.children() {
            self.node(&child, &world, depth + 1)?;
        }
        Ok(())
    }

    fn mesh(&mut self, mesh: &gltf::Mesh<'_>, world: &Matrix) -> Result<()> {
        for primitive in mesh.primitives() {
            let mode = primitive.mode();
            if !matches!(
                mode,
                Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan
            ) {
                continue;
            }
            let m = mesh.index();
            let p = primitive.index();
            let what = |s: &str| parse(format!("mesh {m} primitive {p}: {s}"));
            let Some(accessor) = primitive.get(&gltf::Semantic::Positions) else {
                return Err(what("has no POSITION"));
            };
            if accessor.data_type() != gltf::accessor::DataType::F32
                || accessor.dimensions() != gltf::accessor::Dimensions::Vec3
            {
                return Err(what("its POSITION is not VEC3 of FLOAT"));
            }
            let buffers = self.buffers;
            let reader = primitive.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
            let positions = reader
                .read_positions()
                .ok_or_else(|| what("its POSITION accessor lies outside its buffer"))?;
            let base = self.soup.vertices.len();
            self.soup
                .vertices
                .extend(positions.map(|q| apply(world, q)));
            let count = self.soup.vertices.len() - base;
            let corners: Vec<u32> = match primitive.indices() {
                None => (0..count as u32).collect(),
                Some(_) => reader
                    .read_indices()
                    .ok_or_else(|| what("its index accessor lies outside its buffer"))?
                    .into_u32()
                    .collect(),
            };
            if let Some(&c) = corners.iter().find(|&&c| c as usize >= count) {
                return Err(what(&format!(
                    "uses vertex {c}, but it has {count} vertices"
                )));
            }
            let first = self.soup.triangles.len();
            triangles(mode, &corners, base as u32, &mut self.soup.triangles);
            let uv: Option<Vec<[f32; 2]>> =
                reader.read_tex_coords(0).map(|t| t.into_f32().collect());
            match (self.uvs.as_mut(), uv) {
                (Some(out), Some(uv)) if uv.len() == count => {
                    for t in &self.soup.triangles[first..] {
                        // glTF's v runs down the picture; OBJ's, kept here, runs up.
                        out.push(t.map(|i| {
                            let [s, t] = uv[i as usize - base].map(f64::from);
                            [s, 1.0 - t]
                        }));
                    }
                }
                _ => *self.uvs = None,
            }
        }
        Ok(())
    }
}

/// A primitive's triangles from its corner list, offset by `base`: strips and fans as the
/// other readers take them ([`strip`], [`fan`]), lists three corners at a time.
fn triangles(mode: Mode, corners: &[u32], base: u32, out: &mut Vec<[u32; 3]>) {
    let corners: Vec<u32> = corners.iter().map(|&c| c + base).collect();
    match mode {
        Mode::TriangleStrip => strip(&corners, out),
        Mode::TriangleFan => fan(&corners, out),
        _ => out.extend(corners.chunks_exact(3).map(|t| [t[0], t[1], t[2]])),
    }
}
