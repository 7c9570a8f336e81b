//! Gap filling for [`Algorithm::Maximal`](super::Algorithm::Maximal).
//!
//! After Bridson's active list empties, about 0.1% (2D) to 0.4% (4D) of the domain is still
//! farther than r from every sample. Following Ebeida et al., "Efficient Maximal Poisson-Disk
//! Sampling" (SIGGRAPH 2011), the background grid's cells become a list of candidate cubes:
//! a cube is dropped once one sample covers it (every vertex within r, which by convexity
//! covers the whole cube), darts are thrown into the cubes that remain, and the survivors are
//! split into 2^d children for the next level. Each accepted dart goes back to Bridson's
//! active list, so growth fills around it before the next dart.
//!
//! Domains: a box is exact (periodic axes use toroidal distances). A cube that straddles a
//! ball's sphere is replaced by its intersection with the tangent half-space at the cube's
//! direction, a convex polytope that contains the cube's part of the ball, so dropping it is
//! still exact. A custom domain only answers "inside?": from level
//! [`CUSTOM_PROBE_LEVEL`] on, a cube that straddles its edge counts as covered when its corners
//! and centre that lie inside are, so gaps thinner than that cube can remain at its edges.

use super::area::Area;
use super::layout::Layout;
use super::query::Store;
use poisson_geom::cells::ulp;
use poisson_geom::domain::{Aabb, Shape};
use poisson_geom::rng::Rng;

/// Dart passes over the cubes of a level before the survivors are split.
const PASSES: u8 = 2;
/// Deepest level: cubes of 2^-30 of a grid cell.
const MAX_LEVEL: u32 = 30;
/// Level from which custom domains are probed at corners and centre.
pub const CUSTOM_PROBE_LEVEL: u32 = 4;

/// What a cube still asks for.
enum Region {
    /// No part of the cube is in the domain.
    Outside,
    /// One sample is within r of every point of the cube's part of the domain.
    Covered,
    /// Possibly a gap.
    Open,
    /// Possibly a gap, and the scratch vertices hold the hull of the domain's part of the
    /// cube (from [`Domain::hull_in_box`](crate::Domain::hull_in_box)), where darts go.
    OpenPart,
}

impl Region {
    /// Whether a gap may be left.
    fn open(&self) -> bool {
        matches!(self, Self::Open | Self::OpenPart)
    }
}

/// State of the gap-filling phase.
#[derive(Debug)]
pub(super) struct Fill<const N: usize> {
    started: bool,
    done: bool,
    /// Lower corners of the open cubes of the current level.
    cubes: Vec<[f64; N]>,
    pos: usize,
    pass: u8,
    level: u32,
    /// Per axis, the narrowest side a split may leave: 64 ulps at the domain's coordinates.
    min_side: [f64; N],
    side: [f64; N],
    /// Scratch space for polytope vertices.
    verts: Vec<[f64; N]>,
}

impl<const N: usize> Default for Fill<N> {
    fn default() -> Self {
        Self {
            started: false,
            done: false,
            cubes: Vec::new(),
            pos: 0,
            pass: 0,
            level: 0,
            min_side: [0.0; N],
            side: [0.0; N],
            verts: Vec::new(),
        }
    }
}

/// What gap filling reads of a run: its samples in their grid, and its domain.
#[derive(Clone, Copy)]
struct Cover<'a, const N: usize> {
    store: &'a Store<N>,
    shape: &'a Shape<N>,
}

impl<const N: usize> Fill<N> {
    /// The next gap-filling sample of the run over `store` and `area` (not yet placed),
    /// drawing from `rng` and counting the darts; `None` once no gap is left.
    pub(super) fn next(
        &mut self,
        store: &Store<N>,
        area: &Area<N>,
        rng: &mut Rng,
        candidates: &mut u64,
    ) -> Option<[f64; N]> {
        let cx = Cover {
            store,
            shape: &area.shape,
        };
        if !self.started {
            self.start(cx, area.fill_box, rng);
        }
        if self.done {
            return None;
        }
        self.step(cx, area, rng, candidates)
    }

