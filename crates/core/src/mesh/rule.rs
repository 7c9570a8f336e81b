//! The conflict rule of a surface run: one radius, or a field over the surface (per
//! vertex, of the 3D position, or of the place on a triangle), and the darts it weighs.

use super::cells::Cells;
use poisson_geom::error::{Error, Result};
use poisson_geom::field::RadiusField;
use poisson_geom::mesh::{Alias, Mesh};
use std::sync::Arc;

/// How the radius varies over the surface.
#[derive(Clone)]
pub(super) enum Field {
    /// One value per vertex, interpolated with the barycentric coordinates.
    Vertex(Arc<[f64]>),
    /// A function of the 3D position.
    Position(Arc<dyn RadiusField<3>>, f64, f64),
    /// A function of the triangle (an index into [`Mesh::triangles`]) and the barycentric
    /// `(u, v)` on it; infinity where no sample may lie.
    Surface(Arc<SurfaceFn>, f64, f64),
}

/// A radius on the surface: of the triangle's index and the barycentric `(u, v)` on it.
pub type SurfaceFn = dyn Fn(usize, [f64; 2]) -> f64 + Send + Sync;

/// One dart: its triangle slot, barycentric coordinates, position and radius.
#[derive(Clone, Copy)]
pub(super) struct Dart {
    pub(super) slot: u32,
    pub(super) uv: [f64; 2],
    pub(super) p: [f64; 3],
    pub(super) r: f64,
}

/// The conflict rule of one run.
pub(super) enum Rule<'f> {
    One(f64),
    Field(&'f Field, f64, f64),
}

impl Rule<'_> {
    /// The smallest radius and the farthest a conflict reaches.
    pub(super) fn range(&self) -> (f64, f64) {
        match self {
            Self::One(r) => (*r, *r),
            Self::Field(_, lo, hi) => (*lo, *hi),
        }
    }

    /// The radius at a point of live triangle `slot`.
    pub(super) fn at(&self, mesh: &Mesh, slot: usize, uv: [f64; 2], p: &[f64; 3]) -> Result<f64> {
        let (field, lo, hi) = match self {
            Self::One(r) => return Ok(*r),
            Self::Field(f, lo, hi) => (f, *lo, *hi),
        };
        let r = match field {
            Field::Vertex(values) => {
                let [a, b, c] = mesh.triangles()[mesh.live()[slot] as usize];
                let [u, v] = uv;
                let r = (1.0 - u - v) * values[a as usize]
                    + u * values[b as usize]
                    + v * values[c as usize];
                // A mix of values in range is in range, up to rounding.
                return Ok(r.clamp(lo, hi));
            }
            Field::Position(f, ..) => f.radius(p),
            Field::Surface(f, ..) => {
                let r = f(mesh.live()[slot] as usize, uv);
                if r == f64::INFINITY {
                    // No sample here: a dart that lands here is dropped.
                    return Ok(r);
                }
                r
            }
        };
        if r.is_finite() && r >= lo && r <= hi {
            Ok(r)
        } else {
            Err(Error::parameter_error(
                "radius_field",
                format!(
                    "gave {r} at ({}, {}, {}); it must be finite and within {lo}..={hi}",
                    p[0], p[1], p[2]
                ),
            ))
        }
    }

    /// Whether a sample of `cells` conflicts with a dart.
    #[inline]
    pub(super) fn blocked(&self, cells: &Cells, d: &Dart) -> bool {
        match self {
            Self::One(r) => {
                let r2 = r * r;
                cells.any_near(&d.p, *r, |_, d2| d2 < r2)
            }
            Self::Field(..) if d.r == f64::INFINITY => true,
            Self::Field(.., hi) => cells.any_near(&d.p, *hi, |i, d2| {
                let m = d.r.max(cells.radii[i]);
                d2 < m * m
            }),
        }
    }
}

/// Under a surface field or vertex radii, darts land on each triangle in proportion to its
/// area over the square of the radius at its centroid (the samples it is expected to hold),
/// so every part of the surface fills alike before the run stops (by area, the dense parts
/// were still filling when the sparse ones had saturated); a face where no sample may lie
/// gets none. `None` (darts by area) for one radius and for fields of the position.
pub(super) fn dart_weights(mesh: &Mesh, rule: &Rule) -> Result<Option<Alias>> {
    // The radius at each triangle's centroid, for the fields that have one to give.
    let centre: Box<dyn Fn(usize) -> f64 + '_> = match rule {
        Rule::Field(Field::Surface(f, ..), ..) => Box::new(|t| f(t, [1.0 / 3.0, 1.0 / 3.0])),
        Rule::Field(Field::Vertex(values), ..) => Box::new(|t| {
            mesh.triangles()[t]
                .iter()
                .map(|&i| values[i as usize])
                .sum::<f64>()
                / 3.0
        }),
        _ => return Ok(None),
    };
    let weights: Vec<f64> = mesh
        .live_areas()
        .iter()
        .zip(mesh.live())
        .map(|(a, &t)| {
            let r = centre(t as usize);
            if r.is_finite() && r > 0.0 {
                a / (r * r)
            } else {
                0.0
            }
        })
        .collect();
    if !weights.iter().any(|&w| w > 0.0) {
        return Err(Error::parameter_error(
            "radius_field",
            "is infinite at every triangle's centroid: no sample could be placed".to_string(),
        ));
    }
    Ok(Some(Alias::new(&weights)))
}
