//! Metrics of a point set in any dimension: exact minimum distance, close pairs, the
//! normalized radius rho and coverage.
//!
//! Point sets are flat `&[f64]` slices of `n * dim` coordinates, so the functions serve any
//! dimension chosen at run time (the CLI's `stats` reads files of any width).

use poisson_core::{Rng, packing::bounding_box, packing::r_max};
use std::collections::HashMap;

/// The normalized radius `rho = r / r_max`: 1 for the densest packing, about 0.75 for
/// Bridson in 2D, 0.01 for random points taken at their own minimum distance.
#[must_use]
pub fn rho(r: f64, n: usize, volume: f64, d: usize) -> Option<f64> {
    r_max(n, volume, d).map(|m| r / m)
}

/// Axis bounds of a periodic domain, one `(min, max)` per axis; `None` means Euclidean.
pub type Periodic<'a> = Option<&'a [(f64, f64)]>;

/// The grid cell of `p` on the first `axes` axes, wrapped on periodic ones.
fn cell_key(p: &[f64], axes: usize, lo: &[f64], side: &[f64], dims: &[i64]) -> [i64; 4] {
    let mut k = [0i64; 4];
    for a in 0..axes {
        let t = ((p[a] - lo[a]) / side[a]).floor();
        k[a] = (t.clamp(-(1i64 << 52) as f64, (1i64 << 52) as f64)) as i64;
        if dims[a] != i64::MAX {
            k[a] = k[a].rem_euclid(dims[a]);
        }
    }
    k
}

/// A bucket grid over the first few axes, for pair searches within a distance `h`.
pub(crate) struct PairGrid<'a> {
    coords: &'a [f64],
    dim: usize,
    axes: usize,
    lo: Vec<f64>,
    side: Vec<f64>,
    dims: Vec<i64>,
    extent: Option<Vec<f64>>,
    order: Vec<u32>,
    /// Each occupied cell's run of `order`, in key order: what the pair walk iterates.
    runs: Vec<([i64; 4], u32, u32)>,
    /// The same runs by key, for lookups only (never iterated, so hash order cannot leak).
    cells: HashMap<[i64; 4], (u32, u32)>,
}

impl<'a> PairGrid<'a> {
    pub(crate) fn new(coords: &'a [f64], dim: usize, h: f64, periodic: Periodic<'_>) -> Self {
        let n = coords.len() / dim;
        let axes = dim.min(4);
        let (mut lo, _): (Vec<f64>, Vec<f64>) =
            bounding_box(coords, dim).into_iter().take(axes).unzip();
        let mut side = vec![h; axes];
        let mut dims = vec![i64::MAX; axes];
        let extent = periodic.map(|b| b.iter().map(|(a, z)| z - a).collect::<Vec<_>>());
        if let Some(b) = periodic {
            for a in 0..axes {
                let l = b[a].1 - b[a].0;
                let cells = ((l / h).floor() as i64).clamp(1, 1 << 40);
                lo[a] = b[a].0;
                side[a] = l / cells as f64;
                dims[a] = cells;
            }
        }
        let key = |p: &[f64]| cell_key(p, axes, &lo, &side, &dims);
        let mut keyed: Vec<([i64; 4], u32)> = coords
            .chunks_exact(dim)
            .enumerate()
            .map(|(i, p)| (key(p), i as u32))
            .collect();
        keyed.sort_unstable();
        let mut cells = HashMap::with_capacity(n);
        let mut runs = Vec::new();
        let mut start = 0;
        while start < keyed.len() {
            let mut end = start + 1;
            while end < keyed.len() && keyed[end].0 == keyed[start].0 {
                end += 1;
            }
            cells.insert(keyed[start].0, (start as u32, end as u32));
            runs.push((keyed[start].0, start as u32, end as u32));
            start = end;
        }
        Self {
            coords,
            dim,
            axes,
            lo,
            side,
            dims,
            extent,
            order: keyed.into_iter().map(|(_, i)| i).collect(),
            runs,
            cells,
        }
    }

