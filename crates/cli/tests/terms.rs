//! Sets on the user's terms through the CLI: `--count`, `--progressive`, `--initial`,
//! per-axis `--radius`, and every bad input as one line with no file written.

mod common;

use common::{fails_cleanly, run, stderr, text, tmp};

fn ok(args: &[&str]) -> std::process::Output {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

/// Rows of a CSV set, as numbers.
fn rows(bytes: &[u8]) -> Vec<Vec<f64>> {
    text(bytes)
        .lines()
        .skip(1)
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect()
}

fn stats_json(file: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["stats", file, "--json", "--probes", "1000"];
    args.extend_from_slice(extra);
    serde_json::from_slice(&ok(&args).stdout).expect("json")
}

#[test]
fn count_gives_exactly_n_and_reports_the_radius() {
    for (dim, n, shape) in [
        ("1", "9", "box"),
        ("2", "1", "box"),
        ("2", "2500", "ball"),
        ("3", "800", "box"),
    ] {
        let o = ok(&["generate", "--dim", dim, "--count", n, "--shape", shape]);
        assert_eq!(
            rows(&o.stdout).len(),
            n.parse::<usize>().expect("n"),
            "{dim}D {n}"
        );
        let err = stderr(&o);
        assert!(err.contains("radius achieved"), "{err}");
    }
    let out = tmp("count.npy");
    let out = out.to_str().expect("path");
    let o = ok(&["generate", "--count", "5000", "--out", out]);
    let r: f64 = stderr(&o)
        .split("radius achieved ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|t| t.parse().ok())
        .expect("the radius in the summary");
    let s = stats_json(out, &["--radius", &r.to_string()]);
    assert_eq!(s["count"], 5000);
    assert_eq!(s["pairs_closer_than_radius"], 0);
    assert!(s["rho"].as_f64().expect("rho") >= 0.75, "{s}");
    // bench reports the radius as a key.
    let b: serde_json::Value =
        serde_json::from_slice(&ok(&["bench", "--count", "2000", "--reps", "1", "--json"]).stdout)
            .expect("json");
    assert_eq!(b["samples"], 2000);
    assert!(b["radius"].as_f64().expect("radius") > 0.0);
}

#[test]
fn progressive_prefixes_spread_over_the_domain() {
    let o = ok(&["generate", "--count", "4000", "--progressive"]);
    let pts = rows(&o.stdout);
    assert_eq!(pts.len(), 4000);
    let quarter = &pts[..1000];
    let (mut lo, mut hi) = ([1.0f64; 2], [0.0f64; 2]);
    for p in quarter {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    assert!(lo[0] < 0.05 && lo[1] < 0.05 && hi[0] > 0.95 && hi[1] > 0.95);
    let path = tmp("quarter.csv");
    let csv: String = std::iter::once("x0,x1".to_string())
        .chain(quarter.iter().map(|p| format!("{},{}", p[0], p[1])))
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&path, csv).expect("write");
    let path = path.to_str().expect("path");
    let d = stats_json(path, &["--radius", "0.01"])["min_distance"]
        .as_f64()
        .expect("d");
    // rho of the quarter at its own minimum distance.
    let s = stats_json(path, &["--radius", &d.to_string()]);
    assert!(s["rho"].as_f64().expect("rho") >= 0.6, "{s}");
}

#[test]
fn initial_points_come_first_unchanged() {
    let init = tmp("initial.csv");
    // The third is closer than r to the second: kept, with a warning.
    std::fs::write(
        &init,
        "x,y\n0.25,0.5\n0.75,0.5\n0.755,0.5\n0.1234567890123,0.9\n",
    )
    .expect("write");
    let init = init.to_str().expect("path");
    for algo in ["bridson", "surface", "dart", "maximal"] {
        let o = ok(&[
            "generate",
            "--radius",
            "0.05",
            "--initial",
            init,
            "--algorithm",
            algo,
        ]);
        let out = text(&o.stdout);
        let lines: Vec<&str> = out
            .lines()
            .filter(|l| !l.starts_with('#'))
            .skip(1)
            .take(4)
            .collect();
        let want = ["0.25,0.5", "0.75,0.5", "0.755,0.5", "0.1234567890123,0.9"];
        assert_eq!(lines, want, "{algo}");
        assert!(stderr(&o).contains("warning: 1 pair"), "{}", stderr(&o));
        let pts = rows(&o.stdout);
        for (i, p) in pts.iter().enumerate().skip(4) {
            for q in &pts[..i] {
                let d = ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
                assert!(d >= 0.05, "{algo}: {p:?} {q:?} at {d}");
            }
        }
    }
}

#[test]
fn per_axis_radii_in_generate_and_stats() {
    let out = tmp("aniso.csv");
    let out = out.to_str().expect("path");
    ok(&["generate", "--radius", "0.01,0.04", "--out", out]);
    let s = stats_json(out, &["--radius", "0.01,0.04"]);
    assert_eq!(s["pairs_closer_than_radius"], 0, "{s}");
    assert!(s["min_distance"].as_f64().expect("d") >= 1.0, "{s}");
    let rho = s["rho"].as_f64().expect("rho");
    assert!((0.6..1.0).contains(&rho), "{s}");
    // Measured with one radius, the set breaks the smaller one's rule nowhere but is far
    // from the larger one's.
    let iso = stats_json(out, &["--radius", "0.04"]);
    assert!(
        iso["pairs_closer_than_radius"].as_u64().expect("pairs") > 100,
        "{iso}"
    );
    let png = tmp("aniso.png");
    ok(&[
        "render",
        "--radius",
        "0.01,0.04",
        "--size",
        "64x64",
        "--out",
        png.to_str().expect("path"),
    ]);
    assert!(png.exists());
}

#[test]
fn bad_terms_are_one_line_and_no_file() {
    let outside = tmp("outside.csv");
    std::fs::write(&outside, "x,y\n0.5,0.5\n1.5,0.5\n").expect("write");
    let garbage = tmp("garbage.csv");
    std::fs::write(&garbage, "this is not, a point file\n1,2,3\n").expect("write");
    let (outside, garbage) = (
        outside.to_str().expect("path"),
        garbage.to_str().expect("path"),
    );
    let out = tmp("never.csv");
    let cases: &[(&[&str], &str)] = &[
        (&["--count", "0"], "--count"),
        (&["--count", "-5"], "--count"),
        (&["--count", "10", "--radius", "0.1"], "--radius"),
        (&["--radius", "0,0.1"], "--radius"),
        (&["--radius", "-0.1,0.1"], "--radius"),
        (&["--radius", "0.1,0.1,0.1"], "--radius"),
        (&["--radius", "0.1,x"], "--radius"),
        (
            &["--radius", "0.05", "--initial", "/no/such.csv"],
            "--initial",
        ),
        (&["--radius", "0.05", "--initial", garbage], "--initial"),
        (&["--radius", "0.05", "--initial", outside], "--initial"),
        (
            &["--radius", "0.05", "--initial", outside, "--dim", "3"],
            "--initial",
        ),
        (
            &[
                "--count",
                "1000000000",
                "--bounds=0:1e-6",
                "--memory-mib",
                "1",
            ],
            "--count",
        ),
    ];
    for (extra, name) in cases {
        let args: Vec<&str> = ["generate", "--out", out.to_str().expect("path")]
            .iter()
            .chain(extra.iter())
            .copied()
            .collect();
        fails_cleanly(&args, name, &out);
    }
}

#[test]
fn polygons_from_geojson() {
    let asset = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/polygons/outline.geojson"
    );
    let out = tmp("poly.csv");
    let out = out.to_str().expect("path");
    ok(&[
        "generate",
        "--radius",
        "0.02",
        "--polygon",
        asset,
        "--out",
        out,
    ]);
    let s = stats_json(
        out,
        &["--radius", "0.02", "--shape", "polygon", "--polygon", asset],
    );
    assert_eq!(s["pairs_closer_than_radius"], 0, "{s}");
    assert!(s["uncovered_fraction"].as_f64().expect("u") < 0.02, "{s}");
    assert!(
        s["covering_radius"]
            .as_f64()
            .expect("exact covering radius")
            > 0.02,
        "{s}"
    );
    let pts = rows(&std::fs::read(out).expect("read"));
    assert!(pts.iter().any(|p| p[0] > 0.85), "the island has samples");
    // Maximal mode fills the polygon to its edges: exactly maximal.
    ok(&[
        "generate",
        "--radius",
        "0.03",
        "--polygon",
        asset,
        "--algorithm",
        "maximal",
        "--out",
        out,
    ]);
    let s = stats_json(out, &["--radius", "0.03", "--polygon", asset]);
    assert_eq!(s["maximal"], true, "{s}");
    let bad = tmp("bad.geojson");
    std::fs::write(
        &bad,
        r#"{"type":"Polygon","coordinates":[[[0,0],[1,1],[2,2],[0,0]]]}"#,
    )
    .expect("write");
    let broken = tmp("broken.geojson");
    std::fs::write(&broken, "{\"type\":").expect("write");
    let never = tmp("never-poly.csv");
    for file in [
        bad.to_str().expect("p"),
        broken.to_str().expect("p"),
        "/no/such.geojson",
    ] {
        let args = ["generate", "--radius", "0.02", "--polygon", file, "--out"];
        let mut args = args.to_vec();
        args.push(never.to_str().expect("path"));
        fails_cleanly(&args, "--polygon", &never);
    }
    let args = [
        "generate", "--radius", "0.02", "--shape", "polygon", "--out",
    ];
    let mut args = args.to_vec();
    args.push(never.to_str().expect("path"));
    fails_cleanly(&args, "--polygon", &never);
}
