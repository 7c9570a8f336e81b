//! What grids of cells share: the spacing of f64 values ([`ulp`]), and per-cell lists built
//! by a counting sort ([`cell_lists`]), the index of a polygon's edges and of a mesh's
//! triangles.

/// The spacing of f64 values at `x` (x finite, >= 0).
#[must_use]
#[inline]
pub fn ulp(x: f64) -> f64 {
    let x = x.abs();
    if x == 0.0 {
        return f64::MIN_POSITIVE;
    }
    f64::from_bits(x.to_bits() + 1) - x
}

/// Per-cell lists from `(cell, id)` pairs, by a counting sort: `starts` (one entry more than
/// `cells`, cell c's ids are `ids[starts[c]..starts[c + 1]]`) and `ids`. Each cell keeps its
/// pairs' order, so pairs made in id order give ascending lists. Serves the polygon's index
/// of edges and the mesh's index of triangles.
#[must_use]
pub fn cell_lists(cells: usize, pairs: &[(u32, u32)]) -> (Vec<u32>, Vec<u32>) {
    let mut starts = vec![0u32; cells + 1];
    for &(c, _) in pairs {
        starts[c as usize + 1] += 1;
    }
    for c in 0..cells {
        starts[c + 1] += starts[c];
    }
    let mut fill = starts.clone();
    let mut ids = vec![0u32; pairs.len()];
    for &(c, id) in pairs {
        ids[fill[c as usize] as usize] = id;
        fill[c as usize] += 1;
    }
    (starts, ids)
}
