//! `poisson-lab noise`, `dither` and `spectrum --mask` end to end: the files each writes, the
//! golden mask, thread-count identity, and every bad input as one line naming its flag.

mod common;

use common::*;

fn fnv(values: impl IntoIterator<Item = u32>) -> u64 {
    values.into_iter().fold(0xcbf2_9ce4_8422_2325, |h, v| {
        (h ^ u64::from(v)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn npy_ranks(path: &std::path::Path) -> (Vec<usize>, Vec<u32>) {
    poisson_io::read_mask_npy(&std::fs::read(path).expect("the .npy")).expect("a mask .npy")
}

/// The golden mask (64x64, seed 7) made with `extra` flags, as its shape and ranks.
fn golden_mask(extra: &[&str], name: &str) -> (Vec<usize>, Vec<u32>) {
    let out = tmp(&format!("{name}.npy"));
    let mut args = vec!["noise", "--size", "64x64", "--seed", "7"];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", out.to_str().expect("a UTF-8 path")]);
    let o = run(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    npy_ranks(&out)
}

#[test]
fn the_golden_mask_is_the_same_on_every_thread_count() {
    let mut hashes = Vec::new();
    for threads in ["1", "2", "3"] {
        let (shape, ranks) = golden_mask(&["--threads", threads], &format!("golden-{threads}"));
        assert_eq!(shape, vec![64, 64]);
        let mut sorted = ranks.clone();
        sorted.sort_unstable();
        assert!(
            sorted.iter().enumerate().all(|(i, &r)| r as usize == i),
            "a permutation of 0..4096"
        );
        hashes.push(fnv(ranks));
    }
    assert!(hashes.iter().all(|&h| h == hashes[0]), "{hashes:x?}");
    // The golden: a change to the algorithm, the kernel or the generator changes it; say so in
    // the CHANGELOG when it must.
    assert_eq!(hashes[0], GOLDEN_64_SEED_7, "got {:#018x}", hashes[0]);
}

const GOLDEN_64_SEED_7: u64 = 0xf9b3_37f3_a66f_4cf7;

#[test]
fn the_gpu_writes_the_cpus_bytes() {
    if std::env::var_os("POISSON_LAB_SKIP_GPU").is_some_and(|v| v == "1") {
        eprintln!("SKIPPED: POISSON_LAB_SKIP_GPU=1, noise --device gpu did not run");
        return;
    }
    let mut files = Vec::new();
    for device in ["cpu", "gpu"] {
        let out = tmp(&format!("device-{device}.npy"));
        let o = run(&[
            "noise",
            "--size",
            "40x24",
            "--channels",
            "2",
            "--seed",
            "3",
            "--device",
            device,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{device}: {}", stderr(&o));
        files.push(std::fs::read(&out).expect("the .npy"));
    }
    assert!(
        files[0] == files[1],
        "--device gpu wrote other bytes than the CPU"
    );
    // The golden mask, on the device.
    let (_, ranks) = golden_mask(&["--device", "gpu"], "golden-gpu");
    assert_eq!(fnv(ranks), GOLDEN_64_SEED_7);
}

#[test]
fn a_sixteen_bit_png_keeps_every_rank_and_its_histogram_is_flat() {
    let png = tmp("m16.png");
    let npy = tmp("m16.npy");
    for (out, bits) in [(&png, "16"), (&npy, "16")] {
        let o = run(&[
            "noise",
            "--size",
            "64x64",
            "--bits",
            bits,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let img = image::open(&png).expect("a PNG").to_luma16();
    let (_, ranks) = npy_ranks(&npy);
    for (v, r) in img.as_raw().iter().zip(&ranks) {
        assert_eq!(u32::from(*v), r * 16, "the PNG holds rank * 65536 / 4096");
    }
    let eight = tmp("m8.png");
    assert!(
        run(&["noise", "--size", "64x64", "--out", eight.to_str().unwrap()])
            .status
            .success()
    );
    let mut hist = [0usize; 256];
    for &v in image::open(&eight).unwrap().to_luma8().as_raw() {
        hist[v as usize] += 1;
    }
    assert!(
        hist.iter().all(|&c| c == 16),
        "each 8-bit value held by 4096 / 256 pixels"
    );
}

#[test]
fn stats_of_a_mask_sees_a_flat_histogram_and_a_permutation() {
    let npy = tmp("st.npy");
    assert!(
        run(&["noise", "--size", "32x32", "--out", npy.to_str().unwrap()])
            .status
            .success()
    );
    let o = run(&["stats", npy.to_str().unwrap(), "--mask", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).expect("one JSON object");
    assert_eq!(v["permutation"], true);
    assert_eq!(v["flat"], true);
    assert_eq!(v["values"], 1024);
    assert!(v["low_band_25"].as_f64().unwrap() < 0.12, "{v}");
    // A picture that is not a mask: one value everywhere but one pixel.
    let flat = tmp("notmask.png");
    let mut img = image::GrayImage::from_pixel(16, 16, image::Luma([9]));
    img.put_pixel(3, 3, image::Luma([200]));
    img.save(&flat).unwrap();
    let o = run(&["stats", flat.to_str().unwrap(), "--mask", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).expect("JSON");
    assert_eq!(
        (v["flat"].clone(), v["permutation"].clone()),
        (serde_json::json!(false), serde_json::json!(false))
    );
}

#[test]
fn an_exr_mask_holds_rank_over_n() {
    let exr = tmp("m.exr");
    let npy = tmp("m-exr.npy");
    for out in [&exr, &npy] {
        assert!(
            run(&[
                "noise",
                "--size",
                "32x16",
                "--seed",
                "3",
                "--out",
                out.to_str().unwrap()
            ])
            .status
            .success()
        );
    }
    let img = image::open(&exr).expect("an EXR").to_rgb32f();
    let (_, ranks) = npy_ranks(&npy);
    for (p, r) in img.pixels().zip(&ranks) {
        assert_eq!(p[0], (f64::from(*r) / 512.0) as f32);
        assert_eq!((p[1], p[2]), (p[0], p[0]));
    }
}

#[test]
fn stbn_slices_and_the_mask_spectrum() {
    let dir = tmp("stbn");
    let o = run(&[
        "noise",
        "--size",
        "32x32x8",
        "--kind",
        "stbn",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for z in 0..8 {
        assert!(dir.join(format!("slice-{z:03}.png")).exists());
    }
    let o = run(&["spectrum", "--mask", dir.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).expect("one JSON object");
    assert_eq!(v["size"], serde_json::json!([32, 32, 8]));
    assert_eq!(v["levels"].as_array().unwrap().len(), 3);
    let t = v["temporal"]["low_band"].as_f64().unwrap();
    assert!(t < 0.2, "temporal low band {t}");
    let m = tmp("s.png");
    assert!(
        run(&["noise", "--size", "64x64", "--out", m.to_str().unwrap()])
            .status
            .success()
    );
    let o = run(&[
        "spectrum",
        "--mask",
        m.to_str().unwrap(),
        "--levels",
        "0.05,0.5,0.95",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&text(&o.stdout)).expect("JSON");
    for l in v["levels"].as_array().unwrap() {
        assert!(l["low_band"].as_f64().unwrap() < 0.12, "{l}");
    }
}

#[test]
fn a_gradient_dithers_to_its_grey_column_by_column() {
    let ramp = tmp("ramp.png");
    let img = image::GrayImage::from_fn(256, 64, |x, _| image::Luma([x as u8]));
    img.save(&ramp).unwrap();
    let mask = tmp("dmask.png");
    assert!(
        run(&[
            "noise",
            "--size",
            "64x64",
            "--bits",
            "16",
            "--out",
            mask.to_str().unwrap()
        ])
        .status
        .success()
    );
    let out = tmp("dithered.png");
    let o = run(&[
        "dither",
        ramp.to_str().unwrap(),
        "--mask",
        mask.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let d = image::open(&out).unwrap().to_luma8();
    // Each 64x64 block of columns: white share within 1/64 of its mean grey.
    for block in 0..4 {
        let (mut white, mut grey) = (0usize, 0.0);
        for x in block * 64..(block + 1) * 64 {
            grey += x as f64 / 255.0 * 64.0;
            white += (0..64)
                .filter(|&y| d.get_pixel(x as u32, y)[0] == 255)
                .count();
        }
        assert!(
            (white as f64 - grey).abs() <= 64.0,
            "block {block}: {white} white for grey {grey}"
        );
    }
    // The GPU (lavapipe in CI) gives the same picture.
    if std::env::var_os("POISSON_LAB_SKIP_GPU").is_none_or(|v| v != "1") {
        let on_gpu = tmp("dithered-gpu.png");
        let o = run(&[
            "dither",
            ramp.to_str().unwrap(),
            "--mask",
            mask.to_str().unwrap(),
            "--gpu",
            "--out",
            on_gpu.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert_eq!(
            image::open(&on_gpu).unwrap().to_luma8(),
            d,
            "GPU and CPU dither alike"
        );
    } else {
        eprintln!("SKIPPED: POISSON_LAB_SKIP_GPU=1, the GPU dither did not run");
    }
    let four = tmp("dithered4.png");
    assert!(
        run(&[
            "dither",
            ramp.to_str().unwrap(),
            "--mask",
            mask.to_str().unwrap(),
            "--levels",
            "4",
            "--out",
            four.to_str().unwrap()
        ])
        .status
        .success()
    );
    let values: std::collections::BTreeSet<u8> = image::open(&four)
        .unwrap()
        .to_luma8()
        .as_raw()
        .iter()
        .copied()
        .collect();
    assert_eq!(
        values.into_iter().collect::<Vec<_>>(),
        vec![0, 85, 170, 255]
    );
}

#[test]
fn unit_vector_masks_as_npy_and_png() {
    let npy = tmp("u3.npy");
    let o = run(&[
        "noise",
        "--size",
        "16x16x4",
        "--kind",
        "stbn",
        "--values",
        "unit3",
        "--out",
        npy.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = std::fs::read(&npy).unwrap();
    let head = String::from_utf8_lossy(&bytes[..128]).into_owned();
    assert!(
        head.contains("'<f4'") && head.contains("(4, 16, 16, 3)"),
        "{head}"
    );
    let hlen = usize::from(u16::from_le_bytes([bytes[8], bytes[9]]));
    let v: Vec<f32> = bytes[10 + hlen..]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect();
    assert_eq!(v.len(), 16 * 16 * 4 * 3);
    for p in v.chunks_exact(3) {
        assert!(((p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt() - 1.0).abs() < 1e-5);
    }
    let png = tmp("u2.png");
    assert!(
        run(&[
            "noise",
            "--size",
            "16x16",
            "--values",
            "unit2",
            "--out",
            png.to_str().unwrap()
        ])
        .status
        .success()
    );
    let img = image::open(&png).unwrap().to_rgb8();
    for p in img.pixels() {
        let (x, y) = (f64::from(p[0]) / 127.5 - 1.0, f64::from(p[1]) / 127.5 - 1.0);
        assert!(
            ((x * x + y * y).sqrt() - 1.0).abs() < 0.02 && p[2] == 0,
            "{p:?}"
        );
    }
}

#[test]
fn bad_input_is_one_line_exit_2_and_no_file() {
    let out = tmp("bad.png");
    let o = out.to_str().unwrap();
    fails_cleanly(&["noise", "--size", "0x64", "--out", o], "--size", &out);
    fails_cleanly(
        &["noise", "--size", "100000x100000", "--out", o],
        "--size",
        &out,
    );
    fails_cleanly(&["noise", "--sigma", "0", "--out", o], "--sigma", &out);
    fails_cleanly(&["noise", "--sigma", "-1", "--out", o], "--sigma", &out);
    fails_cleanly(&["noise", "--sigma", "NaN", "--out", o], "--sigma", &out);
    fails_cleanly(
        &["noise", "--kind", "stbn", "--size", "8x8", "--out", o],
        "--kind",
        &out,
    );
    fails_cleanly(&["noise", "--size", "8x8x4", "--out", o], "--out", &out);
    fails_cleanly(&["noise", "--bits", "12", "--out", o], "--bits", &out);
    fails_cleanly(
        &["noise", "--channels", "5", "--out", o],
        "--channels",
        &out,
    );
    fails_cleanly(&["noise", "--device", "tpu", "--out", o], "--device", &out);
    fails_cleanly(
        &["noise", "--device", "gpu", "--values", "unit2", "--out", o],
        "--device",
        &out,
    );
    fails_cleanly(
        &[
            "noise",
            "--device",
            "gpu",
            "--adapter",
            "no such adapter",
            "--out",
            o,
        ],
        "--device",
        &out,
    );
    let tiff = tmp("bad.tiff");
    fails_cleanly(&["noise", "--out", tiff.to_str().unwrap()], "--out", &tiff);
    let exr3 = tmp("bad3.exr");
    fails_cleanly(
        &["noise", "--size", "8x8x2", "--out", exr3.to_str().unwrap()],
        "--out",
        &exr3,
    );
    let small = tmp("small.png");
    image::GrayImage::from_pixel(32, 32, image::Luma([128]))
        .save(&small)
        .unwrap();
    let mask = tmp("big-mask.png");
    assert!(
        run(&["noise", "--size", "64x64", "--out", mask.to_str().unwrap()])
            .status
            .success()
    );
    let (s, m) = (small.to_str().unwrap(), mask.to_str().unwrap());
    fails_cleanly(&["dither", s, "--mask", m, "--out", o], "--mask", &out);
    fails_cleanly(
        &["dither", s, "--mask", s, "--levels", "1", "--out", o],
        "--levels",
        &out,
    );
    fails_cleanly(
        &["dither", s, "--mask", "missing.png", "--out", o],
        "--mask",
        &out,
    );
}
