//! Golden images of the point renderer on the software adapter.

use poisson_core::Sampler;
use poisson_gpu::{PointRenderer, RenderOptions, Style, Theme, View};
use poisson_tests::{check_snapshot, diff, gpu};

fn points(r: f64) -> Vec<[f64; 2]> {
    Sampler::<2>::new(r).with_seed(7).generate().expect("valid")
}

/// `pts` as dots on the dark theme, 256 x 256, r = 0.03.
fn dots_256(gpu: &poisson_gpu::Gpu, pts: &[[f64; 2]]) -> image::RgbaImage {
    let opts = RenderOptions {
        width: 256,
        height: 256,
        radius: 0.03,
        ..RenderOptions::default()
    };
    let view = View::fit([0.0, 0.0], [1.0, 1.0], 256, 256, 0.02);
    PointRenderer::render(gpu, pts, &view, &opts).expect("render")
}

#[test]
fn dots_dark_256() {
    let Some(gpu) = gpu() else { return };
    check_snapshot("dots_dark_256", &dots_256(&gpu, &points(0.03)));
}

#[test]
fn disks_light_grid_300x200_has_no_row_shear() {
    // 300 px rows are 1200 bytes, padded to 1280 on readback: a shear would move every row.
    let Some(gpu) = gpu() else { return };
    let r = 0.05;
    let opts = RenderOptions {
        width: 300,
        height: 200,
        style: Style::Disks,
        theme: Theme::Light,
        radius: r,
        grid: Some(r / 2f64.sqrt()),
        by_order: true,
        ..RenderOptions::default()
    };
    let view = View::fit([0.0, 0.0], [1.0, 1.0], 300, 200, 0.02);
    let img = PointRenderer::render(&gpu, &points(r), &view, &opts).expect("render");
    assert_eq!(img.dimensions(), (300, 200));
    check_snapshot("disks_light_grid_300x200", &img);
}

#[test]
fn a_single_disk_lands_where_it_should() {
    // One disk at (0.25, 0.75) of a square view: its centre pixel is bright, the mirror
    // positions are background, on dark and light themes.
    let Some(gpu) = gpu() else { return };
    for theme in [Theme::Dark, Theme::Light] {
        let opts = RenderOptions {
            width: 128,
            height: 128,
            style: Style::Disks,
            radius: 0.2,
            theme,
            ..RenderOptions::default()
        };
        let view = View {
            min: [0.0, 0.0],
            max: [1.0, 1.0],
        };
        let img = PointRenderer::render(&gpu, &[[0.25, 0.75]], &view, &opts).expect("render");
        let bg = theme.palette()[0];
        let fg = theme.palette()[1];
        let at = |x: u32, y: u32| img.get_pixel(x, y).0;
        assert_eq!(
            &at(32, 32)[..3],
            &fg,
            "{theme:?}: disk centre (x 0.25, y 0.75 is near the top)"
        );
        assert_eq!(&at(96, 96)[..3], &bg, "{theme:?}");
        assert_eq!(&at(32, 96)[..3], &bg, "{theme:?}");
        // Disk radius 0.1 = 12.8 px: 10 px from the centre is inside, 16 px outside.
        assert_eq!(&at(42, 32)[..3], &fg);
        assert_eq!(&at(48, 32)[..3], &bg);
    }
}

#[test]
fn snapshot_comparison_catches_a_change() {
    let Some(gpu) = gpu() else { return };
    let opts = RenderOptions {
        width: 64,
        height: 64,
        radius: 0.1,
        ..RenderOptions::default()
    };
    let view = View::fit([0.0, 0.0], [1.0, 1.0], 64, 64, 0.0);
    let a = PointRenderer::render(&gpu, &points(0.1), &view, &opts).expect("render");
    let shifted: Vec<[f64; 2]> = points(0.1).iter().map(|p| [p[0] + 0.05, p[1]]).collect();
    let b = PointRenderer::render(&gpu, &shifted, &view, &opts).expect("render");
    let (same, _) = diff(&a, &a).expect("same size");
    assert_eq!(same.mean, 0.0);
    assert!(same.passes());
    let (d, _) = diff(&a, &b).expect("same size");
    assert!(!d.passes(), "a shifted image must fail: {d:?}");
}

#[test]
fn snapshot_comparison_sees_colour_and_a_few_dots() {
    let Some(gpu) = gpu() else { return };
    let pts = points(0.03);
    let a = dots_256(&gpu, &pts);
    // The same picture with red and blue swapped: the dots' hue changes, and the dark
    // theme's near-grey background barely does.
    let mut hue = a.clone();
    for p in hue.pixels_mut() {
        p.0.swap(0, 2);
    }
    let (d, _) = diff(&a, &hue).expect("same size");
    assert!(!d.passes(), "a change of hue must fail: {d:?}");
    // Eight dots moved by two radii.
    let mut moved = pts.clone();
    for p in moved.iter_mut().step_by(pts.len() / 8).take(8) {
        p[0] = (p[0] + 0.06) % 1.0;
    }
    let (d, _) = diff(&a, &dots_256(&gpu, &moved)).expect("same size");
    assert!(!d.passes(), "eight moved dots must fail: {d:?}");
}

