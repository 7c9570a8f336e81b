//! The energy kernels: a Gaussian of the toroidal distance (Ulichney 1993), or the
//! spatiotemporal kernel of Wolfe et al. 2022, as a list of offsets with integer weights.
//!
//! Weights are integers (the Gaussian times 2^16, rounded), so every energy is an exact sum:
//! the order in which splats land cannot change a bit, which is what makes a mask the same on
//! every thread count and every platform.

use crate::shape::Shape;

/// The scale of a weight: exp(0) = 1 is 2^16.
pub(crate) const ONE: f64 = 65536.0;

/// How far a kernel reaches, in sigmas (exp(-4.5) = 1.1% of the centre weight at the edge).
const REACH: f64 = 3.0;

/// A box of offsets (inclusive, per axis) that a kernel's footprint covers: the tiles a splat
/// touches are those meeting one of these boxes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Reach {
    pub lo: [isize; 3],
    pub hi: [isize; 3],
}

/// One offset of the footprint and its weight.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tap {
    pub d: [isize; 3],
    pub w: u64,
}

/// A kernel: its taps (the centre among them) and the boxes that hold them.
pub(crate) struct Kernel {
    pub taps: Vec<Tap>,
    pub reach: Vec<Reach>,
    /// The largest |offset| per axis.
    pub radius: [isize; 3],
}

/// The offsets of one axis of length `len` within `r`: each residue at most once, so an axis
/// shorter than the footprint is summed over one period (the minimum-image distance).
fn axis_span(len: usize, r: isize) -> (isize, isize) {
    let len = len as isize;
    if 2 * r < len {
        (-r, r)
    } else {
        (-(len - 1) / 2, len / 2)
    }
}

fn weight(d2: f64, two_s2: f64) -> u64 {
    (libm::exp(-d2 / two_s2) * ONE).round() as u64
}

fn reach_of(sigma: f64) -> isize {
    (REACH * sigma).ceil() as isize
}

impl Kernel {
    /// The Gaussian exp(-|d|^2 / (2 sigma^2)) over every axis of `shape`.
    pub(crate) fn gaussian(shape: &Shape, sigma: f64) -> Self {
        let r = reach_of(sigma);
        let span: Vec<(isize, isize)> = (0..3)
            .map(|a| {
                if a < shape.axes() {
                    axis_span(shape.len(a), r)
                } else {
                    (0, 0)
                }
            })
            .collect();
        let two_s2 = 2.0 * sigma * sigma;
        let mut taps = Vec::new();
        for dz in span[2].0..=span[2].1 {
            for dy in span[1].0..=span[1].1 {
                for dx in span[0].0..=span[0].1 {
                    let d2 = (dx * dx + dy * dy + dz * dz) as f64;
                    let w = weight(d2, two_s2);
                    if w > 0 {
                        taps.push(Tap { d: [dx, dy, dz], w });
                    }
                }
            }
        }
        let lo = [span[0].0, span[1].0, span[2].0];
        let hi = [span[0].1, span[1].1, span[2].1];
        Self {
            taps,
            reach: vec![Reach { lo, hi }],
            radius: [hi[0].max(-lo[0]), hi[1].max(-lo[1]), hi[2].max(-lo[2])],
        }
    }

    /// The spatiotemporal kernel: pixels of the same slice repel with the spatial Gaussian,
    /// the same pixel's values in other slices with the temporal one, and no other pair
    /// interacts. This is the separable energy exp(-|dxy|^2 / 2 sigma_s^2 - dt^2 / 2
    /// sigma_t^2) restricted to pairs that share a slice or a pixel, after Wolfe, Morrical,
    /// Akenine-Moller and Ramamoorthi, "Spatiotemporal Blue Noise Masks" (EGSR 2022): each
    /// slice is then a 2D blue-noise mask and each pixel's sequence over time is blue.
    pub(crate) fn spatiotemporal(shape: &Shape, sigma: f64, time_sigma: f64) -> Self {
        let (rs, rt) = (reach_of(sigma), reach_of(time_sigma));
        let (sx, sy, st) = (
            axis_span(shape.len(0), rs),
            axis_span(shape.len(1), rs),
            axis_span(shape.len(2), rt),
        );
        let (two_s2, two_t2) = (2.0 * sigma * sigma, 2.0 * time_sigma * time_sigma);
        let mut taps = Vec::new();
        for dy in sy.0..=sy.1 {
            for dx in sx.0..=sx.1 {
                let w = weight((dx * dx + dy * dy) as f64, two_s2);
                if w > 0 {
                    taps.push(Tap { d: [dx, dy, 0], w });
                }
            }
        }
        for dt in st.0..=st.1 {
            let w = weight((dt * dt) as f64, two_t2);
            if dt != 0 && w > 0 {
                taps.push(Tap { d: [0, 0, dt], w });
            }
        }
        let reach = vec![
            Reach {
                lo: [sx.0, sy.0, 0],
                hi: [sx.1, sy.1, 0],
            },
            Reach {
                lo: [0, 0, st.0],
                hi: [0, 0, st.1],
            },
        ];
        let radius = [sx.1.max(-sx.0), sy.1.max(-sy.0), st.1.max(-st.0)];
        Self {
            taps,
            reach,
            radius,
        }
    }
}
