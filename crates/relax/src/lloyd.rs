//! Lloyd's relaxation (Lloyd, "Least squares quantization in PCM", IEEE Trans. Inf. Theory
//! 28(2), 1982) on the cell grid, in 2D and 3D: each point moves to the centroid of its exact
//! Voronoi cell, the cell clipped to the box on walled axes and wrapped on periodic ones.
//!
//! A cell is the box around its point cut by the bisector of each neighbour, nearest first; a
//! neighbour farther than twice the cell's farthest vertex cannot cut it (the bisector lies
//! past that vertex), so the cut stops there. The neighbours come from a grid whose reach is
//! [`REACH`] mean spacings; a cell whose farthest vertex is more than half the reach away (a
//! hole in the set) is cut again from a grid four times coarser, and so on until the grid
//! holds the whole box, where every point (and on a periodic axis its images) is read. Each
//! cell is computed from the positions before the step alone, in f64, so any thread count
//! gives the same bytes.

use crate::bounds::Bounds;
use crate::grid::Grid;

/// The first grid's reach in mean spacings `(V / N)^(1 / d)`: a Poisson-disk set's cells reach
/// about 0.9 spacings, so their neighbours lie within 1.8.
const REACH: f64 = 2.5;
/// Each retry's grid reaches this many times farther.
const WIDEN: f64 = 4.0;

/// A point's cell: its area or volume, its centroid's offset from the point, and the
/// quantization energy (the integral of `|x - p|^2` over the cell).
#[derive(Debug, Clone, Copy, Default)]
struct Cell {
    measure: f64,
    centroid: [f64; 3],
    energy: f64,
}

/// The clipping of one point's cell, with the scratch it reuses.
struct Cutter<'a> {
    bounds: &'a Bounds,
    dim: usize,
    /// Neighbours' offsets from the point (a periodic axis's images included where asked),
    /// their squared lengths and indices.
    near: Vec<([f64; 3], f64, usize)>,
    poly: Vec<[f64; 2]>,
    faces: Vec<Vec<[f64; 3]>>,
}

/// One Lloyd step: each point of `points` moved to its cell's centroid in `next`; returns the
/// step's quantization energy (the sum over cells before the move, in point order).
pub(crate) fn lloyd_step(points: &[f64], bounds: &Bounds, threads: usize, next: &mut [f64]) -> f64 {
    let dim = bounds.dim();
    let n = points.len() / dim;
    let spacing = (bounds.volume() / n.max(1) as f64).powf(1.0 / dim as f64);
    let whole = (0..dim).map(|k| bounds.extent(k)).fold(0.0, f64::max);
    let mut cells = vec![None; n];
    let mut pending: Vec<usize> = (0..n).collect();
    let mut reach = REACH * spacing;
    while !pending.is_empty() {
        let grid = (reach < whole).then(|| Grid::new(points, bounds, reach));
        let found = cut_all(points, bounds, grid.as_ref(), reach, &pending, threads);
        for (&i, cell) in pending.iter().zip(found) {
            cells[i] = cell;
        }
        pending.retain(|&i| cells[i].is_none());
        reach *= WIDEN;
    }
    let mut energy = 0.0;
    for (i, cell) in cells.into_iter().enumerate() {
        let cell: Cell = cell.unwrap_or_default();
        energy += cell.energy;
        for k in 0..dim {
            let x = points[i * dim + k];
            // A cell of no area (three points at one place) keeps its point.
            let c = if cell.measure > 0.0 {
                cell.centroid[k]
            } else {
                0.0
            };
            next[i * dim + k] = bounds.inside(k, x + c);
        }
    }
    energy
}

