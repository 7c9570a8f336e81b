//! The exact covering radius of a 2D point set: the largest distance from a point of the
//! domain to its nearest sample. A set is maximal for radius r exactly when this is <= r.
//!
//! The distance to the nearest sample, f(x) = min_i |x - p_i|, is the lower envelope of cones;
//! over a convex region its maximum lies at a vertex of the Voronoi diagram clipped to the
//! region: a region corner, a bisector meeting an edge, or a circumcentre of three samples
//! (the largest-empty-circle argument of Toussaint 1983 and of Delaunay-based maximality
//! checks). The domain is cut into small cells; for each cell every candidate built from the
//! samples that can be nearest to some point of it is evaluated exactly, so the maximum is the
//! true one (up to f64 rounding), with no resolution to choose. For a disk domain the region's
//! curved side adds the bisectors' and edges' intersections with the circle and, per sample,
//! the circle point farthest from it.

use poisson_core::{Aabb, Domain, Error, Polygon, Result, Shape};

type P = [f64; 2];

/// Samples in cells of a uniform grid, with periodic images.
struct Buckets {
    lo: P,
    extent: P,
    cell: P,
    dims: [usize; 2],
    periodic: [bool; 2],
    start: Vec<usize>,
    items: Vec<P>,
}

impl Buckets {
    fn new(pts: &[P], lo: P, extent: P, periodic: [bool; 2]) -> Self {
        let n = pts.len().max(1);
        let h = (extent[0] * extent[1] / n as f64).sqrt() * 0.75;
        let mut dims: [usize; 2] =
            core::array::from_fn(|i| ((extent[i] / h).ceil() as usize).clamp(1, 1 << 15));
        // About two cells per sample at most, whatever the extents (an area that underflows
        // to 0 would otherwise ask for 2^30 cells).
        while dims[0] * dims[1] > 4 * n + 16 {
            let i = usize::from(dims[1] > dims[0]);
            dims[i] = dims[i].div_ceil(2);
        }
        let cell = core::array::from_fn(|i| extent[i] / dims[i] as f64);
        let mut b = Self {
            lo,
            extent,
            cell,
            dims,
            periodic,
            start: vec![0; dims[0] * dims[1] + 1],
            items: vec![[0.0; 2]; pts.len()],
        };
        let idx: Vec<usize> = pts.iter().map(|p| b.index(p)).collect();
        for &i in &idx {
            b.start[i + 1] += 1;
        }
        for i in 0..dims[0] * dims[1] {
            b.start[i + 1] += b.start[i];
        }
        let mut fill = b.start.clone();
        for (p, &i) in pts.iter().zip(&idx) {
            b.items[fill[i]] = *p;
            fill[i] += 1;
        }
        b
    }

    fn cell_of(&self, p: &P) -> [usize; 2] {
        core::array::from_fn(|i| {
            (((p[i] - self.lo[i]) / self.cell[i]) as usize).min(self.dims[i] - 1)
        })
    }

    fn index(&self, p: &P) -> usize {
        let c = self.cell_of(p);
        c[1] * self.dims[0] + c[0]
    }

    /// Calls `f` with every sample image in the cells `reach` or fewer cells away from `c`.
    fn around(&self, c: [usize; 2], reach: f64, mut f: impl FnMut(P)) {
        // Off the grid there is nothing on a bounded axis: only the cells inside are walked,
        // however far a distant sample makes `reach`. Cells are counted per axis (a box 1e20
        // times longer than wide has cells of very different sides), and a periodic axis
        // needs at most one period each way (`reach` is below a period plus a cell there).
        let span = |axis: usize| {
            let (c, d) = (c[axis] as i64, self.dims[axis] as i64);
            let cells = (reach / self.cell[axis]).ceil() + 1.0;
            let r = if cells.is_finite() {
                cells.min((1u64 << 40) as f64) as i64
            } else {
                1 << 40
            };
            if self.periodic[axis] {
                let r = r.min(d + 2);
                (c - r, c + r)
            } else {
                ((c - r).max(0), (c + r).min(d - 1))
            }
        };
        let ((y0, y1), (x0, x1)) = (span(1), span(0));
        for y in y0..=y1 {
            let Some((cy, sy)) = self.wrap(1, y) else {
                continue;
            };
            for x in x0..=x1 {
                let Some((cx, sx)) = self.wrap(0, x) else {
                    continue;
                };
                let i = cy * self.dims[0] + cx;
                for p in &self.items[self.start[i]..self.start[i + 1]] {
                    f([p[0] + sx, p[1] + sy]);
                }
            }
        }
    }

