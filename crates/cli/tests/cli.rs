//! The `poisson-lab` binary end to end: every format, the summaries, and every bad input.

mod common;

use common::*;
use poisson_io::{Format, read};

#[test]
fn generate_every_format_round_trips() {
    for (ext, fmt) in [
        ("csv", Format::Csv),
        ("json", Format::Json),
        ("npy", Format::Npy),
    ] {
        let out = tmp(&format!("set.{ext}"));
        let o = run(&[
            "generate",
            "--dim",
            "3",
            "--radius",
            "0.1",
            "--seed",
            "5",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let set = read(&std::fs::read(&out).unwrap(), Some(fmt)).unwrap();
        assert_eq!(set.dim, 3);
        let summary = stderr(&o);
        assert!(
            summary.starts_with(&format!("generated {} samples in ", set.len())),
            "{summary}"
        );
        assert!(
            summary.contains("samples/s") && summary.contains("rho = 0."),
            "{summary}"
        );
        assert!(poisson_measure::min_distance(&set.coords, 3, None).unwrap() >= 0.1);
    }
}

#[test]
fn generate_to_stdout_is_csv_with_header() {
    let o = run(&[
        "generate",
        "--radius",
        "0.2",
        "--bounds=-2:3,0:1",
        "--shape",
        "ball",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(text.lines().next(), Some("x0,x1"));
    let set = read(text.as_bytes(), Some(Format::Csv)).unwrap();
    // The ball inscribed in [-2,3]x[0,1]: centre (0.5, 0.5), radius 0.5.
    assert!(
        set.iter()
            .all(|p| (p[0] - 0.5).powi(2) + (p[1] - 0.5).powi(2) < 0.25)
    );
}

#[test]
fn generate_is_deterministic_and_periodic_works() {
    let a = run(&[
        "generate",
        "--radius",
        "0.05",
        "--seed",
        "9",
        "--periodic",
        "--algorithm",
        "surface",
    ]);
    let b = run(&[
        "generate",
        "--radius",
        "0.05",
        "--seed",
        "9",
        "--periodic",
        "--algorithm",
        "surface",
    ]);
    assert!(a.status.success());
    assert_eq!(a.stdout, b.stdout);
}

#[test]
fn stats_reports_close_pairs() {
    let out = tmp("stats.csv");
    let o = run(&[
        "generate",
        "--radius",
        "0.05",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let o = run(&[
        "stats",
        out.to_str().unwrap(),
        "--radius",
        "0.05",
        "--probes",
        "20000",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("pairs_closer_than_radius: 0"), "{text}");
    let o = run(&[
        "stats",
        out.to_str().unwrap(),
        "--radius",
        "0.2",
        "--json",
        "--probes",
        "1000",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v["pairs_closer_than_radius"].as_u64().unwrap() > 0);
    assert!(v["min_distance"].as_f64().unwrap() >= 0.05);
    assert!(v["uncovered_fraction"].as_f64().unwrap() < 0.05);
}

#[test]
fn bench_json_is_one_object_with_the_keys() {
    let o = run(&["bench", "--radius", "0.02", "--reps", "3", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert_eq!(text.trim().lines().count(), 1);
    let v: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    let obj = v.as_object().unwrap();
    let mut keys: Vec<&str> = obj.keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(keys, ["median_s", "rho", "samples", "samples_per_s"]);
    assert!(v["samples"].as_u64().unwrap() > 1000);
    assert!(v["rho"].as_f64().unwrap() > 0.6);
}

#[test]
fn bad_input_is_one_line_naming_the_parameter() {
    let missing = tmp("never/there.csv");
    let bad_out = missing.to_str().unwrap().to_string();
    let cases: &[(&[&str], &str)] = &[
        (&["generate", "--radius", "-1"], "--radius"),
        (&["generate", "--radius", "nan"], "--radius"),
        (&["generate", "--radius", "inf"], "--radius"),
        (&["generate", "--radius", "0"], "--radius"),
        (&["generate", "--radius", "0.1", "--dim", "0"], "--dim"),
        (&["generate", "--radius", "0.1", "--dim", "13"], "--dim"),
        (&["generate", "--radius", "0.1", "--k", "0"], "--k"),
        (&["generate", "--radius", "1e-9"], "--radius"),
        (&["generate", "--radius", "1e-200"], "--radius"),
        (&["generate", "--radius", "1e200"], "--radius"),
        (
            &["generate", "--radius", "1", "--bounds=1e15:1.0001e15"],
            "--radius",
        ),
        (
            &["generate", "--radius", "1", "--bounds=0:1e200"],
            "--bounds",
        ),
        (
            &[
                "generate",
                "--radius",
                "0.5",
                "--dim",
                "5",
                "--algorithm",
                "maximal",
            ],
            "--algorithm",
        ),
        (
            &["stats", "/no/such/file.csv", "--radius", "1e-300"],
            "--radius",
        ),
        (
            &["generate", "--radius", "0.1", "--bounds", "0:1,0:1,0:1"],
            "--bounds",
        ),
        (
            &["generate", "--radius", "0.1", "--bounds", "1:0"],
            "--bounds",
        ),
        (
            &["generate", "--radius", "0.1", "--bounds", "a:b"],
            "--bounds",
        ),
        (
            &[
                "generate",
                "--radius",
                "0.1",
                "--shape",
                "ball",
                "--periodic",
            ],
            "--periodic",
        ),
        (
            &["generate", "--radius", "0.1", "--algorithm", "magic"],
            "--algorithm",
        ),
        (
            &["generate", "--radius", "0.1", "--format", "xml"],
            "--format",
        ),
        (&["generate", "--radius", "0.1", "--out", &bad_out], "--out"),
        (&["generate"], "--radius"),
        (
            &["stats", "/no/such/file.csv", "--radius", "0.1"],
            "/no/such/file.csv",
        ),
        (
            &["stats", "/no/such/file.csv", "--radius", "-3"],
            "--radius",
        ),
        (&["bench", "--radius", "0.1", "--reps", "0"], "--reps"),
        // The value typed, the flag's own name, and clap's suggestion (issue 51).
        (&["generate", "--radius", "nan"], "'nan'"),
        (&["generate", "--radius", "0.1", "--k", "-3"], "--k"),
        (&["generate", "--radius", "0.1", "--k", "-3"], "'-3'"),
        (&["generate", "--radius", "0.1", "--seed", "-1"], "--seed"),
        (&["generate", "--radius", "0.1", "--sed", "3"], "'--seed'"),
        (&["noise", "--out", "m.tif"], ".exr"),
    ];
    for (args, name) in cases {
        let o = run(args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("error:"), "{args:?}: {err}");
        assert!(err.contains(name), "{args:?} should name {name}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    assert!(!missing.exists());
}

#[test]
fn failed_run_leaves_no_file() {
    let out = tmp("nothing.csv");
    let o = run(&[
        "generate",
        "--radius",
        "1e-9",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(!out.exists());
    let dir = out.parent().unwrap();
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn stats_reads_a_foreign_npy() {
    // A NumPy file as numpy.save writes it (version 1.0, '<f8', shape (3, 2)).
    let dict = "{'descr': '<f8', 'fortran_order': False, 'shape': (3, 2), }";
    let mut header = dict.to_string();
    while !(10 + header.len() + 1).is_multiple_of(64) {
        header.push(' ');
    }
    header.push('\n');
    let mut bytes = b"\x93NUMPY\x01\x00".to_vec();
    bytes.extend((header.len() as u16).to_le_bytes());
    bytes.extend(header.as_bytes());
    for x in [0.1f64, 0.1, 0.5, 0.5, 0.9, 0.1] {
        bytes.extend(x.to_le_bytes());
    }
    let path = tmp("foreign.npy");
    std::fs::write(&path, bytes).unwrap();
    let o = run(&[
        "stats",
        path.to_str().unwrap(),
        "--radius",
        "0.6",
        "--json",
        "--probes",
        "100",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["count"], 3);
    assert_eq!(v["pairs_closer_than_radius"], 2);
    assert!((v["min_distance"].as_f64().unwrap() - 0.32f64.sqrt()).abs() < 1e-12);
}

/// A reader that stops reading (`| head -1`) ends the run quietly: exit 0, nothing on stderr.
#[test]
fn a_closed_pipe_ends_the_run_quietly() {
    use std::io::BufRead;
    for format in ["svg", "csv"] {
        let mut child = bin()
            .args(["generate", "--radius", "0.002", "--format", format])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let mut first = String::new();
        let stdout = child.stdout.take().unwrap();
        std::io::BufReader::new(stdout)
            .read_line(&mut first)
            .unwrap();
        assert!(!first.is_empty());
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{format}: {}", stderr(&o));
        assert_eq!(stderr(&o), "", "{format}");
    }
}