    fn start(&mut self, cx: Cover<'_, N>, fill_box: Option<Aabb<N>>, rng: &mut Rng) {
        let geom = &cx.store.geom;
        self.started = true;
        self.side = geom.cell;
        // A side is split while it stays 64 ulps wide at the domain's coordinates, axis by
        // axis ([`Fill::split_axes`]).
        self.min_side =
            core::array::from_fn(|i| 64.0 * ulp(geom.lo[i].abs().max(geom.hi[i].abs())));
        let mut verts = core::mem::take(&mut self.verts);
        if let Some(b) = fill_box {
            self.start_tile(cx, &b, &mut verts, rng);
            return;
        }
        let dims = geom.dims;
        let total: u64 = dims.iter().product();
        for idx in 0..total {
            let mut rem = idx;
            let mut c = [0u64; N];
            for i in (0..N).rev() {
                c[i] = rem % dims[i];
                rem /= dims[i];
            }
            // A slot-grid cell's diagonal is shorter than r: its own sample covers it.
            if let Layout::Slot { slots, .. } = &cx.store.layout
                && slots.get(&c) != 0
            {
                continue;
            }
            let lo = core::array::from_fn(|i| geom.lo[i] + c[i] as f64 * geom.cell[i]);
            if cx.region(&lo, &self.side, 0, &mut verts).open() {
                self.cubes.push(lo);
            }
        }
        self.begin(verts, rng);
    }

    /// A tile's first level: cubes of at most a grid cell that tile `b`, the tile's part of
    /// the domain's bounds, exactly (the last cube on an axis ends at or a few ulps past its
    /// side, never short of it), so the tile fills its own gaps and no one else's. Every
    /// point of `b` in the domain is then within r of a sample known to the tile: its halo
    /// holds every finished sample within 2r of it, and later tiles only add samples.
    fn start_tile(
        &mut self,
        cx: Cover<'_, N>,
        b: &Aabb<N>,
        verts: &mut Vec<[f64; N]>,
        rng: &mut Rng,
    ) {
        let ext = b.extent();
        let mut n = [1u64; N];
        for i in 0..N {
            n[i] = ((ext[i] / cx.store.geom.cell[i]).ceil() as u64).max(1);
            let mut side = ext[i] / n[i] as f64;
            while b.min[i] + n[i] as f64 * side < b.max[i] {
                side = side.next_up();
            }
            self.side[i] = side;
        }
        let total: u64 = n.iter().product();
        for idx in 0..total {
            let mut rem = idx;
            let lo = core::array::from_fn(|i| {
                let c = rem % n[i];
                rem /= n[i];
                b.min[i] + c as f64 * self.side[i]
            });
            if cx.region(&lo, &self.side, 0, verts).open() {
                self.cubes.push(lo);
            }
        }
        let verts = core::mem::take(verts);
        self.begin(verts, rng);
    }

    /// Starts a pass over the open cubes now held: gives back the scratch vertices,
    /// shuffles the cubes (darts visit them in an order drawn from the run's generator) and
    /// ends the fill when none is left.
    fn begin(&mut self, verts: Vec<[f64; N]>, rng: &mut Rng) {
        self.verts = verts;
        rng.shuffle(&mut self.cubes);
        self.done = self.cubes.is_empty();
    }

    fn step(
        &mut self,
        cx: Cover<'_, N>,
        area: &Area<N>,
        rng: &mut Rng,
        candidates: &mut u64,
    ) -> Option<[f64; N]> {
        loop {
            if self.pos == self.cubes.len() {
                self.next_pass(cx, rng);
                if self.done {
                    return None;
                }
            }
            let lo = self.cubes[self.pos];
            self.pos += 1;
            let region = cx.region(&lo, &self.side, self.level, &mut self.verts);
            if !region.open() {
                continue;
            }
            let side = self.side;
            let part = matches!(region, Region::OpenPart).then_some(&self.verts[..]);
            let p = part
                .and_then(|part| dart_in_part(rng, part))
                .unwrap_or_else(|| core::array::from_fn(|i| lo[i] + side[i] * rng.next_f64()));
            *candidates += 1;
            if area.inside(&p) && !cx.store.conflicts(&p) {
                return Some(p);
            }
        }
    }

