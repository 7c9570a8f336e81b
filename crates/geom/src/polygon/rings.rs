//! One ring at a time: its edges, the exact crossing-parity test and its area.

use super::exact::orient;

/// Inside the outer ring and outside every hole.
pub(super) fn in_part(part: &[Vec<[f64; 2]>], p: &[f64; 2]) -> bool {
    in_ring(&part[0], p) && !part[1..].iter().any(|h| in_ring(h, p))
}

/// The edges of an open ring, `(a, b)` pairs, the last closing it.
pub(super) fn edges(r: &[[f64; 2]]) -> impl Iterator<Item = (&[f64; 2], &[f64; 2])> {
    r.iter().zip(r.iter().cycle().skip(1))
}

/// Crossing parity of a ray from `p` towards +x, exact.
pub(super) fn in_ring(r: &[[f64; 2]], p: &[f64; 2]) -> bool {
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
pub(super) fn ring_area(r: &[[f64; 2]]) -> f64 {
    let o = r[0];
    edges(r)
        .map(|(a, b)| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
        .sum::<f64>()
        * 0.5
}