    /// Calls `f(j, d2)` for every point `j` in the cells around `p` (every point closer than
    /// the cell side is among them) until `f` returns false.
    fn near(&self, p: &[f64], visited: &mut Vec<[i64; 4]>, mut f: impl FnMut(usize, f64) -> bool) {
        let own = cell_key(p, self.axes, &self.lo, &self.side, &self.dims);
        self.neighbours(own, visited);
        for k in visited.iter() {
            let Some(&(s, e)) = self.cells.get(k) else {
                continue;
            };
            for x in s..e {
                let j = self.order[x as usize] as usize;
                if !f(j, self.dist2(p, self.point(j))) {
                    return;
                }
            }
        }
    }

    /// The cells around `own`, each once (periodic axes with one or two cells wrap onto
    /// themselves).
    fn neighbours(&self, own: [i64; 4], out: &mut Vec<[i64; 4]>) {
        out.clear();
        for c in 0..3usize.pow(self.axes as u32) {
            let mut k = own;
            let mut t = c;
            for a in 0..self.axes {
                k[a] += (t % 3) as i64 - 1;
                t /= 3;
                if self.dims[a] != i64::MAX {
                    k[a] = k[a].rem_euclid(self.dims[a]);
                }
            }
            if !out.contains(&k) {
                out.push(k);
            }
        }
    }

    fn point(&self, i: usize) -> &[f64] {
        &self.coords[i * self.dim..(i + 1) * self.dim]
    }

    fn dist2(&self, a: &[f64], b: &[f64]) -> f64 {
        let mut s = 0.0;
        for i in 0..self.dim {
            let mut d = (a[i] - b[i]).abs();
            if let Some(e) = &self.extent
                && d > 0.5 * e[i]
            {
                d = e[i] - d;
            }
            s += d * d;
        }
        s
    }

    /// Calls `f(i, j, d2)` once for every pair `i < j` closer than `h` (and maybe others),
    /// stopping early when `f` returns false.
    pub(crate) fn pairs(&self, mut f: impl FnMut(usize, usize, f64) -> bool) {
        let mut visited: Vec<[i64; 4]> = Vec::with_capacity(81);
        for &(key, s, e) in &self.runs {
            self.neighbours(key, &mut visited);
            for k in &visited {
                let Some(&(s2, e2)) = self.cells.get(k) else {
                    continue;
                };
                for x in s..e {
                    let i = self.order[x as usize] as usize;
                    let pi = self.point(i);
                    for y in s2..e2 {
                        let j = self.order[y as usize] as usize;
                        if j <= i {
                            continue;
                        }
                        if !f(i, j, self.dist2(pi, self.point(j))) {
                            return;
                        }
                    }
                }
            }
        }
    }
}

/// Checks a flat coordinate slice; returns the number of points.
fn count(coords: &[f64], dim: usize) -> Option<usize> {
    (dim > 0 && coords.len().is_multiple_of(dim)).then(|| coords.len() / dim)
}

/// The exact minimum pairwise distance of `coords` (`n * dim` values), toroidal when
/// `periodic` gives the box. `None` with fewer than two points or a slice whose length is not
/// a multiple of `dim`. A grid sized from the mean spacing finds every pair closer than its
/// cell side, doubling the side until a pair is found, so the work is O(n) for well-spread
/// sets; exact duplicates are found first by sorting.
#[must_use]
pub fn min_distance(coords: &[f64], dim: usize, periodic: Periodic<'_>) -> Option<f64> {
    let n = count(coords, dim)?;
    if n < 2 {
        return None;
    }
    // Exact duplicates (and NaN-free equal points) give 0 at once.
    let mut idx: Vec<u32> = (0..n as u32).collect();
    let pt = |i: u32| &coords[i as usize * dim..(i as usize + 1) * dim];
    idx.sort_unstable_by(|&a, &b| {
        pt(a)
            .iter()
            .zip(pt(b))
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(core::cmp::Ordering::Equal)
    });
    if idx.windows(2).any(|w| pt(w[0]) == pt(w[1])) {
        return Some(0.0);
    }
    let (lo, hi): (Vec<f64>, Vec<f64>) = bounding_box(coords, dim).into_iter().unzip();
    let diag = (0..dim)
        .map(|a| (hi[a] - lo[a]) * (hi[a] - lo[a]))
        .sum::<f64>()
        .sqrt();
    if !diag.is_finite() {
        return None;
    }
    let volume: f64 = (0..dim).map(|a| (hi[a] - lo[a]).max(diag * 1e-9)).product();
    let mut h = libm::pow(volume / n as f64, 1.0 / dim as f64).max(diag * 1e-12);
    loop {
        let grid = PairGrid::new(coords, dim, h, periodic);
        let mut best = f64::INFINITY;
        grid.pairs(|_, _, d2| {
            best = best.min(d2);
            true
        });
        // Every pair closer than h was seen: if the best is below h, it is the minimum.
        if best < h * h || h > 2.0 * diag {
            return Some(best.sqrt());
        }
        h *= 2.0;
    }
}

