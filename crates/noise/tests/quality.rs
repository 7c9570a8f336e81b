//! Issue 27's quality targets: every threshold level of a mask is blue, a spatiotemporal
//! mask is blue in each slice and along each pixel's time, the ranks are exact permutations,
//! and the ranks are the same on every thread count.

use poisson_measure::mask::{five_percent_steps, mask_levels, temporal};
use poisson_noise::{Kind, Settings, generate, generate_channels};

fn is_permutation(ranks: &[u32]) -> bool {
    let mut seen = vec![false; ranks.len()];
    ranks
        .iter()
        .all(|&r| !std::mem::replace(&mut seen[r as usize], true))
}

#[test]
fn every_level_of_a_2d_mask_is_blue() {
    for side in [64usize, 128, 256] {
        let mask = generate(
            &Settings::new(&[side, side], Kind::VoidCluster)
                .unwrap()
                .with_seed(1),
            2,
        )
        .unwrap();
        assert!(is_permutation(mask.ranks()), "{side}: not a permutation");
        let spectra = mask_levels(&[side, side], mask.ranks(), &five_percent_steps()).unwrap();
        let worst = spectra.iter().map(|s| s.low_band).fold(0.0, f64::max);
        println!(
            "{side}x{side}: worst low band {worst:.4}: {:?}",
            spectra
                .iter()
                .map(|s| (s.level, (s.low_band * 1e4).round() / 1e4))
                .collect::<Vec<_>>()
        );
        assert!(worst < 0.12, "{side}x{side}: low band {worst} >= 0.12");
    }
}

#[test]
fn white_noise_measures_one() {
    // The measure's own calibration: a random permutation's levels sit near 1.
    let mut ranks: Vec<u32> = (0..128 * 128).collect();
    poisson_geom::rng::Rng::new(9).shuffle(&mut ranks);
    for s in mask_levels(&[128, 128], &ranks, &[0.1, 0.5]).unwrap() {
        assert!(
            (0.75..1.25).contains(&s.low_band),
            "white noise at {}: {}",
            s.level,
            s.low_band
        );
    }
}

#[test]
fn three_dimensional_masks_are_blue() {
    let dims = [32usize, 32, 32];
    let mask = generate(&Settings::new(&dims, Kind::VoidCluster).unwrap(), 1).unwrap();
    assert!(is_permutation(mask.ranks()));
    let worst = mask_levels(&dims, mask.ranks(), &five_percent_steps())
        .unwrap()
        .iter()
        .map(|s| s.low_band)
        .fold(0.0, f64::max);
    assert!(worst < 0.12, "{dims:?}: low band {worst}");
}

#[test]
fn one_dimensional_masks_are_blue_between_the_extremes() {
    // A Gaussian of one sigma cannot serve every density on a line: at 5% the neighbours are
    // 20 pixels apart, beyond a 1.9-pixel kernel's reach, so the extreme levels are close to
    // white (0.6 at 5% and 95%, measured). Between 15% and 85% they are blue.
    let mask = generate(
        &Settings::new(&[4096], Kind::VoidCluster)
            .unwrap()
            .with_sigma(1.9)
            .unwrap(),
        1,
    )
    .unwrap();
    assert!(is_permutation(mask.ranks()));
    let mid: Vec<f64> = (3..18).map(|i| f64::from(i) * 0.05).collect();
    for s in mask_levels(&[4096], mask.ranks(), &mid).unwrap() {
        assert!(
            s.low_band < 0.25,
            "1D level {}: low band {}",
            s.level,
            s.low_band
        );
    }
}

#[test]
fn a_spatiotemporal_mask_is_blue_in_space_and_time() {
    let dims = [64usize, 64, 16];
    let mask = generate(&Settings::new(&dims, Kind::Stbn).unwrap().with_seed(2), 2).unwrap();
    assert!(is_permutation(mask.ranks()));
    let t = temporal(&dims, mask.ranks()).unwrap();
    println!(
        "temporal low band {:.4}, worst pixel {:.4}",
        t.low_band, t.worst_pixel
    );
    assert!(t.low_band < 0.2, "temporal low band {}", t.low_band);
    let n = mask.ranks().len();
    let slice = 64 * 64;
    let mut worst = 0.0f64;
    for z in 0..16 {
        // Each slice as its own mask: its pixels ranked by their values.
        let ranks = poisson_measure::mask::ranks_of(&mask.ranks()[z * slice..(z + 1) * slice]);
        for s in mask_levels(&[64, 64], &ranks, &five_percent_steps()).unwrap() {
            worst = worst.max(s.low_band);
        }
    }
    println!("slices: worst low band {worst:.4} (n = {n})");
    assert!(worst < 0.12, "a slice's low band {worst}");
}

