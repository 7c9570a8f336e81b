//! A 2D polygon as the domain of a sampler whose dimension is a const generic (checked to be
//! 2 before one is made).

use poisson_geom::domain::{Aabb, Domain};
use poisson_geom::polygon::Polygon;
use std::sync::Arc;

/// A polygon as a domain of `N = 2` dimensions (the dimension is checked before).
pub(super) struct InPlane<const N: usize>(pub(super) Arc<Polygon>);

impl<const N: usize> Domain<N> for InPlane<N> {
    fn contains(&self, p: &[f64; N]) -> bool {
        N == 2 && self.0.contains(&[p[0], p[1]])
    }
    fn bounds(&self) -> Aabb<N> {
        let b = Domain::<2>::bounds(&*self.0);
        Aabb::new(
            core::array::from_fn(|i| b.min[i.min(1)]),
            core::array::from_fn(|i| b.max[i.min(1)]),
        )
    }
    fn volume(&self) -> Option<f64> {
        Some(self.0.area())
    }
    fn hull_in_box(&self, lo: &[f64; N], hi: &[f64; N]) -> Option<Vec<[f64; N]>> {
        (N == 2).then(|| {
            self.0
                .vertices_in_box(&[lo[0], lo[1]], &[hi[0], hi[1]])
                .into_iter()
                .map(|p| core::array::from_fn(|i| p[i.min(1)]))
                .collect()
        })
    }
    fn seeds(&self) -> Vec<[f64; N]> {
        self.0
            .interior_points()
            .into_iter()
            .map(|p| core::array::from_fn(|i| p[i.min(1)]))
            .collect()
    }
}
