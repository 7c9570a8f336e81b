//! The mesh readers on small files of every format, and on broken ones.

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

/// A 3 x 2 grid of unit quads in the plane z = x / 4: vertex `(i, j)` is `j * 4 + i`.
fn grid() -> (Vec<[f64; 3]>, Vec<[u32; 4]>) {
    let mut v = Vec::new();
    for j in 0..3 {
        for i in 0..4 {
            v.push([f64::from(i), f64::from(j), f64::from(i) / 4.0]);
        }
    }
    let mut quads = Vec::new();
    for j in 0..2u32 {
        for i in 0..3u32 {
            let a = j * 4 + i;
            quads.push([a, a + 1, a + 5, a + 4]);
        }
    }
    (v, quads)
}

/// The grid's quads fanned, as every reader fans them.
fn grid_triangles() -> Vec<[[f64; 3]; 3]> {
    let (v, quads) = grid();
    quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .map(|t| t.map(|i| v[i as usize]))
        .collect()
}

fn corners(mesh: &Mesh) -> Vec<[[f64; 3]; 3]> {
    let v = mesh.vertices();
    mesh.triangles()
        .iter()
        .map(|t| t.map(|i| v[i as usize]))
        .collect()
}

/// Each triangle's corners in a canonical order, the list sorted: the same triangles in any
/// order and winding compare equal.
fn canonical(mut tris: Vec<[[f64; 3]; 3]>) -> Vec<[[f64; 3]; 3]> {
    let key = |p: &[f64; 3]| p.map(f64::to_bits);
    for t in &mut tris {
        t.sort_by_key(key);
    }
    tris.sort_by_key(|t| t.map(|p| key(&p)));
    tris
}

