//! `poisson-lab spectrum` end to end: the JSON schema, the files of `--out`, a point file as
//! input, and every bad input as one line naming the parameter.

mod common;

use common::*;

#[test]
fn json_has_every_key_and_equal_lengths() {
    let o = run(&[
        "spectrum",
        "--radius",
        "0.02",
        "--periodic",
        "--sets",
        "2",
        "--json",
        "--cpu",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = text(&o.stdout);
    assert_eq!(out.lines().count(), 1, "exactly one JSON object: {out}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    for key in [
        "n",
        "sets",
        "frequencies",
        "radial",
        "anisotropy_db",
        "effective_nyquist",
        "oscillation",
    ] {
        assert!(v.get(key).is_some(), "missing {key}: {out}");
    }
    let len = |k: &str| v[k].as_array().map(Vec::len);
    assert_eq!(len("frequencies"), len("radial"));
    assert_eq!(len("frequencies"), len("anisotropy_db"));
    assert_eq!(v["sets"], 2);
    // The range reaches 2/r: at least 100 cycles per unit length at r = 0.02.
    let top = v["frequencies"]
        .as_array()
        .and_then(|a| a.last())
        .and_then(serde_json::Value::as_f64)
        .expect("a frequency");
    assert!(top >= 95.0, "{top}");
}

#[test]
fn a_file_on_the_gpu_writes_the_three_outputs() {
    let set = tmp("disk.csv");
    let o = run(&[
        "generate",
        "--radius",
        "0.01",
        "--shape",
        "ball",
        "--out",
        set.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let dir = tmp("spectrum-out");
    let o = run(&[
        "spectrum",
        set.to_str().unwrap(),
        "--shape",
        "ball",
        "--radius",
        "0.01",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = text(&o.stdout);
    assert!(summary.contains("Hann-windowed"), "{summary}");
    let low: f64 = summary
        .lines()
        .find_map(|l| l.strip_prefix("low band (0.03/r to 0.3/r): "))
        .and_then(|v| v.trim().parse().ok())
        .expect("a low band line");
    assert!(
        low < 0.2,
        "a disk's set must show the blue-noise hole: {low}"
    );
    for f in ["spectrum.png", "radial.png"] {
        image::open(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
    let csv = std::fs::read_to_string(dir.join("radial.csv")).expect("radial.csv");
    assert!(csv.starts_with("frequency,radial,anisotropy_db\n"));
    assert!(csv.lines().count() > 50);
}

#[test]
fn bad_input_is_one_line_naming_the_parameter() {
    let empty = tmp("empty.csv");
    std::fs::write(&empty, "x0,x1\n").unwrap();
    let one = tmp("one.csv");
    std::fs::write(&one, "x0,x1\n0.5,0.5\n").unwrap();
    let freq = |k: &'static str| -> Vec<&'static str> {
        vec!["spectrum", "--radius", "0.05", "--frequencies", k, "--cpu"]
    };
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["spectrum", empty.to_str().unwrap(), "--cpu"], "points"),
        (vec!["spectrum", one.to_str().unwrap(), "--cpu"], "points"),
        (freq("33"), "--frequencies"),
        (freq("0"), "--frequencies"),
        (freq("8192"), "--frequencies"),
        (
            vec!["spectrum", "--radius", "0.05", "--sets", "0", "--cpu"],
            "--sets",
        ),
    ];
    for (args, want) in cases {
        let o = run(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("error: ") && err.contains(want),
            "{args:?}: {err}"
        );
        assert!(o.stdout.is_empty());
    }
}