    /// A cell coordinate wrapped onto the grid, with the shift of the image it stands for.
    fn wrap(&self, axis: usize, v: i64) -> Option<(usize, f64)> {
        let d = self.dims[axis] as i64;
        if (0..d).contains(&v) {
            Some((v as usize, 0.0))
        } else if self.periodic[axis] {
            Some((
                v.rem_euclid(d) as usize,
                v.div_euclid(d) as f64 * self.extent[axis],
            ))
        } else {
            None
        }
    }

    /// The exact distance from `x` (a point of the box) to its nearest sample (image).
    ///
    /// Searches the cells within `reach` of `x` along each axis ([`Buckets::around`]), which
    /// hold every sample that close, doubling `reach` until the nearest found is within it.
    /// Every sample lies in the box, so that ends by its diagonal. (Square rings of whole
    /// cells, stopped by the narrower side, went out to the whole grid from every cell of
    /// a box 1e-221 by 2e-110: 256 cells of 1e-111 by 0.006 in the box's units, 2.3e7
    /// visits each, 7 s for 60 samples; found by the sampler fuzz target.)
    fn nearest(&self, x: &P) -> f64 {
        let c = self.cell_of(x);
        let mut reach = self.cell[0].max(self.cell[1]).max(f64::MIN_POSITIVE);
        loop {
            let mut best2 = f64::INFINITY;
            self.around(c, reach, |p| best2 = best2.min(dist2(x, &p)));
            if best2 <= reach * reach || !reach.is_finite() {
                return best2.sqrt();
            }
            reach *= 2.0;
        }
    }
}

#[inline]
fn dist2(a: &P, b: &P) -> f64 {
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1])
}

/// The covering radius of `coords` (x, y pairs) over a 2D box or disk, toroidal on periodic
/// axes (boxes only): the largest distance from a point of the domain to its nearest sample.
/// Infinite for an empty set.
///
/// ```
/// use poisson_core::{Aabb, Shape};
/// use poisson_measure::covering_radius_2d;
/// // One point in the middle of the unit square: the corners are sqrt(0.5) away.
/// let c = covering_radius_2d(&[0.5, 0.5], &Shape::Box(Aabb::UNIT), [false; 2]).unwrap();
/// assert!((c - 0.5f64.sqrt()).abs() < 1e-12);
/// ```
///
/// # Errors
/// [`Error::Unsupported`] for a custom domain, [`Error::PeriodicNeedsBox`] for a periodic
/// disk, [`Error::DimensionMismatch`] when the coordinates are not pairs, and the domain's own
/// validation errors.
pub fn covering_radius_2d(coords: &[f64], shape: &Shape<2>, periodic: [bool; 2]) -> Result<f64> {
    if !coords.len().is_multiple_of(2) {
        return Err(Error::DimensionMismatch {
            what: "coordinates",
            expected: 2,
            got: coords.len() % 2,
        });
    }
    let disk = match shape {
        Shape::Box(b) => {
            b.validate()?;
            None
        }
        Shape::Ball(b) => {
            b.validate()?;
            if periodic.iter().any(|&p| p) {
                return Err(Error::PeriodicNeedsBox { shape: "ball" });
            }
            Some((b.center, b.radius))
        }
        Shape::Custom(_) => {
            return Err(Error::Unsupported {
                what: "the exact covering radius of a custom domain",
            });
        }
    };
    covering(coords, &shape.bounds(), periodic, disk, None)
}

