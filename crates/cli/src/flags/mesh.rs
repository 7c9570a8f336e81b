//! `--mesh`: the reading of the mesh file, and the sampling flags turned into a
//! [`MeshSampler`] (the flags are declared in `defs.rs`, [`MeshArgs`](super::MeshArgs)).

use super::convert::{read_points, spacing};
use super::defs::SampleArgs;
use super::gbn::Method;
use super::names::{INITIAL, MESH, user_error};
use anyhow::{anyhow, bail};
use poisson_core::mesh::{DEFAULT_DARTS_PER_SAMPLE, Mesh, MeshSampler};
use poisson_core::{Algorithm, Params, ShapeKind, Spacing};

/// Reads the mesh of `--mesh FILE`.
///
/// # Errors
/// An unreadable file, one that is not a mesh, or a mesh with no area.
pub fn read_mesh(file: &str) -> anyhow::Result<Mesh> {
    let bytes = std::fs::read(file).map_err(|e| anyhow!("{MESH} {file:?}: cannot read: {e}"))?;
    poisson_io::read_mesh(&bytes, file).map_err(|e| user_error(&e))
}

/// The sampler of `mesh` that the sampling flags ask for.
///
/// # Errors
/// A flag that does not apply to a mesh, a bad spacing, `--initial` points that are not 3D.
pub fn mesh_sampler<'m>(a: &SampleArgs, mesh: &'m Mesh) -> anyhow::Result<MeshSampler<'m>> {
    let unused = [
        ("--bounds", a.bounds.is_some()),
        ("--shape", a.shape != ShapeKind::Box),
        ("--polygon", a.polygon.is_some()),
        ("--periodic", a.periodic.is_some()),
        ("--progressive", a.progressive),
    ];
    if let Some((flag, _)) = unused.iter().find(|(_, given)| *given) {
        bail!("{flag} does not apply with {MESH}: the mesh's surface is the domain");
    }
    let algorithm = match a.algorithm {
        None => Algorithm::Dart,
        Some(Method::Sample(algorithm @ (Algorithm::Dart | Algorithm::Maximal))) => algorithm,
        Some(other) => bail!(
            "--algorithm {} does not apply with {MESH}: a surface takes dart (the default) or \
             maximal",
            other.sampler().map_or("gbn", Algorithm::name)
        ),
    };
    let (spacing, count) = spacing(a, 3)?;
    if let (Some(_), Spacing::Field(_)) = (count, &spacing) {
        bail!("--count with --density is not supported with {MESH}: give one of them");
    }
    let initial = match &a.initial {
        Some(file) => {
            let set = read_points(INITIAL, file)?;
            if set.dim != 3 {
                bail!(
                    "{INITIAL} {file:?}: points on a mesh have 3 coordinates, got {}",
                    set.dim
                );
            }
            Some(set)
        }
        None => None,
    };
    // The run's description, as for any domain; a surface's k is darts per sample.
    let params = Params::surface(spacing)
        .with_seed(a.seed)
        .with_k(a.k.unwrap_or(DEFAULT_DARTS_PER_SAMPLE))
        .with_threads(a.threads)
        .with_initial(initial)
        .with_memory_budget(a.memory_mib.saturating_mul(1 << 20))
        .with_algorithm(algorithm);
    MeshSampler::new(mesh, &params).map_err(|e| user_error(&e))
}
