//! Poisson-disk sets on a mesh: area-weighted dart throwing on the surface, every dart tested
//! against the samples within reach in 3D.
//!
//! A dart is a uniform random point of the surface (a triangle by Walker's alias table, then
//! a uniform point of it); it becomes a sample when no sample is closer than the radius, by
//! the Euclidean distance in 3D. Darts come in chunks of [`CHUNK`], each chunk from its own
//! generator seeded by the run's seed and the chunk's number, so a chunk can be drawn by any
//! thread. Threads only pre-test a batch of chunks against the samples placed before the
//! batch (a dart that fails there fails in any order); the darts that pass are then tested
//! again and placed one by one in chunk order. The set is therefore the serial one for any
//! thread count. The run stops after the first batch at whose end `k` darts or more have been
//! thrown per sample placed.

use super::cells::Cells;
use super::maximal;
pub use super::rule::SurfaceFn;
use super::rule::{Dart, Field, Rule, dart_weights};
use super::seed::chunk_seed;
pub use super::set::MeshSamples;
use crate::achieved::Achieved;
use crate::limits::check_radius;
use crate::params::Params;
use crate::sampler::Algorithm;
use crate::spacing::Spacing;
use poisson_geom::cells::ulp;
use poisson_geom::error::{Error, Result};
use poisson_geom::field::RadiusField;
use poisson_geom::mesh::{Alias, Mesh, closest};
use poisson_geom::rng::Rng;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

pub use crate::limits::DEFAULT_DARTS_PER_SAMPLE;

/// The most darts per sample of a maximal run's first phase.
const MAXIMAL_DARTS_PER_SAMPLE: usize = 4;
/// Darts per chunk: one generator each.
const CHUNK: usize = 1024;
/// Chunks per batch: the unit of the stopping rule and of the threads' pre-test.
const BATCH: usize = 16;
/// An initial point must lie within this share of the mesh's scale from the surface.
const ON_SURFACE: f64 = 1e-9;

/// Poisson-disk sampling of a [`Mesh`]'s surface: no two samples closer than the radius in 3D.
///
/// With a radius field the bigger-disks rule of [`RadiusField`] applies: `p` and `q` conflict
/// when `|p - q| < max(r(p), r(q))`.
#[derive(Clone)]
pub struct MeshSampler<'m> {
    mesh: &'m Mesh,
    spacing: Spacing,
    field: Option<Field>,
    seed: u64,
    k: usize,
    threads: usize,
    initial: Vec<[f64; 3]>,
    budget: u64,
    cancel: Option<&'m AtomicBool>,
    /// Fill every gap ([`Algorithm::Maximal`]).
    maximal: bool,
}

impl core::fmt::Debug for MeshSampler<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("MeshSampler")
            .field("spacing", &self.spacing)
            .field("seed", &self.seed)
            .field("k", &self.k)
            .field("maximal", &self.maximal)
            .finish_non_exhaustive()
    }
}

impl<'m> MeshSampler<'m> {
    /// The sampler of `mesh` that `params` describe, the one description of a run: its
    /// spacing ([`Spacing::Radius`], [`Spacing::Field`] over the mesh's bounds,
    /// [`Spacing::VertexRadii`], or [`Spacing::Count`]), seed, `k` (darts per sample placed:
    /// a surface's default is [`DEFAULT_DARTS_PER_SAMPLE`], so a front end sets it), threads,
    /// initial points (3D, on the surface) and memory budget. The domain's parts of `params`
    /// (bounds, shape, periodic axes, algorithm) do not apply: the surface is the domain.
    ///
    /// # Errors
    /// [`Error::DimensionMismatch`] for initial points that are not 3D.
    pub fn new(mesh: &'m Mesh, params: &Params) -> Result<Self> {
        let initial = match params.initial() {
            None => Vec::new(),
            Some(set) if set.dim == 3 => set.iter().map(|p| [p[0], p[1], p[2]]).collect(),
            Some(set) => {
                return Err(Error::DimensionMismatch {
                    what: "initial",
                    expected: 3,
                    got: set.dim,
                });
            }
        };
        let maximal = match params.algorithm() {
            Algorithm::Maximal => true,
            // A surface has one way to throw darts; the names of the growth samplers all
            // mean it (a count's default is `Surface`).
            Algorithm::Bridson | Algorithm::Surface | Algorithm::Dart => false,
            other => {
                return Err(Error::parameter_error(
                    "algorithm",
                    format!(
                        "{} does not sample a mesh; a surface takes dart (the default) or \
                         maximal",
                        other.name()
                    ),
                ));
            }
        };
        let resources = params.resources();
        Ok(Self {
            mesh,
            spacing: params.spacing().clone(),
            field: None,
            seed: params.seed(),
            k: params.k(),
            threads: resources.threads,
            initial,
            budget: resources.memory_budget,
            cancel: None,
            maximal,
        })
    }

