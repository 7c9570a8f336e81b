//! `relax`: a point file relaxed to Gaussian blue noise; the same bytes on any thread count;
//! with `--keep-radius`, a set `stats` finds no pair nearer in; bad input is one line.

mod common;

use common::{fails_cleanly, run, stderr, text, tmp};

fn generate(out: &std::path::Path) {
    let o = run(&[
        "generate",
        "--count",
        "1500",
        "--periodic",
        "--seed",
        "9",
        "--out",
        out.to_str().expect("a path"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn a_relaxed_file_keeps_its_radius_and_its_bytes_on_any_thread_count() {
    let input = tmp("start.csv");
    generate(&input);
    let inp = input.to_str().expect("a path");
    let relaxed = |threads: &str, name: &str| {
        let out = tmp(name);
        let o = run(&[
            "relax",
            inp,
            "--periodic",
            "--iterations",
            "30",
            "--keep-radius",
            "0.02",
            "--threads",
            threads,
            "--out",
            out.to_str().expect("a path"),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(
            stderr(&o).starts_with("relaxed 1500 points"),
            "{}",
            stderr(&o)
        );
        std::fs::read(&out).expect("the relaxed file")
    };
    let one = relaxed("1", "one.csv");
    assert_eq!(one, relaxed("2", "two.csv"));
    assert_ne!(one, std::fs::read(&input).expect("the start"));
    let o = run(&[
        "stats",
        tmp("one.csv").to_str().expect("a path"),
        "--radius",
        "0.02",
        "--periodic",
    ]);
    assert!(
        text(&o.stdout).contains("pairs_closer_than_radius: 0"),
        "{}",
        text(&o.stdout)
    );
}

#[test]
fn bad_input_is_one_line_and_no_file() {
    let input = tmp("bad-start.csv");
    generate(&input);
    let inp = input.to_str().expect("a path");
    let out = tmp("never.csv");
    let o = out.to_str().expect("a path");
    fails_cleanly(
        &["relax", inp, "--iterations", "0", "--out", o],
        "--iterations",
        &out,
    );
    fails_cleanly(
        &["relax", inp, "--iterations", "-3", "--out", o],
        "--iterations",
        &out,
    );
    fails_cleanly(
        &["relax", inp, "--sigma", "nan", "--out", o],
        "--sigma",
        &out,
    );
    fails_cleanly(
        &["relax", inp, "--keep-radius", "0.5", "--out", o],
        "--keep-radius",
        &out,
    );
    fails_cleanly(
        &["relax", inp, "--bounds", "0:0.5", "--out", o],
        "outside the bounds",
        &out,
    );
    fails_cleanly(
        &["relax", inp, "--method", "cvt", "--out", o],
        "--method",
        &out,
    );
}

#[test]
fn the_gpu_writes_the_cpus_bytes() {
    let input = tmp("gpu-start.csv");
    generate(&input);
    let inp = input.to_str().expect("a path");
    let relaxed = |device: &str| {
        let out = tmp(&format!("gpu-{device}.csv"));
        let o = run(&[
            "relax",
            inp,
            "--periodic",
            "--iterations",
            "20",
            "--device",
            device,
            "--out",
            out.to_str().expect("a path"),
        ]);
        assert!(o.status.success(), "{device}: {}", stderr(&o));
        std::fs::read(&out).expect("the relaxed file")
    };
    assert_eq!(relaxed("cpu"), relaxed("gpu"));
    // A walled 3D box: the same bytes too.
    let start3 = tmp("gpu-start3.csv");
    let o = run(&[
        "generate",
        "--dim",
        "3",
        "--count",
        "300",
        "--out",
        start3.to_str().expect("a path"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let relaxed3 = |device: &str| {
        let out = tmp(&format!("gpu3-{device}.csv"));
        let o = run(&[
            "relax",
            start3.to_str().expect("a path"),
            "--iterations",
            "10",
            "--device",
            device,
            "--out",
            out.to_str().expect("a path"),
        ]);
        assert!(o.status.success(), "{device}: {}", stderr(&o));
        std::fs::read(&out).expect("the relaxed file")
    };
    assert_eq!(relaxed3("cpu"), relaxed3("gpu"));
}

#[test]
fn generate_gbn_relaxes_the_run_and_keeps_its_radius() {
    let made = |args: &[&str], name: &str| {
        let out = tmp(name);
        let mut all = vec!["generate", "--count", "2000", "--periodic", "--seed", "4"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", out.to_str().expect("a path")]);
        let o = run(&all);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        (std::fs::read(&out).expect("the set"), stderr(&o))
    };
    let (plain, _) = made(&[], "gbn-plain.csv");
    let gbn = ["--algorithm", "gbn", "--iterations", "40", "--keep-radius"];
    let (one, said) = made(&[&gbn[..], &["--threads", "1"]].concat(), "gbn-1.csv");
    let (two, _) = made(&[&gbn[..], &["--threads", "2"]].concat(), "gbn-2.csv");
    let (dev, _) = made(&[&gbn[..], &["--device", "gpu"]].concat(), "gbn-gpu.csv");
    assert_ne!(one, plain, "the relaxed set is the plain one");
    assert_eq!(one, two, "threads changed the bytes");
    assert_eq!(one, dev, "the GPU changed the bytes");
    // "... (radius R), relaxed ... no pair nearer than R": the run's radius, kept.
    let radius = said
        .split("(radius ")
        .nth(1)
        .and_then(|r| r.split(')').next())
        .expect("the summary names the radius");
    assert!(
        said.contains(&format!("no pair nearer than {radius}")),
        "{said}"
    );
    let o = run(&[
        "stats",
        tmp("gbn-1.csv").to_str().expect("a path"),
        "--radius",
        radius,
        "--periodic",
    ]);
    assert!(
        text(&o.stdout).contains("pairs_closer_than_radius: 0"),
        "{}",
        text(&o.stdout)
    );
}

#[test]
fn generate_gbn_refuses_bad_input_naming_the_flag() {
    let out = tmp("gbn-never.csv");
    let o = out.to_str().expect("a path");
    for (args, names) in [
        (
            &[
                "generate",
                "--count",
                "100",
                "--iterations",
                "5",
                "--out",
                o,
            ][..],
            "--iterations",
        ),
        (
            &["generate", "--count", "100", "--keep-radius", "--out", o][..],
            "--keep-radius",
        ),
        (
            &[
                "generate",
                "--count",
                "100",
                "--algorithm",
                "gbn",
                "--iterations",
                "0",
                "--out",
                o,
            ][..],
            "--iterations",
        ),
        (
            &[
                "generate",
                "--count",
                "100",
                "--algorithm",
                "gbn",
                "--shape",
                "ball",
                "--out",
                o,
            ][..],
            "--shape",
        ),
        (
            &[
                "generate",
                "--count",
                "100",
                "--algorithm",
                "gbn",
                "--format",
                "svg",
                "--out",
                o,
            ][..],
            "--format",
        ),
        (
            &[
                "generate",
                "--count",
                "100",
                "--algorithm",
                "nope",
                "--out",
                o,
            ][..],
            "gbn",
        ),
    ] {
        fails_cleanly(args, names, &out);
    }
}

#[test]
fn lloyd_relaxes_a_file_alike_on_any_thread_count_and_refuses_what_it_cannot() {
    let input = tmp("lloyd-start.csv");
    generate(&input);
    let inp = input.to_str().expect("a path");
    let relaxed = |threads: &str| {
        let out = tmp(&format!("lloyd-{threads}.npy"));
        let o = run(&[
            "relax",
            inp,
            "--method",
            "lloyd",
            "--periodic",
            "--iterations",
            "5",
            "--threads",
            threads,
            "--out",
            out.to_str().expect("a path"),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stderr(&o).contains("5 lloyd iterations"), "{}", stderr(&o));
        std::fs::read(&out).expect("the relaxed file")
    };
    assert_eq!(relaxed("1"), relaxed("2"));
    let out = tmp("lloyd-refused.csv");
    let o = out.to_str().expect("a path");
    fails_cleanly(
        &[
            "relax", inp, "--method", "lloyd", "--device", "gpu", "--out", o,
        ],
        "--method lloyd runs on the CPU",
        &out,
    );
    let line = tmp("lloyd-1d.csv");
    std::fs::write(&line, "x\n0.1\n0.5\n0.7\n").expect("a 1D file");
    fails_cleanly(
        &[
            "relax",
            line.to_str().expect("a path"),
            "--method",
            "lloyd",
            "--out",
            o,
        ],
        "--method lloyd relaxes 2 or 3 axes",
        &out,
    );
}

#[test]
fn a_radius_field_relaxes_keeping_its_rule_and_refuses_what_it_cannot() {
    let field = ["--density", "gradient", "--rmin", "0.01", "--rmax", "0.03"];
    let start = tmp("field-start.csv");
    let s = start.to_str().expect("a path");
    let o = run(&[&["generate", "--seed", "2", "--out", s][..], &field[..]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let relaxed = tmp("field-relaxed.csv");
    let r = relaxed.to_str().expect("a path");
    let o = run(&[
        &["relax", s, "--keep-field", "--iterations", "40", "--out", r][..],
        &field[..],
    ]
    .concat());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("no pair nearer than the field's radius"),
        "{}",
        stderr(&o)
    );
    let made = tmp("field-gbn.csv");
    let m = made.to_str().expect("a path");
    let gbn = [
        "generate",
        "--seed",
        "2",
        "--algorithm",
        "gbn",
        "--iterations",
        "40",
        "--keep-radius",
    ];
    let o = run(&[&gbn[..], &field[..], &["--out", m]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    for file in [r, m] {
        let o = run(&[&["stats", file][..], &field[..]].concat());
        let out = text(&o.stdout);
        assert!(out.contains("pairs_closer_than_radius: 0"), "{file}: {out}");
    }
    let out = tmp("field-refused.csv");
    let o = out.to_str().expect("a path");
    fails_cleanly(
        &[&["relax", s, "--device", "gpu", "--out", o][..], &field[..]].concat(),
        "--density",
        &out,
    );
    fails_cleanly(
        &[
            &["relax", s, "--method", "lloyd", "--out", o][..],
            &field[..],
        ]
        .concat(),
        "--method",
        &out,
    );
    fails_cleanly(
        &[
            &["relax", s, "--keep-radius", "0.01", "--out", o][..],
            &field[..],
        ]
        .concat(),
        "--keep-radius",
        &out,
    );
    fails_cleanly(
        &[
            &["generate", "--algorithm", "gbn", "--keep-radius", "0.01"][..],
            &field[..],
            &["--out", o],
        ]
        .concat(),
        "--keep-radius R with --density",
        &out,
    );
    fails_cleanly(
        &[
            "generate",
            "--algorithm",
            "gbn",
            "--count",
            "500",
            "--density",
            "gradient",
            "--rmin",
            "0.01",
            "--rmax",
            "0.03",
            "--out",
            o,
        ],
        "--count",
        &out,
    );
}
