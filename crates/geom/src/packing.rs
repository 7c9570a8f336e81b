//! Packing: the densest known packing of equal balls, the largest radius a count of points can
//! have in a volume (the sampler's first guess for a count, and the denominator of rho), and a
//! set's bounding box.

use crate::domain::unit_ball_volume;

/// Densest known packing density Delta_d of equal balls in `d` dimensions (d = 1..=12), the
/// denominator of rho. d <= 8 are proven optimal or the lattice optima A1, A2, A3, D4, D5, E6,
/// E7, E8 (pi/sqrt12, pi/sqrt18, pi^2/16, pi^2 sqrt2/30, pi^3 sqrt3/144, pi^3/105, pi^4/384);
/// 9..=12 are the best known (Lambda9, P10c, K11 family, K12) from Conway and Sloane's
/// table of center densities delta (Delta = delta * V_d). Lagae and Dutre, "A Comparison of
/// Methods for Generating Poisson Disk Distributions", CGF 2008, define rho with them.
#[must_use]
pub fn packing_density(d: usize) -> Option<f64> {
    use core::f64::consts::PI;
    let center = |delta: f64| delta * unit_ball_volume(d);
    Some(match d {
        1 => 1.0,
        2 => PI / 12f64.sqrt(),
        3 => PI / 18f64.sqrt(),
        4 => PI * PI / 16.0,
        5 => PI * PI * 2f64.sqrt() / 30.0,
        6 => PI * PI * PI * 3f64.sqrt() / 144.0,
        7 => PI * PI * PI / 105.0,
        8 => PI * PI * PI * PI / 384.0,
        9 => center(1.0 / (16.0 * 2f64.sqrt())),
        10 => center(5.0 / 128.0),
        11 => center(9.0 / 256.0),
        12 => center(1.0 / 27.0),
        _ => return None,
    })
}

/// The largest radius `n` points can have in a domain of `volume` in `d` dimensions,
/// `r_max = 2 (Delta_d V / (n V_d))^(1/d)`; `None` for `d > 12` or `n == 0`.
#[must_use]
pub fn r_max(n: usize, volume: f64, d: usize) -> Option<f64> {
    if n == 0 || d == 0 {
        return None;
    }
    let delta = packing_density(d)?;
    Some(
        2.0 * libm::pow(
            delta * volume / (n as f64 * unit_ball_volume(d)),
            1.0 / d as f64,
        ),
    )
}

/// The smallest box holding every point of `coords` (`n * dim` values): `(min, max)` per
/// axis, `(inf, -inf)` on every axis when there is no point.
#[must_use]
pub fn bounding_box(coords: &[f64], dim: usize) -> Vec<(f64, f64)> {
    let mut b = vec![(f64::INFINITY, f64::NEG_INFINITY); dim];
    for p in coords.chunks_exact(dim.max(1)) {
        for (a, (lo, hi)) in b.iter_mut().enumerate() {
            *lo = lo.min(p[a]);
            *hi = hi.max(p[a]);
        }
    }
    b
}