    /// A radius that is a function of the 3D position, within `r_min..=r_max`, for a field
    /// of a library's own ([`Spacing::Field`] names the built-in ones). It replaces the
    /// spacing's radius.
    #[must_use]
    pub fn with_radius_field(
        mut self,
        field: impl RadiusField<3> + 'static,
        r_min: f64,
        r_max: f64,
    ) -> Self {
        self.field = Some(Field::Position(Arc::new(field), r_min, r_max));
        self
    }

    /// A radius that is a function of the place on the surface, within `r_min..=r_max`
    /// (infinity where no sample may lie): of the triangle's index into [`Mesh::triangles`]
    /// and the barycentric `(u, v)` on it, the sample being `a + u (b - a) + v (c - a)`.
    /// Per-face radii and pictures through the mesh's UVs are such fields
    /// ([`face_radii`](super::face_radii), [`picture_radii`](super::picture_radii)). It
    /// replaces the spacing's radius.
    #[must_use]
    pub fn with_surface_field(
        mut self,
        field: impl Fn(usize, [f64; 2]) -> f64 + Send + Sync + 'static,
        r_min: f64,
        r_max: f64,
    ) -> Self {
        self.field = Some(Field::Surface(Arc::new(field), r_min, r_max));
        self
    }

    /// A flag that stops the run (with [`Error::Cancelled`]) when set, checked between
    /// batches of darts.
    #[must_use]
    pub fn with_cancel(mut self, flag: &'m AtomicBool) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// The set.
    ///
    /// # Errors
    /// An invalid radius, field, `k` or initial point; per-axis radii (a surface has no
    /// axes of its own); a radius too small for the mesh's coordinates or the memory budget.
    pub fn generate(&self) -> Result<MeshSamples> {
        if self.k == 0 {
            return Err(Error::InvalidK(0));
        }
        let position;
        match (&self.field, &self.spacing) {
            (Some(field), _) => {
                let (lo, hi) = self.field_range(field)?;
                self.run(&Rule::Field(field, lo, hi))
            }
            (None, Spacing::Radius(r)) => {
                check_radius(*r)?;
                self.run(&Rule::One(*r))
            }
            (None, Spacing::Field(density)) => {
                let map = density.map;
                position = Field::Position(
                    density.field::<3>(&self.mesh.bounds())?,
                    map.r_min,
                    map.r_max,
                );
                self.run(&Rule::Field(&position, map.r_min, map.r_max))
            }
            (None, Spacing::VertexRadii(values)) => {
                let field = Field::Vertex(values.as_slice().into());
                let (lo, hi) = self.field_range(&field)?;
                self.run(&Rule::Field(&field, lo, hi))
            }
            (None, Spacing::Count(n)) if self.maximal => {
                super::count::counted_maximal(&self.search(), *n, |r| self.run(&Rule::One(r)))
            }
            (None, Spacing::Count(n)) => {
                super::count::counted(&self.search(), *n, |r| self.run(&Rule::One(r)))
            }
            (None, Spacing::CountOf(..)) => Err(Error::Unsupported {
                what: "a count over a radius field or vertex radii on a mesh (give the count alone)",
            }),
            (None, Spacing::AxisRadii(_)) => Err(Error::Unsupported {
                what: "per-axis radii on a mesh",
            }),
        }
    }

    fn field_range(&self, field: &Field) -> Result<(f64, f64)> {
        match field {
            Field::Vertex(values) => {
                if values.len() != self.mesh.vertices().len() {
                    return Err(Error::DimensionMismatch {
                        what: "vertex_radii",
                        expected: self.mesh.vertices().len(),
                        got: values.len(),
                    });
                }
                let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = values.iter().copied().fold(0.0, f64::max);
                for &r in values.iter() {
                    check_radius(r).map_err(|_| {
                        Error::parameter_error(
                            "vertex_radii",
                            format!("has {r}; every radius must be a finite number > 0"),
                        )
                    })?;
                }
                Ok((lo, hi))
            }
            Field::Position(_, lo, hi) | Field::Surface(_, lo, hi) => {
                poisson_geom::field::check_radii(*lo, *hi)?;
                Ok((*lo, *hi))
            }
        }
    }

    /// What a count search needs to know of the run.
    fn search(&self) -> super::count::Search<'_> {
        super::count::Search {
            mesh: self.mesh,
            initial: self.initial.len(),
            seed: self.seed,
        }
    }

