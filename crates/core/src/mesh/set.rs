//! What a surface run gives.

use crate::achieved::Achieved;

/// A Poisson-disk set on a mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshSamples {
    /// The samples: the initial points first, then the rest in the order they were placed.
    pub points: Vec<[f64; 3]>,
    /// Each sample's triangle, an index into [`Mesh::triangles`](super::Mesh::triangles).
    pub faces: Vec<u32>,
    /// Each sample's barycentric `(u, v)`: the sample is `a + u (b - a) + v (c - a)` for its
    /// triangle `[a, b, c]` ([`Mesh::point`](super::Mesh::point)).
    pub barycentric: Vec<[f64; 2]>,
    /// What the run achieved ([`Achieved`]): the radius (the one given, a field's smallest,
    /// or the radius a count was reached at), the same on each of the 3 axes, and the runs
    /// it took (more than one under a count).
    pub achieved: Achieved,
    /// The darts thrown (by the last run, for a count).
    pub darts: u64,
}

impl MeshSamples {
    /// Puts the samples (with their faces and barycentric coordinates) in `order`: sample
    /// `order[i]` becomes the `i`-th (a tour's order, [`crate::tour`]).
    ///
    /// # Panics
    /// When `order` is not a permutation of the samples' indices.
    pub fn permute(&mut self, order: &[usize]) {
        assert_eq!(order.len(), self.points.len(), "an order of every sample");
        self.points = order.iter().map(|&i| self.points[i]).collect();
        self.faces = order.iter().map(|&i| self.faces[i]).collect();
        self.barycentric = order.iter().map(|&i| self.barycentric[i]).collect();
    }
}