/// The grid as an OBJ of quads, the second row's faces by negative (relative) indices,
/// with its two rows as two objects.
fn grid_obj() -> String {
    let (v, quads) = grid();
    let mut s = String::from("o first\n");
    for p in &v {
        s += &format!("v {} {} {}\n", p[0], p[1], p[2]);
    }
    for (f, q) in quads.iter().enumerate() {
        if f == 3 {
            s += "o second\n";
        }
        if f < 3 {
            s += &format!("f {} {} {} {}\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
        } else {
            let n = v.len() as i64;
            let rel = q.map(|i| i64::from(i) - n);
            s += &format!("f {} {} {} {}\n", rel[0], rel[1], rel[2], rel[3]);
        }
    }
    s
}

/// The grid as a binary PLY whose vertices carry other properties around x, y, z (a double
/// `z` before a uchar and a float `x`), its faces as quads.
fn grid_ply_quads() -> Vec<u8> {
    let (v, quads) = grid();
    let mut b = format!(
        "ply\nformat binary_little_endian 1.0\ncomment properties in any order\n\
         element vertex {}\nproperty double z\nproperty uchar red\nproperty float x\n\
         property short y\nelement face {}\nproperty list uchar ushort vertex_indices\n\
         end_header\n",
        v.len(),
        quads.len()
    )
    .into_bytes();
    for p in &v {
        b.extend(p[2].to_le_bytes());
        b.push(200);
        b.extend((p[0] as f32).to_le_bytes());
        b.extend((p[1] as i16).to_le_bytes());
    }
    for q in &quads {
        b.push(4);
        for i in q {
            b.extend((*i as u16).to_le_bytes());
        }
    }
    b
}

/// The grid as one big-endian PLY triangle strip per row, joined by a -1 restart.
fn grid_ply_strip() -> Vec<u8> {
    let (v, _) = grid();
    let mut strip: Vec<i32> = Vec::new();
    for j in 0..2 {
        if j > 0 {
            strip.push(-1);
        }
        for i in 0..4 {
            strip.push(j * 4 + i + 4);
            strip.push(j * 4 + i);
        }
    }
    let mut b = format!(
        "ply\nformat binary_big_endian 1.0\nelement vertex {}\nproperty float x\n\
         property float y\nproperty float z\nelement tristrips 1\n\
         property list int int vertex_indices\nend_header\n",
        v.len()
    )
    .into_bytes();
    for p in &v {
        for x in p {
            b.extend((*x as f32).to_be_bytes());
        }
    }
    b.extend((strip.len() as i32).to_be_bytes());
    for i in strip {
        b.extend(i.to_be_bytes());
    }
    b
}

/// A GLB of one buffer (f32 positions, u16 indices) and the given nodes JSON.
fn glb(positions: &[[f32; 3]], indices: &[u16], nodes: &str, roots: &str) -> Vec<u8> {
    let mut bin = Vec::new();
    for p in positions {
        for x in p {
            bin.extend(x.to_le_bytes());
        }
    }
    let pos_len = bin.len();
    for i in indices {
        bin.extend(i.to_le_bytes());
    }
    let idx_len = bin.len() - pos_len;
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let (lo, hi) = positions
        .iter()
        .fold(([f32::MAX; 3], [f32::MIN; 3]), |(mut lo, mut hi), p| {
            for a in 0..3 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
            (lo, hi)
        });
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":{roots}}}],
        "nodes":{nodes},"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1}}]}}],
        "buffers":[{{"byteLength":{}}}],
        "bufferViews":[{{"buffer":0,"byteLength":{pos_len}}},{{"buffer":0,"byteOffset":{pos_len},"byteLength":{idx_len}}}],
        "accessors":[{{"bufferView":0,"componentType":5126,"count":{},"type":"VEC3","min":[{},{},{}],"max":[{},{},{}]}},
        {{"bufferView":1,"componentType":5123,"count":{},"type":"SCALAR"}}]}}"#,
        bin.len(),
        positions.len(),
        lo[0],
        lo[1],
        lo[2],
        hi[0],
        hi[1],
        hi[2],
        indices.len()
    );
    let mut json = json.into_bytes();
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = b"glTF".to_vec();
    out.extend(2u32.to_le_bytes());
    out.extend((total as u32).to_le_bytes());
    out.extend((json.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(json);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(bin);
    out
}

fn grid_glb(nodes: &str, roots: &str) -> Vec<u8> {
    let (v, quads) = grid();
    let positions: Vec<[f32; 3]> = v.iter().map(|p| p.map(|x| x as f32)).collect();
    let indices: Vec<u16> = quads
        .iter()
        .flat_map(|q| [q[0], q[1], q[2], q[0], q[2], q[3]])
        .map(|i| i as u16)
        .collect();
    glb(&positions, &indices, nodes, roots)
}

fn grid_stl() -> String {
    let mut s = String::from("solid grid\n");
    for t in grid_triangles() {
        s += "facet normal 0 0 1\nouter loop\n";
        for p in t {
            s += &format!("vertex {} {} {}\n", p[0], p[1], p[2]);
        }
        s += "endloop\nendfacet\n";
    }
    s + "endsolid grid\n"
}

#[test]
fn the_same_mesh_in_every_format_gives_the_same_triangles() {
    let want = canonical(grid_triangles());
    let files: [(&str, Vec<u8>); 5] = [
        ("grid.obj", grid_obj().into_bytes()),
        ("grid.ply", grid_ply_quads()),
        ("strip.ply", grid_ply_strip()),
        ("grid.stl", grid_stl().into_bytes()),
        ("grid.glb", grid_glb(r#"[{"mesh":0}]"#, "[0]")),
    ];
    for (name, bytes) in &files {
        let mesh = read_mesh(bytes, name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(canonical(corners(&mesh)), want, "{name}");
        assert!((mesh.area() - 6.0 * (1.0f64 + 1.0 / 16.0).sqrt()).abs() < 1e-9);
    }
    // Where the triangle order is the same (fans of the same quads), the triangles are
    // the same list, so a seed gives the same set.
    let order = |i: usize| corners(&read_mesh(&files[i].1, files[i].0).unwrap());
    assert_eq!(order(0), order(1));
    assert_eq!(order(0), order(4));
    assert_eq!(order(0), grid_triangles());
}

#[test]
fn a_glb_applies_its_node_transforms_depth_first() {
    // Node 0 translates by (10, 0, 0) and holds the mesh; its child, node 1, scales by 2
    // and holds it again; node 2, a second root, turns a quarter about z by a matrix.
    let nodes = r#"[{"mesh":0,"translation":[10,0,0],"children":[1]},
        {"mesh":0,"scale":[2,2,2]},
        {"mesh":0,"matrix":[0,1,0,0, -1,0,0,0, 0,0,1,0, 0,0,5,1]}]"#;
    let mesh = read_mesh(&grid_glb(nodes, "[0, 2]"), "three.glb").unwrap();
    let base = grid_triangles();
    let n = base.len();
    assert_eq!(mesh.triangles().len(), 3 * n);
    let got = corners(&mesh);
    let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6);
    for (t, tri) in base.iter().enumerate() {
        for c in 0..3 {
            let [x, y, z] = tri[c];
            assert!(close(got[t][c], [x + 10.0, y, z]), "node 0");
            assert!(
                close(got[n + t][c], [2.0 * x + 10.0, 2.0 * y, 2.0 * z]),
                "node 1"
            );
            assert!(close(got[2 * n + t][c], [-y, x, z + 5.0]), "node 2");
        }
    }
}

#[test]
fn broken_meshes_of_the_new_kinds_are_refused_by_name() {
    let strip = grid_ply_strip();
    let mut out_of_range = strip.clone();
    let last = out_of_range.len() - 4;
    out_of_range[last..].copy_from_slice(&99i32.to_be_bytes());
    let mut short_glb = grid_glb(r#"[{"mesh":0}]"#, "[0]");
    short_glb.truncate(short_glb.len() - 8);
    let missing = br#"{"asset":{"version":"2.0"},"buffers":[{"uri":"gone.bin","byteLength":36}],
        "bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,
        "componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],
        "scenes":[{"nodes":[0]}],"scene":0}"#;
    let mut long_ply = grid_ply_quads();
    long_ply.extend([0u8; 5]);
    let draco = br#"{"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"],
        "extensionsRequired":["KHR_draco_mesh_compression"],"meshes":[],"scenes":[{"nodes":[]}]}"#;
    let cases: [(&str, &[u8], &str); 5] = [
        (
            "d.gltf",
            draco,
            "KHR_draco_mesh_compression\": Unsupported extension",
        ),
        ("s.ply", &out_of_range, "s.ply: tristrip 0 uses vertex 99"),
        ("g.glb", &short_glb, "g.glb: is not a valid glTF"),
        (
            "/nowhere/m.gltf",
            missing,
            "buffer 0's file /nowhere/gone.bin cannot be read",
        ),
        (
            "l.ply",
            &long_ply,
            "l.ply: is not a valid PLY file: its header declares",
        ),
    ];
    for (name, bytes, want) in cases {
        let err = read_mesh(bytes, name).unwrap_err();
        assert_eq!(err.parameter(), Some("mesh"), "{name}");
        assert!(err.to_string().contains(want), "{name}: {err}");
    }
}

#[test]
fn uvs_come_per_corner_from_obj_and_ply() {
    let obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n\
               f 1/1 2/2 3/3 4/4\n";
    let file = read_mesh_file(obj.as_bytes(), "t.obj").unwrap();
    let uvs = file.uvs.unwrap();
    assert_eq!(
        uvs,
        vec![
            [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]],
            [[0.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
        ]
    );
    let ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
               property float z\nproperty float s\nproperty float t\nelement face 1\n\
               property list uchar int vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 0.5 0\n\
               0 1 0 0 0.5\n3 0 1 2\n";
    let file = read_mesh_file(ply.as_bytes(), "t.ply").unwrap();
    assert_eq!(
        file.uvs.unwrap(),
        vec![[[0.0, 0.0], [0.5, 0.0], [0.0, 0.5]]]
    );
    assert!(
        read_mesh_file(OBJ.as_bytes(), "n.obj")
            .unwrap()
            .uvs
            .is_none()
    );
}
