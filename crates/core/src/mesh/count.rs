//! Exact counts on a mesh: the radius searched until a run gives the count asked for.

use super::set::MeshSamples;
use poisson_geom::error::{Error, Result};
use poisson_geom::mesh::Mesh;

/// Runs a maximal count search makes before it gives up.
const MAXIMAL_RUNS: usize = 8;
/// A maximal run's count this close to `n` (a share of it) is brought to `n` by re-draws.
const CLOSE: f64 = 0.004;

/// What a count search knows of the run: the mesh, the initial points' number and the seed.
pub(super) struct Search<'m> {
    pub(super) mesh: &'m Mesh,
    pub(super) initial: usize,
    pub(super) seed: u64,
}

/// Exactly `n` samples: runs at radii found from the area until one gives `n` or a few
/// more, and keeps the first `n` placed (the last placed fill the smallest gaps).
pub(super) fn counted(
    s: &Search<'_>,
    n: usize,
    run: impl Fn(f64) -> Result<MeshSamples>,
) -> Result<MeshSamples> {
    // Dart throwing near saturation reaches rho ~ 0.75 of the hexagonal spacing.
    let mut r = 0.75 * hexagonal(s, n)?;
    let mut best: Option<MeshSamples> = None;
    let mut runs = 0;
    for _ in 0..24 {
        let set = run(r)?;
        runs += 1;
        let got = set.points.len();
        if got >= n {
            let close = got <= n + n / 50 + 2;
            if best
                .as_ref()
                .is_none_or(|b| set.achieved.radius > b.achieved.radius)
            {
                best = Some(set);
            }
            if close {
                break;
            }
        }
        // A surface set's count goes as 1 / r^2; aim 1% over.
        let ratio = (got.max(1) as f64 / (n as f64 * 1.01)).sqrt();
        r *= ratio.clamp(0.5, 1.5);
    }
    let mut set = best.ok_or_else(|| {
        Error::parameter_error(
            "count",
            format!("{n} samples were not reached on this mesh"),
        )
    })?;
    set.points.truncate(n);
    set.faces.truncate(n);
    set.barycentric.truncate(n);
    set.achieved.runs = runs;
    Ok(set)
}

/// Exactly `n` samples of a maximal set, which keeps its guarantee (no pair under r, no
/// point of the surface farther than r from a sample). A maximal set's count falls with r
/// in steps of a dozen samples or more, so a radius is searched until its set is within
/// [`CLOSE`] of `n`, and local re-draws ([`reroll`](super::reroll)) take it the rest of
/// the way.
pub(super) fn counted_maximal(
    s: &Search<'_>,
    n: usize,
    run: impl Fn(f64) -> Result<MeshSamples>,
) -> Result<MeshSamples> {
    // A maximal set on a surface reaches rho ~ 0.78 of the hexagonal spacing.
    let mut r = 0.78 * hexagonal(s, n)?;
    for runs in 1..=MAXIMAL_RUNS {
        let mut set = run(r)?;
        let got = set.points.len();
        if (got.abs_diff(n) as f64) <= CLOSE * n as f64 + 64.0 {
            let attempts = 64 * got.abs_diff(n) + 1024;
            if super::reroll::adjust(
                s.mesh,
                &mut set,
                n,
                r,
                s.seed ^ runs as u64,
                s.initial,
                attempts,
            ) {
                set.achieved.runs = runs;
                return Ok(set);
            }
        }
        // A surface set's count goes as 1 / r^2.
        r *= (got.max(1) as f64 / n as f64).sqrt().clamp(0.5, 2.0);
    }
    Err(Error::parameter_error(
        "count",
        format!(
            "no maximal set of exactly {n} samples was found in {MAXIMAL_RUNS} runs on this \
             mesh"
        ),
    ))
}

/// The hexagonal spacing of `n` samples on the mesh's area, where a count's search starts;
/// a count must exceed the initial points.
fn hexagonal(s: &Search<'_>, n: usize) -> Result<f64> {
    if n <= s.initial {
        return Err(Error::parameter_error(
            "count",
            format!("must exceed the {} initial points, got {n}", s.initial),
        ));
    }
    Ok((2.0 * s.mesh.area() / (3f64.sqrt() * n as f64)).sqrt())
}
