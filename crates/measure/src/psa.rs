//! Spectral analysis of a 2D point set as the point-set-analysis literature does it (Heck,
//! Schloemer and Deussen, "Blue noise sampling with controlled aliasing", TOG 2013; Schloemer
//! and Deussen's PSA tool): the radially averaged power, its anisotropy, the effective Nyquist
//! frequency and the oscillation, with power normalised so that white noise gives 1 and
//! frequencies in cycles per unit length.
//!
//! A periodic box small enough is analysed whole: its periodogram is exact. Anything else is
//! analysed in square crops of about [`CROP_POINTS`] points that lie inside the domain, each
//! under a Hann window `sin^2(pi u) sin^2(pi v)` and normalised by the sum of squared weights.
//! The window vanishes at the crop's edges, so the domain's own boundary never enters the
//! transform; at integer frequencies of the crop its transform is zero beyond one cycle, so
//! only the bins with |kx| <= 1 and |ky| <= 1 see it. The cost is bounded whatever the size
//! of the set: at most [`MAX_CROPS`] crops per set, K^2 frequencies each.

use crate::spectrum::{Periodogram, Spectrum, Weighted, check_size};
use poisson_core::Error;

/// Points per crop, about.
pub const CROP_POINTS: f64 = 4096.0;
/// Crops analysed per set, at most.
pub const MAX_CROPS: usize = 4;
/// A periodic box with at most this many points is analysed whole.
pub const WHOLE_PERIODIC_MAX: usize = 3 * 4096;
/// The effective Nyquist frequency is where the radial power first reaches this level.
pub const NYQUIST_LEVEL: f64 = 0.1;
/// The largest frequency count per axis the automatic choice makes.
pub const MAX_AUTO_FREQUENCIES: usize = 512;

/// The domain a set was drawn in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Domain {
    /// `(min, max)` per axis.
    pub bounds: [(f64, f64); 2],
    /// The disk inscribed in the bounds instead of the box.
    pub disk: bool,
    /// Both axes periodic (boxes only).
    pub periodic: bool,
}

impl Domain {
    fn extent(&self) -> [f64; 2] {
        [
            self.bounds[0].1 - self.bounds[0].0,
            self.bounds[1].1 - self.bounds[1].0,
        ]
    }

    fn center(&self) -> [f64; 2] {
        [
            0.5 * (self.bounds[0].0 + self.bounds[0].1),
            0.5 * (self.bounds[1].0 + self.bounds[1].1),
        ]
    }

    fn disk_radius(&self) -> f64 {
        0.5 * self.extent()[0].min(self.extent()[1])
    }

    /// The domain's area.
    #[must_use]
    pub fn area(&self) -> f64 {
        if self.disk {
            core::f64::consts::PI * self.disk_radius() * self.disk_radius()
        } else {
            self.extent()[0] * self.extent()[1]
        }
    }

    /// The side of the largest axis-aligned square inside the domain.
    fn largest_square(&self) -> f64 {
        if self.disk {
            self.disk_radius() * core::f64::consts::SQRT_2
        } else {
            self.extent()[0].min(self.extent()[1])
        }
    }

    /// Whether the square `[x, x + s) x [y, y + s)` lies inside the domain.
    fn holds(&self, x: f64, y: f64, s: f64) -> bool {
        let [lo, hi] = [
            [self.bounds[0].0, self.bounds[1].0],
            [self.bounds[0].1, self.bounds[1].1],
        ];
        let tol = 1e-12 * s;
        if x < lo[0] - tol || y < lo[1] - tol || x + s > hi[0] + tol || y + s > hi[1] + tol {
            return false;
        }
        if !self.disk {
            return true;
        }
        let c = self.center();
        let r = self.disk_radius() * (1.0 + 1e-12);
        [[x, y], [x + s, y], [x, y + s], [x + s, y + s]]
            .iter()
            .all(|p| (p[0] - c[0]).hypot(p[1] - c[1]) <= r)
    }
}

/// What an analysis asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Request {
    /// The domain of the sets.
    pub domain: Domain,
    /// The sampling radius: the default frequency range reaches 2 / radius. `None` estimates
    /// it from the density (Bridson's sets hold about 0.615 / r^2 points per unit area).
    pub radius: Option<f64>,
    /// Frequencies per axis (even); `None` chooses from the radius and the crop.
    pub frequencies: Option<usize>,
}

