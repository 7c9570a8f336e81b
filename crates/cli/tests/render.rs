//! `render`, `demo` and `bench-gpu` end to end on the software adapter (lavapipe in CI).

mod common;

use common::*;

#[test]
fn render_writes_the_pngs() {
    let (out, spec, radial) = (tmp("s.png"), tmp("spec.png"), tmp("radial.png"));
    let o = run(&[
        "render",
        "--radius",
        "0.03",
        "--periodic",
        "--size",
        "300x200",
        "--style",
        "disks",
        "--grid",
        "--out",
        out.to_str().unwrap(),
        "--spectrum",
        spec.to_str().unwrap(),
        "--radial",
        radial.to_str().unwrap(),
        "--sets",
        "2",
        "--frequencies",
        "32",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(
        image::open(&out).unwrap().to_rgba8().dimensions(),
        (300, 200)
    );
    assert_eq!(
        image::open(&spec).unwrap().to_rgba8().dimensions(),
        (32, 32)
    );
    assert_eq!(
        image::open(&radial).unwrap().to_rgba8().dimensions(),
        (640, 320)
    );
    assert!(text(&o.stderr).contains("spectrum of 2 set(s)"));
}

#[test]
fn render_reads_an_input_file_in_3d() {
    let csv = tmp("in.csv");
    let o = run(&[
        "generate",
        "--dim",
        "3",
        "--radius",
        "0.1",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let png = tmp("in.png");
    let o = run(&[
        "render",
        "--input",
        csv.to_str().unwrap(),
        "--axes",
        "2,0",
        "--size",
        "64x64",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(png.exists());
}

#[test]
fn demo_matches_the_seed_counts() {
    let dir = tmp("demo");
    let o = run(&["demo", "--out", dir.to_str().unwrap(), "--size", "128x128"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    // The seed report's counts: 9832, 12480, 19607, 24900 (within 3%).
    for (line, want) in out.lines().zip([9832.0, 12480.0, 19607.0, 24900.0]) {
        let n: f64 = line
            .split(": ")
            .nth(1)
            .and_then(|s| s.split(' ').next())
            .and_then(|s| s.parse().ok())
            .expect(line);
        assert!((n / want - 1.0).abs() < 0.03, "{line}");
    }
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 4);
}

#[test]
fn bench_gpu_prints_its_table() {
    let o = run(&[
        "bench-gpu",
        "--points",
        "200",
        "--frequencies",
        "16",
        "--reps",
        "1",
        "--render-points",
        "2000",
        "--render-size",
        "64x64",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("| 200 | 16x16 |"), "{out}");
    assert!(out.contains("points to PNG:"), "{out}");
}

#[test]
fn bad_render_input_is_one_clear_line() {
    let missing_dir = tmp("none/x.png");
    let bad = missing_dir.to_str().unwrap();
    let ok = tmp("ok.png");
    let okp = ok.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (
            &["render", "--radius", "0.1", "--size", "0x5", "--out", okp],
            "--size",
        ),
        (
            &["render", "--radius", "0.1", "--size", "big", "--out", okp],
            "--size",
        ),
        (
            &[
                "render", "--radius", "0.1", "--dim", "3", "--axes", "1,1", "--out", okp,
            ],
            "--axes",
        ),
        (
            &["render", "--radius", "0.1", "--axes", "0,5", "--out", okp],
            "--axes",
        ),
        (
            &["render", "--input", "/no/such.csv", "--out", okp],
            "--input",
        ),
        (&["render", "--radius", "0.1", "--out", bad], "--out"),
        (
            &[
                "render",
                "--radius",
                "0.1",
                "--adapter",
                "no-such-gpu",
                "--out",
                okp,
            ],
            "--adapter",
        ),
        (
            &[
                "render", "--radius", "0.1", "--style", "blobs", "--out", okp,
            ],
            "--style",
        ),
        (
            &["render", "--radius", "0.1", "--theme", "pink", "--out", okp],
            "--theme",
        ),
        (
            &[
                "render",
                "--radius",
                "0.1",
                "--out",
                okp,
                "--spectrum",
                okp,
                "--frequencies",
                "7",
            ],
            "--frequencies",
        ),
    ];
    for (args, name) in cases {
        let o = run(args);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(name), "{args:?} should name {name}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    assert!(!missing_dir.exists());
}

#[test]
fn a_headless_render_without_a_session_prints_only_its_summary() {
    // No XDG_RUNTIME_DIR (a CI runner, a cron job): Mesa's two "XDG_RUNTIME_DIR is invalid"
    // lines stay out of the output (issue 51).
    let out = tmp("quiet.png");
    let o = bin()
        .args(["render", "--radius", "0.05", "--size", "64x64", "--out"])
        .arg(&out)
        .env_remove("XDG_RUNTIME_DIR")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 2, "{err}");
    assert!(
        lines[0].starts_with("generated ") && lines[1].starts_with("rendered "),
        "{err}"
    );
}
