//! Polygons with holes as a 2D domain (GeoJSON is read by `poisson_io::read_geojson`).
//!
//! Containment is exact in f64: a point is inside a ring when a ray towards +x crosses it an
//! odd number of times, each edge taken half-open in y (so a vertex is counted once) and the
//! side of an edge decided by the exact sign of the orientation determinant (an error-bound
//! filter, then expansion arithmetic after Shewchuk, "Adaptive Precision Floating-Point
//! Arithmetic and Fast Robust Geometric Predicates", 1997). Each part is its outer ring minus
//! its holes; the domain is the union of the parts.
//!
//! A polygon of many edges carries an index of them (`index.rs`): cells of a grid over its
//! box, each wholly inside, wholly outside or on the boundary with its edges listed, so a
//! test costs the edges near the point rather than all of them, and gives the same answer.

use crate::domain::{Aabb, Domain};
use crate::error::{Error, Result};
use index::EdgeIndex;
use rings::{edges, in_part, ring_area};
use std::sync::Arc;

mod exact;
mod index;
mod rings;

/// The most horizontal lines per box in [`Polygon::points_in_box`].
const MAX_BOX_LINES: usize = 4096;

/// A union of polygons with holes.
#[derive(Clone)]
pub struct Polygon {
    /// Each part: its outer ring, then its holes; rings are open (the last vertex is not the
    /// first repeated).
    parts: Vec<Vec<Vec<[f64; 2]>>>,
    bounds: Aabb<2>,
    area: f64,
    /// The edges by cell, for polygons of many edges; made from `parts`.
    index: Option<Arc<EdgeIndex>>,
    /// One point inside each part, found once ([`Polygon::interior_points`]).
    seeds: Arc<Vec<[f64; 2]>>,
}

impl PartialEq for Polygon {
    /// The same parts (the box, the area and the index follow from them).
    fn eq(&self, other: &Self) -> bool {
        self.parts == other.parts
    }
}

impl core::fmt::Debug for Polygon {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Polygon")
            .field("parts", &self.parts.len())
            .field(
                "edges",
                &self.parts.iter().flatten().map(Vec::len).sum::<usize>(),
            )
            .field("bounds", &self.bounds)
            .field("area", &self.area)
            .field("indexed", &self.index.is_some())
            .finish()
    }
}

impl Polygon {
    /// A polygon from parts, each an outer ring followed by its holes (closed or open rings).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`polygon`): no part, a ring with fewer than three distinct
    /// vertices, a coordinate that is not finite, or a part of zero area.
    pub fn new(parts: Vec<Vec<Vec<[f64; 2]>>>) -> Result<Self> {
        let bad = |m: String| Error::parameter_error("polygon", m);
        if parts.is_empty() {
            return Err(bad("has no polygon in it".into()));
        }
        let mut out = Vec::with_capacity(parts.len());
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        let mut area = 0.0;
        for (pi, part) in parts.into_iter().enumerate() {
            if part.is_empty() {
                return Err(bad(format!("part {} has no outer ring", pi + 1)));
            }
            let mut rings = Vec::with_capacity(part.len());
            let mut part_area = 0.0;
            for (ri, mut ring) in part.into_iter().enumerate() {
                if ring.iter().flatten().any(|x| !x.is_finite()) {
                    return Err(bad(format!(
                        "part {} ring {} has a coordinate that is not a finite number",
                        pi + 1,
                        ri + 1
                    )));
                }
                ring.dedup();
                if ring.len() > 1 && ring.first() == ring.last() {
                    ring.pop();
                }
                let mut distinct = ring.clone();
                distinct.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
                distinct.dedup();
                if distinct.len() < 3 {
                    return Err(bad(format!(
                        "part {} ring {} has {} distinct vertices; a ring needs at least three",
                        pi + 1,
                        ri + 1,
                        distinct.len()
                    )));
                }
                let a = ring_area(&ring).abs();
                if ri == 0 {
                    part_area += a;
                    for p in &ring {
                        for i in 0..2 {
                            lo[i] = lo[i].min(p[i]);
                            hi[i] = hi[i].max(p[i]);
                        }
                    }
                } else {
                    part_area -= a;
                }
                rings.push(ring);
            }
            if !(part_area > 0.0) {
                return Err(bad(format!(
                    "part {} has zero area (degenerate, or its holes cover it)",
                    pi + 1
                )));
            }
            area += part_area;
            out.push(rings);
        }
        // The box is half-open: nudge the upper corner so the outer rings' top and right
        // edges stay inside it.
        let hi = hi.map(f64::next_up);
        let bounds = Aabb::new(lo, hi);
        let index = EdgeIndex::build(&out, &bounds).map(Arc::new);
        let mut poly = Self {
            parts: out,
            bounds,
            area,
            index,
            seeds: Arc::default(),
        };
        poly.seeds = Arc::new(poly.find_interior_points());
        Ok(poly)
    }