/// The covering radius of `coords` (x, y pairs) over a polygon with holes: the largest
/// distance from a point of the polygon (its boundary included) to its nearest sample. Per
/// small cell the region is the cell cut by the polygon, and the candidates add the polygon's
/// vertices, its edges' crossings with the cell's sides and with the bisectors, to the box's.
/// Infinite for an empty set.
///
/// ```
/// use poisson_core::Polygon;
/// use poisson_measure::covering_radius_polygon;
/// let tri = Polygon::new(vec![vec![vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]]]).unwrap();
/// // From the origin, the farthest points are the two other vertices.
/// let c = covering_radius_polygon(&[0.0, 0.0], &tri).unwrap();
/// assert!((c - 1.0).abs() < 1e-12);
/// ```
///
/// # Errors
/// [`Error::DimensionMismatch`] when the coordinates are not pairs.
pub fn covering_radius_polygon(coords: &[f64], poly: &Polygon) -> Result<f64> {
    if !coords.len().is_multiple_of(2) {
        return Err(Error::DimensionMismatch {
            what: "coordinates",
            expected: 2,
            got: coords.len() % 2,
        });
    }
    let b = Domain::<2>::bounds(poly);
    // The polygon's own bounding box, closed (its stored box is nudged up by one ulp).
    let bounds = Aabb::new(b.min, [b.max[0].next_down(), b.max[1].next_down()]);
    covering(coords, &bounds, [false; 2], None, Some(poly))
}

/// The covering radius over `bounds`, cut by the disk or the polygon when there is one.
fn covering(
    coords: &[f64],
    bounds: &Aabb<2>,
    periodic: [bool; 2],
    disk: Option<(P, f64)>,
    poly: Option<&Polygon>,
) -> Result<f64> {
    // At tiny or huge scales squared distances underflow or overflow (a 1e-221 box, found by
    // the sampler fuzz target): work in units of a power of two near the box's size, which
    // scales every coordinate exactly, and scale the answer back.
    let widest = bounds.extent().iter().fold(0.0f64, |m, &e| m.max(e));
    if widest.is_finite() && widest > 0.0 && !(1e-100..=1e100).contains(&widest) && poly.is_none() {
        let s = libm::exp2((-libm::floor(libm::log2(widest))).clamp(-1000.0, 1000.0));
        let scaled: Vec<f64> = coords.iter().map(|x| x * s).collect();
        let b = Aabb::new(bounds.min.map(|x| x * s), bounds.max.map(|x| x * s));
        let d = disk.map(|(c, r)| (c.map(|x| x * s), r * s));
        return Ok(covering_at_scale(&scaled, &b, periodic, d, None)? / s);
    }
    covering_at_scale(coords, bounds, periodic, disk, poly)
}

/// [`covering`] where squared distances are representable.
fn covering_at_scale(
    coords: &[f64],
    bounds: &Aabb<2>,
    periodic: [bool; 2],
    disk: Option<(P, f64)>,
    poly: Option<&Polygon>,
) -> Result<f64> {
    let bounds = *bounds;
    // Periodic axes: every sample stands for its image inside the box. Exact duplicates do
    // not change the distance to the nearest sample.
    let mut pts: Vec<P> = coords
        .chunks_exact(2)
        .map(|c| {
            core::array::from_fn(|i| {
                if periodic[i] && c[i].is_finite() {
                    let e = bounds.max[i] - bounds.min[i];
                    let t = bounds.min[i] + (c[i] - bounds.min[i]).rem_euclid(e);
                    if t < bounds.max[i] { t } else { bounds.min[i] }
                } else {
                    c[i]
                }
            })
        })
        .filter(|p: &P| p.iter().all(|x| x.is_finite()))
        .collect();
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.is_empty() {
        return Ok(f64::INFINITY);
    }
    let extent = bounds.extent();
    let grid = Buckets::new(&pts, bounds.min, extent, periodic);
    let mut near: Vec<P> = Vec::new();
    let mut cand: Vec<P> = Vec::new();
    let mut worst = 0.0f64;
    for cy in 0..grid.dims[1] {
        for cx in 0..grid.dims[0] {
            let x0 = bounds.min[0] + cx as f64 * grid.cell[0];
            let y0 = bounds.min[1] + cy as f64 * grid.cell[1];
            let x1 = if cx + 1 == grid.dims[0] {
                bounds.max[0]
            } else {
                x0 + grid.cell[0]
            };
            let y1 = if cy + 1 == grid.dims[1] {
                bounds.max[1]
            } else {
                y0 + grid.cell[1]
            };
            let rect = [x0, y0, x1, y1];
            if let Some((c, rad)) = disk {
                let nx = (c[0] - c[0].clamp(x0, x1)).abs();
                let ny = (c[1] - c[1].clamp(y0, y1)).abs();
                if nx * nx + ny * ny >= rad * rad {
                    continue;
                }
            }
            let mid = [0.5 * (x0 + x1), 0.5 * (y0 + y1)];
            let half_diag = 0.5 * libm::hypot(x1 - x0, y1 - y0);
            // f is 1-Lipschitz: f <= f(mid) + half_diag on the cell, so a sample nearest to
            // some point of the cell is within f(mid) + 2 half_diag of its middle.
            let reach = grid.nearest(&mid) + 2.0 * half_diag;
            near.clear();
            let reach2 = reach * reach;
            grid.around([cx, cy], reach, |p| {
                if dist2(&p, &mid) <= reach2 {
                    near.push(p);
                }
            });
            candidates(&near, rect, disk, &mut cand);
            if let Some(poly) = poly {
                polygon_candidates(&near, rect, poly, &mut cand);
            }
            for x in &cand {
                let f2 = near.iter().fold(f64::INFINITY, |m, p| m.min(dist2(x, p)));
                worst = worst.max(f2);
            }
        }
    }
    Ok(worst.sqrt())
}