    /// One run under `rule`.
    fn run(&self, rule: &Rule) -> Result<MeshSamples> {
        let mesh = self.mesh;
        let (r_min, reach) = rule.range();
        self.check_scale(r_min, reach)?;
        // Hexagonal packing bounds a surface set by 2 A / (sqrt(3) r^2) samples.
        let most = 2.0 * mesh.area() / (3f64.sqrt() * r_min * r_min);
        let expected = (0.6 * most) as usize + self.initial.len();
        let mut cells = Cells::new(mesh.bounds().min, 2.0 * reach, expected);
        let mut faces = Vec::with_capacity(expected);
        let mut barycentric = Vec::with_capacity(expected);
        let field = matches!(rule, Rule::Field(..));
        let tolerance = ON_SURFACE * mesh.scale();
        // Each initial point's triangle from an index of triangles by cell, built once (a
        // scan of every triangle per point was 1e5 x 1e5 tests for 1e5 points).
        let index = (!self.initial.is_empty())
            .then(|| closest::TriangleIndex::new(mesh, tolerance))
            .flatten();
        for (i, p) in self.initial.iter().enumerate() {
            let (slot, uv, d2) = match &index {
                Some(index) => index.nearest(mesh, p),
                None => closest::nearest(mesh, p),
            };
            if !(d2 <= tolerance * tolerance) {
                return Err(Error::parameter_error(
                    "initial",
                    format!(
                        "point {i} ({}, {}, {}) is {:e} from the mesh; it must lie on the \
                         surface (within {tolerance:e})",
                        p[0],
                        p[1],
                        p[2],
                        d2.sqrt()
                    ),
                ));
            }
            let r = rule.at(mesh, slot, uv, p)?;
            cells.insert(*p, field.then_some(r));
            faces.push(mesh.live()[slot]);
            barycentric.push(uv);
        }
        let threads = crate::parallel::resolve(self.threads);
        // A maximal run's first phase stops early: the fill places the rest faster and packs
        // them closer (rho 0.780 against 0.776 at k = 10 on a scanned mesh, in less time).
        let darted = dart_weights(mesh, rule)?;
        let k = if self.maximal {
            self.k.min(MAXIMAL_DARTS_PER_SAMPLE)
        } else {
            self.k
        } as u64;
        let mut darts = 0u64;
        let mut chunk = 0u64;
        loop {
            if self.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(Error::Cancelled);
            }
            let batch = self.batch(rule, &cells, chunk, threads, darted.as_ref())?;
            for dart in batch.iter().flatten() {
                if !rule.blocked(&cells, dart) {
                    cells.insert(dart.p, field.then_some(dart.r));
                    faces.push(mesh.live()[dart.slot as usize]);
                    barycentric.push(dart.uv);
                }
            }
            darts += (BATCH * CHUNK) as u64;
            chunk += BATCH as u64;
            let placed = (cells.len() - self.initial.len()) as u64;
            if darts >= k * (placed + 1) {
                break;
            }
        }
        if self.maximal {
            let Rule::One(r) = rule else {
                return Err(Error::Unsupported {
                    what: "the maximal algorithm with a radius field on a mesh (give one radius)",
                });
            };
            let mut samples = maximal::Samples {
                mesh,
                cells: &mut cells,
                faces: &mut faces,
                barycentric: &mut barycentric,
            };
            darts += maximal::fill(&mut samples, *r, self.seed, threads, self.cancel)?.darts;
        }
        Ok(MeshSamples {
            points: cells.points,
            faces,
            barycentric,
            achieved: Achieved::uniform(r_min, 3, 1),
            darts,
        })
    }

    /// Refuses radii the coordinates cannot resolve or the memory budget cannot hold.
    fn check_scale(&self, r_min: f64, reach: f64) -> Result<()> {
        let mesh = self.mesh;
        let magnitude = mesh.bounds().magnitude();
        let spacing = ulp(magnitude);
        if r_min < 4096.0 * spacing {
            return Err(Error::Unresolvable {
                radius: r_min,
                magnitude,
                ulp: spacing,
                min_radius: 4096.0 * spacing,
            });
        }
        let most = mesh.most_samples(r_min) + self.initial.len() as f64;
        // A point, its list link, face, barycentrics and (with a field) radius.
        let needed = most * 72.0;
        let extent = mesh.bounds().extent().into_iter().fold(0.0, f64::max);
        if needed > self.budget as f64 || extent / (2.0 * reach) > f64::from(1u32 << 30) {
            return Err(Error::OverBudget {
                radius: r_min,
                needed_bytes: needed as u128,
                budget_bytes: self.budget,
                what: "the samples of the mesh",
            });
        }
        Ok(())
    }

    /// The darts of chunks `first..first + BATCH`, each chunk's in its order, without those
    /// that a sample of `cells` already blocks.
    fn batch(
        &self,
        rule: &Rule,
        cells: &Cells,
        first: u64,
        threads: usize,
        darts: Option<&Alias>,
    ) -> Result<Vec<Vec<Dart>>> {
        let draw = |c: u64, filter: bool| -> Result<Vec<Dart>> {
            let mut rng = Rng::new(chunk_seed(self.seed, first + c));
            let mut out = Vec::with_capacity(CHUNK);
            for _ in 0..CHUNK {
                let (slot, uv, p) = match darts {
                    Some(alias) => self.mesh.dart_by(alias, &mut rng),
                    None => self.mesh.dart(&mut rng),
                };
                let r = rule.at(self.mesh, slot as usize, uv, &p)?;
                let dart = Dart { slot, uv, p, r };
                if !(filter && rule.blocked(cells, &dart)) {
                    out.push(dart);
                }
            }
            Ok(out)
        };
        if threads <= 1 {
            return (0..BATCH as u64).map(|c| draw(c, false)).collect();
        }
        let mut slots: Vec<Option<Result<Vec<Dart>>>> = vec![None; BATCH];
        std::thread::scope(|scope| {
            let draw = &draw;
            let handles: Vec<_> = (0..threads.min(BATCH))
                .map(|t| {
                    scope.spawn(move || {
                        (t..BATCH)
                            .step_by(threads)
                            .map(|c| (c, draw(c as u64, true)))
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            for h in handles {
                let done = h.join().unwrap_or_else(|e| std::panic::resume_unwind(e));
                for (c, darts) in done {
                    slots[c] = Some(darts);
                }
            }
        });
        slots
            .into_iter()
            .map(|s| {
                // Every chunk has a thread: none is left empty.
                s.unwrap_or(Err(Error::Unsupported {
                    what: "a lost thread",
                }))
            })
            .collect()
    }
}
