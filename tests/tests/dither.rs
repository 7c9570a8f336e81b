//! The `dither` shader on the GPU (lavapipe in CI) against its CPU twin
//! `poisson_noise::dither`: the same bytes for every level count, sizes that are not whole
//! words or whole tiles, and the golden picture of a gradient.

use poisson_noise::{Grey, Kind, Settings, Thresholds, dither, generate};

fn mask(side: usize, seed: u64) -> Thresholds {
    let s = Settings::new(&[side, side], Kind::VoidCluster)
        .expect("a size")
        .with_seed(seed);
    generate(&s, 1)
        .expect("a mask")
        .thresholds()
        .expect("a 2D mask")
}

fn gradient(w: usize, h: usize) -> Grey {
    Grey {
        width: w,
        height: h,
        values: (0..w * h)
            .map(|i| ((i % w) * 255 / (w - 1)) as u8)
            .collect(),
    }
}

#[test]
fn the_shader_equals_its_cpu_twin() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    let m = mask(16, 3);
    // Every grey against every threshold class, on a picture that is not whole words (101
    // pixels a row) nor whole tiles of the mask.
    let mut rng = poisson_core::Rng::new(11);
    let noisy = Grey {
        width: 101,
        height: 37,
        values: (0..101 * 37).map(|_| rng.below(256) as u8).collect(),
    };
    for levels in [2u32, 3, 4, 7, 16, 256] {
        for image in [&noisy, &gradient(256, 48)] {
            let cpu = dither(image, &m, levels).unwrap();
            let on_gpu = poisson_gpu::dither::dither(&gpu, image, &m, levels).unwrap();
            assert_eq!(on_gpu.len(), cpu.len());
            let first = on_gpu.iter().zip(&cpu).position(|(a, b)| a != b);
            assert!(
                first.is_none(),
                "levels {levels}: first difference at pixel {first:?}"
            );
        }
    }
    let big = mask(64, 0);
    let too_big = poisson_gpu::dither::dither(&gpu, &gradient(32, 32), &big, 2)
        .unwrap_err()
        .to_string();
    assert!(
        too_big.contains("mask") && too_big.contains("64x64"),
        "{too_big}"
    );
}

#[test]
fn a_dithered_gradient_matches_its_golden() {
    let Some(gpu) = poisson_tests::gpu() else {
        return;
    };
    let image = gradient(256, 64);
    let out = poisson_gpu::dither::dither(&gpu, &image, &mask(64, 0), 2).unwrap();
    let img = image::RgbaImage::from_fn(256, 64, |x, y| {
        let v = out[(y * 256 + x) as usize];
        image::Rgba([v, v, v, 255])
    });
    poisson_tests::check_snapshot("dither_gradient_256x64", &img);
}
