//! `trace` and `trace-study` end to end: the effect analysis, renders on the software adapter
//! and the CPU twin, and bad scenes.

mod common;

use common::*;

#[test]
fn explain_json_is_one_object_per_scene() {
    for (scene, effects, dim) in [
        ("pinhole", vec!["antialiasing"], 2),
        ("focus", vec!["antialiasing", "depth_of_field"], 4),
        ("motion", vec!["antialiasing", "motion_blur"], 3),
        (
            "everything",
            vec![
                "antialiasing",
                "depth_of_field",
                "motion_blur",
                "area_light",
            ],
            7,
        ),
    ] {
        let o = run(&["trace", scene, "--explain", "--json"]);
        assert!(o.status.success());
        let text = String::from_utf8_lossy(&o.stdout);
        assert_eq!(text.trim().lines().count(), 1, "{text}");
        let v: serde_json::Value = serde_json::from_str(text.trim()).expect("JSON");
        let keys: Vec<&str> = v
            .as_object()
            .expect("object")
            .keys()
            .map(String::as_str)
            .collect();
        assert_eq!(keys, ["effects", "sample_dim"]);
        assert_eq!(v["sample_dim"], dim, "{scene}");
        let got: Vec<&str> = v["effects"]
            .as_array()
            .expect("list")
            .iter()
            .map(|e| e.as_str().expect("name"))
            .collect();
        assert_eq!(got, effects, "{scene}");
    }
}

#[test]
fn trace_renders_on_the_gpu_and_the_cpu_twin() {
    for (extra, name) in [(None, "gpu.png"), (Some("--cpu"), "cpu.png")] {
        let out = tmp(name);
        let mut args = vec![
            "trace",
            "everything",
            "--spp",
            "4",
            "--size",
            "40x30",
            "--sampler",
            "padded",
            "--out",
            out.to_str().expect("utf-8"),
        ];
        args.extend(extra);
        let o = run(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let img = image::open(&out).expect("a PNG");
        assert_eq!((img.width(), img.height()), (40, 30));
    }
}

#[test]
fn bad_scenes_and_options_are_one_line_errors() {
    let bad = tmp("bad.ron");
    std::fs::write(
        &bad,
        "Scene(\n  camera: (position: (0.0, 1.0, -4.0), look_at: (0.0, 0.0, 0.0), aperture: -1.0),\n  spheres: [(center: (0.0, 0.5, 0.0), radius: 0.5, albedo: (0.5, 0.5, 0.5))],\n)",
    )
    .expect("write");
    let nan = tmp("nan.ron");
    std::fs::write(
        &nan,
        "Scene(camera: (position: (0.0, 1.0, -4.0), look_at: (0.0, 0.0, 0.0)),\n spheres: [(center: (0.0, 0.5, 0.0), radius: 0.5, albedo: (0.5, 0.5, 0.5), velocity: (NaN, 0.0, 0.0))])",
    )
    .expect("write");
    let out = tmp("never.png");
    let o = out.to_str().expect("utf-8");
    let (b, n) = (bad.to_str().expect("utf-8"), nan.to_str().expect("utf-8"));
    for (args, needle) in [
        (vec!["trace", b, "--out", o], "camera.aperture"),
        (vec!["trace", b, "--explain", "--json"], ":2:"),
        (vec!["trace", n, "--out", o], "sphere.velocity"),
        (vec!["trace", "/no/such.ron", "--out", o], "shipped scenes"),
        (
            vec!["trace", "pinhole", "--sampler", "magic", "--out", o],
            "--sampler",
        ),
        (vec!["trace", "pinhole", "--spp", "0", "--out", o], "--spp"),
        (
            vec!["trace", "pinhole", "--size", "0x5", "--out", o],
            "--size",
        ),
        (
            vec![
                "trace",
                "everything",
                "--spp",
                "4096",
                "--size",
                "4000x4000",
                "--out",
                o,
            ],
            "--spp",
        ),
    ] {
        let r = run(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
    assert!(!out.exists());
}

#[test]
fn quick_trace_study_writes_its_outputs() {
    let dir = tmp("study");
    let o = run(&[
        "trace-study",
        "--quick",
        "--out",
        dir.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(dir.join("trace.csv")).expect("csv");
    assert!(csv.starts_with("scene,sample_dim,sampler,spp,rmse,sample_s,render_s\n"));
    // 4 scenes x 5 samplers x 3 spp.
    assert_eq!(csv.lines().count(), 1 + 60);
    for sampler in ["poisson", "padded", "random", "stratified", "sobol"] {
        assert!(csv.contains(&format!(",{sampler},")), "{sampler}");
    }
    for f in ["rmse_spp.png", "rmse_time.png", "summary.md"] {
        assert!(dir.join(f).exists(), "{f}");
    }
}
