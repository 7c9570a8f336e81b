//! `poisson-lab sweep --quick` end to end: every output, every column, no violation.

mod common;

#[test]
fn quick_sweep_writes_every_output_with_no_violation() {
    let dir = std::env::temp_dir().join(format!("poisson-lab-sweep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = common::bin()
        .args(["sweep", "--quick", "--out"])
        .arg(&dir)
        .output()
        .expect("the binary runs");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(err.contains("0 violations"), "{err}");
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).expect("sweep.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    for col in [
        "study",
        "dim",
        "algorithm",
        "k",
        "radius",
        "seed",
        "samples",
        "seconds",
        "samples_per_s",
        "ns_per_sample",
        "candidates_per_sample",
        "rho",
        "uncovered",
        "uncovered_std_error",
        "violations",
        "iterations",
        "low_band",
        "effective_nyquist",
    ] {
        assert!(header.contains(&col), "sweep.csv lacks {col}: {header:?}");
    }
    let col = |name: &str| header.iter().position(|h| *h == name).expect("column");
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // Dims 2, 3, 4 x 4 algorithms x 3 k x 2 seeds, plus 3 x 3 scaling radii x 2 seeds, plus
    // the relaxation study's 3 k, maximal, phases and 3 iteration counts x 2 seeds.
    assert_eq!(rows.len(), 72 + 18 + 16);
    for r in &rows {
        assert_eq!(r.len(), header.len(), "{r:?}");
        assert_eq!(r[col("violations")], "0", "{r:?}");
        let samples: usize = r[col("samples")].parse().expect("samples");
        assert!(samples >= 1);
        let rho: f64 = r[col("rho")].parse().expect("rho");
        assert!(rho > 0.0 && rho <= 1.0, "{r:?}");
    }
    relaxed_rows_are_bluer(&rows, &col);
    // Maximal mode leaves nothing uncovered that a probe can find.
    for r in rows.iter().filter(|r| r[col("algorithm")] == "maximal") {
        assert_eq!(r[col("uncovered")].parse::<f64>().expect("uncovered"), 0.0);
    }
    let integration = std::fs::read_to_string(dir.join("integration.csv")).expect("integration");
    assert!(
        integration
            .starts_with("sampler,integrand,n_target,n_mean,sets,rmse,seconds_per_set,bias\n")
    );
    for s in [
        "bridson",
        "maximal",
        "bridson-periodic",
        "random",
        "jittered",
        "sobol-owen",
        "gbn",
    ] {
        assert!(integration.contains(&format!("\n{s},")), "no {s} rows");
    }
    for png in ["tradeoff.png", "scaling.png", "rmse.png", "relax.png"] {
        let bytes = std::fs::read(dir.join(png)).expect(png);
        assert!(bytes.starts_with(b"\x89PNG"), "{png}");
    }
    let md = std::fs::read_to_string(dir.join("summary.md")).expect("summary");
    assert!(
        md.contains("poisson-lab sweep --quick"),
        "the summary names its command"
    );
    assert!(
        md.contains("| gbn | 100 it |"),
        "the summary's relaxation table"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweep_rejects_bad_lists() {
    for (args, needle) in [
        (&["sweep", "--dims", "9"][..], "--dims"),
        (&["sweep", "--ks", "0"][..], "--ks"),
        (&["sweep", "--ks", "x"][..], "--ks"),
        (&["sweep", "--algorithms", "fast"][..], "--algorithms"),
        (&["sweep", "--seeds", "0"][..], "--seeds"),
    ] {
        let o = common::bin().args(args).output().expect("the binary runs");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?}");
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
}

/// The relaxation study's gbn rows against Bridson's k = 30 set of the same seed: far bluer,
/// a higher effective Nyquist, the same count.
fn relaxed_rows_are_bluer(rows: &[Vec<&str>], col: &dyn Fn(&str) -> usize) {
    let relax: Vec<&Vec<&str>> = rows.iter().filter(|r| r[col("study")] == "relax").collect();
    let band = |r: &Vec<&str>| r[col("low_band")].parse::<f64>().expect("low_band");
    for g in relax.iter().filter(|r| r[col("algorithm")] == "gbn") {
        let start = relax
            .iter()
            .find(|r| {
                r[col("algorithm")] == "bridson"
                    && r[col("k")] == "30"
                    && r[col("seed")] == g[col("seed")]
            })
            .expect("the start's row");
        assert!(g[col("iterations")].parse::<usize>().expect("iterations") >= 10);
        assert!(band(g) < 0.1 * band(start), "{g:?} against {start:?}");
        assert_eq!(g[col("samples")], start[col("samples")]);
        let nyquist = |r: &Vec<&str>| r[col("effective_nyquist")].parse::<f64>().expect("nyquist");
        assert!(nyquist(g) > nyquist(start), "{g:?} against {start:?}");
    }
    assert_eq!(
        relax
            .iter()
            .filter(|r| r[col("algorithm")] == "gbn")
            .count(),
        6
    );
}
