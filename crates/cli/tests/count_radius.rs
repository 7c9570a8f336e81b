//! A count's radius is the radius achieved wherever the CLI uses it: the SVG's circles, the
//! summary's rho, `spectrum`'s frequency range and `render`'s disks. Before, each of these
//! read the placeholder radius 1 that `--count` stands in for.

mod common;

use common::*;

/// The radius achieved, from `generate`'s summary line (`radius achieved R in N run(s)`).
fn achieved(stderr: &str) -> f64 {
    let at = stderr
        .find("radius achieved ")
        .expect("the summary names the radius")
        + 16;
    stderr[at..]
        .split_whitespace()
        .next()
        .and_then(|r| r.parse().ok())
        .expect("a number")
}

/// rho from the summary line (`rho = X`).
fn summary_rho(stderr: &str) -> f64 {
    let at = stderr.find("rho = ").expect("the summary gives rho") + 6;
    stderr[at..]
        .split(|c: char| c.is_whitespace() || c == ',')
        .next()
        .and_then(|r| r.parse().ok())
        .expect("a number")
}

#[test]
fn svg_circles_and_rho_take_the_searched_radius() {
    let o = run(&[
        "generate", "--count", "500", "--format", "svg", "--seed", "3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let err = stderr(&o);
    let r = achieved(&err);
    assert!(r > 0.02 && r < 0.06, "radius achieved {r}: {err}");
    // Bridson's surface variant packs at rho about 0.86; the placeholder gave 20.8.
    let rho = summary_rho(&err);
    assert!(rho > 0.5 && rho < 1.0, "rho {rho}: {err}");
    let svg = text(&o.stdout);
    let circles: Vec<&str> = svg.lines().filter(|l| l.starts_with("<circle")).collect();
    assert_eq!(circles.len(), 500);
    for c in circles {
        let at = c.find("data-r=\"").expect("data-r") + 8;
        let v: f64 = c[at..].split('"').next().unwrap().parse().unwrap();
        assert_eq!(v, r, "{c}");
    }
}

#[test]
fn spectrum_range_follows_the_searched_radius() {
    let o = run(&["spectrum", "--count", "3000", "--json", "--cpu"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let top = v["frequencies"]
        .as_array()
        .and_then(|a| a.last())
        .and_then(serde_json::Value::as_f64)
        .expect("a frequency");
    // 3000 points in the unit square sit about 0.016 apart: the range reaches 2 / r, about
    // 120 cycles (it stopped at 7 with the placeholder radius 1).
    assert!(top > 60.0, "the range stops at {top} cycles");
}

#[test]
fn render_disks_take_the_searched_radius() {
    let out = tmp("count-disks.png");
    let o = run(&[
        "render",
        "--count",
        "2000",
        "--style",
        "disks",
        "--size",
        "200x200",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgba8();
    // Disks of the placeholder radius 1 cover the whole canvas in one colour; disks of the
    // searched radius leave the background between them.
    let first = *img.get_pixel(0, 0);
    let mut colours = std::collections::BTreeSet::new();
    for p in img.pixels() {
        colours.insert(p.0);
    }
    assert!(
        colours.len() > 8,
        "{} colours (first {first:?})",
        colours.len()
    );
    let background = img.pixels().filter(|p| **p == first).count();
    assert!(
        background > 200 * 200 / 20 && background < 200 * 200 * 19 / 20,
        "{background} background pixels of 40000"
    );
}
