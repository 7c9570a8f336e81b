//! Each point's nearest neighbours within a piece of the tour: a grid over the two widest
//! axes, searched ring by ring. A ring's distance in those two axes is a lower bound of the
//! full distance, so the search is exact in any dimension.

/// The squared distance between points `a` and `b` of `pts` (`dim` numbers each).
#[inline]
pub(super) fn dist2(pts: &[f64], dim: usize, a: usize, b: usize) -> f64 {
    let (p, q) = (&pts[a * dim..(a + 1) * dim], &pts[b * dim..(b + 1) * dim]);
    p.iter().zip(q).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// Up to `k` nearest other points of each of the `pts.len() / dim` points, nearest first
/// (ties by index): `k` entries a point, `u32::MAX` past the last when there are fewer.
pub(super) fn nearest(pts: &[f64], dim: usize, k: usize) -> Vec<u32> {
    let n = pts.len() / dim;
    let mut out = vec![u32::MAX; n * k];
    if n < 2 || k == 0 {
        return out;
    }
    let grid = Grid::new(pts, dim);
    let mut best: Vec<(f64, u32)> = Vec::with_capacity(k + 1);
    for i in 0..n {
        best.clear();
        let (cx, cy) = grid.cell_of(pts, dim, i);
        let mut ring = 0usize;
        loop {
            grid.ring(cx, cy, ring, |j| {
                if j == i {
                    return;
                }
                let d = dist2(pts, dim, i, j);
                let entry = (d, j as u32);
                if best.len() == k && entry >= best[k - 1] {
                    return;
                }
                let at = best.partition_point(|e| *e < entry);
                best.insert(at, entry);
                best.truncate(k);
            });
            // Points in farther rings are at least `ring` cells away in the grid's axes.
            let reach = ring as f64 * grid.cell;
            if (best.len() == k && best[k - 1].0 <= reach * reach) || ring > grid.side_max {
                break;
            }
            ring += 1;
        }
        for (slot, e) in out[i * k..(i + 1) * k].iter_mut().zip(&best) {
            *slot = e.1;
        }
    }
    out
}

/// Points bucketed in square cells over two axes, about two a cell.
struct Grid {
    axes: [usize; 2],
    lo: [f64; 2],
    cell: f64,
    nx: usize,
    ny: usize,
    side_max: usize,
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    fn new(pts: &[f64], dim: usize) -> Self {
        let n = pts.len() / dim;
        let (lo, hi) = super::extent(pts, dim);
        let mut by_extent: Vec<usize> = (0..dim).collect();
        by_extent.sort_by(|&a, &b| (hi[b] - lo[b]).total_cmp(&(hi[a] - lo[a])).then(a.cmp(&b)));
        let axes = [by_extent[0], *by_extent.get(1).unwrap_or(&by_extent[0])];
        let (ex, ey) = (hi[axes[0]] - lo[axes[0]], hi[axes[1]] - lo[axes[1]]);
        let area = if dim == 1 {
            ex * ex
        } else {
            (ex * ey).max(ex * ex * 1e-6)
        };
        let cell = (2.0 * area / n as f64).sqrt().max(f64::MIN_POSITIVE);
        let nx = ((ex / cell) as usize + 1).min(1 << 15);
        let ny = if dim == 1 {
            1
        } else {
            ((ey / cell) as usize + 1).min(1 << 15)
        };
        let mut g = Self {
            axes,
            lo: [lo[axes[0]], lo[axes[1]]],
            cell,
            nx,
            ny,
            side_max: nx.max(ny),
            start: vec![0; nx * ny + 1],
            items: vec![0; n],
        };
        let cells: Vec<usize> = (0..n)
            .map(|i| {
                let (x, y) = g.cell_of(pts, dim, i);
                y * nx + x
            })
            .collect();
        for &c in &cells {
            g.start[c + 1] += 1;
        }
        for c in 0..nx * ny {
            g.start[c + 1] += g.start[c];
        }
        let mut fill = g.start.clone();
        for (i, &c) in cells.iter().enumerate() {
            g.items[fill[c] as usize] = i as u32;
            fill[c] += 1;
        }
        g
    }

    fn cell_of(&self, pts: &[f64], dim: usize, i: usize) -> (usize, usize) {
        let c = |k: usize, n: usize| {
            let v = (pts[i * dim + self.axes[k]] - self.lo[k]) / self.cell;
            (v.max(0.0) as usize).min(n - 1)
        };
        (c(0, self.nx), c(1, self.ny))
    }

    /// Calls `f` with every point in the cells at Chebyshev distance `r` from `(cx, cy)`.
    fn ring(&self, cx: usize, cy: usize, r: usize, mut f: impl FnMut(usize)) {
        let (x0, x1) = (cx as i64 - r as i64, cx as i64 + r as i64);
        let (y0, y1) = (cy as i64 - r as i64, cy as i64 + r as i64);
        let mut cell = |x: i64, y: i64| {
            if x < 0 || y < 0 || x >= self.nx as i64 || y >= self.ny as i64 {
                return;
            }
            let c = y as usize * self.nx + x as usize;
            for &j in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                f(j as usize);
            }
        };
        if r == 0 {
            cell(x0, y0);
            return;
        }
        for x in x0..=x1 {
            cell(x, y0);
            cell(x, y1);
        }
        for y in y0 + 1..y1 {
            cell(x0, y);
            cell(x1, y);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Rng;

    #[test]
    fn the_grid_finds_the_brute_force_neighbours() {
        for dim in [1, 2, 3] {
            let mut rng = Rng::new(dim as u64);
            // A thin slab in 3D: the grid's axes are the wide ones.
            let pts: Vec<f64> = (0..600 * dim)
                .map(|i| rng.next_f64() * if i % dim == 2 { 0.01 } else { 1.0 })
                .collect();
            let k = 6;
            let got = nearest(&pts, dim, k);
            for i in 0..600 {
                let mut all: Vec<(f64, u32)> = (0..600)
                    .filter(|&j| j != i)
                    .map(|j| (dist2(&pts, dim, i, j), j as u32))
                    .collect();
                all.sort_by(|a, b| a.partial_cmp(b).unwrap());
                let want: Vec<u32> = all[..k].iter().map(|e| e.1).collect();
                assert_eq!(&got[i * k..(i + 1) * k], &want[..], "dim {dim}, point {i}");
            }
        }
    }
}