    /// Ends a pass: keeps the open cubes, or splits them after the last pass of a level.
    fn next_pass(&mut self, cx: Cover<'_, N>, rng: &mut Rng) {
        self.pos = 0;
        self.pass += 1;
        let (side, level) = (self.side, self.level);
        let mut verts = core::mem::take(&mut self.verts);
        let mut cubes = core::mem::take(&mut self.cubes);
        if self.pass < PASSES {
            cubes.retain(|lo| cx.region(lo, &side, level, &mut verts).open());
        } else if let Some(split) = self.split_axes() {
            self.pass = 0;
            let half: [f64; N] = core::array::from_fn(|i| {
                if (split >> i) & 1 == 1 {
                    0.5 * side[i]
                } else {
                    side[i]
                }
            });
            let mut next = Vec::new();
            for lo in &cubes {
                if !cx.region(lo, &side, level, &mut verts).open() {
                    continue;
                }
                for m in 0..(1usize << N) {
                    // Children differ only along the axes that split.
                    if m & !split != 0 {
                        continue;
                    }
                    let child = core::array::from_fn(|i| {
                        if (m >> i) & 1 == 1 {
                            lo[i] + half[i]
                        } else {
                            lo[i]
                        }
                    });
                    if cx.region(&child, &half, level + 1, &mut verts).open() {
                        next.push(child);
                    }
                }
            }
            cubes = next;
            self.side = half;
            self.level += 1;
        } else {
            cubes.clear();
        }
        self.cubes = cubes;
        self.begin(verts, rng);
    }

    /// The axes the next level halves, as a bit mask (bit i for axis i, the bits of a child's
    /// index), or `None` once splitting ends (after [`MAX_LEVEL`]
    /// levels, or when no side may be halved). A side is halved while its half stays at
    /// least [`Fill::min_side`] and it is more than half the longest such side. The grid's
    /// cells are within a factor 2 of each other, so for an ordinary domain every axis
    /// splits at every level; a box one ulp wide (5e-324 at x = 1e-311) beside a long axis
    /// splits along the long axis alone, where one unsplittable axis used to stop every
    /// axis at level 0 and leave gaps of 1.2r (found by the sampler fuzz target).
    fn split_axes(&self) -> Option<usize> {
        if self.level >= MAX_LEVEL {
            return None;
        }
        let can: [bool; N] = core::array::from_fn(|i| 0.5 * self.side[i] >= self.min_side[i]);
        let longest = (0..N)
            .filter(|&i| can[i])
            .map(|i| self.side[i])
            .fold(0.0, f64::max);
        let split = (0..N)
            .filter(|&i| can[i] && self.side[i] > 0.5 * longest)
            .fold(0usize, |m, i| m | 1 << i);
        (split != 0).then_some(split)
    }
}

