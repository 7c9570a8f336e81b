//! What a run achieved: the radius every pair keeps and the runs it took.

/// What a run achieved ([`crate::Counted`] without the points): from
/// [`AnySampler::generate_counted`](crate::AnySampler::generate_counted) and
/// [`Sampler::stream_counted`](crate::Sampler::stream_counted).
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