/// Every point of the region (rectangle, cut by the disk when there is one) where the
/// distance to the nearest of `s` can peak.
fn candidates(s: &[P], rect: [f64; 4], disk: Option<(P, f64)>, out: &mut Vec<P>) {
    out.clear();
    let [x0, y0, x1, y1] = rect;
    let tol = 1e-12 * (x1 - x0).abs().max((y1 - y0).abs()).max(1e-300);
    let in_rect =
        |p: &P| p[0] >= x0 - tol && p[0] <= x1 + tol && p[1] >= y0 - tol && p[1] <= y1 + tol;
    let in_disk = |p: &P| {
        disk.is_none_or(|(c, rad)| {
            let d = dist2(p, &c).sqrt();
            d <= rad * (1.0 + 1e-12) + tol
        })
    };
    let push = |p: P, out: &mut Vec<P>| {
        if in_rect(&p) && in_disk(&p) {
            out.push([p[0].clamp(x0, x1), p[1].clamp(y0, y1)]);
        }
    };
    for p in [[x0, y0], [x1, y0], [x0, y1], [x1, y1]] {
        push(p, out);
    }
    for (i, a) in s.iter().enumerate() {
        for b in &s[i + 1..] {
            // Bisector: (x - m) . d = 0.
            let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            let d = [b[0] - a[0], b[1] - a[1]];
            if d[1] != 0.0 {
                for x in [x0, x1] {
                    push([x, m[1] - (x - m[0]) * d[0] / d[1]], out);
                }
            }
            if d[0] != 0.0 {
                for y in [y0, y1] {
                    push([m[0] - (y - m[1]) * d[1] / d[0], y], out);
                }
            }
            if let Some((c, rad)) = disk {
                // Line through m along (-d1, d0) against the circle.
                let u = [-d[1], d[0]];
                for p in line_circle(m, u, c, rad) {
                    push(p, out);
                }
            }
        }
    }
    // A circumcentre lies on the bisector of each of its pairs: a pair whose bisector misses
    // the rectangle has no circumcentre in it, which prunes clustered samples far away.
    let n = s.len();
    let mut crosses = vec![false; n * n];
    let corners = [[x0, y0], [x1, y0], [x0, y1], [x1, y1]];
    for i in 0..n {
        for j in i + 1..n {
            let m = [0.5 * (s[i][0] + s[j][0]), 0.5 * (s[i][1] + s[j][1])];
            let d = [s[j][0] - s[i][0], s[j][1] - s[i][1]];
            let side = |c: &P| (c[0] - m[0]) * d[0] + (c[1] - m[1]) * d[1];
            let slack = tol * (d[0].abs() + d[1].abs());
            let (lo, hi) = corners
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), c| {
                    (l.min(side(c)), h.max(side(c)))
                });
            crosses[i * n + j] = lo <= slack && hi >= -slack;
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            if !crosses[i * n + j] {
                continue;
            }
            for k in j + 1..n {
                if !crosses[i * n + k] {
                    continue;
                }
                if let Some(p) = circumcentre(&s[i], &s[j], &s[k])
                    && in_rect(&p)
                {
                    push(p, out);
                }
            }
        }
    }
    if let Some((c, rad)) = disk {
        for (p, u) in [
            ([x0, y0], [1.0, 0.0]),
            ([x0, y1], [1.0, 0.0]),
            ([x0, y0], [0.0, 1.0]),
            ([x1, y0], [0.0, 1.0]),
        ] {
            for q in line_circle(p, u, c, rad) {
                push(q, out);
            }
        }
        for a in s {
            let d = [c[0] - a[0], c[1] - a[1]];
            let len = libm::hypot(d[0], d[1]);
            if len > 0.0 {
                push([c[0] + rad * d[0] / len, c[1] + rad * d[1] / len], out);
            }
        }
    }
}

