//! Pictures as people have them (issue 47): the same set from a picture stored as PNG, TIFF,
//! BMP or lossless WebP; a JPEG read as its decoded pixels; `dither` on every format; and a
//! truncated or empty picture refused by the argument that named it.

mod common;

use common::{fails_cleanly, run, stderr, tmp};
use image::{DynamicImage, ImageFormat};

/// A colour picture with tones from black to white and hard edges, saved as `name` in
/// `format`.
fn picture(name: &str, format: ImageFormat) -> String {
    let img = image::RgbImage::from_fn(96, 64, |x, y| {
        let ramp = (x * 255 / 95) as u8;
        if (20..40).contains(&y) && (30..60).contains(&x) {
            image::Rgb([200, 30, 30])
        } else {
            image::Rgb([ramp, ramp / 2 + (y as u8), 255 - ramp])
        }
    });
    let path = tmp(name);
    let img = DynamicImage::from(img);
    img.save_with_format(&path, format).expect("saved");
    path.to_string_lossy().into_owned()
}

fn set(density: &str, name: &str) -> Vec<u8> {
    let out = tmp(name);
    let o = run(&[
        "generate",
        "--density",
        density,
        "--rmin",
        "0.01",
        "--rmax",
        "0.05",
        "--seed",
        "3",
        "--out",
        out.to_str().expect("a UTF-8 path"),
    ]);
    assert!(o.status.success(), "{density}: {}", stderr(&o));
    std::fs::read(out).expect("the set")
}

#[test]
fn lossless_formats_give_the_png_set_and_a_jpeg_its_pixels() {
    let png = set(&picture("tones.png", ImageFormat::Png), "tones-png.csv");
    for (ext, format) in [
        ("tif", ImageFormat::Tiff),
        ("bmp", ImageFormat::Bmp),
        ("webp", ImageFormat::WebP),
    ] {
        let got = set(
            &picture(&format!("tones.{ext}"), format),
            &format!("tones-{ext}.csv"),
        );
        assert!(got == png, "{ext} gives another set than PNG");
    }
    // A JPEG's set is that of its decoded pixels, stored losslessly.
    let jpeg = picture("tones.jpg", ImageFormat::Jpeg);
    let decoded = image::open(&jpeg).expect("decoded").to_rgb8();
    let as_png = tmp("tones-decoded.png");
    decoded.save(&as_png).expect("saved");
    assert!(
        set(&jpeg, "tones-jpg.csv") == set(as_png.to_str().unwrap(), "tones-dec.csv"),
        "a JPEG's set is not its pixels' set"
    );
}

#[test]
fn dither_reads_every_format_and_names_its_argument() {
    let mask = tmp("pmask.png");
    let o = run(&["noise", "--size", "32x32", "--out", mask.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for (ext, format) in [("jpg", ImageFormat::Jpeg), ("tif", ImageFormat::Tiff)] {
        let img = picture(&format!("dither.{ext}"), format);
        let out = tmp(&format!("dithered-{ext}.png"));
        let o = run(&[
            "dither",
            &img,
            "--mask",
            mask.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{ext}: {}", stderr(&o));
        assert!(out.exists());
    }
    let jpeg = std::fs::read(picture("cut.jpg", ImageFormat::Jpeg)).expect("jpeg");
    let cut = tmp("truncated.jpg");
    std::fs::write(&cut, &jpeg[..jpeg.len() / 3]).expect("written");
    let out = tmp("never.png");
    fails_cleanly(
        &[
            "dither",
            cut.to_str().unwrap(),
            "--mask",
            mask.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        "IMAGE",
        &out,
    );
}

#[test]
fn a_truncated_or_empty_picture_is_refused_by_density() {
    let jpeg = std::fs::read(picture("cut2.jpg", ImageFormat::Jpeg)).expect("jpeg");
    let cut = tmp("truncated2.jpg");
    std::fs::write(&cut, &jpeg[..jpeg.len() / 3]).expect("written");
    // A BMP header that claims 0 x 0 pixels.
    let mut bmp = std::fs::read(picture("empty.bmp", ImageFormat::Bmp)).expect("bmp");
    bmp[18..26].fill(0);
    let empty = tmp("empty0.bmp");
    std::fs::write(&empty, &bmp).expect("written");
    for bad in [&cut, &empty] {
        let out = tmp("never.csv");
        fails_cleanly(
            &[
                "generate",
                "--density",
                bad.to_str().unwrap(),
                "--rmin",
                "0.01",
                "--rmax",
                "0.05",
                "--out",
                out.to_str().unwrap(),
            ],
            "--density",
            &out,
        );
    }
}
