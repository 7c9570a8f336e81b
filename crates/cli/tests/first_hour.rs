//! A new user's first hour (issue 51): `stats` knows the domain a file was made in, the
//! messages name what the user typed, and a successful headless run is quiet.

mod common;

use common::*;

fn json(o: &std::process::Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", stderr(o));
    serde_json::from_slice(&o.stdout).expect("one JSON object")
}

/// `generate ARGS --out NAME` in this test's folder, checked to succeed; the file's path.
fn made(name: &str, args: &[&str]) -> String {
    let out = tmp(name).to_str().expect("a UTF-8 path").to_string();
    let mut all = vec!["generate"];
    all.extend(args);
    all.extend(["--out", out.as_str()]);
    let o = run(&all);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    out
}

fn root(path: &str) -> String {
    format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"))
}

/// `stats FILE --json ARGS` (with few probes), checked to succeed, as JSON.
fn stats(file: &str, args: &[&str]) -> serde_json::Value {
    let mut all = vec!["stats", file, "--json", "--probes", "20000"];
    all.extend(args);
    json(&run(&all))
}

#[test]
fn stats_reads_the_radius_and_domain_the_file_says() {
    for ext in ["csv", "json"] {
        let name = format!("said.{ext}");
        let domain = ["--radius", "0.03", "--bounds", "-2:0,1:3", "--periodic"];
        let mut args = domain.to_vec();
        args.extend(["--seed", "4"]);
        let out = made(&name, &args);
        // No flags: the file's radius, bounds and periodic axes.
        let said = stats(&out, &[]);
        assert_eq!(said, stats(&out, &domain), "{ext}");
        assert_eq!(said["pairs_closer_than_radius"], 0, "{ext}");
        let rho = said["rho"].as_f64().unwrap_or_default();
        assert!((0.6..0.9).contains(&rho), "{ext}: rho {rho}");
        let uncovered = said["uncovered_fraction"].as_f64().unwrap_or(1.0);
        assert!(uncovered < 0.05, "{ext}: {uncovered}");
    }
}

#[test]
fn stats_of_the_world_polygon_measures_the_polygon() {
    // The README's world run: bounds -180:180 and beyond, shape polygon.
    let polygon = root("assets/polygons/world-110m.geojson");
    let out = made("world.csv", &["--radius", "0.5", "--polygon", &polygon]);
    let t = std::time::Instant::now();
    let st = json(&run(&["stats", &out, "--radius", "0.5", "--json"]));
    let rho = st["rho"].as_f64().unwrap_or_default();
    assert!(rho < 1.0 && rho > 0.5, "rho {rho}");
    let uncovered = st["uncovered_fraction"].as_f64().unwrap_or(1.0);
    assert!(uncovered < 0.5, "uncovered {uncovered}");
    eprintln!(
        "stats world.csv: {:.2} s (debug build)",
        t.elapsed().as_secs_f64()
    );
    // Bounds given that do not hold the points are refused, naming --bounds.
    fails_cleanly(
        &["stats", &out, "--radius", "0.5", "--bounds", "0:1"],
        "--bounds 0:1,0:1: points of",
        &tmp("none"),
    );
}

#[test]
fn a_file_that_says_nothing_is_measured_in_the_unit_box_or_its_points_box() {
    let inside = made("inside.npy", &["--radius", "0.05"]);
    let o = run(&["stats", &inside, "--radius", "0.05", "--json"]);
    assert_eq!(stderr(&o), "", "a set inside the unit box needs no word");
    assert_eq!(
        json(&o),
        json(&run(&[
            "stats", &inside, "--radius", "0.05", "--json", "--bounds", "0:1"
        ]))
    );
    // Points far outside 0:1, in a .npy that cannot say its bounds.
    let outside = made(
        "outside.npy",
        &["--radius", "5", "--bounds", "100:200,-50:50"],
    );
    let o = run(&["stats", &outside, "--radius", "5", "--json"]);
    let warned = stderr(&o);
    assert!(
        warned.starts_with("warning:") && warned.contains("bounding box"),
        "{warned}"
    );
    let st = json(&o);
    assert!(st["rho"].as_f64().unwrap_or(2.0) < 1.0);
    assert!(st["uncovered_fraction"].as_f64().unwrap_or(1.0) < 0.2);
}

