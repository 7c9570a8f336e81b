//! Local moves on an open path whose two ends stay put: 2-opt (a piece reversed) and Or-opt
//! (a run of one to three points moved elsewhere, either way round), each tried from the
//! neighbour lists of a point whose surroundings changed (don't-look bits, Bentley 1992), and
//! kicks of iterated local search: a double bridge among near points, kept when the search
//! after it ends shorter, undone otherwise (Johnson and McGeoch, "The traveling salesman
//! problem: a case study in local optimization", 1997).
//!
//! Every change is a reversal of positions `i..=j`, so a journal of reversals undoes any
//! sequence of moves.

use super::near::dist2;
use crate::rng::Rng;
use std::collections::VecDeque;

/// Longest run Or-opt moves.
const OR_RUN: usize = 3;
/// A kick's three cuts lie within this many positions.
const KICK_SPAN: usize = 64;

/// An open path over a piece's points, its first and last fixed.
pub(super) struct Path<'a> {
    pts: &'a [f64],
    dim: usize,
    near: &'a [u32],
    k: usize,
    /// The points in path order.
    t: Vec<u32>,
    /// Each point's position in `t`.
    pos: Vec<u32>,
    /// Gains smaller than this are rounding.
    eps: f64,
    journal: Option<Vec<(u32, u32)>>,
    queue: VecDeque<u32>,
    queued: Vec<bool>,
}

impl<'a> Path<'a> {
    /// The path `0, 1, ..., n - 1` over `pts` (`dim` numbers a point), with `k` neighbours a
    /// point in `near` (as [`super::near::nearest`] gives them).
    pub(super) fn new(pts: &'a [f64], dim: usize, near: &'a [u32], k: usize, eps: f64) -> Self {
        let n = pts.len() / dim;
        Self {
            pts,
            dim,
            near,
            k,
            t: (0..n as u32).collect(),
            pos: (0..n as u32).collect(),
            eps,
            journal: None,
            queue: (0..n as u32).collect(),
            queued: vec![true; n],
        }
    }

    /// The points in path order.
    pub(super) fn into_order(self) -> Vec<u32> {
        self.t
    }

    fn d(&self, a: u32, b: u32) -> f64 {
        dist2(self.pts, self.dim, a as usize, b as usize).sqrt()
    }

    fn len(&self) -> usize {
        self.t.len()
    }