    /// A Koch snowflake of `level` (3 * 4^level vertices, counter-clockwise), fitted into the
    /// unit square: a shape of many short edges at every scale, for tests and benchmarks.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`level`) above 11 (12.6M vertices).
    pub fn koch_snowflake(level: u32) -> Result<Self> {
        if level > 11 {
            return Err(Error::parameter_error(
                "level",
                format!("must be at most 11 (12.6M vertices), got {level}"),
            ));
        }
        let h = 3f64.sqrt() / 2.0;
        let mut ring = vec![[0.0, 0.0], [1.0, 0.0], [0.5, h]];
        // The bump's height over an edge's length; it points right of the edge: outwards
        // for a counter-clockwise ring.
        let k = 3f64.sqrt() / 6.0;
        for _ in 0..level {
            let mut next = Vec::with_capacity(ring.len() * 4);
            for (a, b) in edges(&ring) {
                let d = [b[0] - a[0], b[1] - a[1]];
                next.push(*a);
                next.push([a[0] + d[0] / 3.0, a[1] + d[1] / 3.0]);
                next.push([a[0] + d[0] / 2.0 + k * d[1], a[1] + d[1] / 2.0 - k * d[0]]);
                next.push([a[0] + 2.0 * d[0] / 3.0, a[1] + 2.0 * d[1] / 3.0]);
            }
            ring = next;
        }
        let (lo, hi) = ring.iter().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), p| {
                (
                    [lo[0].min(p[0]), lo[1].min(p[1])],
                    [hi[0].max(p[0]), hi[1].max(p[1])],
                )
            },
        );
        let s = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let ring = ring
            .iter()
            .map(|p| [(p[0] - lo[0]) / s, (p[1] - lo[1]) / s])
            .collect();
        Self::new(vec![vec![ring]])
    }

    /// The parts: each an outer ring followed by its holes (open rings).
    #[must_use]
    pub fn parts(&self) -> &[Vec<Vec<[f64; 2]>>] {
        &self.parts
    }

    /// The area: the outer rings' less their holes'.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }

    /// One point inside each part (where one is found): Bridson starts from every part, so a
    /// piece that no path of samples can reach still gets its samples.
    #[must_use]
    pub fn interior_points(&self) -> Vec<[f64; 2]> {
        self.seeds.to_vec()
    }

    fn find_interior_points(&self) -> Vec<[f64; 2]> {
        const LINES: usize = 64;
        let mut out = Vec::new();
        for (pi, part) in self.parts.iter().enumerate() {
            let (lo, hi) = part[0]
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p[1]), hi.max(p[1]))
                });
            // The widest inside interval over a few horizontal lines.
            let mut best: Option<([f64; 2], f64)> = None;
            for i in 0..LINES {
                let y = lo + (hi - lo) * (i as f64 + 0.5) / LINES as f64;
                let mut xs: Vec<f64> = Vec::new();
                for r in part {
                    for (a, b) in edges(r) {
                        if (a[1] > y) != (b[1] > y) {
                            xs.push(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
                        }
                    }
                }
                xs.sort_by(f64::total_cmp);
                for w in xs.chunks_exact(2) {
                    let p = [0.5 * (w[0] + w[1]), y];
                    let width = w[1] - w[0];
                    if best.is_none_or(|(_, bw)| width > bw) && self.in_part(pi, &p) {
                        best = Some((p, width));
                    }
                }
            }
            out.extend(best.map(|(p, _)| p));
        }
        out
    }
}

impl Domain<2> for Polygon {
    #[inline]
    fn contains(&self, p: &[f64; 2]) -> bool {
        self.bounds.contains(p)
            && match self.index.as_ref().and_then(|ix| ix.contains(p)) {
                Some(inside) => inside,
                None => self.parts.iter().any(|part| in_part(part, p)),
            }
    }
    fn bounds(&self) -> Aabb<2> {
        self.bounds
    }
    fn volume(&self) -> Option<f64> {
        Some(self.area)
    }
    fn seeds(&self) -> Vec<[f64; 2]> {
        self.interior_points()
    }
    fn seeds_in_box(&self, lo: &[f64; 2], hi: &[f64; 2], r: f64) -> Vec<[f64; 2]> {
        self.points_in_box(lo, hi, r)
    }
    fn hull_in_box(&self, lo: &[f64; 2], hi: &[f64; 2]) -> Option<Vec<[f64; 2]>> {
        Some(self.vertices_in_box(lo, hi))
    }
}