#[test]
fn bad_sizes_are_errors() {
    let Some(gpu) = gpu() else { return };
    let view = View {
        min: [0.0, 0.0],
        max: [1.0, 1.0],
    };
    for (w, h) in [(0, 10), (10, 0), (100_000, 10)] {
        let opts = RenderOptions {
            width: w,
            height: h,
            ..RenderOptions::default()
        };
        let e = PointRenderer::render(&gpu, &[], &view, &opts).unwrap_err();
        assert_eq!(e.parameter(), Some("size"), "{e}");
        assert!(e.to_string().starts_with("size must be"), "{e}");
    }
}

#[test]
fn stippled_gradient_256() {
    // A gradient from r = 0.01 (left) to 0.05 (right), disks drawn at r(p) / 2: the golden
    // stipple, and dots that grow from left to right.
    let Some(gpu) = gpu() else { return };
    let (a, b) = (0.01, 0.05);
    let g = poisson_core::field::LinearGradient::along(
        0,
        &poisson_core::Aabb::UNIT,
        poisson_core::field::RadiusMap::new(a, b),
    )
    .expect("gradient");
    let sampler = Sampler::<2>::new(a).with_seed(3).with_radius_field(g, a, b);
    let pts = sampler.generate().expect("valid");
    let scales: Vec<f32> = pts
        .iter()
        .map(|p| (sampler.radius_at(p) / a) as f32)
        .collect();
    let opts = RenderOptions {
        width: 256,
        height: 256,
        style: Style::Disks,
        theme: Theme::Light,
        radius: a,
        ..RenderOptions::default()
    };
    let view = View::fit([0.0, 0.0], [1.0, 1.0], 256, 256, 0.02);
    let img = PointRenderer::render_scaled(&gpu, &pts, &scales, &view, &opts).expect("render");
    check_snapshot("stipple_gradient_256", &img);
    // Drawn at their own size: the same image with every disk at r_min / 2 is lighter on
    // the right, where the disks are largest.
    let flat = PointRenderer::render(&gpu, &pts, &view, &opts).expect("render");
    let ink = |im: &image::RgbaImage, x0: u32| {
        (x0..x0 + 60)
            .flat_map(|x| (0..256).map(move |y| (x, y)))
            .filter(|&(x, y)| im.get_pixel(x, y).0[0] < 128)
            .count()
    };
    assert!(
        ink(&img, 190) > 3 * ink(&flat, 190),
        "{} {}",
        ink(&img, 190),
        ink(&flat, 190)
    );
}

#[test]
fn dense_sets_draw_single_pixels_that_fill_the_domain() {
    // 300k samples on 128 x 128 pixels (18 a pixel): drawn as a point list, every pixel of
    // the domain's interior inked; the background beyond it untouched.
    let Some(gpu) = gpu() else { return };
    let pts = points(0.0014);
    assert!(pts.len() > 300_000, "{}", pts.len());
    let opts = RenderOptions {
        width: 128,
        height: 128,
        radius: 0.0014,
        ..RenderOptions::default()
    };
    let view = View::fit([-0.25, -0.25], [1.25, 1.25], 128, 128, 0.0);
    let u = poisson_gpu::render::Uniforms::new(&opts, &view, 128, 128);
    assert!(u.dots(pts.len()), "a dense set is drawn as single pixels");
    assert!(!u.dots(poisson_gpu::render::DOTS_FROM as usize - 1));
    assert!(
        !u.with_transform([20.0, 20.0], [0.0, 0.0]).dots(pts.len()),
        "zoomed in: disks"
    );
    let img = PointRenderer::render(&gpu, &pts, &view, &opts).expect("render");
    let [bg, fg, ..] = opts.theme.palette();
    let near = |p: &image::Rgba<u8>, c: [u8; 3]| (0..3).all(|i| p[i].abs_diff(c[i]) <= 8);
    // The domain spans pixels 21.3..106.7 on each axis.
    for y in 0..128u32 {
        for x in 0..128u32 {
            let p = img.get_pixel(x, y);
            if (23..105).contains(&x) && (23..105).contains(&y) {
                assert!(near(p, fg), "({x}, {y}) not inked: {p:?}");
            } else if !(19..109).contains(&x) || !(19..109).contains(&y) {
                assert!(near(p, bg), "({x}, {y}) outside inked: {p:?}");
            }
        }
    }
}
