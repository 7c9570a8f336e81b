//! Small raster plots drawn on the CPU (no fonts): the radial power profile.

use image::{Rgba, RgbaImage};

/// Draws a thick line segment.
fn line(img: &mut RgbaImage, a: (f64, f64), b: (f64, f64), color: Rgba<u8>, thick: i64) {
    let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as usize).max(1);
    for s in 0..=steps {
        let t = s as f64 / steps as f64;
        let (x, y) = (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
        for dy in -thick / 2..=thick / 2 {
            for dx in -thick / 2..=thick / 2 {
                let (px, py) = (x.round() as i64 + dx, y.round() as i64 + dy);
                if px >= 0 && py >= 0 && (px as u32) < img.width() && (py as u32) < img.height() {
                    img.put_pixel(px as u32, py as u32, color);
                }
            }
        }
    }
}

/// The radial mean power against frequency `|k|` (x: 0..K/2, y: 0..`y_max`), with the white
/// noise level 1 as a grey reference line and grid lines every 0.5 in power and every 16 in
/// frequency. Bin 0 (the DC term, P = N) is left out.
#[must_use]
pub fn radial_plot(radial: &[f64], width: u32, height: u32, y_max: f64) -> RgbaImage {
    let mut img = RgbaImage::from_pixel(width, height, Rgba([255, 255, 255, 255]));
    let (m, w, h) = (24.0, f64::from(width) - 48.0, f64::from(height) - 48.0);
    let n = radial.len().max(2) as f64;
    let to_px = |i: f64, p: f64| {
        (
            m + i / (n - 1.0) * w,
            m + h - (p / y_max).clamp(0.0, 1.0) * h,
        )
    };
    let light = Rgba([225, 225, 225, 255]);
    let mut p = 0.5;
    while p < y_max {
        line(&mut img, to_px(0.0, p), to_px(n - 1.0, p), light, 1);
        p += 0.5;
    }
    let mut f = 16.0;
    while f < n {
        line(&mut img, to_px(f, 0.0), to_px(f, y_max), light, 1);
        f += 16.0;
    }
    line(
        &mut img,
        to_px(0.0, 1.0),
        to_px(n - 1.0, 1.0),
        Rgba([150, 150, 150, 255]),
        1,
    );
    line(
        &mut img,
        to_px(0.0, 0.0),
        to_px(n - 1.0, 0.0),
        Rgba([0, 0, 0, 255]),
        2,
    );
    line(
        &mut img,
        to_px(0.0, 0.0),
        to_px(0.0, y_max),
        Rgba([0, 0, 0, 255]),
        2,
    );
    let blue = Rgba([30, 90, 200, 255]);
    for i in 2..radial.len() {
        line(
            &mut img,
            to_px((i - 1) as f64, radial[i - 1]),
            to_px(i as f64, radial[i]),
            blue,
            2,
        );
    }
    img
}