#[test]
fn ranks_are_the_same_on_every_thread_count() {
    let s = Settings::new(&[48, 40], Kind::VoidCluster)
        .unwrap()
        .with_seed(5);
    let one = generate(&s, 1).unwrap();
    for threads in [2, 3, 8] {
        assert_eq!(generate(&s, threads).unwrap(), one, "{threads} threads");
    }
    let st = Settings::new(&[16, 16, 8], Kind::Stbn).unwrap();
    assert_eq!(generate(&st, 1).unwrap(), generate(&st, 2).unwrap());
    let ch1 = generate_channels(&s, 4, 1).unwrap();
    assert_eq!(ch1, generate_channels(&s, 4, 3).unwrap());
    assert_eq!(ch1[0], one);
    assert_ne!(ch1[1], one, "channels are independent masks");
}

/// The smallest torus distance between two pixels of `set` (a 2D pattern of side `side`),
/// among pairs whose shortest offset crosses the tile's edge and among those that do not.
fn closest_across_and_inside(side: usize, set: &[bool]) -> (f64, f64) {
    let (mut across, mut inside) = (f64::INFINITY, f64::INFINITY);
    let s = side as isize;
    for i in 0..side * side {
        if !set[i] {
            continue;
        }
        let (x, y) = ((i % side) as isize, (i / side) as isize);
        for dy in -4isize..=4 {
            for dx in -4isize..=4 {
                if (dx, dy) == (0, 0) {
                    continue;
                }
                let (qx, qy) = (x + dx, y + dy);
                let j = (qx.rem_euclid(s) + s * qy.rem_euclid(s)) as usize;
                if !set[j] {
                    continue;
                }
                let d = ((dx * dx + dy * dy) as f64).sqrt();
                let crosses = qx < 0 || qy < 0 || qx >= s || qy >= s;
                let slot = if crosses { &mut across } else { &mut inside };
                *slot = slot.min(d);
            }
        }
    }
    (across, inside)
}

#[test]
fn the_mask_tiles_without_a_seam() {
    // A mask made on a plane and cut out would put pixels of a sparse level side by side
    // across the tile's edge; on the torus the edge is like any other line.
    let side = 64;
    let mask = generate(
        &Settings::new(&[side, side], Kind::VoidCluster)
            .unwrap()
            .with_seed(3),
        1,
    )
    .unwrap();
    for level in [0.05, 0.1, 0.2] {
        let ones = (level * (side * side) as f64) as u32;
        let set: Vec<bool> = mask.ranks().iter().map(|&r| r < ones).collect();
        let (across, inside) = closest_across_and_inside(side, &set);
        println!("level {level}: closest pair across the edge {across:.3}, inside {inside:.3}");
        assert!(
            across >= inside,
            "level {level}: {across} across the edge, {inside} inside"
        );
    }
}

/// Each component of `mask` as a real-valued mask: (spatial low band, temporal low band).
fn component_bands(mask: &poisson_noise::VectorMask) -> Vec<(f64, Option<f64>)> {
    use poisson_measure::mask::{field_low_band, field_temporal};
    let dims = mask.shape().dims().to_vec();
    let d = mask.dim();
    (0..d)
        .map(|c| {
            let comp: Vec<f64> = mask
                .values()
                .iter()
                .skip(c)
                .step_by(d)
                .map(|&v| f64::from(v))
                .collect();
            let t = (dims.len() == 3).then(|| field_temporal(&dims, &comp).expect("a 3D mask"));
            (field_low_band(&dims, &comp).expect("a 2D or 3D mask"), t)
        })
        .collect()
}

#[test]
fn unit_vector_masks_are_blue_in_space_and_time() {
    use poisson_noise::{DEFAULT_SWEEPS, generate_vectors, vector_energy};
    let plane = Settings::new(&[48, 48], Kind::VoidCluster)
        .unwrap()
        .with_seed(4);
    let m = generate_vectors(&plane, 2, DEFAULT_SWEEPS).unwrap();
    assert_eq!(
        m,
        generate_vectors(&plane, 2, DEFAULT_SWEEPS).unwrap(),
        "deterministic"
    );
    for v in m.values().chunks_exact(2) {
        let len = (v[0] * v[0] + v[1] * v[1]).sqrt();
        assert!((len - 1.0).abs() < 1e-6, "a unit vector: {len}");
    }
    assert!(vector_energy(&plane, 2, DEFAULT_SWEEPS) < 0.95 * vector_energy(&plane, 2, 0));
    for (c, (space, _)) in component_bands(&m).into_iter().enumerate() {
        println!("unit2 48x48 component {c}: low band {space:.4}");
        assert!(space < 0.3, "component {c}: {space}");
    }
    let st = Settings::new(&[24, 24, 8], Kind::Stbn).unwrap();
    let m = generate_vectors(&st, 3, DEFAULT_SWEEPS).unwrap();
    for (c, (space, time)) in component_bands(&m).into_iter().enumerate() {
        let time = time.unwrap();
        println!("unit3 stbn 24x24x8 component {c}: space {space:.4}, time {time:.4}");
        assert!(
            space < 0.5 && time < 0.6,
            "component {c}: space {space}, time {time}"
        );
    }
}
