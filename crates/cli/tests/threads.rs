//! `--threads` and streamed output: any thread count gives the same file, a file written as
//! the tiles finish is byte for byte the set written at once, `stats` measures a .npy over
//! its memory budget in bands with the same results, and bad values are one line.

mod common;

use common::{run, stderr, text, tmp};

/// A tiled run: tiles of 64 expected samples are 13 radii wide, so r = 0.01 makes 7 x 7.
const RUN: &[&str] = &[
    "generate",
    "--radius",
    "0.01",
    "--tile-size",
    "64",
    "--seed",
    "5",
];

fn generate(extra: &[&str]) -> Vec<u8> {
    let args: Vec<&str> = RUN.iter().chain(extra).copied().collect();
    let o = run(&args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o.stdout
}

#[test]
fn every_thread_count_writes_the_same_set() {
    let one = generate(&["--threads", "1"]);
    assert!(one.len() > 100_000, "{} bytes", one.len());
    for t in ["2", "3", "8", "0"] {
        assert!(one == generate(&["--threads", t]), "--threads {t} differs");
    }
    // Periodic and the surface variant too.
    let periodic = generate(&["--threads", "1", "--periodic", "--algorithm", "surface"]);
    assert!(periodic == generate(&["--threads", "2", "--periodic", "--algorithm", "surface"]));
    assert!(periodic != one);
}

#[test]
fn a_streamed_file_is_the_set_written_at_once() {
    for format in ["csv", "json", "npy"] {
        let path = tmp(&format!("streamed.{format}"));
        let o = run(&[RUN, &["--out", path.to_str().unwrap(), "--threads", "2"]].concat());
        assert!(o.status.success(), "{format}: {}", stderr(&o));
        assert!(stderr(&o).starts_with("generated "), "{}", stderr(&o));
        let at_once = generate(&["--format", format, "--threads", "1"]);
        assert!(std::fs::read(&path).unwrap() == at_once, "{format} differs");
    }
}

#[test]
fn stats_in_bands_match_stats_read_whole() {
    let path = tmp("bands.npy");
    let file = path.to_str().expect("path");
    let o = run(&[RUN, &["--out", file]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let stats = |extra: &[&str]| {
        let args = [&["stats", file, "--radius", "0.01", "--json"], extra].concat();
        let o = run(&args);
        assert!(o.status.success(), "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        (o.stdout, err)
    };
    let (whole, quiet) = stats(&[]);
    assert!(quiet.is_empty(), "{quiet}");
    // About 7,000 points at 216 bytes each: 1 MiB makes two bands.
    let (banded, said) = stats(&["--memory-mib", "1"]);
    assert!(said.starts_with("measured in 2 bands"), "{said}");
    assert_eq!(text(&banded), text(&whole));
    // What bands cannot measure is refused, naming the flag; read whole it is measured.
    let o = run(&[
        "stats",
        file,
        "--radius",
        "0.01",
        "--periodic",
        "--memory-mib",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).starts_with("error: --periodic cannot be measured in bands"),
        "{}",
        stderr(&o)
    );
    assert!(
        run(&["stats", file, "--radius", "0.01", "--periodic"])
            .status
            .success()
    );
}

#[test]
fn bad_thread_and_tile_values_are_one_line() {
    let out = tmp("never.csv");
    let cases: &[(&[&str], &str)] = &[
        (&["--tile-size", "0"], "--tile-size"),
        (&["--threads", "many"], "--threads"),
    ];
    for (extra, name) in cases {
        let args: Vec<&str> = [
            "generate",
            "--radius",
            "0.01",
            "--out",
            out.to_str().unwrap(),
        ]
        .iter()
        .chain(extra.iter())
        .copied()
        .collect();
        let o = run(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.starts_with("error:") && err.contains(name),
            "{args:?}: {err}"
        );
    }
    assert!(!out.exists());
    // A radius whose rows of tiles would not fit is refused before any work, streamed too.
    let o = run(&[
        "generate",
        "--radius",
        "1e-9",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("--radius"), "{}", stderr(&o));
    assert!(!out.exists());
}

#[test]
fn bench_takes_threads() {
    let o = run(&[
        "bench",
        "--radius",
        "0.01",
        "--threads",
        "2",
        "--reps",
        "1",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(v["samples"].as_u64().unwrap() > 5000, "{v}");
}