impl<const N: usize> Cover<'_, N> {
    /// Classifies the cube `[lo, lo + side)` at `level`.
    fn region(
        &self,
        lo: &[f64; N],
        side: &[f64; N],
        level: u32,
        verts: &mut Vec<[f64; N]>,
    ) -> Region {
        let g = &self.store.geom;
        let h: [f64; N] = core::array::from_fn(|i| 0.5 * side[i]);
        let m: [f64; N] = core::array::from_fn(|i| lo[i] + h[i]);
        let r2 = g.r2;
        // One sample covers the cube when its farthest corner is within r.
        let covers_cube = |s: &[f64; N]| {
            let mut d2 = 0.0;
            for i in 0..N {
                let mut d = (s[i] - m[i]).abs();
                if g.periodic[i] && d > 0.5 * g.extent[i] {
                    d = g.extent[i] - d;
                }
                let far = d + h[i];
                d2 += far * far;
            }
            d2 <= r2
        };
        let covers_verts = |verts: &[[f64; N]], s: &[f64; N]| {
            verts.iter().all(|v| {
                let d2: f64 = (0..N).map(|i| (v[i] - s[i]) * (v[i] - s[i])).sum();
                d2 <= r2
            })
        };
        let open_unless = |covered: bool| {
            if covered {
                Region::Covered
            } else {
                Region::Open
            }
        };
        match self.shape {
            Shape::Box(_) => open_unless(self.store.near_any(&m, covers_cube)),
            Shape::Ball(b) => {
                let (mut near2, mut far2) = (0.0, 0.0);
                for i in 0..N {
                    let d = (b.center[i] - m[i]).abs();
                    let n = (d - h[i]).max(0.0);
                    near2 += n * n;
                    far2 += (d + h[i]) * (d + h[i]);
                }
                let rr = b.radius * b.radius;
                if near2 >= rr {
                    return Region::Outside;
                }
                if far2 <= rr {
                    return open_unless(self.store.near_any(&m, covers_cube));
                }
                ball_polytope(lo, side, &m, &b.center, b.radius, verts);
                if verts.is_empty() {
                    return Region::Outside;
                }
                // The vertices' mean lies inside the polytope, so every sample that covers it
                // is within r of that point.
                let inv = 1.0 / verts.len() as f64;
                let q: [f64; N] =
                    core::array::from_fn(|i| verts.iter().map(|v| v[i]).sum::<f64>() * inv);
                open_unless(self.store.near_any(&q, |s| covers_verts(verts, s)))
            }
            Shape::Custom(d) => {
                if self.store.near_any(&m, covers_cube) {
                    return Region::Covered;
                }
                let hi: [f64; N] = core::array::from_fn(|i| lo[i] + side[i]);
                if let Some(hull) = d.hull_in_box(lo, &hi) {
                    // Exact: one sample within r of every vertex covers the hull.
                    if hull.is_empty() {
                        return Region::Outside;
                    }
                    verts.clear();
                    verts.extend(hull);
                    let inv = 1.0 / verts.len() as f64;
                    let q: [f64; N] =
                        core::array::from_fn(|i| verts.iter().map(|v| v[i]).sum::<f64>() * inv);
                    return if self.store.near_any(&q, |s| covers_verts(verts, s)) {
                        Region::Covered
                    } else {
                        Region::OpenPart
                    };
                }
                if level < CUSTOM_PROBE_LEVEL {
                    return Region::Open;
                }
                verts.clear();
                if d.contains(&m) {
                    verts.push(m);
                }
                for mask in 0..(1usize << N) {
                    let v = corner(lo, side, mask);
                    if d.contains(&v) {
                        verts.push(v);
                    }
                }
                let Some(&q) = verts.first() else {
                    return Region::Outside;
                };
                open_unless(self.store.near_any(&q, |s| covers_verts(verts, s)))
            }
        }
    }
}

