//! Helpers for poisson-lab's end-to-end tests: the GPU every test must get, and golden-image
//! comparison with a perceptual tolerance.
//!
//! Goldens live in `tests/snapshots/NAME.png`. `UPDATE_SNAPSHOTS=1` writes them; a mismatch
//! writes `tests/failures/NAME.actual.png` and `NAME.diff.png` (git-ignored) and fails.

use image::{Rgba, RgbaImage};
use std::path::PathBuf;

/// The test device. No adapter is a failure with a clear message; `POISSON_LAB_SKIP_GPU=1`
/// is a local opt-out that prints that it skipped.
#[must_use]
pub fn gpu() -> Option<poisson_gpu::Gpu> {
    if std::env::var_os("POISSON_LAB_SKIP_GPU").is_some_and(|v| v == "1") {
        eprintln!("SKIPPED: POISSON_LAB_SKIP_GPU=1 is set, this GPU test did not run");
        return None;
    }
    match poisson_gpu::Gpu::new(None) {
        Ok(g) => Some(g),
        Err(e) => panic!(
            "GPU tests need an adapter (CI uses Mesa lavapipe; `bash .ci/run` installs it): {e}"
        ),
    }
}

fn dir(sub: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(sub)
}

/// Relative luminance of an sRGB pixel, 0..1.
fn luma(p: &Rgba<u8>) -> f64 {
    (0.2126 * f64::from(p[0]) + 0.7152 * f64::from(p[1]) + 0.0722 * f64::from(p[2])) / 255.0
}

/// What a comparison measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diff {
    /// Mean absolute luminance difference, 0..1.
    pub mean: f64,
    /// Fraction of pixels whose luminance differs by more than 0.25.
    pub outliers: f64,
}

/// Compares two images of the same size.
#[must_use]
pub fn diff(a: &RgbaImage, b: &RgbaImage) -> Option<(Diff, RgbaImage)> {
    if a.dimensions() != b.dimensions() {
        return None;
    }
    let mut sum = 0.0;
    let mut out = 0usize;
    let img = RgbaImage::from_fn(a.width(), a.height(), |x, y| {
        let d = (luma(a.get_pixel(x, y)) - luma(b.get_pixel(x, y))).abs();
        sum += d;
        out += usize::from(d > 0.25);
        let v = (d * 255.0).round() as u8;
        Rgba([v, 0, 255 - v, 255])
    });
    let n = f64::from(a.width() * a.height());
    Some((
        Diff {
            mean: sum / n,
            outliers: out as f64 / n,
        },
        img,
    ))
}

/// Checks `actual` against the golden `name`: mean luminance error at most 0.01 and at most
/// 0.5% of pixels off by more than 0.25 (thresholds set on llvmpipe, Mesa 22.3).
///
/// # Panics
/// When the image differs, or the golden is missing and `UPDATE_SNAPSHOTS` is not set.
pub fn check_snapshot(name: &str, actual: &RgbaImage) {
    let golden = dir("snapshots").join(format!("{name}.png"));
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::create_dir_all(golden.parent().expect("has parent")).expect("snapshot dir");
        actual.save(&golden).expect("write golden");
        eprintln!("blessed {}", golden.display());
        return;
    }
    let Ok(expected) = image::open(&golden) else {
        panic!(
            "missing golden {}: run with UPDATE_SNAPSHOTS=1 to create it",
            golden.display()
        );
    };
    let expected = expected.to_rgba8();
    let verdict = diff(actual, &expected);
    let ok = verdict
        .as_ref()
        .is_some_and(|(d, _)| d.mean <= 0.01 && d.outliers <= 0.005);
    if !ok {
        let fail = dir("failures");
        std::fs::create_dir_all(&fail).expect("failure dir");
        actual
            .save(fail.join(format!("{name}.actual.png")))
            .expect("write actual");
        if let Some((_, img)) = &verdict {
            img.save(fail.join(format!("{name}.diff.png")))
                .expect("write diff");
        }
        panic!(
            "{name} differs from its golden: {:?} (sizes {:?} vs {:?}); see {}",
            verdict.map(|v| v.0),
            actual.dimensions(),
            expected.dimensions(),
            fail.display()
        );
    }
}
