//! Unit-vector masks: every pixel a unit vector in 2D or 3D, arranged so that nearby pixels
//! (in space, and for a spatiotemporal mask in time) hold vectors far apart.
//!
//! The energy is blue-noise dithered sampling's (I. Georgiev and M. Fajardo, "Blue-noise
//! dithered sampling", SIGGRAPH 2016 Talks): E = sum over pairs of w(p - q) exp(-|v_p -
//! v_q|^(d/2) / sigma_v^2), d the vectors' dimension, sigma_v = 1, w the mask's kernel (a
//! Gaussian, or for a spatiotemporal mask the kernel of Wolfe et al. 2022 that only couples a
//! pixel with its slice and its own column). It is lowered by swaps: a pixel and one of its
//! kernel's neighbours exchange vectors when that lowers E. The vectors themselves are a fixed
//! uniform set, so the swaps only arrange them; every swap is decided in exact order on one
//! thread, so the mask is the same on any thread count.

use crate::error::{NoiseError, Result};
use crate::kernel::{Kernel, ONE};
use crate::settings::{Kind, Settings};
use crate::shape::Shape;
use poisson_geom::rng::Rng;

/// Swap trials per pixel by default: the low band falls from 1 (white) to about 0.15 for
/// 2D vectors on a 64x64 mask (measured by the tests' probe), and keeps falling slowly after.
pub const DEFAULT_SWEEPS: usize = 16;

/// A unit-vector mask.
#[derive(Clone, Debug, PartialEq)]
pub struct VectorMask {
    shape: Shape,
    dim: usize,
    values: Vec<f32>,
}

impl VectorMask {
    /// The shape.
    #[must_use]
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// The vectors' dimension (2 or 3).
    #[must_use]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Every pixel's vector, `dim` values a pixel, x fastest.
    #[must_use]
    pub fn values(&self) -> &[f32] {
        &self.values
    }
}

/// A uniform unit vector from two uniforms (Archimedes' theorem on the sphere in 3D).
fn unit(dim: usize, rng: &mut Rng) -> [f64; 3] {
    let phi = std::f64::consts::TAU * rng.next_f64();
    let (s, c) = (libm::sin(phi), libm::cos(phi));
    if dim == 2 {
        return [c, s, 0.0];
    }
    let z = 2.0 * rng.next_f64() - 1.0;
    let r = libm::sqrt((1.0 - z * z).max(0.0));
    [r * c, r * s, z]
}

/// Entries of the table of exp(-|a - b|^(d/2)) over |a - b|^2 in [0, 4].
const TABLE: usize = 1 << 12;

struct Swapper {
    shape: Shape,
    /// Each tap's offset in the flat index, for pixels whose footprint does not wrap.
    flat: Vec<isize>,
    radius: [isize; 3],
    /// exp(-|a - b|^(d/2)) at |a - b|^2 = 4 i / TABLE, one entry past the end.
    table: Vec<f64>,
    /// The taps other than the centre, with weights as reals.
    taps: Vec<([isize; 3], f64)>,
    v: Vec<[f64; 3]>,
}

impl Swapper {
    fn neighbour(&self, c: [usize; 3], d: [isize; 3]) -> usize {
        let q: [usize; 3] = std::array::from_fn(|a| {
            (c[a] as isize + d[a]).rem_euclid(self.shape.len(a) as isize) as usize
        });
        self.shape.index(q)
    }

    /// exp(-|a - b|^(d/2)), interpolated in the table (the same table everywhere, so the
    /// same bits on every platform).
    fn g(&self, a: &[f64; 3], b: &[f64; 3]) -> f64 {
        let d2: f64 = (0..3).map(|k| (a[k] - b[k]) * (a[k] - b[k])).sum();
        let x = (d2 * (TABLE as f64 / 4.0)).min(TABLE as f64 - 1e-9);
        let i = x as usize;
        let f = x - i as f64;
        self.table[i] + f * (self.table[i + 1] - self.table[i])
    }

    /// The change of E if pixels `a` and `b` swapped vectors.
    fn delta(&self, a: usize, b: usize) -> f64 {
        let mut d = 0.0;
        for (p, q) in [(a, b), (b, a)] {
            let c = self.shape.coords(p);
            let inside = (0..3).all(|k| {
                let (x, r) = (c[k] as isize, self.radius[k]);
                x >= r && x + r < self.shape.len(k) as isize
            });
            let (vp, vq) = (self.v[p], self.v[q]);
            for (t, &(off, w)) in self.taps.iter().enumerate() {
                let n = if inside {
                    (p as isize + self.flat[t]) as usize
                } else {
                    self.neighbour(c, off)
                };
                if n == q || n == p {
                    continue;
                }
                let vn = &self.v[n];
                d += w * (self.g(&vq, vn) - self.g(&vp, vn));
            }
        }
        d
    }

