//! The reference point sets people use instead of blue noise, on the unit square: uniform
//! random points, a jittered grid and the Owen-scrambled 2D Sobol sequence. The accuracy
//! study integrates with them, the viewer compares spectra and the tracer samples with them.

use poisson_core::Rng;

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
