//! The exact sign of the orientation determinant: an error-bound filter, then expansion
//! arithmetic (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
//! Geometric Predicates", 1997).

use num_bigint::BigInt;

/// Products below this (2^-960) skip the filter: its relative bound is then smaller than a
/// subnormal product's absolute rounding error. Below it a product's rounding error may not
/// be representable either, so the expansion path hands such a product to integers.
const TINY: f64 = f64::MIN_POSITIVE * 4_611_686_018_427_387_904.0;

/// The exact sign of `(b - a) x (p - a)`: positive when `p` is left of `a -> b`.
pub(super) fn orient(a: &[f64; 2], b: &[f64; 2], p: &[f64; 2]) -> i8 {
    let l = (b[0] - a[0]) * (p[1] - a[1]);
    let r = (b[1] - a[1]) * (p[0] - a[0]);
    let det = l - r;
    // Shewchuk's bound for the rounded determinant (orient2d, ccwerrboundA), with margin. It
    // bounds relative errors only: where the products come near the subnormal range, their
    // absolute rounding error (half a subnormal ulp) can exceed it, so those go exact (found
    // by the polygon_index fuzz target: a vertex at y = 5.6e-293 judged on its edge's side).
    let sum = l.abs() + r.abs();
    if sum >= TINY {
        let bound = 4.0 * f64::EPSILON * sum;
        if det > bound {
            return 1;
        }
        if det < -bound {
            return -1;
        }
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

/// The shifts by a power of two that keep every part of a pair exact and finite: at least
/// the most any part needs so that no bit falls below 2^-1074 (a normal part of exponent e may
/// go down to -1022 - e; a subnormal one may not go down), at most what keeps every part under
/// 2^1000. `None` when every part is zero.
fn shifts(u: (f64, f64), v: (f64, f64)) -> Option<(i32, i32)> {
    [u.0, u.1, v.0, v.1]
        .into_iter()
        .filter(|x| *x != 0.0)
        .map(|x| {
            let e = libm::ilogb(x);
            (
                (-1022i32).saturating_sub(e).min(0),
                1000i32.saturating_sub(e),
            )
        })
        .fold(None, |r, (lo, hi)| match r {
            None => Some((lo, hi)),
            Some((a, b)) => Some((a.max(lo), b.min(hi))),
        })
}

/// The two pairs of `bx * py - by * px`, each scaled by its own power of two so that the
/// larger product is near 1 and every part stays representable; `None` when the
/// determinant is 0 for want of a nonzero product.
#[allow(clippy::type_complexity)] // four hi-lo pairs, named by position
fn centred(
    bx: (f64, f64),
    by: (f64, f64),
    px: (f64, f64),
    py: (f64, f64),
) -> Option<(((f64, f64), (f64, f64)), ((f64, f64), (f64, f64)))> {
    // Saturating: a difference may overflow to infinity (ilogb i32::MAX) for coordinates
    // near f64::MAX.
    let term = |u: f64, v: f64| {
        (u != 0.0 && v != 0.0).then(|| libm::ilogb(u).saturating_add(libm::ilogb(v)))
    };
    let big = term(bx.0, py.0).max(term(by.0, px.0))?;
    let (b_min, b_max) = shifts(bx, by)?;
    let (p_min, p_max) = shifts(px, py)?;
    let want = big.saturating_neg();
    let sb = (want / 2).clamp(b_min, b_max.max(b_min));
    let sp = want.saturating_sub(sb).clamp(p_min, p_max.max(p_min));
    let sb = want.saturating_sub(sp).clamp(b_min, b_max.max(b_min));
    let s = |(h, l): (f64, f64), k: i32| (libm::scalbn(h, k), libm::scalbn(l, k));
    Some(((s(bx, sb), s(by, sb)), (s(px, sp), s(py, sp))))
}

/// The exact sign of the orientation determinant, in expansion arithmetic.
fn exact_orient(a: &[f64; 2], b: &[f64; 2], p: &[f64; 2]) -> i8 {
    // Each difference is exactly hi + lo.
    let d = |x: f64, y: f64| two_sum(x, -y);
    let (bx, by, px, py) = (d(b[0], a[0]), d(b[1], a[1]), d(p[0], a[0]), d(p[1], a[1]));
    // Both terms are one factor from (bx, by) times one from (px, py), so scaling each pair by
    // its own power of two scales both terms alike (exact, and the sign is unchanged). Shift
    // the larger product to about 1 (so a subnormal difference against one of 1e-72 does not
    // underflow, nor do huge ones overflow), splitting the shift between the pairs so that no
    // difference loses a bit or leaves the range (a pair may span 1e-311 to 1e57, and a
    // subnormal part must not be shifted down: the fuzz target's third find).
    let Some(((bx, by), (px, py))) = centred(bx, by, px, py) else {
        return 0;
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
                // A product near the subnormal range may have lost bits below 2^-1074 (its
                // error term underflows), one past f64::MAX is infinite: neither is exact, so
                // the determinant is taken in integers (hard case 59: a subnormal x beside
                // edges of 1e49 to 1e52, where the scaled pair still spans 2^1200).
                if x != 0.0 && y != 0.0 && !(h.abs() >= TINY && h.abs() <= f64::MAX) {
                    return big_orient(a, b, p);
                }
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

/// `x` exactly, in units of 2^-1074 (the smallest subnormal): every finite f64 is an integer
/// there, of at most 2,098 bits.
fn scaled(x: f64) -> BigInt {
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as usize;
    let frac = bits & ((1u64 << 52) - 1);
    let mag = if exp == 0 {
        BigInt::from(frac)
    } else {
        BigInt::from(frac | (1u64 << 52)) << (exp - 1)
    };
    if x.is_sign_negative() { -mag } else { mag }
}

/// The exact sign of the orientation determinant in integers: slow (some 70 words a
/// product), and only reached where the expansion path cannot be exact.
pub(super) fn big_orient(a: &[f64; 2], b: &[f64; 2], p: &[f64; 2]) -> i8 {
    let [ax, ay, bx, by, px, py] = [a[0], a[1], b[0], b[1], p[0], p[1]].map(scaled);
    let det = (&bx - &ax) * (&py - &ay) - (&by - &ay) * (&px - &ax);
    match det.sign() {
        num_bigint::Sign::Plus => 1,
        num_bigint::Sign::Minus => -1,
        num_bigint::Sign::NoSign => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exact_path_agrees_with_integer_arithmetic() {
        // Small integers scaled by a power of two: the determinant is exact in i64, and the
        // expansion path must give its sign (also at subnormal scales).
        let mut rng = crate::rng::Rng::new(7);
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
    fn integers_agree_with_the_expansion_path_where_both_are_exact() {
        let mut rng = crate::rng::Rng::new(9);
        for scale in [
            1.0,
            libm::scalbn(1.0, -1060),
            libm::scalbn(1.0, 600),
            1e-300,
        ] {
            for _ in 0..500 {
                let v: Vec<f64> = (0..6).map(|_| (rng.next_f64() - 0.5) * scale).collect();
                let (a, b, p) = ([v[0], v[1]], [v[2], v[3]], [v[4], v[5]]);
                assert_eq!(big_orient(&a, &b, &p), orient(&a, &b, &p), "{v:?}");
                // Collinear: p on the line through a and b, exactly (a midpoint of a power
                // of two apart is not always exact, so take p = a).
                assert_eq!(big_orient(&a, &b, &a), 0);
            }
        }
        assert_eq!(scaled(f64::MIN_POSITIVE / 4.0), BigInt::from(1u64 << 50));
        assert_eq!(scaled(-1.0), -(BigInt::from(1u8) << 1074usize));
    }

    #[test]
    fn mixed_scales_keep_the_sign() {
        // The edge's differences at one scale and the point's at another: products of the two
        // fall below the subnormal range, where neither the filter's relative bound nor an
        // unscaled expansion holds (the polygon_index fuzz target's find).
        let mut rng = crate::rng::Rng::new(8);
        for (s1, s2) in [(-240, -1040), (-1040, -240), (-1000, -74), (600, -900)] {
            let (s1, s2) = (libm::scalbn(1.0, s1), libm::scalbn(1.0, s2));
            for _ in 0..2000 {
                let v: Vec<i64> = (0..4).map(|_| rng.below(9) as i64 - 4).collect();
                let want = (v[0] * v[3] - v[1] * v[2]).signum();
                let b = [v[0] as f64 * s1, v[1] as f64 * s1];
                let p = [v[2] as f64 * s2, v[3] as f64 * s2];
                assert_eq!(
                    i64::from(orient(&[0.0, 0.0], &b, &p)),
                    want,
                    "{v:?} at {s1:e}, {s2:e}"
                );
            }
        }
        // Each pair spanning 1e-311 to 1e57 (the fuzz target's next find: scaling a pair's
        // larger part to 1 flushed its smaller one).
        let (tiny, huge) = (libm::scalbn(1.0, -1030), libm::scalbn(1.0, 190));
        for _ in 0..2000 {
            let v: Vec<i64> = (0..4).map(|_| rng.below(9) as i64 - 4).collect();
            let want = (v[0] * v[3] - v[1] * v[2]).signum();
            let b = [v[0] as f64 * tiny, v[1] as f64 * huge];
            let p = [v[2] as f64 * tiny, v[3] as f64 * huge];
            let exact = exact_orient(&[0.0, 0.0], &b, &p);
            assert_eq!(i64::from(exact), want, "{v:?}");
            assert_eq!(orient(&[0.0, 0.0], &b, &p), exact, "{v:?}");
        }
    }
}
