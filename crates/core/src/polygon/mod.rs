//! Polygons with holes as a 2D domain, read from GeoJSON (a Polygon or MultiPolygon, bare, in
//! a Feature or in a FeatureCollection).
//!
//! Containment is exact in f64: a point is inside a ring when a ray towards +x crosses it an
//! odd number of times, each edge taken half-open in y (so a vertex is counted once) and the
//! side of an edge decided by the exact sign of the orientation determinant (an error-bound
//! filter, then expansion arithmetic after Shewchuk, "Adaptive Precision Floating-Point
//! Arithmetic and Fast Robust Geometric Predicates", 1997). Each part is its outer ring minus
//! its holes; the domain is the union of the parts.

use crate::domain::{Aabb, Domain};
use crate::error::{Error, Result};

/// A union of polygons with holes.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    /// Each part: its outer ring, then its holes; rings are open (the last vertex is not the
    /// first repeated).
    parts: Vec<Vec<Vec<[f64; 2]>>>,
    bounds: Aabb<2>,
    area: f64,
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
        Ok(Self {
            parts: out,
            bounds: Aabb::new(lo, hi),
            area,
        })
    }

    /// Reads GeoJSON text: a Polygon or MultiPolygon geometry, a Feature holding one, or a
    /// FeatureCollection of them (every polygon of every feature).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`polygon`): malformed JSON or GeoJSON, another geometry type, and
    /// [`Polygon::new`]'s.
    pub fn from_geojson(text: &str) -> Result<Self> {
        use geojson::{GeoJson, Geometry, GeometryValue};
        let bad = |m: String| Error::parameter_error("polygon", m);
        let gj: GeoJson = text
            .parse()
            .map_err(|e| bad(format!("is not valid GeoJSON: {e}")))?;
        let mut geoms: Vec<Geometry> = Vec::new();
        match gj {
            GeoJson::Geometry(g) => geoms.push(g),
            GeoJson::Feature(f) => geoms.extend(f.geometry),
            GeoJson::FeatureCollection(c) => {
                geoms.extend(c.features.into_iter().filter_map(|f| f.geometry));
            }
        }
        let ring = |r: &Vec<geojson::Position>| -> Result<Vec<[f64; 2]>> {
            r.iter()
                .map(|p| match p.as_slice() {
                    [x, y, ..] => Ok([*x, *y]),
                    _ => Err(bad("has a position with fewer than two coordinates".into())),
                })
                .collect()
        };
        let mut parts = Vec::new();
        for g in &geoms {
            match &g.value {
                GeometryValue::Polygon { coordinates } => {
                    parts.push(coordinates.iter().map(ring).collect::<Result<_>>()?);
                }
                GeometryValue::MultiPolygon { coordinates } => {
                    for poly in coordinates {
                        parts.push(poly.iter().map(ring).collect::<Result<_>>()?);
                    }
                }
                other => {
                    return Err(bad(format!(
                        "holds a {}; only Polygon and MultiPolygon are areas",
                        other.type_name()
                    )));
                }
            }
        }
        Self::new(parts)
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
        const LINES: usize = 64;
        let mut out = Vec::new();
        for part in &self.parts {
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
                    if best.is_none_or(|(_, bw)| width > bw) && in_part(part, &p) {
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
    fn contains(&self, p: &[f64; 2]) -> bool {
        self.bounds.contains(p) && self.parts.iter().any(|part| in_part(part, p))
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
    fn hull_in_box(&self, lo: &[f64; 2], hi: &[f64; 2]) -> Option<Vec<[f64; 2]>> {
        Some(self.vertices_in_box(lo, hi))
    }
}

impl Polygon {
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
        for r in self.parts.iter().flatten() {
            for (a, b) in edges(r) {
                if a[0].min(b[0]) > hi[0]
                    || a[0].max(b[0]) < lo[0]
                    || a[1].min(b[1]) > hi[1]
                    || a[1].max(b[1]) < lo[1]
                {
                    continue;
                }
                if in_box(a) {
                    keep(*a, &mut out);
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
            }
        }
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
        for r in self.parts.iter().flatten() {
            for (a, b) in edges(r) {
                if a[0].min(b[0]) > p[0] + 2.0 * h
                    || a[0].max(b[0]) < p[0] - 2.0 * h
                    || a[1].min(b[1]) > p[1] + 2.0 * h
                    || a[1].max(b[1]) < p[1] - 2.0 * h
                {
                    continue;
                }
                // The edge's direction and normal, in units that neither overflow nor
                // underflow.
                let d = [b[0] - a[0], b[1] - a[1]];
                let s = d[0].abs().max(d[1].abs());
                if !(s > 0.0 && s.is_finite()) {
                    continue;
                }
                let len = libm::hypot(d[0] / s, d[1] / s);
                let u = [d[0] / s / len, d[1] / s / len];
                let n = [-u[1], u[0]];
                let w = [p[0] - a[0], p[1] - a[1]];
                if (u[0] * w[1] - u[1] * w[0]).abs() > 2.0 * h {
                    continue;
                }
                let along = |t: f64, side: f64| {
                    [p[0] + t * u[0] + side * n[0], p[1] + t * u[1] + side * n[1]]
                };
                let probes = if libm::hypot(w[0], w[1]) <= 2.0 * h {
                    // At the edge's start: just off its first stretch, either side.
                    [along(h, tilt * h), along(h, -tilt * h)]
                } else if libm::hypot(p[0] - b[0], p[1] - b[1]) <= 2.0 * h {
                    [along(-h, tilt * h), along(-h, -tilt * h)]
                } else {
                    [along(0.0, h), along(0.0, -h)]
                };
                if probes.iter().any(|q| self.contains(q)) {
                    return true;
                }
            }
        }
        false
    }
}

/// Inside the outer ring and outside every hole.
fn in_part(part: &[Vec<[f64; 2]>], p: &[f64; 2]) -> bool {
    in_ring(&part[0], p) && !part[1..].iter().any(|h| in_ring(h, p))
}

fn edges(r: &[[f64; 2]]) -> impl Iterator<Item = (&[f64; 2], &[f64; 2])> {
    r.iter().zip(r.iter().cycle().skip(1))
}

/// Crossing parity of a ray from `p` towards +x, exact.
fn in_ring(r: &[[f64; 2]], p: &[f64; 2]) -> bool {
    let mut inside = false;
    for (a, b) in edges(r) {
        // Half-open in y: an edge counts when it spans p's y with one end above, one not.
        if (a[1] > p[1]) != (b[1] > p[1]) {
            // The crossing is right of p when p is left of the upward edge (right of the
            // downward one).
            let o = orient(a, b, p);
            if (b[1] > a[1] && o > 0) || (b[1] < a[1] && o < 0) {
                inside = !inside;
            }
        }
    }
    inside
}

/// The signed area of a ring (shoelace), taken about its first vertex so that rings far
/// from the origin (1e15) keep their digits.
fn ring_area(r: &[[f64; 2]]) -> f64 {
    let o = r[0];
    edges(r)
        .map(|(a, b)| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
        .sum::<f64>()
        * 0.5
}

/// The exact sign of `(b - a) x (p - a)`: positive when `p` is left of `a -> b`.
fn orient(a: &[f64; 2], b: &[f64; 2], p: &[f64; 2]) -> i8 {
    let l = (b[0] - a[0]) * (p[1] - a[1]);
    let r = (b[1] - a[1]) * (p[0] - a[0]);
    let det = l - r;
    // Shewchuk's bound for the rounded determinant (orient2d, ccwerrboundA), with margin.
    let bound = 4.0 * f64::EPSILON * (l.abs() + r.abs());
    if det > bound {
        return 1;
    }
    if det < -bound {
        return -1;
    }
    exact_orient(a, b, p)
}

/// `x + y` as a rounded sum and its exact error (Knuth's two-sum).
fn two_sum(x: f64, y: f64) -> (f64, f64) {
    let s = x + y;
    let bv = s - x;
    let av = s - bv;
    (s, (x - av) + (y - bv))
}

/// `x * y` as a rounded product and its exact error (through a fused multiply-add).
fn two_product(x: f64, y: f64) -> (f64, f64) {
    let p = x * y;
    (p, x.mul_add(y, -p))
}

/// The exact sign of the orientation determinant, in expansion arithmetic.
fn exact_orient(a: &[f64; 2], b: &[f64; 2], p: &[f64; 2]) -> i8 {
    // Each difference is exactly hi + lo.
    let d = |x: f64, y: f64| two_sum(x, -y);
    let (bx, by, px, py) = (d(b[0], a[0]), d(b[1], a[1]), d(p[0], a[0]), d(p[1], a[1]));
    // The sign is unchanged by a power-of-two scale, which is exact: bring the differences
    // near 1 so that no product underflows (subnormal coordinates) or overflows.
    let m = [bx, by, px, py]
        .iter()
        .fold(0.0f64, |m, &(h, _)| m.max(h.abs()));
    let k = if m > 0.0 { libm::ilogb(m) } else { 0 };
    let (bx, by, px, py) = if (-500..=500).contains(&k) {
        (bx, by, px, py)
    } else {
        let s = |(h, l): (f64, f64)| (libm::scalbn(h, -k), libm::scalbn(l, -k));
        (s(bx), s(by), s(px), s(py))
    };
    // Grow a nonoverlapping expansion term by term, in place (at most 16 components: one per
    // term); its sign is its largest component's. No allocation: this runs wherever the
    // filter cannot decide, which for subnormal coordinates is nearly every call.
    let mut e = [0.0f64; 16];
    let mut len = 0;
    for (u, v, sign) in [(bx, py, 1.0), (by, px, -1.0)] {
        for x in [u.0, u.1] {
            for y in [v.0, v.1] {
                let (h, l) = two_product(x, y);
                for t in [sign * h, sign * l] {
                    let mut q = t;
                    let mut kept = 0;
                    for i in 0..len {
                        let (s, err) = two_sum(q, e[i]);
                        if err != 0.0 {
                            e[kept] = err;
                            kept += 1;
                        }
                        q = s;
                    }
                    if q != 0.0 {
                        e[kept] = q;
                        kept += 1;
                    }
                    len = kept;
                }
            }
        }
    }
    match e[..len].last() {
        Some(x) if *x > 0.0 => 1,
        Some(x) if *x < 0.0 => -1,
        _ => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertices_edges_and_holes() {
        let sq = vec![vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.0, 0.0],
        ]];
        let p = Polygon::new(vec![sq.clone()]).unwrap();
        assert_eq!(p.area(), 1.0);
        assert!(p.contains(&[0.5, 0.5]));
        assert!(
            p.contains(&[0.0, 0.0]),
            "the lower-left vertex is inside (half-open)"
        );
        assert!(
            !p.contains(&[1.0, 0.5]),
            "the right edge is outside (half-open)"
        );
        assert!(!p.contains(&[1.5, 0.5]) && !p.contains(&[-0.1, 0.5]));
        // A hole touching the outer ring at a vertex.
        let mut holed = sq;
        holed.push(vec![[0.0, 0.0], [0.5, 0.0], [0.5, 0.5]]);
        let h = Polygon::new(vec![holed]).unwrap();
        assert!((h.area() - 0.875).abs() < 1e-15);
        assert!(!h.contains(&[0.4, 0.1]) && h.contains(&[0.1, 0.4]));
        // Near-collinear points decided exactly: one ulp left or right of a long diagonal.
        let tri = Polygon::new(vec![vec![vec![
            [0.0, 0.0],
            [1e15, 1e15 + 1.0],
            [0.0, 1e15],
        ]]])
        .unwrap();
        let y = 0.3e15;
        assert!(tri.contains(&[0.0, y]));
        let (a, b) = ([0.5, 0.5], [12.0, 12.0]);
        let on = [24.0, 24.0];
        assert_eq!(orient(&a, &b, &on), 0);
        assert_eq!(orient(&a, &b, &[24.0, 24.0f64.next_up()]), 1);
        assert_eq!(orient(&a, &b, &[24.0, 24.0f64.next_down()]), -1);
    }

    #[test]
    fn the_exact_path_agrees_with_integer_arithmetic() {
        // Small integers scaled by a power of two: the determinant is exact in i64, and the
        // expansion path must give its sign (also at subnormal scales).
        let mut rng = crate::Rng::new(7);
        for scale in [1.0, libm::scalbn(1.0, -1060), libm::scalbn(1.0, 600)] {
            for _ in 0..2000 {
                let v: Vec<i64> = (0..6).map(|_| rng.below(9) as i64 - 4).collect();
                let want = ((v[2] - v[0]) * (v[5] - v[1]) - (v[3] - v[1]) * (v[4] - v[0])).signum();
                let f = |i: usize| v[i] as f64 * scale;
                let got = exact_orient(&[f(0), f(1)], &[f(2), f(3)], &[f(4), f(5)]);
                assert_eq!(i64::from(got), want, "{v:?} at scale {scale:e}");
            }
        }
    }

    #[test]
    fn degenerate_and_malformed_input() {
        for parts in [
            vec![],
            vec![vec![vec![[0.0, 0.0], [1.0, 1.0]]]],
            vec![vec![vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]]],
            vec![vec![vec![[0.0, 0.0], [1.0, 0.0], [f64::NAN, 1.0]]]],
            vec![vec![vec![[0.0, 0.0], [0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]]],
        ] {
            let e = Polygon::new(parts).unwrap_err();
            assert_eq!(e.parameter(), Some("polygon"), "{e}");
        }
        for text in [
            "",
            "{",
            r#"{"type":"Point","coordinates":[0,0]}"#,
            r#"{"type":"Polygon","coordinates":[[[0,0],[1,0]]]}"#,
            r#"{"type":"FeatureCollection","features":[]}"#,
        ] {
            let e = Polygon::from_geojson(text).unwrap_err();
            assert_eq!(e.parameter(), Some("polygon"), "{text}: {e}");
        }
        let ok = Polygon::from_geojson(
            r#"{"type":"Feature","properties":{},"geometry":{"type":"MultiPolygon","coordinates":[[[[0,0],[1,0],[1,1],[0,0]]],[[[2,0],[3,0],[3,1],[2,0]]]]}}"#,
        )
        .unwrap();
        assert_eq!(ok.parts().len(), 2);
        assert_eq!(ok.interior_points().len(), 2);
    }
}
