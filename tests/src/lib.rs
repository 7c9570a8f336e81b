//! Helpers for poisson-lab's end-to-end tests: the GPU every test must get, and golden-image
//! comparison in colour, channel by channel.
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

/// The largest difference of one colour channel (or alpha) between two pixels, 0..1: a
/// change of hue at equal luminance counts as much as a change of brightness.
fn channel_diff(a: &Rgba<u8>, b: &Rgba<u8>) -> f64 {
    (0..4)
        .map(|i| f64::from(a[i].abs_diff(b[i])))
        .fold(0.0, f64::max)
        / 255.0
}

/// A pixel is an outlier when one of its channels differs by more than this.
pub const OUTLIER_CHANNEL: f64 = 0.1;
/// The most mean channel difference a golden allows.
pub const MAX_MEAN: f64 = 0.004;
/// The most outlier pixels a golden allows, as a fraction: 0.1% (65 pixels of a 256x256
/// image, a handful of dots). The renderer is deterministic on one adapter; this leaves
/// room for anti-aliasing that differs in the last bit between driver versions.
pub const MAX_OUTLIERS: f64 = 0.001;

/// What a comparison measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diff {
    /// Mean over pixels of the largest channel difference, 0..1.
    pub mean: f64,
    /// Fraction of pixels with a channel off by more than [`OUTLIER_CHANNEL`].
    pub outliers: f64,
}

impl Diff {
    /// Whether the difference is within a golden's tolerance.
    #[must_use]
    pub fn passes(&self) -> bool {
        self.mean <= MAX_MEAN && self.outliers <= MAX_OUTLIERS
    }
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
        let d = channel_diff(a.get_pixel(x, y), b.get_pixel(x, y));
        sum += d;
        out += usize::from(d > OUTLIER_CHANNEL);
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

/// Checks `actual` against the golden `name` in colour: see [`Diff::passes`] (thresholds set
/// on llvmpipe, Mesa 22.3).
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
    let ok = verdict.as_ref().is_some_and(|(d, _)| d.passes());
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
