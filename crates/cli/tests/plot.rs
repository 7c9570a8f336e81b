//! `--order tour`, `stats --tour` and SVG for pen plotters (issue 47): the same points in a
//! shorter order in every format and on any thread count, pages in mm with layers and dot
//! styles, and bad pages refused by name.

mod common;

use common::{fails_cleanly, run, stderr, text, tmp};

fn ok(args: &[&str]) -> std::process::Output {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

fn tour_stats(file: &str) -> serde_json::Value {
    let o = ok(&["stats", file, "--tour", "--json"]);
    serde_json::from_slice(&o.stdout).expect("json")
}

fn sorted_rows(file: &std::path::Path) -> Vec<String> {
    let mut rows: Vec<String> = text(&std::fs::read(file).expect("csv"))
        .lines()
        .skip(1)
        .map(String::from)
        .collect();
    rows.sort();
    rows
}

#[test]
fn a_tour_orders_the_same_points_shorter_on_any_thread_count() {
    let plain = tmp("plain.csv");
    let base = ["generate", "--count", "5000", "--seed", "4"];
    ok(&[&base[..], &["--out", plain.to_str().unwrap()]].concat());
    let mut toured = Vec::new();
    for threads in ["1", "2", "3"] {
        let out = tmp(&format!("tour{threads}.csv"));
        ok(&[
            &base[..],
            &[
                "--order",
                "tour",
                "--threads",
                threads,
                "--out",
                out.to_str().unwrap(),
            ],
        ]
        .concat());
        toured.push(std::fs::read(&out).expect("tour"));
        assert_eq!(sorted_rows(&out), sorted_rows(&plain), "the same points");
    }
    assert!(
        toured.iter().all(|t| *t == toured[0]),
        "thread counts differ"
    );
    let before = tour_stats(plain.to_str().unwrap());
    let after = tour_stats(tmp("tour1.csv").to_str().unwrap());
    let (b, a) = (
        before["pen_up_length"].as_f64().unwrap(),
        after["pen_up_length"].as_f64().unwrap(),
    );
    assert!(a < 0.1 * b, "{a} against {b}");
    assert_eq!(after["tour_pen_up_length"], before["tour_pen_up_length"]);
    assert_eq!(after["count"], 5000);
    // npy and JSON carry the same order.
    for ext in ["npy", "json"] {
        let out = tmp(&format!("tour.{ext}"));
        ok(&[
            &base[..],
            &["--order", "tour", "--out", out.to_str().unwrap()],
        ]
        .concat());
        let v = tour_stats(out.to_str().unwrap());
        assert_eq!(v["pen_up_length"], after["pen_up_length"], "{ext}");
    }
}

#[test]
fn sets_on_a_mesh_and_relaxed_sets_take_the_tour_too() {
    let mesh = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/meshes/bunny.obj");
    let plain = tmp("bunny.ply");
    let toured = tmp("bunny-tour.ply");
    let base = ["generate", "--mesh", mesh, "--count", "3000"];
    ok(&[&base[..], &["--out", plain.to_str().unwrap()]].concat());
    ok(&[
        &base[..],
        &["--order", "tour", "--out", toured.to_str().unwrap()],
    ]
    .concat());
    let (p, t) = (
        tour_stats(plain.to_str().unwrap()),
        tour_stats(toured.to_str().unwrap()),
    );
    assert_eq!(p["dim"], 3);
    assert!(t["pen_up_length"].as_f64().unwrap() < 0.2 * p["pen_up_length"].as_f64().unwrap());
    let gbn = tmp("gbn-tour.csv");
    ok(&[
        "generate",
        "--count",
        "2000",
        "--algorithm",
        "gbn",
        "--iterations",
        "5",
        "--order",
        "tour",
        "--out",
        gbn.to_str().unwrap(),
    ]);
    let g = tour_stats(gbn.to_str().unwrap());
    assert_eq!(g["pen_up_length"], g["tour_pen_up_length"]);
}

#[test]
fn a_page_holds_layers_of_dots_in_millimetres() {
    let ramp = concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets/images/ramp.png");
    let out = tmp("page.svg");
    ok(&[
        "generate",
        "--density",
        ramp,
        "--rmin",
        "0.01",
        "--rmax",
        "0.04",
        "--out",
        out.to_str().unwrap(),
        "--page",
        "a4-landscape",
        "--margin",
        "15",
        "--layers",
        "3",
        "--dot-style",
        "point",
        "--pen-width",
        "0.5",
        "--order",
        "tour",
    ]);
    let svg = text(&std::fs::read(&out).expect("svg"));
    assert!(
        svg.contains("width=\"297mm\" height=\"210mm\""),
        "{}",
        &svg[..300]
    );
    assert_eq!(svg.matches("inkscape:groupmode=\"layer\"").count(), 3);
    assert!(
        svg.contains("inkscape:label=\"1 radius 0.0"),
        "{}",
        &svg[..600]
    );
    assert!(svg.contains("stroke-width=\"0.5\""));
    let dots = svg.matches("<polyline").count();
    assert!(dots > 100, "{dots}");
    // Every dot inside the margins: x in [15, 282], y in [15, 195].
    for line in svg.lines().filter(|l| l.starts_with("<polyline")) {
        let xy: Vec<f64> = line
            .split('"')
            .nth(1)
            .unwrap()
            .split([' ', ','])
            .map(|v| v.parse().unwrap())
            .collect();
        assert!(
            (15.0..=282.0).contains(&xy[0]) && (15.0..=195.0).contains(&xy[1]),
            "{line}"
        );
    }
    for (style, element) in [("circle", "<circle"), ("line", "<path d=\"M")] {
        let o = tmp(&format!("page-{style}.svg"));
        ok(&[
            "generate",
            "--count",
            "300",
            "--out",
            o.to_str().unwrap(),
            "--page",
            "100x100mm",
            "--dot-style",
            style,
        ]);
        let s = text(&std::fs::read(&o).expect("svg"));
        assert_eq!(s.matches(element).count(), 300, "{style}");
    }
}

#[test]
fn bad_pages_and_orders_are_refused_by_name() {
    let out = tmp("never.svg");
    let o = out.to_str().unwrap();
    let base = ["generate", "--count", "100", "--out", o];
    fails_cleanly(&[&base[..], &["--page", "b7"]].concat(), "--page", &out);
    fails_cleanly(
        &[&base[..], &["--page", "a4", "--margin", "110"]].concat(),
        "--margin",
        &out,
    );
    fails_cleanly(
        &[&base[..], &["--page", "a4", "--margin", "-1"]].concat(),
        "--margin",
        &out,
    );
    fails_cleanly(
        &[&base[..], &["--page", "a4", "--pen-width", "0"]].concat(),
        "--pen-width",
        &out,
    );
    fails_cleanly(
        &[&base[..], &["--page", "a4", "--layers", "0"]].concat(),
        "--layers",
        &out,
    );
    fails_cleanly(
        &[&base[..], &["--order", "zigzag"]].concat(),
        "--order",
        &out,
    );
    let o = run(&[&base[..], &["--margin", "5"]].concat());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--page"), "{}", stderr(&o));
    let csv = tmp("never.csv");
    fails_cleanly(
        &["generate", "--count", "0", "--out", csv.to_str().unwrap()],
        "--count",
        &csv,
    );
}
