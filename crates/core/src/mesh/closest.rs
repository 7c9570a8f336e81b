//! The point of a triangle nearest a given point, for placing initial points on the mesh.
//!
//! C. Ericson, "Real-Time Collision Detection" (Morgan Kaufmann, 2005), section 5.1.5: the
//! Voronoi regions of the vertices, then of the edges, then the face.

use super::{Mesh, dot, sub};

/// The barycentric `(u, v)` of the point of triangle `[a, e1, e2]` (a frame) nearest `p`.
pub(super) fn closest_uv(frame: &[[f64; 3]; 3], p: &[f64; 3]) -> [f64; 2] {
    let [a, ab, ac] = frame;
    let ap = sub(p, a);
    let d1 = dot(ab, &ap);
    let d2 = dot(ac, &ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return [0.0, 0.0];
    }
    let bp = sub(&ap, ab);
    let d3 = dot(ab, &bp);
    let d4 = dot(ac, &bp);
    if d3 >= 0.0 && d4 <= d3 {
        return [1.0, 0.0];
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return [d1 / (d1 - d3), 0.0];
    }
    let cp = sub(&ap, ac);
    let d5 = dot(ab, &cp);
    let d6 = dot(ac, &cp);
    if d6 >= 0.0 && d5 <= d6 {
        return [0.0, 1.0];
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return [0.0, d2 / (d2 - d6)];
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return [1.0 - w, w];
    }
    let denom = 1.0 / (va + vb + vc);
    [vb * denom, vc * denom]
}

/// The live triangle (its slot) of `mesh` nearest `p`, the barycentric coordinates of the
/// nearest point on it and the squared distance: a scan of every triangle.
pub(super) fn nearest(mesh: &Mesh, p: &[f64; 3]) -> (usize, [f64; 2], f64) {
    let mut best = (0, [0.0, 0.0], f64::INFINITY);
    for (slot, frame) in mesh.frames.iter().enumerate() {
        let uv = closest_uv(frame, p);
        let q = super::at(frame, uv[0], uv[1]);
        let d = sub(p, &q);
        let d2 = dot(&d, &d);
        if d2 < best.2 {
            best = (slot, uv, d2);
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_point_is_in_the_right_region() {
        let frame = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        assert_eq!(closest_uv(&frame, &[-1.0, -1.0, 3.0]), [0.0, 0.0]);
        assert_eq!(closest_uv(&frame, &[2.0, -0.5, 0.0]), [1.0, 0.0]);
        assert_eq!(closest_uv(&frame, &[0.5, -2.0, 1.0]), [0.5, 0.0]);
        assert_eq!(closest_uv(&frame, &[0.25, 0.25, -4.0]), [0.25, 0.25]);
        let [u, v] = closest_uv(&frame, &[1.0, 1.0, 0.0]);
        assert!((u - 0.5).abs() < 1e-15 && (v - 0.5).abs() < 1e-15);
    }
}