impl Polygon {
    /// A point inside in each piece of the polygon's part of the box `[lo, hi)` that a
    /// horizontal line crosses, lines `step / 2` apart (at most 4096): the
    /// middle of each inside stretch of each line, and the part seeds in the box. A tile of
    /// a tiled run of radius `step` tries them once its darts fail, so it reaches every
    /// piece of an island that it cuts, whichever tile holds the island's own seed.
    #[must_use]
    pub fn points_in_box(&self, lo: &[f64; 2], hi: &[f64; 2], step: f64) -> Vec<[f64; 2]> {
        let b = Aabb::new(*lo, *hi);
        let mut out: Vec<[f64; 2]> = self
            .seeds
            .iter()
            .copied()
            .filter(|p| b.contains(p))
            .collect();
        let (y0, y1) = (lo[1].max(self.bounds.min[1]), hi[1].min(self.bounds.max[1]));
        let (x0, x1) = (lo[0].max(self.bounds.min[0]), hi[0].min(self.bounds.max[0]));
        if !(y0 < y1 && x0 < x1) {
            return out;
        }
        let mut xs: Vec<f64> = Vec::new();
        let lines = ((y1 - y0) / (0.5 * step)).ceil();
        let lines = if lines >= 1.0 {
            (lines as usize).min(MAX_BOX_LINES)
        } else {
            1
        };
        for i in 0..lines {
            let y = y0 + (y1 - y0) * (i as f64 + 0.5) / lines as f64;
            xs.clear();
            xs.push(x0);
            xs.push(x1);
            for (a, c) in self.edges_meeting(&[x0, y], &[x1, y]) {
                if (a[1] > y) != (c[1] > y) {
                    let x = a[0] + (y - a[1]) / (c[1] - a[1]) * (c[0] - a[0]);
                    if x > x0 && x < x1 {
                        xs.push(x);
                    }
                }
            }
            xs.sort_by(f64::total_cmp);
            for w in xs.windows(2) {
                let p = [0.5 * (w[0] + w[1]), y];
                if w[1] > w[0] && b.contains(&p) && self.contains(&p) {
                    out.push(p);
                }
            }
        }
        out
    }

    /// The edge-by-edge containment test: the reference the index is checked against (every
    /// point gets the same answer as [`Domain::contains`]), at the cost of every edge.
    #[must_use]
    pub fn contains_by_edges(&self, p: &[f64; 2]) -> bool {
        self.bounds.contains(p) && self.parts.iter().any(|part| in_part(part, p))
    }

    /// Whether `p` is in part `pi` (its outer ring, none of its holes).
    fn in_part(&self, pi: usize, p: &[f64; 2]) -> bool {
        let indexed = match &self.index {
            Some(ix) if self.bounds.contains(p) => ix.in_part(pi, p),
            _ => None,
        };
        indexed.unwrap_or_else(|| in_part(&self.parts[pi], p))
    }

    /// Whether the closed box `[lo, hi]` lies wholly inside (`Some(true)`) or wholly outside
    /// (`Some(false)`) the polygon, as its index of edges tells (every point of the box gets
    /// that answer from [`Domain::contains`]); `None` where the box meets the boundary's
    /// cells, or the polygon has too few edges to carry an index.
    #[must_use]
    pub fn box_state(&self, lo: &[f64; 2], hi: &[f64; 2]) -> Option<bool> {
        self.index.as_ref()?.box_state(lo, hi)
    }

    /// The edges `(a, b)` whose boxes meet the closed box `[lo, hi]`, in the order of the
    /// parts, their rings and their vertices (and through the index where the polygon has
    /// one, so the cost follows the edges near the box, not all of them).
    #[must_use]
    pub fn edges_meeting(&self, lo: &[f64; 2], hi: &[f64; 2]) -> Vec<([f64; 2], [f64; 2])> {
        let mut out = Vec::new();
        self.find_edge_meeting(lo, hi, |a, b| {
            out.push((*a, *b));
            false
        });
        out
    }

