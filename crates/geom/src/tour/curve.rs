//! The tour's start: points in the order of a Hilbert curve through their bounding box, in
//! any dimension, after John Skilling, "Programming the Hilbert curve" (AIP Conference
//! Proceedings 707, 2004): the axes' bits in the "transpose" form, whose interleave is the
//! distance along the curve.

/// The points' indices (`coords` of `dim` numbers each) in Hilbert order: each axis quantised
/// to `63 / dim` bits (at most 20) over the bounding box; ties in order of index.
pub(super) fn hilbert_order(coords: &[f64], dim: usize) -> Vec<u32> {
    let n = coords.len() / dim;
    let bits = (63 / dim).min(20) as u32;
    let cells = f64::from((1u32 << bits) - 1);
    let (lo, hi) = super::extent(coords, dim);
    // One scale for every axis keeps the curve's cells square.
    let span = (0..dim).map(|a| hi[a] - lo[a]).fold(0.0, f64::max);
    let scale = if span > 0.0 { cells / span } else { 0.0 };
    let mut axes = vec![0u32; dim];
    let mut keyed: Vec<(u64, u32)> = coords
        .chunks_exact(dim)
        .enumerate()
        .map(|(i, p)| {
            for (a, &x) in p.iter().enumerate() {
                axes[a] = ((x - lo[a]) * scale).clamp(0.0, cells) as u32;
            }
            (key(&mut axes, bits), i as u32)
        })
        .collect();
    keyed.sort_unstable();
    debug_assert_eq!(keyed.len(), n);
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// The distance along the Hilbert curve of the cell `x` (`bits` bits an axis); `x` is
/// overwritten.
fn key(x: &mut [u32], bits: u32) -> u64 {
    let n = x.len();
    let m = 1u32 << (bits - 1);
    // Skilling's AxestoTranspose: undo the excess work, then Gray-encode.
    let mut q = m;
    while q > 1 {
        let p = q - 1;
        for i in 0..n {
            if x[i] & q != 0 {
                x[0] ^= p;
            } else {
                let t = (x[0] ^ x[i]) & p;
                x[0] ^= t;
                x[i] ^= t;
            }
        }
        q >>= 1;
    }
    for i in 1..n {
        x[i] ^= x[i - 1];
    }
    let mut t = 0;
    let mut q = m;
    while q > 1 {
        if x[n - 1] & q != 0 {
            t ^= q - 1;
        }
        q >>= 1;
    }
    for v in x.iter_mut() {
        *v ^= t;
    }
    // The transpose's bits, most significant first, axis by axis.
    let mut k = 0u64;
    for b in (0..bits).rev() {
        for v in x.iter() {
            k = (k << 1) | u64::from((v >> b) & 1);
        }
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every cell of a grid of `2^bits` a side in `dim` dimensions, in curve order, is one
    /// step from the last, and every key is distinct.
    fn unit_steps(dim: usize, bits: u32) {
        let side = 1u32 << bits;
        let cells = side.pow(dim as u32);
        let mut keyed: Vec<(u64, Vec<u32>)> = (0..cells)
            .map(|c| {
                let x: Vec<u32> = (0..dim).map(|a| (c / side.pow(a as u32)) % side).collect();
                (key(&mut x.clone(), bits), x)
            })
            .collect();
        keyed.sort();
        for w in keyed.windows(2) {
            assert_ne!(w[0].0, w[1].0);
            let step: u32 = (0..dim).map(|a| w[0].1[a].abs_diff(w[1].1[a])).sum();
            assert_eq!(step, 1, "{:?} -> {:?}", w[0].1, w[1].1);
        }
    }

    #[test]
    fn the_curve_steps_by_one_cell_in_2d_to_4d() {
        unit_steps(2, 4);
        unit_steps(3, 3);
        unit_steps(4, 2);
    }

    #[test]
    fn points_sort_along_the_curve() {
        let coords = [0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        // The 2x2 curve: (0,0), then (0,1) or (1,0), the diagonal never next.
        let order = hilbert_order(&coords, 2);
        assert_eq!(order.len(), 4);
        for w in order.windows(2) {
            let (a, b) = (2 * w[0] as usize, 2 * w[1] as usize);
            let step = (coords[a] - coords[b]).abs() + (coords[a + 1] - coords[b + 1]).abs();
            assert_eq!(step, 1.0);
        }
    }
}
