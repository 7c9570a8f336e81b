//! What the timing examples share: a set's hash and a median.

/// FNV-1a over the bits of every coordinate: two builds' sets compare by it.
pub fn hash(points: &[[f64; 2]]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for x in points.iter().flatten() {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    h
}

/// The median of a few timings.
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}
