//! Issue 27: our masks against a published one, measured the same way. The published masks
//! are Christoph Peters' 16-bit void-and-cluster textures (`assets/noise/peters/`, CC0), 16
//! of each size; ours are 16 seeds at the default sigma (1.5) and at sigma 1.9. For each
//! mask the figure is its worst low band over the levels 5%..95% (the measure, white
//! noise 1); the medians over the 16 are compared.

use poisson_measure::mask::{five_percent_steps, mask_levels, ranks_of};
use poisson_noise::{Kind, Settings, generate};
use std::path::PathBuf;

const MASKS: u64 = 16;

/// The worst low band of a `side` x `side` mask over the levels.
fn worst(side: usize, ranks: &[u32]) -> f64 {
    mask_levels(&[side, side], ranks, &five_percent_steps())
        .expect("a square mask's levels")
        .iter()
        .map(|s| s.low_band)
        .fold(0.0, f64::max)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    0.5 * (v[v.len() / 2] + v[(v.len() - 1) / 2])
}

/// The ranks of Peters' mask `i` of size `side`: its 16-bit grey values ranked as the CLI
/// ranks a mask file ([`ranks_of`]).
fn published(side: usize, i: u64) -> Vec<u32> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets/noise/peters")
        .join(format!("{side}_{i}.png"));
    let img = image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .into_luma16();
    assert_eq!(
        img.dimensions(),
        (side as u32, side as u32),
        "{}",
        path.display()
    );
    let values: Vec<u32> = img.pixels().map(|p| u32::from(p.0[0])).collect();
    ranks_of(&values)
}

fn ours(side: usize, sigma: Option<f64>, seed: u64) -> Vec<u32> {
    let mut s = Settings::new(&[side, side], Kind::VoidCluster)
        .expect("a valid size")
        .with_seed(seed);
    if let Some(sigma) = sigma {
        s = s.with_sigma(sigma).expect("a valid sigma");
    }
    generate(&s, 2).expect("a mask").ranks().to_vec()
}

#[test]
fn our_masks_are_no_less_blue_than_a_published_one() {
    for side in [64usize, 128] {
        let theirs = median(
            (0..MASKS)
                .map(|i| worst(side, &published(side, i)))
                .collect(),
        );
        let default = median(
            (0..MASKS)
                .map(|i| worst(side, &ours(side, None, i)))
                .collect(),
        );
        let same = median(
            (0..MASKS)
                .map(|i| worst(side, &ours(side, Some(1.9), i)))
                .collect(),
        );
        println!(
            "{side}x{side}: median worst low band, Peters {theirs:.4}, ours at sigma 1.5 \
             {default:.4}, ours at sigma 1.9 {same:.4}"
        );
        assert!(
            default <= theirs,
            "{side}: ours at the default sigma {default} > published {theirs}"
        );
        // At the same sigma the two constructions are the same algorithm: equal within the
        // seeds' spread (measured 0.0905 against 0.0908 at 64, 0.0888 against 0.0889 at 128).
        assert!(
            same <= theirs * 1.05,
            "{side}: ours at sigma 1.9 {same} > 1.05 x published {theirs}"
        );
    }
}
