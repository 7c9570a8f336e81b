//! `generate --classes` (issue 48): a multi-class set with its class column in every format,
//! exact counts, every r_ij checked by `stats --classes`, a class's spectrum and the cross
//! spectrum, the same bytes on 1, 2 and 3 threads, and bad input refused by its flag.

mod common;

use common::{fails_cleanly, run, stderr, text, tmp};

fn ok(args: &[&str]) -> std::process::Output {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

const RADII: &str = "0.03,0.02,0.015";

/// The bytes `generate ARGS --out NAME-T.csv` writes on 1, 2 and 3 threads.
fn on_threads(name: &str, args: &[&str]) -> Vec<Vec<u8>> {
    ["1", "2", "3"]
        .iter()
        .map(|threads| {
            let out = tmp(&format!("{name}-{threads}.csv"));
            let mut full = vec!["generate"];
            full.extend(args);
            full.extend([
                "--threads",
                threads,
                "--out",
                out.to_str().expect("a UTF-8 path"),
            ]);
            ok(&full);
            std::fs::read(&out).expect("the output file")
        })
        .collect()
}

#[test]
fn every_format_holds_the_classes_and_stats_checks_every_radius() {
    let csv = tmp("classes.csv");
    let o = ok(&[
        "generate",
        "--classes",
        RADII,
        "--seed",
        "4",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(stderr(&o).contains("3 classes: class 0:"), "{}", stderr(&o));
    let body = text(&std::fs::read(&csv).unwrap());
    assert!(body.starts_with("x0,x1,class\n"));
    let classes: Vec<u32> = body
        .lines()
        .skip(1)
        .map(|l| l.rsplit(',').next().unwrap().parse().unwrap())
        .collect();
    for c in 0..3 {
        assert!(
            classes.iter().filter(|&&k| k == c).count() > 100,
            "class {c}"
        );
    }
    for (ext, rule) in [("csv", "optimal"), ("json", "optimal"), ("npy", "optimal")] {
        let out = tmp(&format!("classes-st.{ext}"));
        ok(&[
            "generate",
            "--classes",
            RADII,
            "--out",
            out.to_str().unwrap(),
        ]);
        let st = ok(&[
            "stats",
            out.to_str().unwrap(),
            "--classes",
            RADII,
            "--class-rule",
            rule,
            "--json",
        ]);
        let v: serde_json::Value = serde_json::from_slice(&st.stdout).unwrap();
        assert_eq!(v["violations"], 0, "{ext}");
        assert_eq!(v["classes"], 3);
        assert_eq!(v["pairs"].as_array().unwrap().len(), 6);
        // Against radii the set was not made for, the checker finds the pairs.
        let st = ok(&[
            "stats",
            out.to_str().unwrap(),
            "--classes",
            "0.05,0.02,0.015",
            "--json",
        ]);
        let v: serde_json::Value = serde_json::from_slice(&st.stdout).unwrap();
        assert!(v["violations"].as_u64().unwrap() > 0, "{ext}");
    }
    let svg = tmp("classes.svg");
    ok(&[
        "generate",
        "--classes",
        RADII,
        "--out",
        svg.to_str().unwrap(),
    ]);
    let svg = text(&std::fs::read(&svg).unwrap());
    assert!(svg.contains("<g id=\"class0\"") && svg.contains("<g id=\"class2\""));
    let ply = tmp("classes.ply");
    ok(&[
        "generate",
        "--classes",
        RADII,
        "--out",
        ply.to_str().unwrap(),
    ]);
    let head = std::fs::read(&ply).unwrap();
    assert!(String::from_utf8_lossy(&head[..300]).contains("property uint class"));
}

#[test]
fn counts_are_exact_and_threads_change_nothing() {
    let files = on_threads(
        "classes-count",
        &[
            "--classes",
            RADII,
            "--class-count",
            "150,300,600",
            "--class-rule",
            "geometric",
        ],
    );
    assert!(files.windows(2).all(|w| w[0] == w[1]));
    let body = text(&files[0]);
    for (c, want) in [(0, 150), (1, 300), (2, 600)] {
        let got = body
            .lines()
            .skip(1)
            .filter(|l| l.ends_with(&format!(",{c}")))
            .count();
        assert_eq!(got, want, "class {c}");
    }
}

#[test]
fn a_class_and_the_cross_spectrum() {
    let file = tmp("classes-spectrum.csv");
    ok(&[
        "generate",
        "--classes",
        "0.01,0.01",
        "--class-rule",
        "geometric",
        "--out",
        file.to_str().unwrap(),
    ]);
    let o = ok(&[
        "spectrum",
        file.to_str().unwrap(),
        "--class",
        "0,1",
        "--cpu",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // One class of a random split of one Poisson-disk set: about half of white at low
    // frequencies, and the two classes anticorrelated there (cross near -1/2).
    let cross = v["cross_low_band"].as_f64().unwrap();
    assert!((-0.7..-0.3).contains(&cross), "cross {cross}");
    assert_eq!(
        v["radial"].as_array().unwrap().len(),
        v["cross_radial"].as_array().unwrap().len()
    );
}

#[test]
fn bad_input_names_its_flag() {
    let out = tmp("classes-bad.csv");
    let o = out.to_str().unwrap();
    let matrix = tmp("classes-bad-matrix.csv");
    std::fs::write(&matrix, "0.03,0.02\n0.01,0.02\n").unwrap();
    let m = matrix.to_str().unwrap();
    for (args, name) in [
        (vec!["--classes", "0.03,-0.02"], "--classes"),
        (vec!["--classes", "0.03,nan"], "--classes"),
        (vec!["--classes", "0.03,abc"], "--classes"),
        (
            vec!["--classes", "0.03,0.02", "--class-rule", m],
            "symmetric",
        ),
        (
            vec!["--classes", "0.03,0.02", "--class-count", "10"],
            "--class-count",
        ),
        (
            vec!["--classes", "0.03,0.02", "--class-count", "10,0"],
            "--class-count",
        ),
        (
            vec!["--classes", "0.03,0.02", "--class-density", "-"],
            "--class-density",
        ),
        (
            vec!["--classes", "0.03,0.02", "--class-rule", "nope"],
            "--class-rule",
        ),
        (
            vec![
                "--classes",
                "0.00001,0.02",
                "--class-count",
                "100000000000,2",
            ],
            "--class-count",
        ),
        (
            vec!["--classes", "0.03,0.02", "--radius", "0.1"],
            "--classes",
        ),
        (vec!["--classes", "0.6,0.2", "--periodic"], "--periodic"),
        (vec!["--stable", "--radius", "0.02,0.03"], "--stable"),
        (
            vec!["--stable", "--radius", "0.02", "--classes", "0.1"],
            "--stable",
        ),
        (
            vec!["--stable", "--radius", "0.02", "--progressive"],
            "--stable",
        ),
        (
            vec!["--stable", "--radius", "0.02", "--device", "gpu"],
            "--device",
        ),
    ] {
        let mut full = vec!["generate"];
        full.extend(args);
        full.extend(["--out", o]);
        fails_cleanly(&full, name, &out);
    }
}

/// `--periodic` with classes: every r_ij kept across the seams by `stats --classes
/// --periodic`, which finds the seams' close pairs in a set made without it.
#[test]
fn periodic_classes_keep_every_radius_across_the_seams() {
    let mut seen = Vec::new();
    for periodic in [true, false] {
        let out = tmp(&format!("classes-periodic-{periodic}.csv"));
        let o = out.to_str().unwrap();
        let mut args = vec!["generate", "--classes", RADII, "--seed", "6", "--out", o];
        if periodic {
            args.push("--periodic");
        }
        ok(&args);
        let st = ok(&["stats", o, "--classes", RADII, "--periodic", "--json"]);
        let v: serde_json::Value = serde_json::from_slice(&st.stdout).unwrap();
        seen.push(v["violations"].as_u64().unwrap());
    }
    assert_eq!(seen[0], 0, "the periodic set");
    assert!(
        seen[1] > 0,
        "the set without --periodic has close pairs across the seams"
    );
}

/// `--stable`: one class, plain points (no class column), exact at its radius, its density
/// and its count, the same bytes on 1, 2 and 3 threads.
#[test]
fn a_stable_set_is_plain_exact_and_counted() {
    let files = on_threads("stable", &["--stable", "--radius", "0.004"]);
    assert!(files.windows(2).all(|w| w[0] == w[1]));
    assert!(text(&files[0]).starts_with("x0,x1\n"));
    let plain = tmp("stable-1.csv");
    let p = plain.to_str().unwrap();
    let st = ok(&["stats", p, "--radius", "0.004", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&st.stdout).unwrap();
    assert_eq!(v["pairs_closer_than_radius"], 0);
    assert!(v["rho"].as_f64().unwrap() > 0.7, "{v}");
    let field = tmp("stable-field.csv");
    let f = field.to_str().unwrap();
    let density = ["--density", "gradient", "--rmin", "0.01", "--rmax", "0.03"];
    let mut args = vec!["generate", "--stable", "--out", f];
    args.extend(density);
    ok(&args);
    let mut args = vec!["stats", f, "--json"];
    args.extend(density);
    let v: serde_json::Value = serde_json::from_slice(&ok(&args).stdout).unwrap();
    assert_eq!(v["pairs_closer_than_radius"], 0, "{v}");
    let counted = tmp("stable-count.csv");
    ok(&[
        "generate",
        "--stable",
        "--count",
        "700",
        "--out",
        counted.to_str().unwrap(),
    ]);
    let rows = text(&std::fs::read(&counted).unwrap());
    // The header, the run's provenance line, then one row a sample.
    assert_eq!(rows.lines().filter(|l| !l.starts_with('#')).count(), 701);
}

/// `--initial FILE` with `--classes`: the file's class column gives each point's class; the
/// points lead the output, count in their class's count, and every r_ij holds; a file
/// without classes is refused by `--initial`.
#[test]
fn placed_points_of_each_class_lead_the_set() {
    let start = tmp("classes-initial.csv");
    std::fs::write(&start, "x0,x1,class\n0.5,0.5,0\n0.25,0.75,2\n").unwrap();
    let out = tmp("classes-initial-out.csv");
    let o = out.to_str().unwrap();
    let args = [
        "generate",
        "--classes",
        RADII,
        "--class-count",
        "40,80,160",
        "--initial",
        start.to_str().unwrap(),
        "--out",
        o,
    ];
    ok(&args);
    let body = text(&std::fs::read(&out).unwrap());
    let rows: Vec<&str> = body.lines().collect();
    assert_eq!(&rows[1..3], &["0.5,0.5,0", "0.25,0.75,2"]);
    for (c, want) in [(0, 40), (1, 80), (2, 160)] {
        let got = rows[1..]
            .iter()
            .filter(|l| l.ends_with(&format!(",{c}")))
            .count();
        assert_eq!(got, want, "class {c}");
    }
    let st = ok(&["stats", o, "--classes", RADII, "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&st.stdout).unwrap();
    assert_eq!(v["violations"], 0);
    let plain = tmp("classes-initial-plain.csv");
    std::fs::write(&plain, "x0,x1\n0.5,0.25\n").unwrap();
    let mut bad = args;
    bad[6] = plain.to_str().unwrap();
    let failed = tmp("classes-initial-bad.csv");
    bad[8] = failed.to_str().unwrap();
    fails_cleanly(&bad, "--initial", &failed);
}
