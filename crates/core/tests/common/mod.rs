//! Helpers the core's test files share.

/// Calls `f(i, j, d2)` for every pair `i < j` of `pts` with their squared distance, toroidal
/// on `torus` extents: the brute force the tests hold the samplers to.
pub fn each_pair<const N: usize>(
    pts: &[[f64; N]],
    torus: Option<[f64; N]>,
    mut f: impl FnMut(usize, usize, f64),
) {
    for i in 0..pts.len() {
        for j in i + 1..pts.len() {
            let mut s = 0.0;
            for a in 0..N {
                let mut d = (pts[i][a] - pts[j][a]).abs();
                if let Some(e) = torus
                    && d > 0.5 * e[a]
                {
                    d = e[a] - d;
                }
                s += d * d;
            }
            f(i, j, s);
        }
    }
}
