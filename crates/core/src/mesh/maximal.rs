//! Maximal sets on a mesh: the gaps a dart-throwing run leaves are found and filled until no
//! point of the surface is farther than r from a sample (Euclidean, in 3D).
//!
//! After Ebeida et al., "Efficient Maximal Poisson-Disk Sampling" (SIGGRAPH 2011), with the
//! triangles in place of grid cubes: every triangle is cut (midpoint subdivision, four
//! children) until its pieces' longest edge is at most r/2, and a piece is dropped once one
//! sample lies within r of its three corners. A ball is convex and a piece is the convex
//! hull of its corners, so that sample covers the whole piece: dropping it is exact, never a
//! probe. Darts are thrown into the pieces that remain (one a piece a pass, uniform on the
//! piece), each kept when no sample is closer than r; after [`PASSES`] passes the open
//! pieces are split in four and the next level begins. The run ends when no piece is open:
//! every point of every triangle is then within r of a sample.
//!
//! Determinism: the pieces are visited in triangle order and the darts of a pass come from
//! one generator seeded by the run's seed and the pass's number, so the set depends on
//! nothing else. The coverage tests, the bulk of the work, run on the threads in contiguous
//! parts and keep the pieces' order, so the bytes are the same for any thread count.

use super::cells::Cells;
use poisson_geom::error::{Error, Result};
use poisson_geom::mesh::Mesh;
use poisson_geom::rng::Rng;
use std::sync::atomic::{AtomicBool, Ordering};

/// Dart passes over the open pieces of a level before they are split.
const PASSES: u32 = 2;
/// The deepest level: pieces 2^-40 of r/2 across. A piece still open there holds only points
/// within rounding of r from the nearest samples.
const MAX_LEVEL: u32 = 40;
/// Pieces per thread below which the coverage tests run on one thread.
const PER_THREAD: usize = 4096;
/// Mixed into the seed so the fill's darts are not the first phase's.
const SALT: u64 = 0x6D61_7869_6D61_6C21;

/// A piece of a live triangle: its slot and its corners' barycentric `(u, v)`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Piece {
    slot: u32,
    corners: [[f64; 2]; 3],
    /// The corners in 3D, by the mesh's arithmetic ([`Samples::point`]).
    at: [[f64; 3]; 3],
}

/// What a fill placed, and how.
#[derive(Debug, Default, Clone, Copy)]
pub(super) struct Filled {
    /// Darts thrown into pieces.
    pub(super) darts: u64,
    /// Levels of subdivision used.
    pub(super) levels: u32,
}

/// The samples of a run and the mesh they lie on; `fill` adds to them.
pub(super) struct Samples<'a> {
    pub(super) mesh: &'a Mesh,
    pub(super) cells: &'a mut Cells,
    pub(super) faces: &'a mut Vec<u32>,
    pub(super) barycentric: &'a mut Vec<[f64; 2]>,
}

