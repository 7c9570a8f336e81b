//! `--mesh`: the reading of the mesh file, and the sampling flags turned into a
//! [`MeshSampler`] (the flags are declared in `defs.rs`, [`MeshArgs`](super::MeshArgs)).

use super::convert::{read_points, spacing};
use super::defs::SampleArgs;
use super::gbn::Method;
use super::names::FACE_WEIGHTS;
use super::names::{INITIAL, MESH, user_error};
use anyhow::{anyhow, bail};
use poisson_core::field::{Luma, RadiusMap};
use poisson_core::mesh::{DEFAULT_DARTS_PER_SAMPLE, MeshSampler};
use poisson_core::{Algorithm, Params, ShapeKind, Spacing};
use poisson_io::MeshFile;
use std::sync::Arc;

/// Reads the mesh of `--mesh FILE`, with its UVs.
///
/// # Errors
/// An unreadable file, one that is not a mesh, or a mesh with no area.
pub fn read_mesh(file: &str) -> anyhow::Result<MeshFile> {
    let bytes = std::fs::read(file).map_err(|e| anyhow!("{MESH} {file:?}: cannot read: {e}"))?;
    poisson_io::read_mesh_file(&bytes, file).map_err(|e| user_error(&e))
}

/// Reads `--face-weights FILE`: numbers separated by white space or commas, one a triangle.
fn read_weights(file: &str) -> anyhow::Result<Vec<f64>> {
    let text = std::fs::read_to_string(file)
        .map_err(|e| anyhow!("{FACE_WEIGHTS} {file:?}: cannot read: {e}"))?;
    text.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|w| !w.is_empty())
        .enumerate()
        .map(|(i, w)| {
            w.parse::<f64>()
                .map_err(|_| anyhow!("{FACE_WEIGHTS} {file:?}: weight {i} is {w:?}, not a number"))
        })
        .collect()
}

/// A density over the surface that `--density` or `--face-weights` asks for, which the
/// generic spacing cannot say: `curvature`, a picture through the UVs, or per-face weights.
enum SurfaceDensity {
    Curvature(RadiusMap),
    Picture(Arc<Luma>, RadiusMap),
    Faces(Vec<f64>, f64),
}

/// The surface density of the flags, if they ask for one.
fn surface_density(
    a: &SampleArgs,
    file: &MeshFile,
    face_weights: Option<&str>,
) -> anyhow::Result<Option<SurfaceDensity>> {
    if let Some(weights) = face_weights {
        if a.field.density.is_some() || a.count.is_some() {
            bail!("{FACE_WEIGHTS} takes --radius (the radius on the heaviest faces) alone");
        }
        let Some(r) = &a.radius else {
            bail!("{FACE_WEIGHTS} needs --radius: the radius on the heaviest faces");
        };
        return Ok(Some(SurfaceDensity::Faces(
            read_weights(weights)?,
            r.smallest(),
        )));
    }
    let Some(spec) = a.field.density.as_deref() else {
        return Ok(None);
    };
    if spec.starts_with("gradient") {
        return Ok(None);
    }
    let map = a.field.map()?;
    if spec == "curvature" {
        return Ok(Some(SurfaceDensity::Curvature(map)));
    }
    if file.uvs.is_none() {
        bail!(
            "--density {spec:?} with {MESH}: a picture follows the mesh's UVs, and this mesh \
             has none (OBJ vt, PLY s/t, glTF TEXCOORD_0); use --density curvature or gradient"
        );
    }
    Ok(Some(SurfaceDensity::Picture(
        Arc::new(super::density::picture(spec)?),
        map,
    )))
}

/// The sampler of `mesh` that the sampling flags ask for.
///
/// # Errors
/// A flag that does not apply to a mesh, a bad spacing, `--initial` points that are not 3D.
pub fn mesh_sampler<'m>(
    a: &SampleArgs,
    file: &'m MeshFile,
    face_weights: Option<&str>,
) -> anyhow::Result<MeshSampler<'m>> {
    let mesh = &file.mesh;
    let unused = [
        ("--bounds", a.bounds.is_some()),
        ("--shape", a.shape != ShapeKind::Box),
        ("--polygon", a.polygon.is_some()),
        ("--periodic", a.periodic.is_some()),
        ("--progressive", a.start.progressive),
    ];
    if let Some((flag, _)) = unused.iter().find(|(_, given)| *given) {
        bail!("{flag} does not apply with {MESH}: the mesh's surface is the domain");
    }
    let not_yet = [
        ("--classes", a.classes.classes.is_some()),
        ("--stable", a.classes.stable),
    ];
    if let Some((flag, _)) = not_yet.iter().find(|(_, given)| *given) {
        bail!("{flag} is not supported with {MESH} yet: sample a box, a ball or a polygon");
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
    let surface = surface_density(a, file, face_weights)?;
    let (spacing, count) = match &surface {
        Some(SurfaceDensity::Curvature(map)) => (
            Spacing::VertexRadii(
                poisson_core::mesh::curvature_radii(mesh, map).map_err(|e| user_error(&e))?,
            ),
            None,
        ),
        // The surface field replaces this radius.
        Some(SurfaceDensity::Picture(_, map)) => (Spacing::Radius(map.r_min), None),
        Some(SurfaceDensity::Faces(_, r)) => (Spacing::Radius(*r), None),
        None => spacing(a, 3)?,
    };
    if surface.is_some() && a.count.is_some() {
        bail!("--count with a surface density is not supported with {MESH}: give one of them");
    }
    if let (Some(_), Spacing::Field(_)) = (count, &spacing) {
        bail!("--count with --density is not supported with {MESH}: give one of them");
    }
    let initial = match &a.start.initial {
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
    let sampler = MeshSampler::new(mesh, &params).map_err(|e| user_error(&e))?;
    Ok(match surface {
        Some(SurfaceDensity::Picture(luma, map)) => {
            let uvs: Arc<[[[f64; 2]; 3]]> = file.uvs.clone().unwrap_or_default().into();
            let field = poisson_core::mesh::picture_radii(mesh, luma, uvs, map)
                .map_err(|e| user_error(&e))?;
            sampler.with_surface_field(field, map.r_min, map.r_max)
        }
        Some(SurfaceDensity::Faces(weights, r)) => {
            let (radii, lo, hi) =
                poisson_core::mesh::face_radii(mesh, &weights, r).map_err(|e| user_error(&e))?;
            sampler.with_surface_field(move |t, _| radii[t], lo, hi)
        }
        _ => sampler,
    })
}
