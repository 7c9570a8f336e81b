//! What a run achieved: the radius every pair keeps and the runs it took.

/// What a run achieved, the one type for it: a finished run's ([`crate::Counted`]: the points
/// and this), a surface run's ([`MeshSamples`](crate::mesh::MeshSamples)), and
/// [`AnySampler::generate_counted`](crate::AnySampler::generate_counted)'s and
/// [`Sampler::stream_counted`](crate::Sampler::stream_counted)'s.
#[derive(Debug, Clone, PartialEq)]
pub struct Achieved {
    /// The minimum distance every pair keeps (the searched radius under a count; with
    /// per-axis radii, the factor applied to them).
    pub radius: f64,
    /// The radius each axis keeps.
    pub axis_radii: Vec<f64>,
    /// Runs made (more than one when a count searched the radius).
    pub runs: usize,
}

impl Achieved {
    /// One `radius` on each of `dim` axes, after `runs` runs.
    #[must_use]
    pub fn uniform(radius: f64, dim: usize, runs: usize) -> Self {
        Self {
            radius,
            axis_radii: vec![radius; dim],
            runs,
        }
    }
}