#[test]
fn a_radius_wider_than_the_domain_is_said_so() {
    let out = made("wide.csv", &["--radius", "0.05"]);
    let o = run(&["stats", &out, "--radius", "1e9"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("wider than the domain"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_first_tries_end_in_one_clear_line() {
    let svg = made("set.svg", &["--radius", "0.05"]);
    let none = tmp("never.out");
    let flipped = [
        "generate",
        "--density",
        "gradient",
        "--rmin",
        "0.02",
        "--rmax",
        "0.01",
    ];
    let cases: &[(&[&str], &str)] = &[
        (&["stats", &svg], "not a point file"),
        (&["generate", "--sed", "3"], "--seed"),
        (&["generate", "--k", "-3"], "--k"),
        (&["generate", "--seed", "-1"], "--seed"),
        (&flipped, "--rmax"),
        (&["generate", "--radius", "nan"], "nan"),
    ];
    for (args, name) in cases {
        fails_cleanly(args, name, &none);
    }
    // --rmin and --rmax are named as the flags, not the library's r_max.
    let o = run(&flipped);
    assert!(!stderr(&o).contains("r_max"), "{}", stderr(&o));
}

#[test]
fn the_descriptions_name_every_command_and_the_version_prints() {
    let o = run(&["--version"]);
    assert!(o.status.success());
    assert_eq!(
        text(&o.stdout).trim(),
        format!("poisson-lab {}", env!("CARGO_PKG_VERSION"))
    );
    let help = text(&run(&["--help"]).stdout);
    let about = help.split("Usage:").next().unwrap();
    let commands = commands(&help);
    assert!(commands.len() >= 14, "{commands:?}");
    for c in &commands {
        assert!(
            about.contains(c.as_str()),
            "the description omits {c}: {about}"
        );
    }
    let generate = text(&run(&["generate", "--help"]).stdout);
    assert!(
        generate.contains("SVG") && generate.contains("PLY"),
        "{generate}"
    );
    assert!(
        !generate.contains("--bounds=-"),
        "obsolete advice: {generate}"
    );
}

#[test]
fn a_report_to_a_closed_pipe_ends_quietly() {
    let out = made("piped.csv", &["--radius", "0.05"]);
    for args in [&["stats"][..], &["stats", "--json"][..]] {
        let mut child = bin()
            .args(args)
            .arg(&out)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // The reader is gone before the report is printed.
        drop(child.stdout.take());
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        assert_eq!(stderr(&o), "", "{args:?}");
    }
}

/// The commands `poisson-lab --help` lists (not `help`).
fn commands(help: &str) -> Vec<String> {
    help.split("Commands:")
        .nth(1)
        .unwrap_or_default()
        .lines()
        .take_while(|l| !l.starts_with("Options:"))
        .filter(|l| l.starts_with("  ") && !l.starts_with("   "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|c| c != "help")
        .collect()
}

/// The flags each command's `--help` declares.
fn declared(help: &str) -> Vec<String> {
    help.lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with('-'))
        .flat_map(|l| l.split([',', ' ', '=', '<', '[']).map(str::to_string))
        .filter(|w| w.starts_with("--"))
        .collect()
}

#[test]
fn every_flag_a_help_text_names_exists() {
    let helps: Vec<(String, String)> = commands(&text(&run(&["--help"]).stdout))
        .iter()
        .map(|c| (c.clone(), text(&run(&[c.as_str(), "--help"]).stdout)))
        .collect();
    let every: std::collections::BTreeSet<String> =
        helps.iter().flat_map(|(_, h)| declared(h)).collect();
    let mut unknown = Vec::new();
    for (c, h) in &helps {
        for w in h.split(|ch: char| !(ch.is_ascii_alphanumeric() || ch == '-')) {
            let w = w.trim_end_matches('-');
            if w.starts_with("--") && w.len() > 2 && !every.contains(w) {
                unknown.push(format!("{c}: {w}"));
            }
        }
    }
    assert!(
        unknown.is_empty(),
        "help texts name flags no command has: {unknown:?}"
    );
}
