//! # poisson-benches: poisson-lab beside its peer crates (the criterion bench, the peer table)
//!
//! poisson-lab beside its peers (the crates fast_poisson, poisson-diskus, bluenoise and
//! faster_poisson), each called the same way by the criterion bench (`benches/peers.rs`) and
//! the table bench (`benches/peer_table.rs`): each function generates one set and returns its
//! points as flat f64 coordinates. The peers build only here, never with the core's tests.

use poisson_core::{Algorithm, PointSet, Sampler};

/// One generation by one implementation.
pub type Generator = fn(r: f64, k: usize, seed: u64) -> Vec<f64>;

/// poisson-lab, classic Bridson, one thread (as every peer).
pub fn ours<const N: usize>(r: f64, k: usize, seed: u64) -> Vec<f64> {
    let pts = Sampler::<N>::new(r)
        .with_k(k)
        .with_seed(seed)
        .with_threads(1)
        .generate()
        .expect("valid");
    PointSet::from_points(&pts).coords
}

/// poisson-lab, classic Bridson on every core (the same set as [`ours`]).
pub fn ours_every_core<const N: usize>(r: f64, k: usize, seed: u64) -> Vec<f64> {
    let pts = Sampler::<N>::new(r)
        .with_k(k)
        .with_seed(seed)
        .with_threads(0)
        .generate()
        .expect("valid");
    PointSet::from_points(&pts).coords
}

/// poisson-lab, surface variant.
pub fn ours_surface<const N: usize>(r: f64, k: usize, seed: u64) -> Vec<f64> {
    let pts = Sampler::<N>::new(r)
        .with_k(k)
        .with_seed(seed)
        .with_algorithm(Algorithm::Surface)
        .with_threads(1)
        .generate()
        .expect("valid");
    PointSet::from_points(&pts).coords
}

/// fast_poisson 1.0 (f64 build).
pub fn fast_poisson<const N: usize>(r: f64, k: usize, seed: u64) -> Vec<f64> {
    let p = fast_poisson::Poisson::<N>::new()
        .with_dimensions([1.0; N], r)
        .with_samples(k as u32)
        .with_seed(seed)
        .generate();
    p.into_iter().flatten().collect()
}

/// poisson-diskus 1.0.
pub fn poisson_diskus<const N: usize>(r: f64, k: usize, seed: u64) -> Vec<f64> {
    use rand08::SeedableRng;
    let mut rng = rand08::rngs::SmallRng::seed_from_u64(seed);
    let p = poisson_diskus::bridson_rng(&[1.0; N], r, k, false, &mut rng).expect("valid");
    p.into_iter().flatten().collect()
}

/// faster_poisson 1.3 with its own defaults (its attempts per parent; `k` is not passed):
/// the parental sampler in 2D, its Bridson in 3D and N dimensions.
pub fn faster_poisson_2d(r: f64, _k: usize, seed: u64) -> Vec<f64> {
    let p = faster_poisson::Poisson2D::new().radius(r).seed(Some(seed));
    p.run().into_iter().flatten().collect()
}

/// [`faster_poisson_2d`] in 3D.
pub fn faster_poisson_3d(r: f64, _k: usize, seed: u64) -> Vec<f64> {
    let p = faster_poisson::Poisson3D::new().radius(r).seed(Some(seed));
    p.run().into_iter().flatten().collect()
}

/// [`faster_poisson_2d`] in 4D.
pub fn faster_poisson_4d(r: f64, _k: usize, seed: u64) -> Vec<f64> {
    let p = faster_poisson::PoissonND::<4>::new()
        .radius(r)
        .seed(Some(seed));
    p.run().into_iter().flatten().collect()
}

/// bluenoise 0.2 (2D, f32).
pub fn bluenoise(r: f64, k: usize, seed: u64) -> Vec<f64> {
    let mut b = bluenoise::BlueNoise::<rand09::rngs::SmallRng>::from_seed(1.0, 1.0, r as f32, seed);
    b.with_samples(k as u32);
    b.flat_map(|v| [f64::from(v.x), f64::from(v.y)]).collect()
}
