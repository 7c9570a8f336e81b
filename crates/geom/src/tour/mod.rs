//! Tours: an order of a point set whose path (from each point to the next, not back to the
//! first) is short, as a pen plotter travels between dots with the pen up.
//!
//! The points are first put in the order of a Hilbert curve (`curve.rs`; [`curve_order`]). The order is then
//! cut into pieces of at most [`TourOptions::piece`] consecutive points, each an open path
//! whose two ends stay put, improved by 2-opt and Or-opt moves over each point's nearest
//! neighbours in the piece and by kicks of iterated local search (`local.rs`). A second round
//! cuts the pieces half a piece further on, so no seam of the first round is left unimproved.
//! Pieces are independent, so they run on any number of threads and give the same order.
//!
//! ```
//! use poisson_geom::tour::{TourOptions, path_length, tour};
//! let pts: Vec<f64> = (0..400).map(|i| ((i * 7919) % 400) as f64 / 400.0).collect();
//! let order = tour(&pts, 2, &TourOptions::default()).unwrap();
//! assert_eq!(order.len(), 200);
//! let identity: Vec<usize> = (0..200).collect();
//! assert!(path_length(&pts, 2, &order) < path_length(&pts, 2, &identity));
//! ```

mod curve;
mod local;
mod near;

use crate::error::{Error, Result};
use crate::rng::Rng;

/// Neighbours a point the moves try.
const NEIGHBOURS: usize = 8;

/// Kicks a point by default on sets of up to [`AUTO_KICKS_UP_TO`] points: within 2.1% of
/// LKH-3 at 20,000 blue-noise points (`scripts/tour_compare.py`).
pub const AUTO_KICKS: f64 = 1.0;
/// The size up to which [`AUTO_KICKS`] apply.
pub const AUTO_KICKS_UP_TO: usize = 200_000;
/// Kicks a point by default on larger sets: a million points in under 5 s on 2 cores.
pub const AUTO_KICKS_BEYOND: f64 = 0.3;

/// How hard a tour is worked.
#[derive(Debug, Clone, PartialEq)]
pub struct TourOptions {
    /// Threads (0: as many as the machine has). The order is the same on any number.
    pub threads: usize,
    /// Points a piece at most.
    pub piece: usize,
    /// Kicks of iterated local search a point (0: local moves only); `None`: [`AUTO_KICKS`]
    /// up to [`AUTO_KICKS_UP_TO`] points, [`AUTO_KICKS_BEYOND`] past them.
    pub kicks: Option<f64>,
    /// Seed of the kicks.
    pub seed: u64,
}

impl Default for TourOptions {
    fn default() -> Self {
        Self {
            threads: 0,
            piece: 8192,
            kicks: None,
            seed: 0,
        }
    }
}

/// A short open path through the `coords.len() / dim` points: their indices in path order.
///
/// # Errors
/// [`Error::Parameter`] naming `dim` (0, or not dividing the coordinates), `points` (a
/// coordinate that is not finite), `piece` (below 8) or `kicks` (negative or not finite).
pub fn tour(coords: &[f64], dim: usize, opts: &TourOptions) -> Result<Vec<usize>> {
    check(coords, dim, opts)?;
    let n = coords.len() / dim;
    if n <= 3 {
        return Ok((0..n).collect());
    }
    let mut order = curve::hilbert_order(coords, dim);
    let kicks = opts.kicks.unwrap_or(if n <= AUTO_KICKS_UP_TO {
        AUTO_KICKS
    } else {
        AUTO_KICKS_BEYOND
    });
    let piece = opts.piece.min(n);
    let threads = match opts.threads {
        0 => std::thread::available_parallelism().map_or(1, usize::from),
        t => t,
    };
    for (round, offset) in [0, piece / 2].into_iter().enumerate() {
        if round == 1 && piece >= n {
            break;
        }
        let mut bounds: Vec<(usize, usize)> = Vec::new();
        let mut at = 0;
        if offset > 0 {
            bounds.push((0, offset));
            at = offset;
        }
        while at < n {
            let end = (at + piece).min(n);
            bounds.push((at, end));
            at = end;
        }
        let improved = improve_pieces(coords, dim, &order, &bounds, (opts, kicks), round, threads);
        for ((start, _), got) in bounds.iter().zip(improved) {
            order[*start..*start + got.len()].copy_from_slice(&got);
        }
    }
    Ok(order.into_iter().map(|i| i as usize).collect())
}