    fn run(&mut self, trials: usize, rng: &mut Rng) {
        let n = self.shape.pixels();
        for _ in 0..trials {
            let a = rng.below(n);
            let (off, _) = self.taps[rng.below(self.taps.len())];
            let b = self.neighbour(self.shape.coords(a), off);
            if a != b && self.delta(a, b) < 0.0 {
                self.v.swap(a, b);
            }
        }
    }

    /// E over every pair (each counted once), for the tests.
    fn energy(&self) -> f64 {
        let mut e = 0.0;
        for p in 0..self.shape.pixels() {
            let c = self.shape.coords(p);
            for &(off, w) in &self.taps {
                let q = self.neighbour(c, off);
                if q != p {
                    e += 0.5 * w * self.g(&self.v[p], &self.v[q]);
                }
            }
        }
        e
    }
}

fn swapper(settings: &Settings, kernel: &Kernel, dim: usize, rng: &mut Rng) -> Swapper {
    let taps = kernel
        .taps
        .iter()
        .filter(|t| t.d != [0, 0, 0])
        .map(|t| (t.d, t.w as f64 / ONE))
        .collect();
    let v = (0..settings.shape.pixels())
        .map(|_| unit(dim, rng))
        .collect();
    let (w, h) = (
        settings.shape.len(0) as isize,
        settings.shape.len(1) as isize,
    );
    let flat = kernel
        .taps
        .iter()
        .filter(|t| t.d != [0, 0, 0])
        .map(|t| t.d[0] + w * (t.d[1] + h * t.d[2]))
        .collect();
    // |a - b|^(d/2): d = 2 gives the distance, d = 3 its 1.5th power.
    let table = (0..=TABLE)
        .map(|i| {
            let d2 = 4.0 * i as f64 / TABLE as f64;
            libm::exp(-if dim == 2 {
                libm::sqrt(d2)
            } else {
                libm::pow(d2, 0.75)
            })
        })
        .collect();
    Swapper {
        shape: settings.shape,
        flat,
        radius: kernel.radius,
        table,
        taps,
        v,
    }
}

fn kernel_of(settings: &Settings) -> Kernel {
    if settings.kind == Kind::Stbn {
        Kernel::spatiotemporal(&settings.shape, settings.sigma, settings.time_sigma)
    } else {
        Kernel::gaussian(&settings.shape, settings.sigma)
    }
}

/// A unit-vector mask of `dim` (2 or 3) components, `sweeps` swap trials a pixel.
///
/// # Errors
/// [`NoiseError::Mismatch`] (`values`) for a `dim` other than 2 or 3 or a mask of one pixel.
pub fn generate_vectors(settings: &Settings, dim: usize, sweeps: usize) -> Result<VectorMask> {
    if !(2..=3).contains(&dim) || settings.shape.pixels() < 2 {
        return Err(NoiseError::Mismatch {
            what: "values",
            detail: format!(
                "unit vectors need 2 or 3 components and 2 or more pixels, got {dim} on {}",
                settings.shape
            ),
        });
    }
    let kernel = kernel_of(settings);
    let mut rng = Rng::new(settings.seed);
    let mut s = swapper(settings, &kernel, dim, &mut rng);
    s.run(sweeps * settings.shape.pixels(), &mut rng);
    let values =
        s.v.iter()
            .flat_map(|v| v[..dim].iter().map(|&x| x as f32).collect::<Vec<_>>())
            .collect();
    Ok(VectorMask {
        shape: settings.shape,
        dim,
        values,
    })
}

/// The energy E of a mask's vectors under its settings' kernel, before any swap (`sweeps`
/// 0) and after `sweeps` a pixel: what the swaps achieve, for tests and benchmarks.
#[must_use]
pub fn vector_energy(settings: &Settings, dim: usize, sweeps: usize) -> f64 {
    let kernel = kernel_of(settings);
    let mut rng = Rng::new(settings.seed);
    let mut s = swapper(settings, &kernel, dim, &mut rng);
    s.run(sweeps * settings.shape.pixels(), &mut rng);
    s.energy()
}