/// The number of pairs closer than `r` (each pair once).
#[must_use]
pub fn count_close_pairs(coords: &[f64], dim: usize, r: f64, periodic: Periodic<'_>) -> u64 {
    let Some(n) = count(coords, dim) else {
        return 0;
    };
    if n < 2 || !(r > 0.0) || !r.is_finite() {
        return 0;
    }
    let grid = PairGrid::new(coords, dim, r, periodic);
    let r2 = r * r;
    let mut c = 0u64;
    grid.pairs(|_, _, d2| {
        c += u64::from(d2 < r2);
        true
    });
    c
}

/// How much of a domain lies farther than `r` from every sample, estimated with random probes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coverage {
    /// Fraction of probes inside the domain that are farther than r from every sample.
    pub uncovered: f64,
    /// Probes that fell inside the domain.
    pub probes: usize,
    /// Binomial standard error of `uncovered`: the resolution of the estimate.
    pub std_error: f64,
}

/// Estimates the uncovered fraction with `probes` uniform random probes in `bounds`
/// (one `(min, max)` per axis), counting those for which `inside` holds. Deterministic for a
/// given `seed`.
#[must_use]
#[expect(
    clippy::too_many_arguments,
    reason = "a flat, dimension-agnostic entry point"
)]
pub fn coverage(
    coords: &[f64],
    dim: usize,
    r: f64,
    bounds: &[(f64, f64)],
    periodic: bool,
    inside: &dyn Fn(&[f64]) -> bool,
    probes: usize,
    seed: u64,
) -> Coverage {
    let (inside_count, far) = coverage_counts(
        coords,
        dim,
        r,
        bounds,
        periodic,
        inside,
        &|_| true,
        probes,
        seed,
    );
    if inside_count == 0 {
        return Coverage {
            uncovered: 0.0,
            probes: 0,
            std_error: 0.0,
        };
    }
    let u = far as f64 / inside_count as f64;
    Coverage {
        uncovered: u,
        probes: inside_count,
        std_error: (u * (1.0 - u) / inside_count as f64).sqrt(),
    }
}

/// The probes of [`coverage`] for which `owned` also holds, as (inside the domain, farther
/// than `r` from every sample): the same probe sequence for any `owned`, so a set measured
/// in parts (bands of a file larger than memory) adds up to the whole.
#[expect(
    clippy::too_many_arguments,
    reason = "a flat, dimension-agnostic entry point"
)]
pub(crate) fn coverage_counts(
    coords: &[f64],
    dim: usize,
    r: f64,
    bounds: &[(f64, f64)],
    periodic: bool,
    inside: &dyn Fn(&[f64]) -> bool,
    owned: &dyn Fn(&[f64]) -> bool,
    probes: usize,
    seed: u64,
) -> (usize, usize) {
    let n = count(coords, dim).unwrap_or(0);
    let mut rng = Rng::new(seed);
    let samples = &coords[..n * dim];
    // One grid over the samples; each probe asks its neighbourhood (O(n + probes)).
    let grid = (n > 0 && r > 0.0 && r.is_finite())
        .then(|| PairGrid::new(samples, dim, r, periodic.then_some(bounds)));
    let r2 = r * r;
    let mut inside_count = 0usize;
    let mut far = 0usize;
    let mut p = vec![0.0; dim];
    let mut visited = Vec::with_capacity(81);
    for _ in 0..probes {
        for a in 0..dim {
            p[a] = rng.range(bounds[a].0, bounds[a].1);
        }
        if !owned(&p) || !inside(&p) {
            continue;
        }
        inside_count += 1;
        let mut covered = false;
        if let Some(g) = &grid {
            g.near(&p, &mut visited, |_, d2| {
                covered = d2 < r2;
                !covered
            });
        }
        far += usize::from(!covered);
    }
    (inside_count, far)
}

