//! Monte Carlo integration on the unit square: integrands with known values, and the
//! reference point sets people use instead of blue noise.

use poisson_core::Rng;

/// A test integrand on `[0, 1)^2` with a known integral.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrand {
    /// Indicator of the disk of radius 0.35 around (0.5, 0.5): discontinuous along a curve.
    Disk,
    /// An isotropic Gaussian, sigma 0.15, centred at (0.45, 0.55): smooth.
    Gaussian,
    /// `x^2 y + y^3 / 2 + x y`: a smooth polynomial.
    Polynomial,
    /// Indicator of `y < 0.2 + 0.45 x`: a slanted step edge.
    Step,
}

const G_SIGMA: f64 = 0.15;
const G_CENTRE: [f64; 2] = [0.45, 0.55];

impl Integrand {
    /// Every integrand, in a stable order.
    pub const ALL: [Self; 4] = [Self::Disk, Self::Gaussian, Self::Polynomial, Self::Step];

    /// A short name for tables and file names.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Disk => "disk",
            Self::Gaussian => "gaussian",
            Self::Polynomial => "polynomial",
            Self::Step => "step",
        }
    }

    /// The value at `p`.
    #[must_use]
    pub fn eval(self, p: [f64; 2]) -> f64 {
        let [x, y] = p;
        match self {
            Self::Disk => f64::from(u8::from(
                (x - 0.5).powi(2) + (y - 0.5).powi(2) < 0.35 * 0.35,
            )),
            Self::Gaussian => {
                let d2 = (x - G_CENTRE[0]).powi(2) + (y - G_CENTRE[1]).powi(2);
                (-d2 / (2.0 * G_SIGMA * G_SIGMA)).exp()
            }
            Self::Polynomial => x * x * y + 0.5 * y * y * y + x * y,
            Self::Step => f64::from(u8::from(y < 0.2 + 0.45 * x)),
        }
    }

    /// The exact integral over the unit square.
    #[must_use]
    pub fn exact(self) -> f64 {
        match self {
            Self::Disk => core::f64::consts::PI * 0.35 * 0.35,
            Self::Gaussian => {
                // Separable: each axis gives sigma sqrt(pi/2) (erf((1-c)/(s sqrt2)) + erf(c/(s sqrt2))).
                let s2 = G_SIGMA * core::f64::consts::SQRT_2;
                G_CENTRE
                    .iter()
                    .map(|&c| {
                        G_SIGMA
                            * (core::f64::consts::PI / 2.0).sqrt()
                            * (libm::erf((1.0 - c) / s2) + libm::erf(c / s2))
                    })
                    .product()
            }
            // 1/6 + 1/8 + 1/4.
            Self::Polynomial => 1.0 / 6.0 + 1.0 / 8.0 + 1.0 / 4.0,
            // The line stays inside the square: 0.2 + 0.45 / 2.
            Self::Step => 0.2 + 0.225,
        }
    }

    /// The mean of the integrand over `points` (x, y pairs): the Monte Carlo estimate.
    #[must_use]
    pub fn estimate(self, points: &[f64]) -> f64 {
        let n = points.len() / 2;
        if n == 0 {
            return 0.0;
        }
        let s: f64 = points
            .chunks_exact(2)
            .map(|c| self.eval([c[0], c[1]]))
            .sum();
        s / n as f64
    }
}

/// A reference point set of `n` points on the unit square.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reference {
    /// Independent uniform points.
    Random,
    /// One uniform point in each cell of an m x m grid, m = round(sqrt n).
    Jittered,
    /// The 2D Sobol sequence, Owen-scrambled per set.
    Sobol,
}

impl Reference {
    /// Every reference, in a stable order.
    pub const ALL: [Self; 3] = [Self::Random, Self::Jittered, Self::Sobol];

    /// A short name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Random => "random",
            Self::Jittered => "jittered",
            Self::Sobol => "sobol-owen",
        }
    }

    /// About `n` points (exactly `n`, except the jittered grid's `m^2`), flat x, y pairs.
    #[must_use]
    pub fn points(self, n: usize, seed: u64) -> Vec<f64> {
        let mut rng = Rng::new(seed ^ 0x005e_ed0f_5eed);
        match self {
            Self::Random => (0..2 * n).map(|_| rng.next_f64()).collect(),
            Self::Jittered => {
                let m = ((n as f64).sqrt().round() as usize).max(1);
                let h = 1.0 / m as f64;
                let mut out = Vec::with_capacity(2 * m * m);
                for j in 0..m {
                    for i in 0..m {
                        out.push((i as f64 + rng.next_f64()) * h);
                        out.push((j as f64 + rng.next_f64()) * h);
                    }
                }
                out
            }
            Self::Sobol => {
                let (sx, sy) = (rng.next_u64() as u32, rng.next_u64() as u32);
                let mut out = Vec::with_capacity(2 * n);
                for i in 0..n as u32 {
                    let [x, y] = sobol2(i);
                    out.push(to_unit(owen(x, sx)));
                    out.push(to_unit(owen(y, sy)));
                }
                out
            }
        }
    }
}

/// The first two Sobol dimensions of point `i` as 32-bit fractions: van der Corput (bit
/// reversal) and the dimension of primitive polynomial x + 1, whose direction numbers follow
/// v_{k+1} = v_k ^ (v_k >> 1) from v_0 = 2^31 (Joe & Kuo's table, first entry).
#[must_use]
pub fn sobol2(i: u32) -> [u32; 2] {
    let x = i.reverse_bits();
    let mut y = 0u32;
    let mut v = 1u32 << 31;
    let mut bits = i;
    while bits != 0 {
        if bits & 1 == 1 {
            y ^= v;
        }
        v ^= v >> 1;
        bits >>= 1;
    }
    [x, y]
}

/// Owen scrambling of a 32-bit fraction by the hash of Burley, "Practical Hash-based Owen
/// Scrambling" (JCGT 2020), after Laine & Karras 2011: on the reversed bits, each bit is
/// flipped by a hash of the bits above it, so the result keeps the net's stratification.
#[must_use]
pub fn owen(x: u32, seed: u32) -> u32 {
    let mut v = x.reverse_bits();
    v ^= v.wrapping_mul(0x3d20_adea);
    v = v.wrapping_add(seed);
    v = v.wrapping_mul((seed >> 16) | 1);
    v ^= v.wrapping_mul(0x0552_6c56);
    v ^= v.wrapping_mul(0x53a2_2864);
    v.reverse_bits()
}

fn to_unit(x: u32) -> f64 {
    (f64::from(x) + 0.5) / 4_294_967_296.0
}

/// Root mean square of the errors of the estimates against the exact value.
#[must_use]
pub fn rmse(estimates: &[f64], exact: f64) -> f64 {
    if estimates.is_empty() {
        return f64::NAN;
    }
    let s: f64 = estimates.iter().map(|e| (e - exact) * (e - exact)).sum();
    (s / estimates.len() as f64).sqrt()
}
