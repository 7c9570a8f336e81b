//! A maximal set's count brought to exactly `n` by local re-draws, keeping the guarantee.
//!
//! A maximal set's count falls with r in steps of a dozen or more samples (one changed
//! decision moves many after it), so no radius need give exactly `n`. Instead, from a set
//! a few samples off, a neighbourhood is drawn again: the samples within 1.5 r of a chosen
//! sample are removed, and the gap they leave (within 2.5 r of it) is filled maximally
//! against the samples around it ([`maximal`](super::maximal)'s pieces and darts, a seed
//! of its own). The re-drawn neighbourhood keeps both rules, no pair under r and no point of
//! the surface farther than r from a sample, so the whole set does. A re-draw that brings the
//! count closer to `n` is kept, any other undone. Each moves the count by a sample or two,
//! so a set within a fraction of a percent of `n` reaches it in a few hundred re-draws, each
//! over a few dozen triangles.

use super::cells::Cells;
use super::maximal::Samples;
use super::seed::chunk_seed;
use super::set::MeshSamples;
use poisson_geom::mesh::Mesh;
use poisson_geom::mesh::closest::{TriangleIndex, closest_uv};
use poisson_geom::rng::Rng;

/// The removed neighbourhood's radius, in r.
const HOLE: f64 = 1.5;
/// Mixed into the seed of the re-draws.
const SALT: u64 = 0x7265_726F_6C6C_2121;

/// Re-draws neighbourhoods of `set` (maximal at `r`) until it has exactly `n` samples or
/// `attempts` re-draws were made; the first `fixed` samples (initial points) stay. Returns
/// whether `n` was reached; `set` stays maximal at `r` either way.
pub(super) fn adjust(
    mesh: &Mesh,
    set: &mut MeshSamples,
    n: usize,
    r: f64,
    seed: u64,
    fixed: usize,
    attempts: usize,
) -> bool {
    if set.points.len() == n {
        return true;
    }
    let reach = (HOLE + 1.0) * r;
    let index = TriangleIndex::new(mesh, reach);
    let mut cells = Cells::new(mesh.bounds().min, 2.0 * r, set.points.len());
    for p in &set.points {
        cells.insert(*p, None);
    }
    let mut faces = std::mem::take(&mut set.faces);
    let mut barycentric = std::mem::take(&mut set.barycentric);
    let mut count = set.points.len();
    let mut rng = Rng::new(chunk_seed(seed ^ SALT, 0));
    // Every live triangle, where the index was not built (a mesh of a few huge triangles).
    let all: Vec<u32> = match index {
        Some(_) => Vec::new(),
        None => (0..mesh.live().len() as u32).collect(),
    };
    let hole2 = (HOLE * r) * (HOLE * r);
    for attempt in 0..attempts {
        if count == n || count <= fixed {
            break;
        }
        // A live sample that is not an initial point: the centre of the re-draw.
        let Some(centre) = (0..64).find_map(|_| {
            let i = fixed + rng.below(cells.len() - fixed);
            let p = cells.points[i];
            (!p[0].is_nan()).then_some(p)
        }) else {
            continue;
        };
        let mut removed = Vec::new();
        cells.any_near(&centre, HOLE * r, |j, d2| {
            if j >= fixed && d2 < hole2 {
                removed.push(j);
            }
            false
        });
        let saved: Vec<[f64; 3]> = removed.iter().map(|&j| cells.points[j]).collect();
        for &j in &removed {
            cells.points[j] = [f64::NAN; 3];
        }
        let before = cells.len();
        let mut samples = Samples {
            mesh,
            cells: &mut cells,
            faces: &mut faces,
            barycentric: &mut barycentric,
        };
        let slots = index.as_ref().map_or(all.as_slice(), |ix| ix.near(&centre));
        let open = samples.pieces(slots.iter().copied(), r, |corners| {
            let frame = [
                corners[0],
                sub(&corners[1], &corners[0]),
                sub(&corners[2], &corners[0]),
            ];
            let [u, v] = closest_uv(&frame, &centre);
            let q: [f64; 3] =
                core::array::from_fn(|i| frame[0][i] + u * frame[1][i] + v * frame[2][i]);
            dist2(&q, &centre) <= reach * reach
        });
        // Without a cancel flag a fill cannot fail.
        let _ = samples.levels(
            open,
            r,
            chunk_seed(seed ^ SALT, attempt as u64 + 1),
            1,
            None,
        );
        let added = cells.len() - before;
        let next = count - removed.len() + added;
        if next.abs_diff(n) < count.abs_diff(n) {
            count = next;
        } else {
            for p in &mut cells.points[before..] {
                *p = [f64::NAN; 3];
            }
            for (&j, p) in removed.iter().zip(saved) {
                cells.points[j] = p;
            }
        }
    }
    // The live samples, in the order they were placed.
    let keep: Vec<bool> = cells.points.iter().map(|p| !p[0].is_nan()).collect();
    let mut points = std::mem::take(&mut cells.points);
    retain_by(&mut points, &keep);
    retain_by(&mut faces, &keep);
    retain_by(&mut barycentric, &keep);
    set.points = points;
    set.faces = faces;
    set.barycentric = barycentric;
    count == n
}

/// `v` without the items whose `keep` is false.
fn retain_by<T>(v: &mut Vec<T>, keep: &[bool]) {
    let mut i = 0;
    v.retain(|_| {
        i += 1;
        keep[i - 1]
    });
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dist2(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let d = sub(a, b);
    d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
}