/// Where the line `p + t u` meets the circle.
fn line_circle(p: P, u: P, c: P, rad: f64) -> impl Iterator<Item = P> {
    let f = [p[0] - c[0], p[1] - c[1]];
    let a = u[0] * u[0] + u[1] * u[1];
    let b = 2.0 * (f[0] * u[0] + f[1] * u[1]);
    let cc = f[0] * f[0] + f[1] * f[1] - rad * rad;
    let disc = b * b - 4.0 * a * cc;
    let roots = if a > 0.0 && disc >= 0.0 {
        let s = disc.sqrt();
        [Some((-b - s) / (2.0 * a)), Some((-b + s) / (2.0 * a))]
    } else {
        [None, None]
    };
    roots
        .into_iter()
        .flatten()
        .map(move |t| [p[0] + t * u[0], p[1] + t * u[1]])
}

/// The centre of the circle through three points, if they are not collinear.
fn circumcentre(a: &P, b: &P, c: &P) -> Option<P> {
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    let d = 2.0 * (bx * cy - by * cx);
    if d == 0.0 {
        return None;
    }
    let b2 = bx * bx + by * by;
    let c2 = cx * cx + cy * cy;
    Some([
        a[0] + (cy * b2 - by * c2) / d,
        a[1] + (bx * c2 - cx * b2) / d,
    ])
}

