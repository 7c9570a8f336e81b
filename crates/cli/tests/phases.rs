//! `--algorithm phases` and `--device gpu` end to end: the GPU (lavapipe in CI) writes the
//! CPU twin's bytes, `stats` finds no pair under the radius and an exact 2D covering radius,
//! and every bad input is one line naming its flag.

mod common;

use common::*;

fn skip_gpu() -> bool {
    let skip = std::env::var_os("POISSON_LAB_SKIP_GPU").is_some_and(|v| v == "1");
    if skip {
        eprintln!("SKIPPED: POISSON_LAB_SKIP_GPU=1, the GPU run did not happen");
    }
    skip
}

fn generate(extra: &[&str], out: &std::path::Path) {
    let mut args = vec!["generate"];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", out.to_str().expect("a UTF-8 path")]);
    let o = run(&args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
}

#[test]
fn the_gpu_writes_the_cpu_bytes() {
    if skip_gpu() {
        return;
    }
    let cases: [&[&str]; 4] = [
        &["--radius", "0.01", "--seed", "3"],
        &["--radius", "0.02", "--seed", "4", "--periodic"],
        &["--dim", "3", "--radius", "0.08", "--seed", "5"],
        &[
            "--dim",
            "3",
            "--radius",
            "0.07",
            "--seed",
            "6",
            "--periodic",
            "--format",
            "csv",
        ],
    ];
    for (i, case) in cases.iter().enumerate() {
        let (cpu, gpu) = (
            tmp(&format!("phases-cpu-{i}")),
            tmp(&format!("phases-gpu-{i}")),
        );
        let mut on_cpu = case.to_vec();
        on_cpu.extend_from_slice(&["--algorithm", "phases", "--format", "npy"]);
        if case.contains(&"--format") {
            on_cpu.truncate(on_cpu.len() - 2);
        }
        generate(&on_cpu, &cpu);
        let mut on_gpu = case.to_vec();
        on_gpu.extend_from_slice(&["--device", "gpu"]);
        if !case.contains(&"--format") {
            on_gpu.extend_from_slice(&["--format", "npy"]);
        }
        generate(&on_gpu, &gpu);
        assert_eq!(
            std::fs::read(&cpu).unwrap(),
            std::fs::read(&gpu).unwrap(),
            "{case:?}: the GPU's file differs"
        );
    }
}

#[test]
fn stats_finds_the_set_exact_and_maximal() {
    let out = tmp("phases-stats.npy");
    generate(
        &["--algorithm", "phases", "--radius", "0.002", "--seed", "9"],
        &out,
    );
    let o = run(&[
        "stats",
        out.to_str().unwrap(),
        "--radius",
        "0.002",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["pairs_closer_than_radius"], 0, "{v}");
    assert!(v["min_distance"].as_f64().unwrap() >= 0.002, "{v}");
    let cover = v["covering_radius"].as_f64().unwrap();
    assert!(cover <= 0.002, "{v}");
    assert_eq!(v["maximal"], true, "{v}");
    assert!(v["rho"].as_f64().unwrap() >= 0.75, "{v}");
}

#[test]
fn bad_input_names_its_flag() {
    let out = tmp("phases-bad.npy");
    let o = out.to_str().unwrap();
    let bad: [(&[&str], &str); 6] = [
        (
            &["--algorithm", "phases", "--dim", "4", "--radius", "0.3"],
            "--algorithm",
        ),
        (
            &[
                "--algorithm",
                "phases",
                "--shape",
                "ball",
                "--radius",
                "0.1",
            ],
            "--algorithm",
        ),
        (
            &["--algorithm", "phases", "--radius", "0.4", "--periodic"],
            "--periodic",
        ),
        (&["--algorithm", "phases", "--radius", "1e-7"], "--radius"),
        (&["--algorithm", "phases", "--count", "100"], "phases"),
        (
            &[
                "--device",
                "gpu",
                "--algorithm",
                "bridson",
                "--radius",
                "0.1",
            ],
            "--device",
        ),
    ];
    for (args, name) in bad {
        let mut all = vec!["generate"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", o]);
        fails_cleanly(&all, name, &out);
    }
}

#[test]
fn gpu_errors_name_the_device() {
    let out = tmp("phases-gpu-bad.npy");
    let o = out.to_str().unwrap();
    fails_cleanly(
        &[
            "generate",
            "--device",
            "gpu",
            "--adapter",
            "no-such-adapter",
            "--radius",
            "0.1",
            "--out",
            o,
        ],
        "--device gpu --adapter",
        &out,
    );
    fails_cleanly(
        &[
            "generate", "--device", "gpu", "--radius", "0.1", "--format", "svg", "--out", o,
        ],
        "--device",
        &out,
    );
    if skip_gpu() {
        return;
    }
    // A grid past the adapter's storage buffers (lavapipe's are 2 GiB at most).
    fails_cleanly(
        &[
            "generate",
            "--device",
            "gpu",
            "--radius",
            "0.00005",
            "--memory-mib",
            "65536",
            "--out",
            o,
        ],
        "--device gpu",
        &out,
    );
}
