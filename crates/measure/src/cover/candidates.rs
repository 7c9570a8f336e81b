//! The points where the distance to the nearest sample can peak inside one cell: region
//! corners, bisectors meeting edges or the circle, circumcentres, and a polygon's vertices
//! and edge crossings.

use super::{P, dist2};
use poisson_core::{Domain, Polygon};

/// Every point of the region (rectangle, cut by the disk when there is one) where the
/// distance to the nearest of `s` can peak.
pub(super) fn candidates(s: &[P], rect: [f64; 4], disk: Option<(P, f64)>, out: &mut Vec<P>) {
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

/// How far outside a cell the polygon's edges still count for it.
pub(super) fn tolerance(rect: [f64; 4]) -> f64 {
    let [x0, y0, x1, y1] = rect;
    1e-12 * (x1 - x0).abs().max((y1 - y0).abs()).max(1e-300)
}

/// Cuts the candidates of a cell down to the polygon and adds the polygon's own: its vertices
/// in the cell, its edges' crossings with the cell's sides and with every bisector of `s`.
pub(super) fn polygon_candidates(s: &[P], rect: [f64; 4], poly: &Polygon, out: &mut Vec<P>) {
    let [x0, y0, x1, y1] = rect;
    let tol = tolerance(rect);
    let in_rect =
        |p: &P| p[0] >= x0 - tol && p[0] <= x1 + tol && p[1] >= y0 - tol && p[1] <= y1 + tol;
    // Closed: inside, or on an edge (the polygon's containment is half-open).
    let edges = poly.edges_meeting(&[x0 - tol, y0 - tol], &[x1 + tol, y1 + tol]);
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
