//! How well a set on a mesh follows its density: counts over patches of equal area against
//! the counts a radius field predicts (a surface set's density goes as `1 / r^2`).

use poisson_core::mesh::Mesh;

/// Patches of equal area and the fit of the counts in them.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchFit {
    /// Patches (runs of triangles along a Morton curve, each about the same area).
    pub patches: usize,
    /// Pearson's correlation of the samples per patch with the patch's predicted share.
    pub pearson: f64,
    /// The largest relative error of a patch's count against its predicted count (the
    /// predictions scaled to the same total).
    pub worst: f64,
}

/// The fit of a set's counts (each sample's triangle in `faces`) to `weight`, the predicted
/// density on each triangle (an index into [`Mesh::triangles`]; `1 / r^2` averaged over it),
/// over `patches` patches of equal area. The patches are runs of the live triangles ordered by
/// their centroids' Morton code in the mesh's box: compact, and cut where the running area
/// reaches the next multiple of the area over `patches`. `None` with fewer than 2 patches.
#[must_use]
pub fn patch_fit(
    mesh: &Mesh,
    faces: &[u32],
    weight: impl Fn(usize) -> f64,
    patches: usize,
) -> Option<PatchFit> {
    if patches < 2 {
        return None;
    }
    let b = mesh.bounds();
    let ext = b.extent();
    let v = mesh.vertices();
    let mut order: Vec<(u64, u32)> = mesh
        .live()
        .iter()
        .map(|&t| {
            let c = mesh.triangles()[t as usize].map(|i| v[i as usize]);
            let q: [u64; 3] = core::array::from_fn(|a| {
                let x = (c[0][a] + c[1][a] + c[2][a]) / 3.0;
                let s = if ext[a] > 0.0 {
                    (x - b.min[a]) / ext[a]
                } else {
                    0.0
                };
                (s.clamp(0.0, 1.0) * f64::from((1u32 << 20) - 1)) as u64
            });
            (morton(q), t)
        })
        .collect();
    order.sort_unstable();
    let total = mesh.area();
    let mut patch_of = vec![usize::MAX; mesh.triangles().len()];
    let mut predicted = vec![0.0; patches];
    let mut area_of = vec![0.0; mesh.triangles().len()];
    for (&t, a) in mesh.live().iter().zip(mesh.live_areas()) {
        area_of[t as usize] = a;
    }
    let mut run = 0.0;
    for &(_, t) in &order {
        let area = area_of[t as usize];
        let p = ((run + 0.5 * area) / total * patches as f64) as usize;
        let p = p.min(patches - 1);
        patch_of[t as usize] = p;
        predicted[p] += area * weight(t as usize);
        run += area;
    }
    let mut counts = vec![0.0; patches];
    for &f in faces {
        if let Some(&p) = patch_of.get(f as usize)
            && p != usize::MAX
        {
            counts[p] += 1.0;
        }
    }
    let scale = counts.iter().sum::<f64>() / predicted.iter().sum::<f64>();
    let worst = counts
        .iter()
        .zip(&predicted)
        .map(|(c, p)| ((c - p * scale) / (p * scale)).abs())
        .fold(0.0, f64::max);
    Some(PatchFit {
        patches,
        pearson: pearson(&counts, &predicted),
        worst,
    })
}

/// The density a radius field predicts on triangle `t`: the mean of `1 / r^2` at its
/// centroid and its edges' midpoints (`r` of the triangle and the barycentric `(u, v)`).
#[must_use]
pub fn inverse_square(r: &dyn Fn(usize, [f64; 2]) -> f64, t: usize) -> f64 {
    let at = [[1.0 / 3.0, 1.0 / 3.0], [0.5, 0.0], [0.5, 0.5], [0.0, 0.5]];
    at.iter()
        .map(|&uv| 1.0 / (r(t, uv) * r(t, uv)))
        .sum::<f64>()
        / at.len() as f64
}

/// Pearson's correlation of two equally long lists.
fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    sxy / (sxx * syy).sqrt()
}

/// The Morton code of three 20-bit coordinates.
fn morton(q: [u64; 3]) -> u64 {
    let spread = |mut x: u64| {
        x &= 0xF_FFFF;
        x = (x | x << 32) & 0x1F_0000_0000_FFFF;
        x = (x | x << 16) & 0x1F_0000_FF00_00FF;
        x = (x | x << 8) & 0x100F_00F0_0F00_F00F;
        x = (x | x << 4) & 0x10C3_0C30_C30C_30C3;
        (x | x << 2) & 0x1249_2492_4924_9249
    };
    spread(q[0]) | spread(q[1]) << 1 | spread(q[2]) << 2
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_in_proportion_fit_and_counts_against_it_do_not() {
        // A 1 x 1 sheet of 2 x 20 x 20 triangles.
        let mut v = Vec::new();
        for j in 0..=20 {
            for i in 0..=20 {
                v.push([f64::from(i) / 20.0, f64::from(j) / 20.0, 0.0]);
            }
        }
        let mut t = Vec::new();
        for j in 0..20u32 {
            for i in 0..20u32 {
                let a = j * 21 + i;
                t.push([a, a + 1, a + 22]);
                t.push([a, a + 22, a + 21]);
            }
        }
        let mesh = Mesh::new(v, t).unwrap();
        // Triangle f holds (f % 7) + 1 samples; the prediction says so, or the reverse.
        let faces: Vec<u32> = (0..800u32)
            .flat_map(|f| std::iter::repeat_n(f, (f % 7) as usize + 1))
            .collect();
        let good = patch_fit(&mesh, &faces, |f| (f % 7) as f64 + 1.0, 40).unwrap();
        assert!(
            (good.pearson - 1.0).abs() < 1e-9 && good.worst < 1e-9,
            "{good:?}"
        );
        let flat = patch_fit(&mesh, &faces, |f| 7.0 - (f % 7) as f64, 40).unwrap();
        assert!(flat.pearson < 0.5, "{flat:?}");
        assert_eq!(morton([1, 0, 0]), 1);
        assert_eq!(morton([0, 1, 1]), 6);
    }
}
