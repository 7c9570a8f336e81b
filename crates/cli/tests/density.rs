//! `--density`: image-driven and gradient stippling on the command line, its statistics,
//! SVG output, and every bad input as one line with no file written.

mod common;

use common::{fails_cleanly, run, stderr, text, tmp};

/// A grey PNG of `w x h` pixels from `f(x, y)`.
fn png(name: &str, w: u32, h: u32, f: impl Fn(u32, u32) -> u8) -> String {
    let path = tmp(name);
    image::GrayImage::from_fn(w, h, |x, y| image::Luma([f(x, y)]))
        .save(&path)
        .expect("png");
    path.to_string_lossy().into_owned()
}

fn ok(args: &[&str]) -> std::process::Output {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

/// Parses a CSV set (`x0,x1` header).
fn csv_points(bytes: &[u8]) -> Vec<[f64; 2]> {
    text(bytes)
        .lines()
        .skip(1)
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let mut it = l.split(',').map(|v| v.parse::<f64>().expect("a number"));
            [it.next().expect("x"), it.next().expect("y")]
        })
        .collect()
}

#[test]
fn a_picture_stipples_and_stats_check_the_rule() {
    // Black on the left half, white on the right.
    let img = png("halves.png", 8, 4, |x, _| if x < 4 { 0 } else { 255 });
    let field = ["--density", &img, "--rmin", "0.006", "--rmax", "0.03"];
    let out = tmp("halves.csv");
    let o = ok(&[&["generate", "--out", out.to_str().unwrap()], &field[..]].concat());
    assert!(
        stderr(&o).contains("radius field 0.006 to 0.03"),
        "{}",
        stderr(&o)
    );
    let pts = csv_points(&std::fs::read(&out).unwrap());
    let left = pts.iter().filter(|p| p[0] < 0.4).count();
    let right = pts.iter().filter(|p| p[0] > 0.6).count();
    assert!(left > 10 * right, "dark is dense: {left} {right}");
    let o = ok(&[&["stats", out.to_str().unwrap(), "--json"], &field[..]].concat());
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(v["pairs_closer_than_radius"], 0);
    assert!(
        v["density_fidelity"]["max_relative_error"]
            .as_f64()
            .unwrap()
            < 0.2,
        "{v}"
    );
    assert!(v["rho"].is_null());
    // Against a uniform radius the same file has close pairs.
    let o = ok(&["stats", out.to_str().unwrap(), "--radius", "0.03", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert!(v["pairs_closer_than_radius"].as_u64().unwrap() > 0);
    // Inverted: white is dense.
    let o = ok(&[&["generate", "--invert"], &field[..]].concat());
    let inv = csv_points(&o.stdout);
    let right = inv.iter().filter(|p| p[0] > 0.6).count();
    assert!(right > 10 * inv.iter().filter(|p| p[0] < 0.4).count());
}

#[test]
fn gradients_in_any_dimension() {
    let o = ok(&[
        "generate",
        "--dim",
        "3",
        "--density",
        "gradient:2",
        "--rmin",
        "0.05",
        "--rmax",
        "0.2",
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let pts = v["points"].as_array().unwrap();
    let low = pts.iter().filter(|p| p[2].as_f64().unwrap() < 0.5).count();
    assert!(low > 2 * (pts.len() - low), "{low} of {}", pts.len());
}

#[test]
fn svg_has_one_circle_per_sample_at_its_radius() {
    let img = png("ramp.png", 16, 1, |x, _| (x * 17) as u8);
    let field = [
        "--density",
        img.as_str(),
        "--rmin",
        "0.005",
        "--rmax",
        "0.03",
        "--seed",
        "2",
    ];
    let svg = tmp("stipple.svg");
    ok(&[&["generate", "--out", svg.to_str().unwrap()], &field[..]].concat());
    let csv = csv_points(&ok(&[&["generate"], &field[..]].concat()).stdout);
    let doc_text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&doc_text).expect("valid XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    let circles: Vec<_> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "circle")
        .collect();
    assert_eq!(circles.len(), csv.len());
    let attr = |n: &roxmltree::Node<'_, '_>, a: &str| -> f64 {
        n.attribute(a).expect(a).parse().expect("a number")
    };
    for (c, p) in circles.iter().zip(&csv) {
        // 1000 units for the unit square, y flipped; r is half the sample's radius.
        assert!((attr(c, "cx") - p[0] * 1000.0).abs() < 1e-3);
        assert!((attr(c, "cy") - (1.0 - p[1]) * 1000.0).abs() < 1e-3);
        let r = attr(c, "data-r");
        assert!((0.005..=0.03).contains(&r));
        assert!((attr(c, "r") - r * 500.0).abs() < 1e-3);
    }
    // Larger dots on the light side.
    let (l, r): (Vec<_>, Vec<_>) = circles.iter().partition(|c| attr(c, "cx") < 500.0);
    let mean = |v: &[&roxmltree::Node<'_, '_>]| {
        v.iter().map(|c| attr(c, "r")).sum::<f64>() / v.len() as f64
    };
    assert!(mean(&r) > 1.5 * mean(&l));
    // Uniform sets too, on stdout with --format svg.
    let o = ok(&[
        "generate",
        "--radius",
        "0.05",
        "--format",
        "svg",
        "--dot-scale",
        "0.25",
    ]);
    let doc_text = text(&o.stdout);
    let doc = roxmltree::Document::parse(&doc_text).expect("valid XML");
    let n = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "circle")
        .count();
    let csv = csv_points(&ok(&["generate", "--radius", "0.05"]).stdout);
    assert_eq!(n, csv.len());
    assert!(doc_text.contains("r=\"12.5000\""), "0.25 x 0.05 x 1000");
}

#[test]
fn render_draws_stipples() {
    let img = png("dark_left.png", 4, 4, |x, _| (x * 80) as u8);
    let out = tmp("stipple.png");
    let o = run(&[
        "render",
        "--density",
        &img,
        "--rmin",
        "0.005",
        "--rmax",
        "0.03",
        "--style",
        "disks",
        "--theme",
        "light",
        "--size",
        "128x128",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(image::open(&out).is_ok());
}

#[test]
fn bad_density_input_is_one_line_and_no_file() {
    let good = png("good.png", 2, 2, |_, _| 128);
    let corrupt = tmp("corrupt.png");
    std::fs::write(&corrupt, b"\x89PNG\r\n\x1a\nnot really").unwrap();
    let empty = tmp("empty.png");
    std::fs::write(&empty, b"").unwrap();
    let (corrupt, empty) = (corrupt.to_str().unwrap(), empty.to_str().unwrap());
    let out = tmp("never.csv");
    let svg = tmp("never.svg");
    // Each case's flags, with GOOD, CORRUPT and EMPTY for the pictures, and what its one line
    // of error must name.
    let cases = [
        ("--density GOOD --rmin 0 --rmax 0.1", "--rmin"),
        ("--density GOOD --rmin -0.1 --rmax 0.1", "--rmin"),
        ("--density GOOD --rmin 0.2 --rmax 0.1", "--rmin"),
        ("--density GOOD --rmin NaN --rmax 0.1", "--rmin"),
        ("--density GOOD --rmin 0.01 --rmax NaN", "--rmax"),
        ("--density GOOD --rmin 0.01 --rmax 0.1 --gamma 0", "--gamma"),
        (
            "--density /no/such.png --rmin 0.01 --rmax 0.1",
            "/no/such.png",
        ),
        ("--density CORRUPT --rmin 0.01 --rmax 0.1", "--density"),
        ("--density EMPTY --rmin 0.01 --rmax 0.1", "--density"),
        ("--density GOOD --rmax 0.1", "--rmin"),
        (
            "--density GOOD --rmin 0.01 --rmax 0.1 --radius 0.01",
            "--radius",
        ),
        ("--density gradient:7 --rmin 0.01 --rmax 0.1", "gradient"),
        ("--density GOOD --rmin 0.01 --rmax 0.1 --dim 3", "--dim"),
    ];
    for (flags, name) in cases {
        let extra: Vec<&str> = flags
            .split(' ')
            .map(|w| match w {
                "GOOD" => good.as_str(),
                "CORRUPT" => corrupt,
                "EMPTY" => empty,
                w => w,
            })
            .collect();
        for target in [&out, &svg] {
            let args: Vec<&str> = ["generate", "--out", target.to_str().unwrap()]
                .iter()
                .chain(extra.iter())
                .copied()
                .collect();
            fails_cleanly(&args, name, target);
        }
    }
    let o = run(&[
        "generate",
        "--radius",
        "0.1",
        "--format",
        "svg",
        "--dot-scale",
        "0",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--dot-scale"), "{}", stderr(&o));
    let o = run(&["stats", &good, "--density", &good, "--rmin", "0.01"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn pictures_of_one_pixel_and_of_one_row() {
    // 1x1: one value everywhere; 10000x1: a fine ramp, sampled between pixel centres.
    let one = png("one.png", 1, 1, |_, _| 0);
    let o = ok(&[
        "generate",
        "--density",
        &one,
        "--rmin",
        "0.02",
        "--rmax",
        "0.1",
    ]);
    let a = csv_points(&o.stdout).len();
    let b = csv_points(&ok(&["generate", "--radius", "0.02"]).stdout).len();
    assert!(
        (a as f64 / b as f64 - 1.0).abs() < 0.1,
        "{a} vs uniform {b}"
    );
    let row = png("row.png", 10000, 1, |x, _| (x * 255 / 9999) as u8);
    let o = ok(&[
        "generate",
        "--density",
        &row,
        "--rmin",
        "0.01",
        "--rmax",
        "0.05",
    ]);
    let pts = csv_points(&o.stdout);
    let left = pts.iter().filter(|p| p[0] < 0.5).count();
    assert!(left > 2 * (pts.len() - left));
}

#[test]
fn a_count_over_a_field_is_exact_and_keeps_the_field_s_shape() {
    // --count with --density: exactly N samples, denser where the field is finer.
    let out = tmp("counted_field.csv");
    ok(&[
        "generate",
        "--count",
        "700",
        "--density",
        "gradient",
        "--rmin",
        "0.01",
        "--rmax",
        "0.05",
        "--out",
        out.to_str().unwrap(),
    ]);
    let pts = csv_points(&std::fs::read(&out).unwrap());
    assert_eq!(pts.len(), 700);
    let left = pts.iter().filter(|p| p[0] < 0.5).count();
    assert!(left > 2 * (700 - left), "finer on the left: {left} of 700");
}
