//! Writes the procedural density pictures shipped in `assets/images/`:
//! `cargo run -p poisson-study --example pictures -- assets/images`.
//!
//! - `sphere.png`: a sphere lit from the upper left (Lambert shading plus a highlight) over a
//!   floor that darkens towards the bottom, with its shadow: smooth tones, a hard silhouette.
//! - `ramp.png`: a horizontal grey ramp, black on the left to white on the right, with a
//!   band of eight steps below it (the stippled gradient of `docs/density.md`).
//!
//! The tracer's render of a scene is the third (`poisson-lab trace everything --cpu --size
//! 256x192 --out assets/images/everything.png`).

use image::GrayImage;

fn sphere(size: u32) -> GrayImage {
    let s = size as f64;
    GrayImage::from_fn(size, size, |x, y| {
        let (u, v) = ((x as f64 + 0.5) / s, (y as f64 + 0.5) / s);
        // The sphere: centre (0.5, 0.45), radius 0.3.
        let (dx, dy) = ((u - 0.5) / 0.3, (v - 0.45) / 0.3);
        let r2 = dx * dx + dy * dy;
        let value = if r2 < 1.0 {
            let dz = (1.0 - r2).sqrt();
            let light = [-0.5f64, -0.6, 0.62];
            let l = (light[0] * light[0] + light[1] * light[1] + light[2] * light[2]).sqrt();
            let lambert = ((dx * light[0] + dy * light[1] + dz * light[2]) / l).max(0.0);
            let highlight = lambert.powi(40);
            (0.08 + 0.75 * lambert + 0.3 * highlight).min(1.0)
        } else {
            // The floor: lighter at the top, and the sphere's shadow to the lower right.
            let (sx, sy) = ((u - 0.62) / 0.34, (v - 0.82) / 0.08);
            let shadow = (1.0 - (sx * sx + sy * sy)).clamp(0.0, 1.0);
            (0.92 - 0.5 * v) * (1.0 - 0.6 * shadow)
        };
        image::Luma([(value.clamp(0.0, 1.0) * 255.0).round() as u8])
    })
}

fn ramp(width: u32, height: u32) -> GrayImage {
    GrayImage::from_fn(width, height, |x, y| {
        let t = (x as f64 + 0.5) / width as f64;
        let t = if y >= height * 3 / 4 {
            // Eight steps.
            ((t * 8.0).floor() / 7.0).min(1.0)
        } else {
            t
        };
        image::Luma([(t * 255.0).round() as u8])
    })
}

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "assets/images".into());
    let dir = std::path::Path::new(&dir);
    if let Err(e) = std::fs::create_dir_all(dir) {
        eprintln!("pictures: cannot create {}: {e}", dir.display());
        std::process::exit(2);
    }
    for (name, img) in [("sphere.png", sphere(256)), ("ramp.png", ramp(256, 128))] {
        let path = dir.join(name);
        if let Err(e) = img.save(&path) {
            eprintln!("pictures: cannot write {}: {e}", path.display());
            std::process::exit(2);
        }
        println!("wrote {}", path.display());
    }
}