/// Each piece `order[start..end]` improved, on `threads` threads (pieces dealt in turn).
fn improve_pieces(
    coords: &[f64],
    dim: usize,
    order: &[u32],
    bounds: &[(usize, usize)],
    (opts, kicks): (&TourOptions, f64),
    round: usize,
    threads: usize,
) -> Vec<Vec<u32>> {
    let work = |p: usize| {
        let (start, end) = bounds[p];
        let seed =
            opts.seed ^ ((round as u64) << 32) ^ (p as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        improve(coords, dim, &order[start..end], kicks, seed)
    };
    let threads = threads.clamp(1, bounds.len().max(1));
    if threads == 1 {
        return (0..bounds.len()).map(work).collect();
    }
    let mut out: Vec<Vec<u32>> = vec![Vec::new(); bounds.len()];
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let work = &work;
                s.spawn(move || {
                    (t..bounds.len())
                        .step_by(threads)
                        .map(|p| (p, work(p)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        for h in handles {
            for (p, got) in h.join().unwrap_or_default() {
                out[p] = got;
            }
        }
    });
    out
}

/// One piece's points (global indices, in their current order) as a shorter path with the
/// same two ends.
fn improve(coords: &[f64], dim: usize, piece: &[u32], kicks: f64, seed: u64) -> Vec<u32> {
    let m = piece.len();
    if m <= 3 {
        return piece.to_vec();
    }
    let mut pts = Vec::with_capacity(m * dim);
    for &i in piece {
        pts.extend_from_slice(&coords[i as usize * dim..(i as usize + 1) * dim]);
    }
    let k = NEIGHBOURS.min(m - 1);
    let near = near::nearest(&pts, dim, k);
    let scale = pts
        .iter()
        .fold(0.0f64, |s, x| s.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    let mut path = local::Path::new(&pts, dim, &near, k, scale * 1e-12);
    path.descend();
    path.iterate((kicks * m as f64) as usize, &mut Rng::new(seed));
    path.into_order()
        .into_iter()
        .map(|i| piece[i as usize])
        .collect()
}

/// The smallest and largest coordinate on each axis.
fn extent(coords: &[f64], dim: usize) -> (Vec<f64>, Vec<f64>) {
    let mut lo = vec![f64::INFINITY; dim];
    let mut hi = vec![f64::NEG_INFINITY; dim];
    for p in coords.chunks_exact(dim) {
        for (a, &x) in p.iter().enumerate() {
            lo[a] = lo[a].min(x);
            hi[a] = hi[a].max(x);
        }
    }
    (lo, hi)
}

fn check(coords: &[f64], dim: usize, opts: &TourOptions) -> Result<()> {
    if dim == 0 || !coords.len().is_multiple_of(dim) {
        return Err(Error::parameter_error(
            "dim",
            format!(
                "must be at least 1 and divide the {} coordinates, got {dim}",
                coords.len()
            ),
        ));
    }
    if let Some(i) = coords.iter().position(|x| !x.is_finite()) {
        return Err(Error::parameter_error(
            "points",
            format!("must be finite, got {} at point {}", coords[i], i / dim),
        ));
    }
    if opts.piece < 8 {
        return Err(Error::parameter_error(
            "piece",
            format!("must be at least 8 points, got {}", opts.piece),
        ));
    }
    if let Some(k) = opts.kicks
        && !(k.is_finite() && k >= 0.0)
    {
        return Err(Error::parameter_error(
            "kicks",
            format!("must be a finite number >= 0, got {k}"),
        ));
    }
    Ok(())
}

/// The points in the order of the Hilbert curve through their bounding box (what [`tour`]
/// starts from), ties by index; `dim` must divide the coordinates.
#[must_use]
pub fn curve_order(coords: &[f64], dim: usize) -> Vec<usize> {
    if dim == 0 || coords.len() < dim {
        return (0..coords.len().checked_div(dim).unwrap_or(0)).collect();
    }
    curve::hilbert_order(coords, dim)
        .into_iter()
        .map(|i| i as usize)
        .collect()
}

/// The length of the path through the points in `order` (each point to the next; the pen-up
/// travel of dots plotted in that order).
#[must_use]
pub fn path_length(coords: &[f64], dim: usize, order: &[usize]) -> f64 {
    order
        .windows(2)
        .map(|w| near::dist2(coords, dim, w[0], w[1]).sqrt())
        .sum()
}

#[cfg(test)]
mod tests;