/// Cuts the candidates of a cell down to the polygon and adds the polygon's own: its vertices
/// in the cell, its edges' crossings with the cell's sides and with every bisector of `s`.
fn polygon_candidates(s: &[P], rect: [f64; 4], poly: &Polygon, out: &mut Vec<P>) {
    let [x0, y0, x1, y1] = rect;
    let tol = 1e-12 * (x1 - x0).abs().max((y1 - y0).abs()).max(1e-300);
    let in_rect =
        |p: &P| p[0] >= x0 - tol && p[0] <= x1 + tol && p[1] >= y0 - tol && p[1] <= y1 + tol;
    // Closed: inside, or on an edge (the polygon's containment is half-open).
    let edges: Vec<(P, P)> = poly
        .parts()
        .iter()
        .flatten()
        .flat_map(|r| {
            r.iter()
                .zip(r.iter().cycle().skip(1))
                .map(|(a, b)| (*a, *b))
        })
        .filter(|(a, b)| {
            a[0].min(b[0]) <= x1 + tol
                && a[0].max(b[0]) >= x0 - tol
                && a[1].min(b[1]) <= y1 + tol
                && a[1].max(b[1]) >= y0 - tol
        })
        .collect();
    let scale = tol.max(1e-12 * (x0.abs() + y0.abs()));
    let on_edge = |p: &P| {
        edges.iter().any(|(a, b)| {
            let d = [b[0] - a[0], b[1] - a[1]];
            let l2 = d[0] * d[0] + d[1] * d[1];
            let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0);
            let q = [a[0] + t * d[0], a[1] + t * d[1]];
            dist2(p, &q) <= scale * scale
        })
    };
    // In the closure of the inside: a boundary point counts where the inside is right next
    // to it (an edge shared by the outer ring and a hole has no inside on either side).
    let step = scale.max(1e-9 * (x1 - x0).abs().max((y1 - y0).abs()));
    let inside = |p: &P| Domain::<2>::contains(poly, p) || (on_edge(p) && poly.beside(p, step));
    out.retain(|p| inside(p));
    let mut push = |p: P| {
        if in_rect(&p) && inside(&p) {
            out.push([p[0].clamp(x0, x1), p[1].clamp(y0, y1)]);
        }
    };
    for (a, b) in &edges {
        push(*a);
        let d = [b[0] - a[0], b[1] - a[1]];
        // The edge against the cell's sides.
        for x in [x0, x1] {
            if d[0] != 0.0 {
                let t = (x - a[0]) / d[0];
                if (0.0..=1.0).contains(&t) {
                    push([x, a[1] + t * d[1]]);
                }
            }
        }
        for y in [y0, y1] {
            if d[1] != 0.0 {
                let t = (y - a[1]) / d[1];
                if (0.0..=1.0).contains(&t) {
                    push([a[0] + t * d[0], y]);
                }
            }
        }
        // The edge against each bisector (x - m) . e = 0.
        for (i, p) in s.iter().enumerate() {
            for q in &s[i + 1..] {
                let m = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
                let e = [q[0] - p[0], q[1] - p[1]];
                let den = d[0] * e[0] + d[1] * e[1];
                if den != 0.0 {
                    let t = ((m[0] - a[0]) * e[0] + (m[1] - a[1]) * e[1]) / den;
                    if (0.0..=1.0).contains(&t) {
                        push([a[0] + t * d[0], a[1] + t * d[1]]);
                    }
                }
            }
        }
        // The point of the edge farthest from each sample is an end: already pushed.
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use poisson_core::Ball;

    #[test]
    fn hexagonal_lattice_covers_at_spacing_over_sqrt3() {
        // A hexagonal lattice of spacing a on a torus that fits it exactly: every Voronoi
        // vertex is a/sqrt(3) from its three samples.
        let a = 0.1;
        let (nx, ny) = (10usize, 12usize);
        let h = a * 3f64.sqrt() / 2.0;
        let mut pts = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                let x = i as f64 * a + if j % 2 == 1 { 0.5 * a } else { 0.0 };
                pts.extend([x, j as f64 * h]);
            }
        }
        let shape = Shape::Box(Aabb::new([0.0, 0.0], [nx as f64 * a, ny as f64 * h]));
        let c = covering_radius_2d(&pts, &shape, [true; 2]).unwrap();
        assert!((c - a / 3f64.sqrt()).abs() < 1e-12, "{c}");
    }

    #[test]
    fn square_corners_and_disk_rim() {
        let pts = [0.25, 0.5, 0.75, 0.5];
        let unit = Shape::Box(Aabb::UNIT);
        let c = covering_radius_2d(&pts, &unit, [false; 2]).unwrap();
        assert!((c - (0.25f64 * 0.25 + 0.25).sqrt()).abs() < 1e-12, "{c}");
        // The unit disk around the origin with one sample at (0.5, 0): the far rim is 1.5 away.
        let disk = Shape::Ball(Ball {
            center: [0.0, 0.0],
            radius: 1.0,
        });
        let c = covering_radius_2d(&[0.5, 0.0], &disk, [false; 2]).unwrap();
        assert!((c - 1.5).abs() < 1e-12, "{c}");
        // Two samples at (+-0.5, 0): the rim points (0, +-1) are sqrt(1.25) away.
        let c = covering_radius_2d(&[0.5, 0.0, -0.5, 0.0], &disk, [false; 2]).unwrap();
        assert!((c - 1.25f64.sqrt()).abs() < 1e-12, "{c}");
    }

    #[test]
    fn empty_and_bad_input() {
        let unit = Shape::Box(Aabb::UNIT);
        assert_eq!(
            covering_radius_2d(&[], &unit, [false; 2]),
            Ok(f64::INFINITY)
        );
        assert!(covering_radius_2d(&[0.5], &unit, [false; 2]).is_err());
    }
}
