//! What a finished run hands the UI: the set and its statistics, those measured once it is on
//! screen, and the mesh it lies on.

use poisson_core::mesh::Mesh;
use poisson_core::{Params, PointSet};
use poisson_measure::FieldStats;
use std::sync::Arc;

/// A finished run and its statistics.
#[derive(Debug, Clone)]
pub struct Generated {
    /// The samples.
    pub set: PointSet,
    /// Generation time in seconds.
    pub secs: f64,
    /// Normalized radius.
    pub rho: Option<f64>,
    /// Exact minimum distance (measured after the set is shown).
    pub min_distance: Option<f64>,
    /// Uncovered fraction and its standard error (measured after the set is shown).
    pub coverage: Option<(f64, f64)>,
    /// The radius used (under a density, its r_min).
    pub radius: f64,
    /// Under a density: each sample's radius over `radius`, for disks drawn at their own
    /// size; empty otherwise.
    pub scales: Vec<f32>,
    /// Under a density (measured after the set is shown): pairs closer than the larger of
    /// their radii, and how closely the density follows the field.
    pub field: Option<(u64, FieldStats)>,
    /// The parameters of the run (for exports that need the radii or the bounds).
    pub params: Params,
    /// The mesh the set lies on, for a set on a mesh.
    pub mesh: Option<Arc<Mesh>>,
}

/// The slower statistics, computed after the set is on screen.
#[derive(Debug, Clone, PartialEq)]
pub struct Measured {
    /// Exact minimum distance.
    pub min_distance: Option<f64>,
    /// Uncovered fraction and its standard error.
    pub coverage: (f64, f64),
    /// Under a density: pairs closer than the larger of their radii, and the fidelity.
    pub field: Option<(u64, FieldStats)>,
}