    fn neighbours(&self, a: u32) -> impl Iterator<Item = u32> + 'a {
        let a = a as usize;
        let near: &'a [u32] = self.near;
        near[a * self.k..(a + 1) * self.k]
            .iter()
            .copied()
            .take_while(|&c| c != u32::MAX)
    }

    fn reverse(&mut self, i: usize, j: usize) {
        if let Some(journal) = &mut self.journal {
            journal.push((i as u32, j as u32));
        }
        self.flip(i, j);
    }

    fn flip(&mut self, mut i: usize, mut j: usize) {
        while i < j {
            self.t.swap(i, j);
            self.pos[self.t[i] as usize] = i as u32;
            self.pos[self.t[j] as usize] = j as u32;
            i += 1;
            j -= 1;
        }
    }

    fn wake(&mut self, nodes: &[u32]) {
        for &a in nodes {
            if !self.queued[a as usize] {
                self.queued[a as usize] = true;
                self.queue.push_back(a);
            }
        }
    }

    /// Moves until none of the queued points has an improving one; the length saved.
    pub(super) fn descend(&mut self) -> f64 {
        let mut saved = 0.0;
        while let Some(a) = self.queue.pop_front() {
            self.queued[a as usize] = false;
            while let Some((gain, touched)) = self.improve(a) {
                saved += gain;
                self.wake(&touched);
            }
        }
        saved
    }

    /// The first improving move from `a`, made: its gain and the points whose edges changed.
    fn improve(&mut self, a: u32) -> Option<(f64, [u32; 6])> {
        self.two_opt(a).or_else(|| self.or_opt(a))
    }

    fn two_opt(&mut self, a: u32) -> Option<(f64, [u32; 6])> {
        let n = self.len();
        let i = self.pos[a as usize] as usize;
        // a's edge to its successor against c's to its successor.
        if i + 1 < n {
            let b = self.t[i + 1];
            let dab = self.d(a, b);
            for c in self.neighbours(a) {
                let dac = self.d(a, c);
                if dac >= dab {
                    break;
                }
                let j = self.pos[c as usize] as usize;
                if j + 1 >= n || c == b {
                    continue;
                }
                let e = self.t[j + 1];
                if e == a {
                    continue;
                }
                let gain = dab + self.d(c, e) - dac - self.d(b, e);
                if gain > self.eps {
                    if j > i {
                        self.reverse(i + 1, j);
                    } else {
                        self.reverse(j + 1, i);
                    }
                    return Some((gain, [a, b, c, e, a, a]));
                }
            }
        }
        // a's edge to its predecessor against c's to its predecessor.
        if i > 0 {
            let p = self.t[i - 1];
            let dpa = self.d(p, a);
            for c in self.neighbours(a) {
                let dac = self.d(a, c);
                if dac >= dpa {
                    break;
                }
                let j = self.pos[c as usize] as usize;
                if j == 0 || c == p {
                    continue;
                }
                let q = self.t[j - 1];
                if q == a {
                    continue;
                }
                let gain = dpa + self.d(q, c) - dac - self.d(p, q);
                if gain > self.eps {
                    if j > i {
                        self.reverse(i, j - 1);
                    } else {
                        self.reverse(j, i - 1);
                    }
                    return Some((gain, [a, p, c, q, a, a]));
                }
            }
        }
        None
    }

    /// Runs of 1 to [`OR_RUN`] points that start or end at `a`, moved between two points
    /// near either end of the run.
    fn or_opt(&mut self, a: u32) -> Option<(f64, [u32; 6])> {
        let n = self.len();
        let i = self.pos[a as usize] as usize;
        for run in 1..=OR_RUN {
            for s in [Some(i), (i + 1).checked_sub(run)] {
                let Some(s) = s else { continue };
                let e = s + run - 1;
                if s == 0 || e + 1 >= n || (run == 1 && s != i) {
                    continue;
                }
                if let Some(found) = self.move_run(s, e) {
                    return Some(found);
                }
            }
        }
        None
    }

    /// The best place for the run `s..=e` among its ends' neighbours, if moving it there
    /// saves length: made.
    fn move_run(&mut self, s: usize, e: usize) -> Option<(f64, [u32; 6])> {
        let (p, nx) = (self.t[s - 1], self.t[e + 1]);
        let (s0, s1) = (self.t[s], self.t[e]);
        let removed = self.d(p, s0) + self.d(s1, nx) - self.d(p, nx);
        if removed <= self.eps {
            return None;
        }
        let n = self.len();
        let mut best: Option<(f64, usize, bool)> = None;
        for end in [s0, s1] {
            for c in self.neighbours(end) {
                if self.d(end, c) >= removed {
                    break;
                }
                let j = self.pos[c as usize] as usize;
                if (s..=e).contains(&j) {
                    continue;
                }
                // The edges (c, its successor) and (its predecessor, c).
                for jj in [Some(j), j.checked_sub(1)] {
                    let Some(jj) = jj else { continue };
                    if jj + 1 >= n || !(jj + 1 < s || jj > e) {
                        continue;
                    }
                    let (u, v) = (self.t[jj], self.t[jj + 1]);
                    let duv = self.d(u, v);
                    let forward = self.d(u, s0) + self.d(s1, v) - duv;
                    let backward = self.d(u, s1) + self.d(s0, v) - duv;
                    let (added, keep) = if forward <= backward {
                        (forward, true)
                    } else {
                        (backward, false)
                    };
                    let gain = removed - added;
                    if gain > self.eps && best.is_none_or(|b| gain > b.0) {
                        best = Some((gain, jj, keep));
                    }
                }
            }
        }
        let (gain, jj, keep) = best?;
        let (u, v) = (self.t[jj], self.t[jj + 1]);
        let run = e - s + 1;
        if jj < s {
            // X = jj+1..s-1, then the run: reversed whole, X put back, the run righted.
            self.reverse(jj + 1, e);
            self.reverse(jj + 1 + run, e);
            if keep {
                self.reverse(jj + 1, jj + run);
            }
        } else {
            let x = jj - e;
            self.reverse(s, jj);
            self.reverse(s, s + x - 1);
            if keep {
                self.reverse(s + x, jj);
            }
        }
        Some((gain, [p, nx, s0, s1, u, v]))
    }

    /// `kicks` rounds of iterated local search, each a double bridge among the positions of
    /// a random point and two of its neighbours, kept when the descent after it ends
    /// shorter. The length saved.
    pub(super) fn iterate(&mut self, kicks: usize, rng: &mut Rng) -> f64 {
        let n = self.len();
        if n < 8 || self.k < 2 {
            return 0.0;
        }
        let mut saved = 0.0;
        for _ in 0..kicks {
            let a = self.t[1 + rng.below(n - 2)];
            let mut cuts = [self.pos[a as usize] as usize, 0, 0];
            let near: Vec<u32> = self.neighbours(a).collect();
            if near.len() < 2 {
                continue;
            }
            let x = rng.below(near.len());
            let y = (x + 1 + rng.below(near.len() - 1)) % near.len();
            cuts[1] = self.pos[near[x] as usize] as usize;
            cuts[2] = self.pos[near[y] as usize] as usize;
            cuts.sort_unstable();
            let [p1, p2, p3] = cuts;
            if p1 == p2 || p2 == p3 || p3 + 1 >= n || p3 - p1 > KICK_SPAN {
                continue;
            }
            self.journal = Some(Vec::new());
            let delta = self.bridge(p1, p2, p3);
            let gain = self.descend();
            let journal = self.journal.take().unwrap_or_default();
            if gain - delta > self.eps {
                saved += gain - delta;
            } else {
                for &(i, j) in journal.iter().rev() {
                    self.flip(i as usize, j as usize);
                }
            }
        }
        saved
    }

    /// The double bridge `A B C D -> A C B D` with B = `p1+1..=p2` and C = `p2+1..=p3`: the
    /// length it adds; the six points at the cuts are queued.
    fn bridge(&mut self, p1: usize, p2: usize, p3: usize) -> f64 {
        let t = |i: usize| self.t[i];
        let (a, b0, b1, c0, c1, d) = (t(p1), t(p1 + 1), t(p2), t(p2 + 1), t(p3), t(p3 + 1));
        let delta = self.d(a, c0) + self.d(c1, b0) + self.d(b1, d)
            - self.d(a, b0)
            - self.d(b1, c0)
            - self.d(c1, d);
        let c_len = p3 - p2;
        self.reverse(p1 + 1, p3);
        self.reverse(p1 + 1, p1 + c_len);
        self.reverse(p1 + c_len + 1, p3);
        self.wake(&[a, b0, b1, c0, c1, d]);
        delta
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tour::near::nearest;

    fn length(pts: &[f64], order: &[u32]) -> f64 {
        order
            .windows(2)
            .map(|w| dist2(pts, 2, w[0] as usize, w[1] as usize).sqrt())
            .sum()
    }

    #[test]
    fn moves_shorten_a_path_keep_its_ends_and_undo_exactly() {
        let mut rng = Rng::new(9);
        let pts: Vec<f64> = (0..2000).map(|_| rng.next_f64()).collect();
        let near = nearest(&pts, 2, 8);
        let mut path = Path::new(&pts, 2, &near, 8, 1e-12);
        let start: Vec<u32> = (0..1000).collect();
        let before = length(&pts, &start);
        let saved = path.descend();
        let after = length(&pts, &path.t);
        assert!(
            (before - saved - after).abs() < 1e-9,
            "{before} {saved} {after}"
        );
        assert!(after < 0.3 * before, "{before} -> {after}");
        let saved_more = path.iterate(2000, &mut Rng::new(1));
        let last = length(&pts, &path.t);
        assert!((after - saved_more - last).abs() < 1e-9);
        assert!(last <= after);
        // A permutation still, its ends where they were.
        let mut seen = path.t.clone();
        seen.sort_unstable();
        assert_eq!(seen, start);
        assert_eq!((path.t[0], path.t[999]), (0, 999));
        for (i, &a) in path.t.iter().enumerate() {
            assert_eq!(path.pos[a as usize] as usize, i);
        }
    }
}
