//! The point of a triangle nearest a given point, for placing initial points on the mesh,
//! and the index of triangles by cell that finds it without a scan of every triangle.
//!
//! C. Ericson, "Real-Time Collision Detection" (Morgan Kaufmann, 2005), section 5.1.5: the
//! Voronoi regions of the vertices, then of the edges, then the face.

use super::{Mesh, dot, sub};

#[cfg(test)]
#[path = "../../../core/tests/shapes/mod.rs"]
mod shapes;

/// About this many cells per live triangle, at most [`MAX_CELLS`].
const CELLS_PER_TRIANGLE: usize = 2;
const MAX_CELLS: usize = 1 << 22;
/// An index whose lists would hold more than this many entries per triangle (a few huge
/// triangles over a fine grid) is not built: the scan serves.
const MAX_ENTRIES_PER_TRIANGLE: usize = 64;

/// The barycentric `(u, v)` of the point of triangle `[a, e1, e2]` (a frame) nearest `p`.
pub fn closest_uv(frame: &[[f64; 3]; 3], p: &[f64; 3]) -> [f64; 2] {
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
pub fn nearest(mesh: &Mesh, p: &[f64; 3]) -> (usize, [f64; 2], f64) {
    closest_of(mesh, 0..mesh.frames.len(), p)
}

/// The live triangles by cell of a grid over the mesh's box, each listed in every cell its
/// box grown by `reach` meets: every triangle within `reach` of a point is listed in the
/// point's cell, so [`TriangleIndex::nearest`] reads one list for a point on the surface.
pub struct TriangleIndex {
    lo: [f64; 3],
    inv: [f64; 3],
    dims: [usize; 3],
    /// Per cell (x fastest), where its slots start in `slots` (one entry more than cells).
    starts: Vec<u32>,
    /// Each cell's live-triangle slots, ascending.
    slots: Vec<u32>,
    reach: f64,
}

impl TriangleIndex {
    /// The index of `mesh` for points within `reach` of its surface; `None` where its lists
    /// would grow past `MAX_ENTRIES_PER_TRIANGLE` a triangle (the scan is then as fast).
    pub fn new(mesh: &Mesh, reach: f64) -> Option<Self> {
        let n = mesh.frames.len();
        let b = &mesh.bounds;
        let lo = b.min.map(|x| x - reach);
        let ext: [f64; 3] =
            core::array::from_fn(|i| (b.max[i] + reach - lo[i]).max(f64::MIN_POSITIVE));
        let cells = (n * CELLS_PER_TRIANGLE).clamp(1, MAX_CELLS) as f64;
        // Cubic cells of the side that makes about `cells` of them; an axis narrower than
        // that side (a flat mesh's) gets one cell and the side is found over the others.
        let mut flat = [false; 3];
        let mut side = f64::INFINITY;
        for _ in 0..3 {
            let open: Vec<usize> = (0..3).filter(|&i| !flat[i]).collect();
            if open.is_empty() {
                break;
            }
            let volume: f64 = open.iter().map(|&i| ext[i]).product();
            side = libm::pow(volume / cells, 1.0 / open.len() as f64);
            let narrow: Vec<usize> = open.into_iter().filter(|&i| ext[i] < side).collect();
            if narrow.is_empty() {
                break;
            }
            for i in narrow {
                flat[i] = true;
            }
        }
        let dims: [usize; 3] = core::array::from_fn(|i| {
            let d = libm::ceil(ext[i] / side);
            if flat[i] || !d.is_finite() {
                1
            } else {
                (d as usize).clamp(1, MAX_CELLS)
            }
        });
        if dims
            .iter()
            .try_fold(1usize, |m, &d| m.checked_mul(d))
            .is_none_or(|t| t > 8 * MAX_CELLS)
        {
            return None;
        }
        let inv: [f64; 3] = core::array::from_fn(|i| dims[i] as f64 / ext[i]);
        let index = Self {
            lo,
            inv,
            dims,
            starts: Vec::new(),
            slots: Vec::new(),
            reach,
        };
        let total = dims.iter().product::<usize>();
        let mut pairs: Vec<(u32, u32)> = Vec::new();
        for (slot, frame) in mesh.frames.iter().enumerate() {
            let [a, e1, e2] = frame;
            let mut tlo = *a;
            let mut thi = *a;
            for e in [e1, e2] {
                for i in 0..3 {
                    tlo[i] = tlo[i].min(a[i] + e[i]);
                    thi[i] = thi[i].max(a[i] + e[i]);
                }
            }
            // Listed a hair past the reach, so a point whose rounded distance is within it
            // lies in the grown box however the box's sides round.
            let mag = tlo.iter().chain(&thi).fold(0.0f64, |m, x| m.max(x.abs()));
            let grow = reach * (1.0 + 1e-6) + 64.0 * crate::cells::ulp(mag);
            let c0 = index.cell(&tlo.map(|x| x - grow));
            let c1 = index.cell(&thi.map(|x| x + grow));
            for z in c0[2]..=c1[2] {
                for y in c0[1]..=c1[1] {
                    for x in c0[0]..=c1[0] {
                        pairs.push((((z * dims[1] + y) * dims[0] + x) as u32, slot as u32));
                    }
                }
                if pairs.len() > MAX_ENTRIES_PER_TRIANGLE * n.max(1) {
                    return None;
                }
            }
        }
        // Pairs come in slot order, so each cell's list is ascending.
        let (starts, slots) = crate::cells::cell_lists(total, &pairs);
        Some(Self {
            starts,
            slots,
            ..index
        })
    }

    /// The cell of `p`, clamped to the grid.
    fn cell(&self, p: &[f64; 3]) -> [usize; 3] {
        core::array::from_fn(|i| {
            let t = libm::floor((p[i] - self.lo[i]) * self.inv[i]);
            if t > 0.0 {
                (t as usize).min(self.dims[i] - 1)
            } else {
                0
            }
        })
    }

    /// The live-triangle slots listed in `p`'s cell, ascending: every triangle within the
    /// index's reach of `p` is among them (with others farther).
    #[must_use]
    pub fn near(&self, p: &[f64; 3]) -> &[u32] {
        let c = self.cell(p);
        let at = (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0];
        &self.slots[self.starts[at] as usize..self.starts[at + 1] as usize]
    }

    /// [`nearest`]'s answer, bit for bit: from the point's cell when some triangle there is
    /// within the reach (every triangle that near is listed there, in slot order), else from
    /// the scan (a point off the surface, for its error message).
    pub fn nearest(&self, mesh: &Mesh, p: &[f64; 3]) -> (usize, [f64; 2], f64) {
        let c = self.cell(p);
        let at = (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0];
        let list = &self.slots[self.starts[at] as usize..self.starts[at + 1] as usize];
        let best = closest_of(mesh, list.iter().map(|&s| s as usize), p);
        if best.2 <= self.reach * self.reach {
            best
        } else {
            nearest(mesh, p)
        }
    }
}

/// The nearest of the triangles `slots` (in ascending order) to `p`: the first of the
/// closest, as the scan takes it.
fn closest_of(
    mesh: &Mesh,
    slots: impl Iterator<Item = usize>,
    p: &[f64; 3],
) -> (usize, [f64; 2], f64) {
    let mut best = (0, [0.0, 0.0], f64::INFINITY);
    for slot in slots {
        let frame = &mesh.frames[slot];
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

    /// A latitude-longitude sphere (slivers at the poles) and a flat sheet, from the mesh
    /// tests' shapes.
    fn meshes() -> Vec<Mesh> {
        let xs = shapes::lin(0.0, 4.0, 41);
        [shapes::sphere(1.0, 24, 48), shapes::sheet(&xs, &xs, 5.0)]
            .into_iter()
            .map(|(v, t)| Mesh::new(v, t).expect("a mesh"))
            .collect()
    }

    #[test]
    fn the_index_finds_the_scans_triangle() {
        for (k, mesh) in meshes().iter().enumerate() {
            let reach = 1e-9 * mesh.scale();
            let index = TriangleIndex::new(mesh, reach).expect("an index");
            let mut rng = crate::rng::Rng::new(k as u64);
            let mut on = 0;
            for (i, p) in mesh.random_points(3000, 5).into_iter().enumerate() {
                // On the surface, a few ulps off it, and well off it (the vertices follow).
                let off = [0.0, 1e-12, 1e-3][i % 3] * (rng.next_f64() - 0.5);
                let q = [p[0] + off, p[1] - off, p[2] + off];
                let want = nearest(mesh, &q);
                let got = index.nearest(mesh, &q);
                assert_eq!(
                    (got.0, got.1.map(f64::to_bits), got.2.to_bits()),
                    (want.0, want.1.map(f64::to_bits), want.2.to_bits()),
                    "mesh {k}, point {q:?}"
                );
                on += usize::from(want.2 <= reach * reach);
            }
            for v in &mesh.vertices {
                let (got, want) = (index.nearest(mesh, v), nearest(mesh, v));
                assert_eq!(
                    (got.0, got.2.to_bits()),
                    (want.0, want.2.to_bits()),
                    "vertex {v:?}"
                );
            }
            assert!(on > 1500, "mesh {k}: {on} points on the surface");
        }
    }
}
