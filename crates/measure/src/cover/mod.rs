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

mod candidates;
use candidates::{candidates, polygon_candidates, tolerance};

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
            // A cell wholly outside the polygon (within the edges' tolerance) holds no point
            // of it; one wholly inside needs none of the polygon's own candidates (it has no
            // edge near, and every candidate is inside): the same answer, sooner.
            let mut poly_here = poly;
            if let Some(p) = poly {
                let t = tolerance(rect);
                match p.box_state(&[x0 - t, y0 - t], &[x1 + t, y1 + t]) {
                    Some(false) => continue,
                    Some(true) => poly_here = None,
                    None => {}
                }
            }
            let mid = [0.5 * (x0 + x1), 0.5 * (y0 + y1)];
            let half_diag = 0.5 * libm::hypot(x1 - x0, y1 - y0);
            // f is 1-Lipschitz: f <= f(mid) + half_diag on the cell, so a sample nearest to
            // some point of the cell is within f(mid) + 2 half_diag of its middle.
            let reach = grid.nearest(&mid) + 2.0 * half_diag;
            near.clear();
            let reach2 = reach * reach;
            // Around the cell the middle falls in, which `nearest` searched from: where the
            // cells are finer than the coordinates' ulp (a periodic box two ulps wide, from
            // the sampler fuzz target), a rounded corner puts it cells away from (cx, cy).
            grid.around(grid.cell_of(&mid), reach, |p| {
                if dist2(&p, &mid) <= reach2 {
                    near.push(p);
                }
            });
            candidates(&near, rect, disk, &mut cand);
            if let Some(poly) = poly_here {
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

#[cfg(test)]
mod tests {
    use super::*;
    use poisson_core::Ball;

    #[test]
    fn cells_finer_than_an_ulp_still_find_the_sample() {
        // The sampler fuzz target's set (hard case 70): one sample in a box two ulps wide on
        // its periodic axis and 5e-312 tall. The grid's cells, after scaling, were finer than
        // the coordinates' ulp, so a cell's rounded corner sat five cells from its index and
        // its neighbourhood missed the sample: the covering radius came out infinite.
        let lo = [3.132277592070384e-294, 1.255e-321];
        let hi = [3.1322775920703854e-294, 5.432308902335e-312];
        let pts = [3.132277592070385e-294, 5.02469290264e-312];
        let shape = Shape::Box(Aabb::new(lo, hi));
        let c = covering_radius_2d(&pts, &shape, [true, false]).unwrap();
        let diag = libm::hypot(hi[0] - lo[0], hi[1] - lo[1]);
        assert!(
            c.is_finite() && c <= diag,
            "{c} against the diagonal {diag}"
        );
        // The farthest point is half a period along the periodic axis, at the bottom edge.
        let half = 0.5 * (hi[0] - lo[0]);
        let exact = libm::hypot(half, pts[1] - lo[1]);
        assert!((c - exact).abs() <= 1e-6 * exact, "{c} against {exact}");
    }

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
