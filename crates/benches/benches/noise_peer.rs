//! Issue 27's peer comparison: a 64x64 void-and-cluster mask from `poisson-noise` and from the
//! `blue-noise` crate (0.2.2), alternated in one run, median of `RUNS` (default 5) each, and
//! each mask's worst low-band energy over the levels 5%..95% (white noise 1; the median over
//! the runs' seeds), sigma 1.9 for both (the peer's default).
//!
//! `cargo bench -p poisson-benches --features blue-noise --bench noise_peer [-- SIDE ...]`

use blue_noise::{BlueNoiseConfig, BlueNoiseGenerator};
use poisson_measure::mask::{five_percent_steps, mask_levels, ranks_of};
use poisson_noise::{Kind, Settings, generate};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn worst(side: usize, ranks: &[u32]) -> f64 {
    mask_levels(&[side, side], ranks, &five_percent_steps())
        .expect("a mask")
        .iter()
        .map(|s| s.low_band)
        .fold(0.0, f64::max)
}

fn main() {
    let runs: usize = std::env::var("RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let mut sides: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    if sides.is_empty() {
        sides.push(64);
    }
    println!(
        "| size | poisson-noise (s) | blue-noise 0.2.2 (s) | ratio | low band ours | low band peer |"
    );
    println!("|---|---|---|---|---|---|");
    for side in sides {
        let ours_settings = Settings::new(&[side, side], Kind::VoidCluster)
            .expect("size")
            .with_sigma(1.9)
            .expect("sigma");
        let (mut ours, mut peer) = (Vec::new(), Vec::new());
        let (mut ours_band, mut peer_band) = (Vec::new(), Vec::new());
        for run in 0..runs {
            let t = Instant::now();
            let m = generate(&ours_settings.with_seed(run as u64), 1).expect("a mask");
            ours.push(t.elapsed().as_secs_f64());
            ours_band.push(worst(side, m.ranks()));
            let config = BlueNoiseConfig {
                width: side,
                height: side,
                sigma: 1.9,
                seed: Some(run as u32),
                verbose: false,
                ..Default::default()
            };
            let t = Instant::now();
            let r = BlueNoiseGenerator::new(config)
                .expect("config")
                .generate()
                .expect("a peer mask");
            peer.push(t.elapsed().as_secs_f64());
            peer_band.push(worst(
                side,
                &ranks_of(&r.data.iter().map(|&v| u32::from(v)).collect::<Vec<_>>()),
            ));
        }
        let (o, p) = (median(ours), median(peer));
        println!(
            "| {side}x{side} | {o:.4} | {p:.4} | {:.0}x | {:.4} | {:.4} |",
            p / o,
            median(ours_band),
            median(peer_band)
        );
    }
}