/// The cells of `which` (`None` where the grid of `reach` cannot prove one), on `threads`
/// threads; without a grid, from every point.
fn cut_all(
    points: &[f64],
    bounds: &Bounds,
    grid: Option<&Grid>,
    reach: f64,
    which: &[usize],
    threads: usize,
) -> Vec<Option<Cell>> {
    let chunk = which.len().div_ceil(threads.max(1)).max(1);
    std::thread::scope(|s| {
        let jobs: Vec<_> = which
            .chunks(chunk)
            .map(|part| {
                s.spawn(move || {
                    let mut cut = Cutter::new(bounds);
                    part.iter()
                        .map(|&i| cut.cell(points, i, grid, reach))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        jobs.into_iter()
            .flat_map(|j| j.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    })
}

impl<'a> Cutter<'a> {
    fn new(bounds: &'a Bounds) -> Self {
        Self {
            bounds,
            dim: bounds.dim(),
            near: Vec::new(),
            poly: Vec::new(),
            faces: Vec::new(),
        }
    }

    /// Point `i`'s cell from the neighbours `grid` holds within `reach` (every point, and the
    /// images on periodic axes, without a grid); `None` where the cell reaches past half of it.
    fn cell(&mut self, points: &[f64], i: usize, grid: Option<&Grid>, reach: f64) -> Option<Cell> {
        let (dim, bounds) = (self.dim, self.bounds);
        let p = &points[i * dim..(i + 1) * dim];
        self.near.clear();
        let near = &mut self.near;
        // The grid's cells hold points past the reach too; those cannot prove a cell.
        let most = if grid.is_some() {
            reach * reach
        } else {
            f64::INFINITY
        };
        let mut add = |j: usize, d: [f64; 3]| {
            let d2: f64 = d[..dim].iter().map(|x| x * x).sum();
            if d2 <= most {
                near.push((d, d2, j));
            }
        };
        match grid {
            Some(grid) => grid.around(p, bounds, |j, q| {
                if j != i {
                    add(j, offset(bounds, q, p));
                }
            }),
            None => each_image(points, bounds, i, &mut add),
        }
        self.near
            .sort_unstable_by(|a, b| a.1.total_cmp(&b.1).then(a.2.cmp(&b.2)));
        let limit = if grid.is_some() { reach } else { f64::INFINITY };
        let (cell, far2) = if dim == 2 {
            self.cut2(p, i, limit)
        } else {
            self.cut3(p, i, limit)
        };
        // Exact when no unread neighbour can cut: a cut needs one within twice the farthest
        // vertex, and all within `reach` are read (as nearest images, which are the only
        // images within half a period).
        let half = (0..dim)
            .filter(|&k| bounds.periodic(k))
            .map(|k| 0.5 * bounds.extent(k))
            .fold(reach, f64::min);
        (grid.is_none() || 4.0 * far2 <= half * half).then_some(cell)
    }

    /// The box around `p`: per axis the walls' offsets, or half the period either side, cut
    /// to `limit` either side. The cut changes no cell that proves itself: a convex cell
    /// holding its point and reaching past `limit / 2` still does so inside the cut box.
    fn start(&self, p: &[f64], limit: f64) -> [(f64, f64); 3] {
        let mut b = [(0.0, 0.0); 3];
        for (k, slot) in b.iter_mut().enumerate().take(self.dim) {
            let (lo, hi) = if self.bounds.periodic(k) {
                let h = 0.5 * self.bounds.extent(k);
                (-h, h)
            } else {
                (self.bounds.lo(k) - p[k], self.bounds.hi(k) - p[k])
            };
            *slot = (lo.max(-limit), hi.min(limit));
        }
        b
    }

    /// The 2D cell; returns it and its farthest vertex's squared distance.
    fn cut2(&mut self, p: &[f64], i: usize, limit: f64) -> (Cell, f64) {
        let b = self.start(p, limit);
        self.poly.clear();
        self.poly.extend([
            [b[0].0, b[1].0],
            [b[0].1, b[1].0],
            [b[0].1, b[1].1],
            [b[0].0, b[1].1],
        ]);
        let mut scratch = Vec::with_capacity(16);
        let mut far2 = far(&self.poly);
        for &(d, d2, j) in &self.near {
            if d2 > 4.0 * far2 {
                break;
            }
            let (n, c) = plane(d, d2, i, j);
            clip(&self.poly, &mut scratch, |v| n[0] * v[0] + n[1] * v[1] - c);
            std::mem::swap(&mut self.poly, &mut scratch);
            far2 = far(&self.poly);
        }
        let mut cell = Cell::default();
        let m = self.poly.len();
        for s in 0..m {
            let (a, b) = (self.poly[s], self.poly[(s + 1) % m]);
            let area = 0.5 * (a[0] * b[1] - a[1] * b[0]);
            cell.measure += area;
            for k in 0..2 {
                cell.centroid[k] += area * (a[k] + b[k]) / 3.0;
            }
            cell.energy += area / 6.0 * (dot(&a, &a) + dot(&b, &b) + dot(&a, &b));
        }
        finish(&mut cell);
        (cell, far2)
    }

    /// The 3D cell; returns it and its farthest vertex's squared distance.
    fn cut3(&mut self, p: &[f64], i: usize, limit: f64) -> (Cell, f64) {
        let b = self.start(p, limit);
        let corner = |m: usize| {
            [
                if m & 1 == 0 { b[0].0 } else { b[0].1 },
                if m & 2 == 0 { b[1].0 } else { b[1].1 },
                if m & 4 == 0 { b[2].0 } else { b[2].1 },
            ]
        };
        self.faces.clear();
        for f in [
            [0, 2, 6, 4],
            [1, 3, 7, 5],
            [0, 1, 5, 4],
            [2, 3, 7, 6],
            [0, 1, 3, 2],
            [4, 5, 7, 6],
        ] {
            self.faces.push(f.iter().map(|&m| corner(m)).collect());
        }
        let mut scratch = Vec::with_capacity(16);
        let mut cap: Vec<[f64; 3]> = Vec::with_capacity(16);
        let mut far2 = self.faces.iter().map(|f| far(f)).fold(0.0, f64::max);
        for &(d, d2, j) in &self.near {
            if d2 > 4.0 * far2 {
                break;
            }
            let (n, c) = plane(d, d2, i, j);
            let side = |v: &[f64; 3]| n[0] * v[0] + n[1] * v[1] + n[2] * v[2] - c;
            if self.faces.iter().flatten().all(|v| side(v) <= 0.0) {
                continue;
            }
            cap.clear();
            for face in &mut self.faces {
                clip(face, &mut scratch, side);
                cap.extend(scratch.iter().filter(|v| on_cut(v, &n, c)));
                std::mem::swap(face, &mut scratch);
            }
            self.faces.retain(|f| f.len() >= 3);
            if let Some(face) = cap_face(&mut cap, &n) {
                self.faces.push(face);
            }
            far2 = self.faces.iter().map(|f| far(f)).fold(0.0, f64::max);
        }
        let mut cell = Cell::default();
        for face in &self.faces {
            for s in 1..face.len().saturating_sub(1) {
                let (a, b, c) = (face[0], face[s], face[s + 1]);
                let cross = [
                    b[1] * c[2] - b[2] * c[1],
                    b[2] * c[0] - b[0] * c[2],
                    b[0] * c[1] - b[1] * c[0],
                ];
                // The point is inside its convex cell, so each tetrahedron from it counts whole.
                let vol = dot(&a, &cross).abs() / 6.0;
                cell.measure += vol;
                for k in 0..3 {
                    cell.centroid[k] += vol * (a[k] + b[k] + c[k]) / 4.0;
                }
                cell.energy += vol / 10.0
                    * (dot(&a, &a)
                        + dot(&b, &b)
                        + dot(&c, &c)
                        + dot(&a, &b)
                        + dot(&a, &c)
                        + dot(&b, &c));
            }
        }
        finish(&mut cell);
        (cell, far2)
    }
}

/// The half-space a neighbour at offset `d` leaves the point: `n . x <= c`. A coincident
/// neighbour splits the cell along the first axis, the lower index taking the upper half.
fn plane(d: [f64; 3], d2: f64, i: usize, j: usize) -> ([f64; 3], f64) {
    if d2 > 0.0 {
        (d, 0.5 * d2)
    } else if j < i {
        ([-1.0, 0.0, 0.0], 0.0)
    } else {
        ([1.0, 0.0, 0.0], 0.0)
    }
}

/// Whether `v` was made on the cutting plane (a new vertex, within rounding of it).
fn on_cut(v: &[f64; 3], n: &[f64; 3], c: f64) -> bool {
    let s = n[0] * v[0] + n[1] * v[1] + n[2] * v[2] - c;
    s.abs() <= 1e-12 * (c.abs() + dot(n, n).sqrt() * dot(v, v).sqrt())
}

/// The cut's new face: `cap`'s distinct points in order around their mean (`None` under 3).
fn cap_face(cap: &mut Vec<[f64; 3]>, n: &[f64; 3]) -> Option<Vec<[f64; 3]>> {
    cap.sort_unstable_by(|a, b| {
        a.iter()
            .zip(b)
            .fold(std::cmp::Ordering::Equal, |o, (x, y)| {
                o.then(x.total_cmp(y))
            })
    });
    cap.dedup();
    if cap.len() < 3 {
        return None;
    }
    let m = cap.len() as f64;
    let mean: [f64; 3] = std::array::from_fn(|k| cap.iter().map(|v| v[k]).sum::<f64>() / m);
    // Two axes in the plane.
    let a = if n[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = cross(n, &a);
    let w = cross(n, &u);
    // A pseudo-angle (the "diamond angle": monotonic in the angle, no trigonometry).
    let angle = |v: &[f64; 3]| {
        let r = [v[0] - mean[0], v[1] - mean[1], v[2] - mean[2]];
        let (x, y) = (dot(&r, &u), dot(&r, &w));
        let t = y / (x.abs() + y.abs());
        if x >= 0.0 { t } else { 2.0 * y.signum() - t }
    };
    let mut face = cap.clone();
    face.sort_unstable_by(|x, y| angle(x).total_cmp(&angle(y)));
    Some(face)
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The farthest vertex's squared distance from the point.
fn far<const D: usize>(poly: &[[f64; D]]) -> f64 {
    poly.iter().map(|v| dot(v, v)).fold(0.0, f64::max)
}

/// The centroid's offset from the summed moments.
fn finish(cell: &mut Cell) {
    if cell.measure > 0.0 {
        for c in &mut cell.centroid {
            *c /= cell.measure;
        }
    }
}

/// Sutherland-Hodgman: `poly` cut to `side(v) <= 0`, into `out` (its order kept).
fn clip<const D: usize>(
    poly: &[[f64; D]],
    out: &mut Vec<[f64; D]>,
    side: impl Fn(&[f64; D]) -> f64,
) {
    out.clear();
    let m = poly.len();
    for s in 0..m {
        let (a, b) = (poly[s], poly[(s + 1) % m]);
        let (sa, sb) = (side(&a), side(&b));
        if sa <= 0.0 {
            out.push(a);
        }
        if (sa <= 0.0) != (sb <= 0.0) {
            // The crossing, computed from the edge's ends in one order whichever face holds
            // it, so both faces of an edge make the same bits.
            let (p, q, sp, sq) = if key(&a) <= key(&b) {
                (a, b, sa, sb)
            } else {
                (b, a, sb, sa)
            };
            let t = sp / (sp - sq);
            out.push(std::array::from_fn(|k| p[k] + t * (q[k] - p[k])));
        }
    }
}

/// An order on points, to compute a crossing alike from either end.
fn key<const D: usize>(v: &[f64; D]) -> [u64; D] {
    std::array::from_fn(|k| v[k].to_bits())
}

/// `q - p` per axis, the nearest image on periodic axes (3 slots; unused ones 0).
fn offset(bounds: &Bounds, q: &[f64], p: &[f64]) -> [f64; 3] {
    let mut d = [0.0; 3];
    for (k, dk) in d.iter_mut().enumerate().take(p.len()) {
        *dk = bounds.delta(k, q[k], p[k]);
    }
    d
}

/// Calls `add` with every other point's offset from point `i`, and on periodic axes each
/// image one period either side too (a set too sparse for its grid).
fn each_image(points: &[f64], bounds: &Bounds, i: usize, add: &mut impl FnMut(usize, [f64; 3])) {
    let dim = bounds.dim();
    let p = &points[i * dim..(i + 1) * dim];
    let shifts = 3usize.pow(dim as u32);
    for (j, q) in points.chunks_exact(dim).enumerate() {
        let base = offset(bounds, q, p);
        for s in 0..shifts {
            let mut d = base;
            let mut code = s;
            let mut skip = false;
            for (k, dk) in d.iter_mut().enumerate().take(dim) {
                let m = code % 3;
                code /= 3;
                if m != 0 {
                    if !bounds.periodic(k) {
                        skip = true;
                    }
                    *dk += if m == 1 { 1.0 } else { -1.0 } * bounds.extent(k);
                }
            }
            if !skip && (j != i || s != 0) {
                add(j, d);
            }
        }
    }
}

#[cfg(test)]
mod tests;