/// The analysis of one or more sets.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// Points, summed over the sets.
    pub n: usize,
    /// Sets analysed.
    pub sets: usize,
    /// Squares analysed (crops, or one per set for a whole periodic box).
    pub squares: usize,
    /// Side of the analysed squares, in domain units.
    pub side: f64,
    /// The radius the frequency range was chosen from: the one asked for, or the estimate
    /// from the density.
    pub radius: f64,
    /// Whether the squares were windowed crops (else whole periodic boxes).
    pub windowed: bool,
    /// The mean periodogram over every square, `K x K` integer frequencies of the square.
    pub spectrum: Spectrum,
    /// Frequency of each radial bin, cycles per unit length: bins 1 to K/2 - 1 for a whole
    /// periodic box (DC is left out), 2 to K/2 - 1 for windowed crops (bin 1 holds the
    /// window's own transform).
    pub frequencies: Vec<f64>,
    /// Radial mean power per bin (white noise: 1).
    pub radial: Vec<f64>,
    /// Anisotropy per bin in dB (PSA's `10 log10(var / mean^2)` over the annulus).
    pub anisotropy_db: Vec<f64>,
    /// The lowest frequency at which the radial power reaches [`NYQUIST_LEVEL`]: below it
    /// the spectrum is blue (cycles per unit length). The last frequency when it never does.
    pub effective_nyquist: f64,
    /// The ringing that aliases as structure: the largest deviation `|P - 1|` of the radial
    /// power from the white level past the rising edge (from the first bin above the
    /// effective Nyquist frequency where the power reaches 1). 0 when it never does.
    pub oscillation: f64,
}

impl Analysis {
    /// The periodogram as a log-scaled picture (see [`Spectrum::image`]) with DC left out:
    /// the frequencies the analysis does not report (DC, and for windowed crops the window's
    /// own lobe, |kx| <= 1 and |ky| <= 1) are drawn black, so the picture shows the set, not
    /// the domain.
    #[must_use]
    pub fn image(&self) -> image::RgbaImage {
        let mut s = self.spectrum.clone();
        let reach: i64 = if self.windowed { 1 } else { 0 };
        let half = (s.size / 2) as i64;
        for ky in -reach..=reach {
            for kx in -reach..=reach {
                if (-half..half).contains(&kx) && (-half..half).contains(&ky) {
                    let i = ((ky + half) as usize) * s.size + (kx + half) as usize;
                    s.power[i] = 0.0;
                }
            }
        }
        s.image()
    }

    /// The object `poisson-lab spectrum --json` prints and the Python package returns:
    /// `n`, `sets`, `frequencies`, `radial`, `anisotropy_db` (the three arrays of one length),
    /// `effective_nyquist`, `oscillation`, and `squares`, `side`, `radius`, `windowed`,
    /// `frequencies_per_axis`. Non-finite numbers become null.
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "n": self.n,
            "sets": self.sets,
            "frequencies": self.frequencies,
            "radial": self.radial,
            "anisotropy_db": self.anisotropy_db,
            "effective_nyquist": self.effective_nyquist,
            "oscillation": self.oscillation,
            "squares": self.squares,
            "side": self.side,
            "radius": self.radius,
            "windowed": self.windowed,
            "frequencies_per_axis": self.spectrum.size,
        })
    }

    /// The mean radial power over the frequencies in `[lo, hi]` (cycles per unit length);
    /// NaN when no bin falls inside.
    #[must_use]
    pub fn band_mean(&self, lo: f64, hi: f64) -> f64 {
        let v: Vec<f64> = self
            .frequencies
            .iter()
            .zip(&self.radial)
            .filter(|(f, _)| **f >= lo && **f <= hi)
            .map(|(_, p)| *p)
            .collect();
        if v.is_empty() {
            f64::NAN
        } else {
            v.iter().sum::<f64>() / v.len() as f64
        }
    }
}

/// One square of the analysis: its points in fixed point over the square, with weights.
fn square(points: &[[f64; 2]], x: f64, y: f64, s: f64, window: bool) -> Weighted {
    let mut local = Vec::new();
    let mut weights = Vec::new();
    for p in points {
        let (u, v) = ((p[0] - x) / s, (p[1] - y) / s);
        if !((0.0..1.0).contains(&u) && (0.0..1.0).contains(&v)) {
            continue;
        }
        let w = if window {
            let (a, b) = (
                (core::f64::consts::PI * u).sin(),
                (core::f64::consts::PI * v).sin(),
            );
            a * a * b * b
        } else {
            1.0
        };
        local.push([u, v]);
        weights.push(w as f32);
    }
    Weighted {
        points: crate::spectrum::to_fixed(&local, [(0.0, 1.0), (0.0, 1.0)]),
        weights,
    }
}