    /// Visits the edges of [`Polygon::edges_meeting`] in its order until `f` returns true;
    /// whether it did. No allocation without an index (maximal mode's gap tests call it
    /// for every cube).
    fn find_edge_meeting(
        &self,
        lo: &[f64; 2],
        hi: &[f64; 2],
        mut f: impl FnMut(&[f64; 2], &[f64; 2]) -> bool,
    ) -> bool {
        let meets = |a: &[f64; 2], b: &[f64; 2]| {
            a[0].min(b[0]) <= hi[0]
                && a[0].max(b[0]) >= lo[0]
                && a[1].min(b[1]) <= hi[1]
                && a[1].max(b[1]) >= lo[1]
        };
        match &self.index {
            Some(ix) => ix
                .edges_near(lo, hi)
                .iter()
                .any(|(a, b)| meets(a, b) && f(a, b)),
            None => self
                .parts
                .iter()
                .flatten()
                .flat_map(|r| edges(r))
                .any(|(a, b)| meets(a, b) && f(a, b)),
        }
    }

    /// The vertices of the polygon's part of the box `[lo, hi]`: the box's corners inside,
    /// the polygon's vertices in the box, and the edges' crossings with the box's sides.
    #[must_use]
    pub fn vertices_in_box(&self, lo: &[f64; 2], hi: &[f64; 2]) -> Vec<[f64; 2]> {
        let step = 1e-9 * (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let mut out = Vec::new();
        let keep = |p: [f64; 2], out: &mut Vec<[f64; 2]>| {
            if self.beside(&p, step) {
                out.push(p);
            }
        };
        for c in [
            [lo[0], lo[1]],
            [hi[0], lo[1]],
            [lo[0], hi[1]],
            [hi[0], hi[1]],
        ] {
            if self.contains(&c) {
                out.push(c);
            }
        }
        let in_box = |p: &[f64; 2]| (0..2).all(|i| p[i] >= lo[i] && p[i] <= hi[i]);
        self.find_edge_meeting(lo, hi, |&a, &b| {
            if in_box(&a) {
                keep(a, &mut out);
            }
            for axis in 0..2 {
                let d = b[axis] - a[axis];
                if d == 0.0 {
                    continue;
                }
                for side in [lo[axis], hi[axis]] {
                    let t = (side - a[axis]) / d;
                    let o = 1 - axis;
                    let x = a[o] + t * (b[o] - a[o]);
                    if (0.0..=1.0).contains(&t) && (lo[o]..=hi[o]).contains(&x) {
                        let mut p = [0.0; 2];
                        p[axis] = side;
                        p[o] = x;
                        keep(p, &mut out);
                    }
                }
            }
            false
        });
        out
    }

    /// Whether the inside comes within about `step` of `p`, a point on the boundary: `p` is
    /// in the closure of the inside, not on an edge that the outer ring shares with a hole.
    ///
    /// Probes a few points beside each edge that passes by `p` (on both sides of it, and
    /// just off its first stretch where `p` is one of its ends, so a sharp corner's wedge
    /// is found); at least a few thousand ulps of `p` away, so a probe never rounds back
    /// onto `p` however small the polygon.
    #[must_use]
    pub fn beside(&self, p: &[f64; 2], step: f64) -> bool {
        if self.contains(p) {
            return true;
        }
        let h = step
            .max(4096.0 * f64::EPSILON * p[0].abs().max(p[1].abs()))
            .max(libm::scalbn(1.0, -1060));
        let tilt = 1.0 / 1024.0;
        let (lo, hi) = (
            [p[0] - 2.0 * h, p[1] - 2.0 * h],
            [p[0] + 2.0 * h, p[1] + 2.0 * h],
        );
        self.find_edge_meeting(&lo, &hi, |a, b| {
            // The edge's direction and normal, in units that neither overflow nor
            // underflow.
            let d = [b[0] - a[0], b[1] - a[1]];
            let s = d[0].abs().max(d[1].abs());
            if !(s > 0.0 && s.is_finite()) {
                return false;
            }
            let len = libm::hypot(d[0] / s, d[1] / s);
            let u = [d[0] / s / len, d[1] / s / len];
            let n = [-u[1], u[0]];
            let w = [p[0] - a[0], p[1] - a[1]];
            if (u[0] * w[1] - u[1] * w[0]).abs() > 2.0 * h {
                return false;
            }
            let along =
                |t: f64, side: f64| [p[0] + t * u[0] + side * n[0], p[1] + t * u[1] + side * n[1]];
            let probes = if libm::hypot(w[0], w[1]) <= 2.0 * h {
                // At the edge's start: just off its first stretch, either side.
                [along(h, tilt * h), along(h, -tilt * h)]
            } else if libm::hypot(p[0] - b[0], p[1] - b[1]) <= 2.0 * h {
                [along(-h, tilt * h), along(-h, -tilt * h)]
            } else {
                [along(0.0, h), along(0.0, -h)]
            };
            probes.iter().any(|q| self.contains(q))
        })
    }
}

#[cfg(test)]
mod tests;
