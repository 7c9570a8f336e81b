//! `--mesh`: sets on a triangle mesh from OBJ, PLY and STL files, their faces, `stats --mesh`,
//! and every bad input as one line with no file written.

mod common;

use common::{fails_cleanly, run, stderr, text, tmp};
use std::path::Path;

const BUNNY: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/meshes/bunny.obj");
const RAMP: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/images/ramp.png");

fn ok(args: &[&str]) -> std::process::Output {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

/// A unit cube as binary STL.
fn cube_stl(path: &Path) {
    let corner = |i: usize| [(i & 1) as f32, ((i >> 1) & 1) as f32, ((i >> 2) & 1) as f32];
    let quads = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let mut b = vec![0u8; 80];
    b.extend(12u32.to_le_bytes());
    for q in quads {
        for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
            b.extend([0u8; 12]);
            for i in t {
                for x in corner(i) {
                    b.extend(x.to_le_bytes());
                }
            }
            b.extend([0u8; 2]);
        }
    }
    std::fs::write(path, b).expect("write the STL");
}

#[test]
fn the_built_in_mesh_is_sampled_exactly_and_measured() {
    let out = tmp("bunny.csv");
    let o = ok(&[
        "generate",
        "--mesh",
        BUNNY,
        "--radius",
        "0.04",
        "--seed",
        "3",
        "--with-faces",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    let summary = stderr(&o);
    assert!(
        summary.contains("3896 triangles (0 degenerate"),
        "{summary}"
    );
    let csv = text(&std::fs::read(&out).expect("the set"));
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("x0,x1,x2,face,u,v"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    assert!(rows.len() > 5000, "{}", rows.len());
    assert!(
        rows.iter()
            .all(|r| r.len() == 6 && r[3] >= 0.0 && r[3] < 3896.0)
    );
    let st = ok(&[
        "stats",
        out.to_str().expect("utf-8"),
        "--mesh",
        BUNNY,
        "--radius",
        "0.04",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&st.stdout).expect("JSON");
    assert_eq!(v["count"], rows.len());
    assert_eq!(v["pairs_closer_than_radius"], 0);
    assert!(v["min_distance"].as_f64().expect("a distance") >= 0.04);
    assert!(v["rho"].as_f64().expect("rho") >= 0.65, "{v}");
    assert!(v["largest_gap"].as_f64().expect("a gap") < 0.08, "{v}");
}

#[test]
fn every_format_in_and_out_gives_the_same_set() {
    let stl = tmp("cube.stl");
    cube_stl(&stl);
    let stl = stl.to_str().expect("utf-8");
    let mut sets = Vec::new();
    for ext in ["csv", "npy", "json", "ply"] {
        let out = tmp(&format!("cube.{ext}"));
        let out = out.to_str().expect("utf-8");
        ok(&["generate", "--mesh", stl, "--radius", "0.05", "--out", out]);
        let st = ok(&["stats", out, "--mesh", stl, "--radius", "0.05", "--json"]);
        let v: serde_json::Value = serde_json::from_slice(&st.stdout).expect("JSON");
        assert_eq!(v["pairs_closer_than_radius"], 0, "{ext}");
        assert!((v["area"].as_f64().expect("area") - 6.0).abs() < 1e-9);
        sets.push((v["count"].clone(), v["min_distance"].clone()));
    }
    assert!(sets.windows(2).all(|w| w[0] == w[1]), "{sets:?}");
    // A count is exact.
    let o = ok(&["generate", "--mesh", stl, "--count", "700"]);
    assert_eq!(text(&o.stdout).lines().count(), 701);
    assert!(stderr(&o).contains("radius achieved"));
}

#[test]
fn bad_meshes_and_flags_are_one_line_and_no_file() {
    let out = tmp("never.csv");
    let o = out.to_str().expect("utf-8");
    let junk = tmp("junk.obj");
    std::fs::write(&junk, "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n").expect("write");
    let range = tmp("range.obj");
    std::fs::write(&range, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n").expect("write");
    let empty = tmp("empty.obj");
    std::fs::write(&empty, "# nothing\n").expect("write");
    let text_file = tmp("notes.txt");
    std::fs::write(&text_file, "hello").expect("write");
    let stl = tmp("cut.stl");
    cube_stl(&stl);
    let bytes = std::fs::read(&stl).expect("read");
    std::fs::write(&stl, &bytes[..bytes.len() - 20]).expect("write");
    let ply = tmp("cut.ply");
    std::fs::write(
        &ply,
        b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n\
          property double y\nproperty double z\nend_header\n\0\0\0\0",
    )
    .expect("write");
    for (mesh, want) in [
        (junk.to_str(), "vertex 2"),
        (range.to_str(), "--mesh"),
        (empty.to_str(), "no triangles"),
        (text_file.to_str(), "not a mesh file"),
        (stl.to_str(), "not a valid STL"),
        (ply.to_str(), "not a valid PLY"),
        (Some("/nonexistent.obj"), "cannot read"),
    ] {
        let mesh = mesh.expect("utf-8");
        fails_cleanly(
            &["generate", "--mesh", mesh, "--radius", "0.1", "--out", o],
            want,
            &out,
        );
        fails_cleanly(
            &["generate", "--mesh", mesh, "--radius", "0.1", "--out", o],
            "--mesh",
            &out,
        );
    }
    for (extra, want) in [
        (&["--radius", "-1"][..], "--radius"),
        (
            &["--radius", "0.1", "--bounds", "0:2"][..],
            "--bounds does not apply",
        ),
        (
            &["--radius", "0.1", "--periodic"][..],
            "--periodic does not apply",
        ),
        (&["--radius", "0.1,0.2"][..], "per-axis"),
        (&["--radius", "0.1", "--k", "0"][..], "--k"),
        (&["--radius", "0.1", "--format", "svg"][..], "--format svg"),
        (&["--radius", "1e-9"][..], "memory budget"),
    ] {
        let mut args = vec!["generate", "--mesh", BUNNY, "--out", o];
        args.extend_from_slice(extra);
        fails_cleanly(&args, want, &out);
    }
    fails_cleanly(
        &["generate", "--radius", "0.1", "--format", "ply", "--out", o],
        "--mesh",
        &out,
    );
}

#[test]
fn render_draws_a_set_on_its_mesh() {
    let (png, set) = (tmp("bunny.png"), tmp("bunny-set.npy"));
    let (png_s, set_s) = (png.to_str().expect("utf-8"), set.to_str().expect("utf-8"));
    let o = ok(&[
        "render", "--mesh", BUNNY, "--radius", "0.05", "--size", "320x240", "--out", png_s,
    ]);
    assert!(stderr(&o).contains("on 3896 triangles"), "{}", stderr(&o));
    let img = image::open(&png).expect("a PNG").to_rgba8();
    assert_eq!(img.dimensions(), (320, 240));
    // The mesh and the dots cover a good part of the picture, the background the rest.
    let bg = *img.get_pixel(0, 0);
    let drawn = img.pixels().filter(|p| **p != bg).count();
    assert!(
        drawn > 320 * 240 / 10 && drawn < 320 * 240 * 9 / 10,
        "{drawn}"
    );
    // A set read back draws the same picture as the one generated.
    ok(&[
        "generate", "--mesh", BUNNY, "--radius", "0.05", "--out", set_s,
    ]);
    let again = tmp("again.png");
    ok(&[
        "render",
        "--mesh",
        BUNNY,
        "--input",
        set_s,
        "--radius",
        "0.05",
        "--size",
        "320x240",
        "--out",
        again.to_str().expect("utf-8"),
    ]);
    assert_eq!(image::open(&again).expect("a PNG").to_rgba8(), img);
    let spec = tmp("spec.png");
    fails_cleanly(
        &[
            "render",
            "--mesh",
            BUNNY,
            "--radius",
            "0.05",
            "--out",
            png_s,
            "--spectrum",
            spec.to_str().expect("utf-8"),
        ],
        "--spectrum",
        &spec,
    );
}

#[test]
fn new_formats_and_modes_fail_as_one_line_naming_the_file() {
    let out = tmp("never2.csv");
    let o = out.to_str().expect("utf-8");
    let gltf = tmp("lost.gltf");
    std::fs::write(
        &gltf,
        r#"{"asset":{"version":"2.0"},"buffers":[{"uri":"lost.bin","byteLength":36}],
        "bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,
        "componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],
        "scenes":[{"nodes":[0]}],"scene":0}"#,
    )
    .expect("write");
    // Two ASCII PLY files of three vertices: a strip reaching vertex 7, and a header that
    // declares one face where the body holds two.
    let ply = |name: &str, element: &str, list: &str, body: &str| {
        let path = tmp(name);
        let text = format!(
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
             property float z\nelement {element} 1\nproperty list {list} vertex_indices\n\
             end_header\n0 0 0\n1 0 0\n0 1 0\n{body}"
        );
        std::fs::write(&path, text).expect("write");
        path
    };
    let strip = ply("strip.ply", "tristrips", "int int", "3 0 1 7\n");
    let long = ply("long.ply", "face", "uchar int", "3 0 1 2\n3 0 2 1\n");
    for (mesh, want) in [
        (&gltf, "lost.bin cannot be read"),
        (&strip, "tristrip 0 uses vertex 7"),
        (&long, "its header declares"),
    ] {
        let mesh = mesh.to_str().expect("utf-8");
        let args = ["generate", "--mesh", mesh, "--radius", "0.1", "--out", o];
        fails_cleanly(&args, want, &out);
        fails_cleanly(&args, &format!("--mesh {mesh}"), &out);
    }
    let weights = tmp("w.txt");
    std::fs::write(&weights, "1 2 3").expect("write");
    let w = weights.to_str().expect("utf-8");
    for (extra, want) in [
        (
            &["--radius", "0.1", "--algorithm", "phases"][..],
            "--algorithm phases",
        ),
        (
            &["--density", RAMP, "--rmin", "0.01", "--rmax", "0.02"][..],
            "UVs",
        ),
        (
            &["--radius", "0.1", "--face-weights", w][..],
            "--face-weights",
        ),
        (&["--face-weights", w][..], "--radius"),
    ] {
        let mut args = vec!["generate", "--mesh", BUNNY, "--out", o];
        args.extend_from_slice(extra);
        fails_cleanly(&args, want, &out);
    }
}

#[test]
fn a_maximal_count_on_a_mesh_is_exact_and_thread_free() {
    let one = tmp("max1.csv");
    let two = tmp("max2.csv");
    for (out, threads) in [(&one, "1"), (&two, "2")] {
        ok(&[
            "generate",
            "--mesh",
            BUNNY,
            "--count",
            "3000",
            "--algorithm",
            "maximal",
            "--threads",
            threads,
            "--with-faces",
            "--out",
            out.to_str().expect("utf-8"),
        ]);
    }
    let read = |p: &Path| std::fs::read_to_string(p).expect("the set");
    let a = read(&one);
    assert_eq!(a, read(&two));
    assert_eq!(a.lines().count(), 3001);
    let curved = tmp("curved.csv");
    ok(&[
        "generate",
        "--mesh",
        BUNNY,
        "--density",
        "curvature",
        "--rmin",
        "0.01",
        "--rmax",
        "0.04",
        "--out",
        curved.to_str().expect("utf-8"),
    ]);
    assert!(read(&curved).lines().count() > 100);
}