/// The median of a list (NaN when empty).
#[must_use]
pub fn median(v: &[f64]) -> f64 {
    let mut v: Vec<f64> = v.iter().copied().filter(|x| !x.is_nan()).collect();
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hexagonal_lattice_has_rho_one() {
        // A periodic hexagonal lattice: rows of m points spaced a, rows sqrt(3)/2 a apart.
        let (m, rows) = (20usize, 20usize);
        let a = 1.0;
        let w = m as f64 * a;
        let h = rows as f64 * a * 3f64.sqrt() / 2.0;
        let mut pts = Vec::new();
        for j in 0..rows {
            for i in 0..m {
                let x = (i as f64 + 0.5 * (j % 2) as f64) * a;
                pts.extend_from_slice(&[x, j as f64 * a * 3f64.sqrt() / 2.0]);
            }
        }
        let bounds = [(0.0, w), (0.0, h)];
        let d = min_distance(&pts, 2, Some(&bounds)).unwrap();
        assert!((d - a).abs() < 1e-9, "{d}");
        let rho = rho(d, m * rows, w * h, 2).unwrap();
        assert!((rho - 1.0).abs() < 1e-9, "rho {rho}");
    }

    #[test]
    fn min_distance_matches_brute_force() {
        let mut rng = Rng::new(5);
        for dim in 1..=6 {
            let pts: Vec<f64> = (0..300 * dim).map(|_| rng.next_f64()).collect();
            let mut best = f64::INFINITY;
            for i in 0..300 {
                for j in i + 1..300 {
                    let d: f64 = (0..dim)
                        .map(|a| {
                            let d = pts[i * dim + a] - pts[j * dim + a];
                            d * d
                        })
                        .sum();
                    best = best.min(d);
                }
            }
            assert_eq!(
                min_distance(&pts, dim, None),
                Some(best.sqrt()),
                "dim {dim}"
            );
        }
    }

    #[test]
    fn degenerate_sets() {
        assert_eq!(min_distance(&[], 2, None), None);
        assert_eq!(min_distance(&[0.5, 0.5], 2, None), None);
        assert_eq!(min_distance(&[0.5; 20], 2, None), Some(0.0));
        assert_eq!(min_distance(&[0.5; 3], 2, None), None);
        assert_eq!(count_close_pairs(&[0.5; 8], 2, 0.1, None), 6);
    }

    #[test]
    fn periodic_distance_wraps() {
        let pts = [0.01, 0.5, 0.99, 0.5];
        let b = [(0.0, 1.0), (0.0, 1.0)];
        let d = min_distance(&pts, 2, Some(&b)).unwrap();
        assert!((d - 0.02).abs() < 1e-12);
        assert_eq!(count_close_pairs(&pts, 2, 0.05, Some(&b)), 1);
        assert_eq!(count_close_pairs(&pts, 2, 0.05, None), 0);
    }

    #[test]
    fn coverage_of_empty_and_dense_sets() {
        let b = [(0.0, 1.0), (0.0, 1.0)];
        let c = coverage(&[], 2, 0.1, &b, false, &|_| true, 1000, 1);
        assert_eq!(c.uncovered, 1.0);
        let grid: Vec<f64> = (0..100)
            .flat_map(|i| [(i % 10) as f64 / 10.0 + 0.05, (i / 10) as f64 / 10.0 + 0.05])
            .collect();
        let c = coverage(&grid, 2, 0.08, &b, false, &|_| true, 20_000, 1);
        assert_eq!(c.uncovered, 0.0);
        let c = coverage(&grid, 2, 0.05, &b, false, &|_| true, 20_000, 1);
        // Disks of radius 0.05 on a 0.1 lattice cover pi/4 of the square.
        assert!(
            (c.uncovered - (1.0 - core::f64::consts::PI / 4.0)).abs() < 4.0 * c.std_error + 1e-3
        );
    }
}
