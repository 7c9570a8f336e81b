//! The growth's scratch buffers that the grid's queries fill: a parent's gathered
//! neighbourhood ([`Gathered`]) and the ring of recent blockers ([`Recent`]).

use super::Algorithm;

/// Samples that blocked recent candidates, tested before the grid walk (see
/// [`Store::conflicts_recent`](super::query::Store::conflicts_recent)).
pub(super) const RECENT: usize = 8;

/// In 2D from this k up, a parent's neighbourhood is gathered once and its k candidates are
/// tested against that short list, [`GROUP`](super::shell::GROUP) at a time; below it (and in other dimensions)
/// each candidate walks the grid itself. The gather pays off once enough candidates share
/// it: from k = 12 for the shell (its 3r window holds about 86 cells), from k = 6 for the
/// surface variant (2r, about 46 cells), measured with `K=k ALGO=.. cargo run --release -p
/// poisson-core --example probe`. Gathering in 3D reads some 1400 cells per parent and was
/// measured twice as slow as the walk at k = 30.
pub(super) fn gather_min_k(algorithm: Algorithm) -> usize {
    if algorithm == Algorithm::Surface {
        6
    } else {
        12
    }
}

/// The samples within [`gather_reach2`](super::layout::gather_reach2) of the current parent (2D only).
pub(super) struct Gathered<const N: usize> {
    /// The first `len` entries are valid; the buffer holds one per offset of the parent's
    /// window.
    pub(super) points: Vec<[f64; N]>,
    pub(super) len: usize,
    /// The occupied cells of the parent's window, the first pass of [`Store::gather`](super::query::Store::gather).
    pub(super) ids: Vec<u32>,
    /// Whether each parent's neighbourhood is gathered and its candidates tested in groups
    /// (2D, k >= [`gather_min_k`]); the result is the same either way.
    pub(super) on: bool,
}

/// The samples that blocked the latest candidates (at infinity until filled), a ring whose
/// next slot is `next`.
pub(super) struct Recent<const N: usize> {
    pub(super) points: [[f64; N]; RECENT],
    pub(super) next: usize,
}