impl Samples<'_> {
    /// The 3D point at barycentric `uv` of live triangle `slot`, by the mesh's arithmetic.
    fn point(&self, slot: u32, uv: [f64; 2]) -> [f64; 3] {
        let face = self.mesh.live()[slot as usize] as usize;
        // `face` is a live triangle's index, so `point` has it.
        self.mesh.point(face, uv[0], uv[1]).unwrap_or([f64::NAN; 3])
    }

    /// A piece of live triangle `slot` with these barycentric corners.
    fn piece(&self, slot: u32, corners: [[f64; 2]; 3]) -> Piece {
        Piece {
            slot,
            corners,
            at: corners.map(|c| self.point(slot, c)),
        }
    }

    /// Whether one sample lies within `r` of every corner of `piece`.
    fn covered(&self, piece: &Piece, r: f64) -> bool {
        let r2 = r * r;
        let p = &piece.at;
        let cells = &*self.cells;
        cells.any_near(&p[0], r, |i, d2| {
            d2 <= r2 && {
                let q = &cells.points[i];
                p[1..].iter().all(|c| dist2(c, q) <= r2)
            }
        })
    }

    /// The longest edge of `piece` in 3D.
    fn longest(piece: &Piece) -> f64 {
        let p = &piece.at;
        dist2(&p[0], &p[1])
            .max(dist2(&p[1], &p[2]))
            .max(dist2(&p[2], &p[0]))
            .sqrt()
    }

    /// `pieces` without the covered ones, in order, tested on up to `threads` threads.
    fn open(&self, pieces: Vec<Piece>, r: f64, threads: usize) -> Vec<Piece> {
        let threads = threads.min(pieces.len() / PER_THREAD).max(1);
        if threads == 1 {
            return pieces.into_iter().filter(|p| !self.covered(p, r)).collect();
        }
        let part = pieces.len().div_ceil(threads);
        std::thread::scope(|scope| {
            let handles: Vec<_> = pieces
                .chunks(part)
                .map(|chunk| {
                    scope.spawn(move || {
                        chunk
                            .iter()
                            .filter(|p| !self.covered(p, r))
                            .copied()
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
                .collect()
        })
    }

    /// The four children of a piece: its corners' and edges' midpoints.
    fn split(&self, piece: &Piece) -> [Piece; 4] {
        let [a, b, c] = piece.corners;
        let mid = |p: [f64; 2], q: [f64; 2]| [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
        let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
        let [pa, pb, pc] = piece.at;
        let (qab, qbc, qca) = (
            self.point(piece.slot, ab),
            self.point(piece.slot, bc),
            self.point(piece.slot, ca),
        );
        let slot = piece.slot;
        [
            ([a, ab, ca], [pa, qab, qca]),
            ([ab, b, bc], [qab, pb, qbc]),
            ([ca, bc, c], [qca, qbc, pc]),
            ([ab, bc, ca], [qab, qbc, qca]),
        ]
        .map(|(corners, at)| Piece { slot, corners, at })
    }
}

fn dist2(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    let d = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
}

/// Fills every gap of `samples` at radius `r`: on return no point of the surface is farther
/// than `r` from a sample, and no two samples are closer than `r`.
///
/// # Errors
/// [`Error::Cancelled`] when `cancel` is set (checked between passes).
pub(super) fn fill(
    samples: &mut Samples<'_>,
    r: f64,
    seed: u64,
    threads: usize,
    cancel: Option<&AtomicBool>,
) -> Result<Filled> {
    let open = samples.pieces(0..samples.mesh.live().len() as u32, r, |_| true);
    samples.levels(open, r, seed ^ SALT, threads, cancel)
}

impl Samples<'_> {
    /// The open pieces of triangles `slots`: each cut until its pieces are at most r/2
    /// across, pieces that a sample covers dropped as soon as they are seen, and those that
    /// `keep` (given the piece's 3D corners) refuses dropped too.
    pub(super) fn pieces(
        &self,
        slots: impl IntoIterator<Item = u32>,
        r: f64,
        keep: impl Fn(&[[f64; 3]; 3]) -> bool,
    ) -> Vec<Piece> {
        let fine = 0.5 * r;
        let mut open = Vec::new();
        let mut stack = Vec::new();
        for slot in slots {
            stack.push(self.piece(slot, [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]));
            while let Some(piece) = stack.pop() {
                if !keep(&piece.at) || self.covered(&piece, r) {
                    continue;
                }
                if Self::longest(&piece) > fine {
                    // Children pushed last-first, so they are visited in order.
                    stack.extend(self.split(&piece).into_iter().rev());
                } else {
                    open.push(piece);
                }
            }
        }
        open
    }

    /// Darts into the `open` pieces, level by level, until none is open.
    pub(super) fn levels(
        &mut self,
        mut open: Vec<Piece>,
        r: f64,
        seed: u64,
        threads: usize,
        cancel: Option<&AtomicBool>,
    ) -> Result<Filled> {
        let samples = self;
        let mesh = samples.mesh;
        let mut filled = Filled::default();
        let r2 = r * r;
        for level in 0..MAX_LEVEL {
            if open.is_empty() {
                break;
            }
            filled.levels = level + 1;
            for pass in 0..PASSES {
                if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                    return Err(Error::Cancelled);
                }
                let mut rng = Rng::new(super::seed::chunk_seed(
                    seed,
                    u64::from(level * PASSES + pass),
                ));
                for piece in &open {
                    let (mut s, mut t) = (rng.next_f64(), rng.next_f64());
                    if s + t > 1.0 {
                        (s, t) = (1.0 - s, 1.0 - t);
                    }
                    let [a, b, c] = piece.corners;
                    let uv = [
                        a[0] + s * (b[0] - a[0]) + t * (c[0] - a[0]),
                        a[1] + s * (b[1] - a[1]) + t * (c[1] - a[1]),
                    ];
                    let p = samples.point(piece.slot, uv);
                    filled.darts += 1;
                    if !samples.cells.any_near(&p, r, |_, d2| d2 < r2) {
                        samples.cells.insert(p, None);
                        samples.faces.push(mesh.live()[piece.slot as usize]);
                        samples.barycentric.push(uv);
                    }
                }
                open = samples.open(open, r, threads);
            }
            let children: Vec<Piece> = open.iter().flat_map(|p| samples.split(p)).collect();
            open = samples.open(children, r, threads);
        }
        Ok(filled)
    }
}