/// The lower-left corners of up to [`MAX_CROPS`] non-overlapping squares of side `s` inside
/// the domain, spread over it.
fn crops(domain: &Domain, s: f64) -> Vec<[f64; 2]> {
    let [ex, ey] = domain.extent();
    let (nx, ny) = ((ex / s).floor() as usize, (ey / s).floor() as usize);
    let (x0, y0) = (
        domain.bounds[0].0 + 0.5 * (ex - nx as f64 * s),
        domain.bounds[1].0 + 0.5 * (ey - ny as f64 * s),
    );
    let mut inside: Vec<[f64; 2]> = (0..ny)
        .flat_map(|j| (0..nx).map(move |i| [x0 + i as f64 * s, y0 + j as f64 * s]))
        .filter(|c| domain.holds(c[0], c[1], s))
        .collect();
    if inside.is_empty() {
        // The domain is smaller than a crop: its largest square, centred.
        let side = domain.largest_square();
        let c = domain.center();
        inside.push([c[0] - 0.5 * side, c[1] - 0.5 * side]);
    }
    let step = inside.len().div_ceil(MAX_CROPS).max(1);
    inside.into_iter().step_by(step).take(MAX_CROPS).collect()
}

/// Analyses `sets` (each the 2D points of one set in `request.domain`) with the periodogram
/// of `backend` ([`crate::spectrum::Cpu`] here, a GPU through `poisson-gpu`); the numbers
/// agree to float precision whichever computes them.
///
/// # Errors
/// No points, a set of one point, an odd or out-of-range frequency count, bad bounds (the
/// core's [`Error`], converted), and the backend's own.
pub fn analyse<B: Periodogram>(
    sets: &[Vec<[f64; 2]>],
    request: &Request,
    backend: &B,
) -> Result<Analysis, B::Error> {
    let d = &request.domain;
    let [ex, ey] = d.extent();
    if !(ex.is_finite() && ey.is_finite() && ex > 0.0 && ey > 0.0) {
        return Err(Error::parameter_error(
            "bounds",
            format!(
                "must be finite with min < max on both axes, got {:?}",
                d.bounds
            ),
        )
        .into());
    }
    let n: usize = sets.iter().map(Vec::len).sum();
    let most = sets.iter().map(Vec::len).max().unwrap_or(0);
    if most < 2 {
        return Err(Error::parameter_error(
            "points",
            format!("must number at least 2 in some set for a spectrum, got {most}"),
        )
        .into());
    }
    if let Some(k) = request.frequencies {
        check_size(k)?;
    }
    let density = n as f64 / sets.len() as f64 / d.area();
    let radius = request
        .radius
        .filter(|r| r.is_finite() && *r > 0.0)
        .unwrap_or_else(|| (0.615 / density).sqrt());
    let whole =
        d.periodic && !d.disk && most <= WHOLE_PERIODIC_MAX && (ex - ey).abs() <= 1e-12 * ex;
    let side = if whole {
        ex
    } else {
        (CROP_POINTS / density).sqrt().min(d.largest_square())
    };
    let corners = if whole {
        vec![[d.bounds[0].0, d.bounds[1].0]]
    } else {
        crops(d, side)
    };
    let squares: Vec<Weighted> = sets
        .iter()
        .flat_map(|set| {
            corners
                .iter()
                .map(move |c| square(set, c[0], c[1], side, !whole))
        })
        .filter(|w| w.points.len() >= 2)
        .collect();
    if squares.is_empty() {
        return Err(Error::parameter_error(
            "points",
            "must number at least 2 in some analysed square (do the bounds match the points?)",
        )
        .into());
    }
    // Reach 2 / r in cycles per unit length: K / 2 >= 2 side / r.
    let k = request.frequencies.unwrap_or_else(|| {
        let half = (2.0 * side / radius).ceil() as usize;
        (2 * half).clamp(16, MAX_AUTO_FREQUENCIES)
    });
    let spectrum = backend.periodogram_weighted(&squares, k)?;
    let (radial_all, aniso_all) = (spectrum.radial_mean(), spectrum.anisotropy_db());
    // Bin 0 is DC. Under the window, bin 1 holds the window's own transform (|kx|, |ky| <= 1),
    // N times larger than any structure: crops report from bin 2.
    let first = if whole { 1 } else { 2 }.min(radial_all.len().saturating_sub(1));
    let frequencies: Vec<f64> = (first..radial_all.len()).map(|b| b as f64 / side).collect();
    let radial = radial_all[first..].to_vec();
    let anisotropy_db = aniso_all[first..].to_vec();
    let nyquist_bin = (0..radial.len())
        .find(|&i| radial[i] >= NYQUIST_LEVEL)
        .unwrap_or(radial.len().saturating_sub(1));
    let effective_nyquist = frequencies.get(nyquist_bin).copied().unwrap_or(0.0);
    // The ringing past the rising edge: from the first bin that reaches the white level.
    let edge = (nyquist_bin..radial.len())
        .find(|&i| radial[i] >= 1.0)
        .unwrap_or(radial.len());
    let oscillation = radial[edge..]
        .iter()
        .map(|p| (p - 1.0).abs())
        .fold(0.0, f64::max);
    Ok(Analysis {
        n,
        sets: sets.len(),
        squares: squares.len(),
        side,
        radius,
        windowed: !whole,
        spectrum,
        frequencies,
        radial,
        anisotropy_db,
        effective_nyquist,
        oscillation,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum::Cpu;

    fn white(n: usize, seed: u64) -> Vec<[f64; 2]> {
        let mut rng = poisson_core::Rng::new(seed);
        (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect()
    }

    fn unit(disk: bool, periodic: bool) -> Domain {
        Domain {
            bounds: [(0.0, 1.0), (0.0, 1.0)],
            disk,
            periodic,
        }
    }

    #[test]
    fn crops_lie_inside_the_domain() {
        for disk in [false, true] {
            let d = unit(disk, false);
            for s in [0.1f64, 0.3, 0.7, 2.0] {
                let side = s.min(d.largest_square());
                let c = crops(&d, side);
                assert!(!c.is_empty() && c.len() <= MAX_CROPS);
                assert!(c.iter().all(|c| d.holds(c[0], c[1], side)), "{disk} {s}");
            }
        }
    }

    #[test]
    fn white_noise_is_flat_at_one() {
        let sets: Vec<Vec<[f64; 2]>> = (0..4).map(|s| white(20_000, s)).collect();
        let req = Request {
            domain: unit(false, false),
            radius: Some(0.01),
            frequencies: Some(64),
        };
        let a = analyse(&sets, &req, &Cpu).unwrap();
        assert!(a.windowed);
        let band = a.band_mean(a.frequencies[0], a.frequencies[a.frequencies.len() - 1]);
        assert!((band - 1.0).abs() < 0.05, "{band}");
        assert_eq!(a.frequencies.len(), a.radial.len());
        assert_eq!(a.frequencies.len(), a.anisotropy_db.len());
    }

    #[test]
    fn the_picture_leaves_dc_and_the_window_out() {
        let req = Request {
            domain: unit(false, false),
            radius: Some(0.01),
            frequencies: Some(32),
        };
        let a = analyse(&[white(5000, 3)], &req, &Cpu).unwrap();
        let img = a.image();
        // DC sits at column K/2, row K/2 - 1 (row 0 is the highest ky).
        for (x, y) in [(16, 15), (15, 15), (17, 14), (17, 16)] {
            assert_eq!(img.get_pixel(x, y).0[0], 0, "({x}, {y})");
        }
        // White noise elsewhere: mid-grey on average.
        let mean = img.pixels().map(|p| f64::from(p.0[0])).sum::<f64>() / (32.0 * 32.0);
        assert!(mean > 100.0, "{mean}");
    }

    #[test]
    fn bad_input_names_the_parameter() {
        let req = Request {
            domain: unit(false, false),
            radius: None,
            frequencies: None,
        };
        for sets in [vec![], vec![vec![]], vec![vec![[0.5, 0.5]]]] {
            let e = analyse(&sets, &req, &Cpu).unwrap_err();
            assert_eq!(e.parameter(), Some("points"), "{e}");
        }
        let odd = Request {
            frequencies: Some(33),
            ..req
        };
        let e = analyse(&[white(100, 1)], &odd, &Cpu).unwrap_err();
        assert_eq!(e.parameter(), Some("frequencies"), "{e}");
    }
}
