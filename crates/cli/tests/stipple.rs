//! `stipple` (issue 47): exactly N dots whose ink follows the tone, in every format, on a
//! plotter's page with dots sized and layered by tone, in a tour's order; bad input refused by
//! name.

mod common;

use common::{fails_cleanly, run, stderr, text, tmp};

fn ok(args: &[&str]) -> std::process::Output {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    o
}

/// A grey picture: black on the left, white on the right, saved as `name`.
fn halves(name: &str) -> String {
    let path = tmp(name);
    image::GrayImage::from_fn(64, 32, |x, _| image::Luma([if x < 32 { 0 } else { 255 }]))
        .save(&path)
        .expect("saved");
    path.to_string_lossy().into_owned()
}

#[test]
fn stipples_follow_the_tone_exactly_n_in_every_format() {
    let pic = halves("halves.png");
    let out = tmp("dots.csv");
    let o = ok(&[
        "stipple",
        &pic,
        "--count",
        "1500",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(stderr(&o).contains("capacity deviation"), "{}", stderr(&o));
    let rows: Vec<Vec<f64>> = text(&std::fs::read(&out).expect("csv"))
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 1500);
    // The picture is 2:1: bounds 0..1 by 0..0.5; the white half holds no dot (past the
    // half pixel of grey its bilinear edge has).
    assert!(rows.iter().all(|p| p[0] < 0.5 + 1.0 / 128.0 && p[0] >= 0.0));
    assert!(rows.iter().all(|p| (0.0..=0.5).contains(&p[1])));
    for ext in ["npy", "json"] {
        let o = tmp(&format!("dots.{ext}"));
        ok(&[
            "stipple",
            &pic,
            "--count",
            "1500",
            "--out",
            o.to_str().unwrap(),
        ]);
        let v: serde_json::Value = serde_json::from_slice(
            &run(&["stats", o.to_str().unwrap(), "--tour", "--json"]).stdout,
        )
        .expect("json");
        assert_eq!(v["count"], 1500, "{ext}");
    }
    // Threads do not change the dots.
    let one = tmp("dots1.csv");
    ok(&[
        "stipple",
        &pic,
        "--count",
        "1500",
        "--threads",
        "1",
        "--out",
        one.to_str().unwrap(),
    ]);
    assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&out).unwrap());
}

#[test]
fn a_page_of_stipples_sizes_and_layers_dots_by_tone() {
    let path = tmp("ramp.png");
    image::GrayImage::from_fn(64, 64, |x, _| image::Luma([(x * 4) as u8]))
        .save(&path)
        .expect("saved");
    let out = tmp("stipple.svg");
    ok(&[
        "stipple",
        path.to_str().unwrap(),
        "--count",
        "2000",
        "--out",
        out.to_str().unwrap(),
        "--page",
        "a5",
        "--dot-size",
        "0.3:1.2",
        "--layers",
        "2",
        "--order",
        "tour",
    ]);
    let svg = text(&std::fs::read(&out).expect("svg"));
    assert_eq!(svg.matches("inkscape:groupmode=\"layer\"").count(), 2);
    assert!(svg.contains("inkscape:label=\"2 tone"), "{}", &svg[..500]);
    let radii: Vec<f64> = svg
        .lines()
        .filter(|l| l.starts_with("<circle"))
        .map(|l| {
            l.split("r=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap()
        })
        .collect();
    // Circles of the darker dots (radius 0.6 mm, less half the 0.3 mm pen) and some lighter.
    assert!(
        radii.iter().any(|&r| r > 0.4) && radii.iter().any(|&r| r < 0.25),
        "{radii:?}"
    );
    let plain = tmp("plain.svg");
    ok(&[
        "stipple",
        path.to_str().unwrap(),
        "--count",
        "500",
        "--out",
        plain.to_str().unwrap(),
    ]);
    assert_eq!(
        text(&std::fs::read(&plain).unwrap())
            .matches("<circle")
            .count(),
        500
    );
}

#[test]
fn bad_stipples_are_refused_by_name() {
    let pic = halves("bad.png");
    let out = tmp("never.csv");
    let o = out.to_str().unwrap();
    fails_cleanly(
        &["stipple", &pic, "--count", "0", "--out", o],
        "--count",
        &out,
    );
    fails_cleanly(
        &["stipple", &pic, "--count", "-3", "--out", o],
        "--count",
        &out,
    );
    fails_cleanly(
        &["stipple", &pic, "--count", "99999999", "--out", o],
        "--count",
        &out,
    );
    fails_cleanly(
        &["stipple", &pic, "--count", "10", "--gamma", "0", "--out", o],
        "--gamma",
        &out,
    );
    fails_cleanly(
        &[
            "stipple",
            &pic,
            "--count",
            "10",
            "--dot-size",
            "2:1",
            "--out",
            o,
        ],
        "--dot-size",
        &out,
    );
    fails_cleanly(
        &["stipple", &pic, "--count", "10", "--page", "a9", "--out", o],
        "--page",
        &out,
    );
    let cut = tmp("cut.jpg");
    image::RgbImage::new(40, 40).save(&cut).expect("jpeg");
    let bytes = std::fs::read(&cut).unwrap();
    std::fs::write(&cut, &bytes[..bytes.len() / 3]).unwrap();
    fails_cleanly(
        &[
            "stipple",
            cut.to_str().unwrap(),
            "--count",
            "10",
            "--out",
            o,
        ],
        "IMAGE",
        &out,
    );
    let white = tmp("white.png");
    image::GrayImage::from_pixel(8, 8, image::Luma([255]))
        .save(&white)
        .expect("png");
    fails_cleanly(
        &[
            "stipple",
            white.to_str().unwrap(),
            "--count",
            "10",
            "--out",
            o,
        ],
        "IMAGE",
        &out,
    );
}
