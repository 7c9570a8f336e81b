//! Monte Carlo integration on the unit square: integrands with known values and the RMSE of
//! their estimates; the reference point sets are `poisson_measure::reference`.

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

/// Root mean square of the errors of the estimates against the exact value.
#[must_use]
pub fn rmse(estimates: &[f64], exact: f64) -> f64 {
    if estimates.is_empty() {
        return f64::NAN;
    }
    let s: f64 = estimates.iter().map(|e| (e - exact) * (e - exact)).sum();
    (s / estimates.len() as f64).sqrt()
}