/// A dart uniform in the convex hull of `part`, a 2D domain's part of a cube (a
/// polygon's vertices there, [`Region::OpenPart`]): where that part is convex, as it is at
/// fine levels, the same as a dart uniform in the cube that lands inside, but it lands
/// inside however thin the part (a needle across a cube took 24 levels of splitting, 2^24
/// cubes, before a cube dart hit it). `None` outside 2D, or where the hull has no area:
/// the caller throws into the cube.
fn dart_in_part<const N: usize>(rng: &mut Rng, part: &[[f64; N]]) -> Option<[f64; N]> {
    if N != 2 {
        return None;
    }
    let hull = convex_hull(part.iter().map(|v| [v[0], v[1]]).collect());
    // Fan triangles from the first vertex, each picked by its area.
    let cross = |a: &[f64; 2], b: &[f64; 2], c: &[f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    };
    let areas: Vec<f64> = (1..hull.len().saturating_sub(1))
        .map(|i| cross(&hull[0], &hull[i], &hull[i + 1]).abs())
        .collect();
    let total: f64 = areas.iter().sum();
    if !(total > 0.0 && total.is_finite()) {
        return None;
    }
    let mut pick = rng.next_f64() * total;
    let mut t = areas.len() - 1;
    for (i, a) in areas.iter().enumerate() {
        if pick < *a {
            t = i;
            break;
        }
        pick -= a;
    }
    let (a, b, c) = (hull[0], hull[t + 1], hull[t + 2]);
    let (mut u, mut v) = (rng.next_f64(), rng.next_f64());
    if u + v > 1.0 {
        (u, v) = (1.0 - u, 1.0 - v);
    }
    let q = [
        a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]),
        a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]),
    ];
    Some(core::array::from_fn(|i| q[i]))
}

/// The convex hull of `points`, counter-clockwise (Andrew's monotone chain).
fn convex_hull(mut points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let turn = |o: &[f64; 2], a: &[f64; 2], b: &[f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * points.len());
    // The lower chain left to right, then the upper one back.
    let n = points.len();
    for pass in 0..2 {
        let start = hull.len();
        for i in 0..n {
            let p = points[if pass == 0 { i } else { n - 1 - i }];
            while hull.len() >= start + 2
                && turn(&hull[hull.len() - 2], &hull[hull.len() - 1], &p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// The corner of the cube `[lo, lo + side]` picked by the bits of `mask`.
fn corner<const N: usize>(lo: &[f64; N], side: &[f64; N], mask: usize) -> [f64; N] {
    core::array::from_fn(|i| {
        if (mask >> i) & 1 == 1 {
            lo[i] + side[i]
        } else {
            lo[i]
        }
    })
}

/// Vertices of the cube cut by the half-space `(x - c) . n <= R`, with `n` the direction from
/// the ball's centre `c` to the cube's centre `m`: a convex polytope holding the cube's part
/// of the ball (the ball lies inside every tangent half-space).
fn ball_polytope<const N: usize>(
    lo: &[f64; N],
    side: &[f64; N],
    m: &[f64; N],
    c: &[f64; N],
    radius: f64,
    out: &mut Vec<[f64; N]>,
) {
    out.clear();
    let mut n: [f64; N] = core::array::from_fn(|i| m[i] - c[i]);
    let len = n.iter().map(|x| x * x).sum::<f64>().sqrt();
    if len > 0.0 {
        n = n.map(|x| x / len);
    } else {
        n = core::array::from_fn(|i| if i == 0 { 1.0 } else { 0.0 });
    }
    let t = |x: &[f64; N]| (0..N).map(|i| (x[i] - c[i]) * n[i]).sum::<f64>() - radius;
    for mask in 0..(1usize << N) {
        let a = corner(lo, side, mask);
        let ta = t(&a);
        if ta <= 0.0 {
            out.push(a);
        }
        for i in 0..N {
            if (mask >> i) & 1 == 1 {
                continue;
            }
            let b = corner(lo, side, mask | (1 << i));
            let tb = t(&b);
            if (ta < 0.0) != (tb < 0.0) && ta != tb {
                let s = ta / (ta - tb);
                out.push(core::array::from_fn(|j| a[j] + (b[j] - a[j]) * s));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::convex_hull;

    #[test]
    fn the_hull_keeps_corners_counter_clockwise() {
        // A square's corners, its centre, a point on an edge and a duplicate.
        let pts = vec![
            [1.0, 1.0],
            [0.5, 0.5],
            [0.0, 0.0],
            [1.0, 0.0],
            [0.5, 0.0],
            [0.0, 1.0],
            [1.0, 1.0],
        ];
        assert_eq!(
            convex_hull(pts),
            vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
        );
        assert_eq!(convex_hull(vec![[2.0, 0.0], [1.0, 0.0]]).len(), 2);
    }
}
