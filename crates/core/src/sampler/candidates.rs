//! Bridson's growth: the one-by-one candidate loop and the grouped one (2D, a parent's
//! gathered neighbourhood tested [`GROUP`] candidates at a time). The two must take exactly
//! the same candidate, so a seed gives the same bits either way; the test at the end of this
//! file runs both and compares them. The uniform run's `Grow` (the one growth driver's view
//! of it) is here too.

use super::area::Area;
use super::buffers::{Gathered, RECENT, Recent};
use super::drive::Grow;
use super::query::{Store, euclid2};
use super::shell::{GROUP, ShellBuffer, direction};
use super::{Progress, SURFACE_EPS, Sampler, Samples};
use crate::sampler::Algorithm;
use poisson_geom::rng::Rng;

/// How a run proposes candidates.
#[derive(Clone, Copy)]
pub(super) struct Rule {
    pub(super) k: usize,
    pub(super) r: f64,
    pub(super) algorithm: Algorithm,
    /// cos and sin of the surface variant's angle step 2 pi / k.
    pub(super) step: (f64, f64),
}

/// Bridson's growth: the active list, the parent, how candidates are proposed and what
/// speeds their test up.
pub(super) struct Growth<const N: usize> {
    /// Indices (into the run's samples) of the samples still active.
    pub(super) active: Vec<u32>,
    /// The active sample whose candidates were tested last, if any.
    pub(super) parent: Option<usize>,
    /// How candidates are proposed.
    pub(super) rule: Rule,
    /// The current parent's gathered neighbourhood (2D).
    pub(super) gathered: Gathered<N>,
    /// Shell offsets drawn ahead in batches, from their own generator.
    pub(super) shell: ShellBuffer<N>,
    /// The samples that blocked the latest candidates.
    pub(super) recent: Recent<N>,
    /// The run's generator, which darts and gap filling draw from too (shell offsets have
    /// their own, in `shell`).
    pub(super) rng: Rng,
    /// Candidates tested so far by the run (darts and gap filling count theirs here).
    pub(super) candidates: u64,
}

impl<const N: usize> Growth<N> {
    /// No parent yet, for a run of `s` over `store` drawing from `seed` (shell offsets from
    /// a generator seeded by its first draw).
    pub(super) fn new(s: &Sampler<N>, store: &Store<N>, seed: u64) -> Self {
        let (sin, cos) = libm::sincos(core::f64::consts::TAU / s.k as f64);
        let mut rng = Rng::new(seed);
        let shell_rng = Rng::new(rng.next_u64());
        Self {
            active: Vec::new(),
            parent: None,
            rule: Rule {
                k: s.k,
                r: s.radius,
                algorithm: s.algorithm,
                step: (cos, sin),
            },
            gathered: store.gathered(s),
            shell: ShellBuffer::new(s.radius, shell_rng),
            recent: Recent {
                points: [[f64::INFINITY; N]; RECENT],
                next: 0,
            },
            rng,
            candidates: 0,
        }
    }

    /// The next sample Bridson's growth accepts (not yet placed); `None` once no sample is
    /// active.
    pub(super) fn grow(&mut self, store: &Store<N>, area: &Area<N>) -> Option<[f64; N]> {
        while !self.active.is_empty() {
            let slot = self.rng.below(self.active.len());
            let parent_idx = self.active[slot] as usize;
            self.parent = Some(parent_idx);
            let parent = store.points[parent_idx + 1];
            let surface = self.rule.algorithm == Algorithm::Surface;
            // Direction for the 2D surface variant, rotated by 2 pi / k per candidate.
            let (mut c, mut s) = if surface && N == 2 {
                let (s, c) = libm::sincos(core::f64::consts::TAU * self.rng.next_f64());
                (c, s)
            } else {
                (1.0, 0.0)
            };
            if self.gathered.on && store.gather(&parent, self.rule.algorithm, &mut self.gathered) {
                let dir = surface.then_some((c, s));
                if let Some(p) = self.grow_grouped(&parent, dir, store, area) {
                    return Some(p);
                }
                self.active.swap_remove(slot);
                continue;
            }
            for _ in 0..self.rule.k {
                let mut p = parent;
                if surface {
                    let rad = self.rule.r * (1.0 + SURFACE_EPS);
                    if N == 2 {
                        p[0] += rad * c;
                        p[1] += rad * s;
                        let (sc, ss) = self.rule.step;
                        (c, s) = (c * sc - s * ss, c * ss + s * sc);
                    } else {
                        let d = direction::<N>(&mut self.rng);
                        for i in 0..N {
                            p[i] += rad * d[i];
                        }
                    }
                } else {
                    let v = self.shell.offset(&mut self.rng);
                    for i in 0..N {
                        p[i] += v[i];
                    }
                }
                self.candidates += 1;
                store.geom.wrap(&mut p);
                // Outside the box wholly inside, the cheaper test first: the domain's for a
                // box or a ball (in a 3D tile 42% of candidates fall outside the tile, and a
                // free one outside the region cost a whole conflict walk), the distances for
                // a polygon. The candidate taken is the same either way; only the ring of
                // recent blockers, which decides nothing, sees fewer of them.
                let free = if area.fast.contains(&p) {
                    !store.conflicts_recent(&p, &mut self.recent)
                } else if area.cheap_test() {
                    area.inside_slow(&p) && !store.conflicts_recent(&p, &mut self.recent)
                } else {
                    let clear = !store.conflicts_recent(&p, &mut self.recent);
                    clear && area.inside_slow(&p)
                };
                if free {
                    return Some(p);
                }
            }
            self.active.swap_remove(slot);
        }
        None
    }

    /// Bridson's k candidates around `parent`, `GROUP` at a time against the gathered
    /// neighbours: the same result as testing them one by one (the first candidate that is
    /// inside the domain and free of conflicts is taken, and the offsets after it stay
    /// unused), with no branch per candidate or per neighbour.
    ///
    /// `surface` is the 2D surface variant's first direction (cos, sin); without it the
    /// offsets come from the shell buffer.
    ///
    /// Kept out of line: inlined into [`Growth::grow`] its loop spilled more registers, and a
    /// tiled one-thread run measured 5.7% slower than before the split into types (2.6%
    /// out of line).
    #[inline(never)]
    fn grow_grouped(
        &mut self,
        parent: &[f64; N],
        surface: Option<(f64, f64)>,
        store: &Store<N>,
        area: &Area<N>,
    ) -> Option<[f64; N]> {
        let mut left = self.rule.k;
        let mut dir = surface.unwrap_or((1.0, 0.0));
        let rad = self.rule.r * (1.0 + SURFACE_EPS);
        while left > 0 {
            let m = left.min(GROUP);
            let mut offs = [[0.0; N]; GROUP];
            if surface.is_some() {
                let (sc, ss) = self.rule.step;
                for v in &mut offs[..m] {
                    let (c, s) = dir;
                    v[0] = rad * c;
                    v[1] = rad * s;
                    dir = (c * sc - s * ss, c * ss + s * sc);
                }
            } else {
                offs[..m].copy_from_slice(self.shell.peek(m));
            }
            let g = &store.geom;
            let mut cand = [*parent; GROUP];
            // Candidates in the box wholly inside; the others are tested against the domain
            // only if they are free, first one first (a polygon's test costs more than the
            // distances).
            let mut fast = 0u32;
            for (j, v) in offs[..m].iter().enumerate() {
                let p = &mut cand[j];
                for i in 0..N {
                    p[i] += v[i];
                }
                g.wrap(p);
                fast |= u32::from(area.fast.contains(p)) << j;
            }
            let r2 = g.r2;
            let mut blocked = [false; GROUP];
            let near = &self.gathered.points[..self.gathered.len];
            if g.any_periodic {
                for q in near {
                    for j in 0..GROUP {
                        blocked[j] |= g.dist2(&cand[j], q) < r2;
                    }
                }
            } else {
                for q in near {
                    for j in 0..GROUP {
                        blocked[j] |= euclid2(&cand[j], q) < r2;
                    }
                }
            }
            let mut unblocked = (1u32 << m) - 1;
            for j in 0..m {
                unblocked &= !(u32::from(blocked[j]) << j);
            }
            // The first free candidate inside: in `fast`, or else by the domain's own test.
            let mut taken = None;
            let mut rest = unblocked;
            while rest != 0 {
                let j = rest.trailing_zeros() as usize;
                if fast & (1 << j) != 0 || area.inside_slow(&cand[j]) {
                    taken = Some(j);
                    break;
                }
                rest &= rest - 1;
            }
            if let Some(j) = taken {
                if surface.is_none() {
                    self.shell.consume(j + 1);
                }
                self.candidates += j as u64 + 1;
                return Some(cand[j]);
            }
            if surface.is_none() {
                self.shell.consume(m);
            }
            self.candidates += m as u64;
            left -= m;
        }
        None
    }
}

/// The uniform run under the one growth driver: a tile's growth that runs dry is restarted
/// by darts into the tile, until [`Area::reseed`] in a row fail (0, never, in a
/// whole-domain run).
impl<const N: usize> Grow for Samples<N> {
    type Error = core::convert::Infallible;

    #[inline]
    fn algorithm(&self) -> Algorithm {
        self.growth.rule.algorithm
    }

    #[inline]
    fn k(&self) -> usize {
        self.growth.rule.k
    }

    #[inline]
    fn parent_turn(&mut self) -> core::result::Result<Option<usize>, Self::Error> {
        let found = self.growth.grow(&self.store, &self.area);
        Ok(found.map(|p| self.insert(p)))
    }

    #[inline]
    fn throw_darts(&mut self, limit: usize) -> core::result::Result<Option<usize>, Self::Error> {
        Ok(self.darts(limit))
    }

    #[inline]
    fn reseed_fails(&self) -> usize {
        self.area.reseed
    }

    #[inline]
    fn fill_gap(&mut self) -> core::result::Result<Option<usize>, Self::Error> {
        let found = self.fill.next(
            &self.store,
            &self.area,
            &mut self.growth.rng,
            &mut self.growth.candidates,
        );
        self.growth.parent = None;
        Ok(found.map(|p| self.insert(p)))
    }

    fn progress(&self) -> Progress {
        Samples::progress(self)
    }

    #[inline]
    fn advance(&mut self) -> core::result::Result<bool, Self::Error> {
        Ok(self.next_index().is_some())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Sampler;

    /// Runs a sampler with the gathered, grouped test on or off.
    fn run<const N: usize>(s: &Sampler<N>, gather: bool) -> (Vec<[f64; N]>, u64) {
        let mut run = Samples::start(s).expect("valid");
        run.growth.gathered.on = gather;
        while run.advance() {}
        let candidates = run.candidates();
        (run.into_points(), candidates)
    }

    #[test]
    fn grouped_candidates_match_one_by_one() {
        // The grouped path must take exactly the candidate the one-by-one walk takes, so the
        // same seed gives bit-identical points and candidate counts both ways.
        let cases: Vec<Sampler<2>> = vec![
            Sampler::new(0.02),
            Sampler::new(0.02).with_periodic(true),
            Sampler::new(0.03).with_ball([0.5, -0.25], 0.6),
            Sampler::new(0.02).with_algorithm(Algorithm::Surface),
            Sampler::new(0.02).with_algorithm(Algorithm::Maximal),
            Sampler::new(0.05).with_box([-3.0, 10.0], [2.0, 10.5]),
            Sampler::new(0.3).with_periodic(true),
            Sampler::new(0.01).with_box([0.0, 0.0], [1.0, 0.004]),
            Sampler::new(0.04).with_k(5),
            Sampler::new(0.04)
                .with_k(9)
                .with_periodic_axes([true, false]),
        ];
        for (i, s) in cases.iter().enumerate() {
            for seed in 0..3 {
                let s = s.clone().with_seed(seed);
                let (a, ca) = run(&s, true);
                let (b, cb) = run(&s, false);
                assert!(a.len() > 1, "case {i}: {} samples", a.len());
                assert_eq!(ca, cb, "case {i} seed {seed}: candidate counts differ");
                assert!(
                    a.iter()
                        .zip(&b)
                        .all(|(p, q)| p.map(f64::to_bits) == q.map(f64::to_bits))
                        && a.len() == b.len(),
                    "case {i} seed {seed}: points differ"
                );
            }
        }
    }

    /// Whether the test that tries remembered blockers first gives the grid's answer for
    /// probes around each sample of a finished run (so the blockers are often hit), with
    /// and without periodic axes; the number of probes blocked.
    fn recent_matches_grid<const N: usize>(s: &Sampler<N>) -> usize {
        let mut run = Samples::start(s).expect("valid");
        while run.advance() {}
        let points = run.points().to_vec();
        let mut rng = poisson_geom::rng::Rng::new(7);
        let mut blocked = 0;
        for p in &points {
            for _ in 0..12 {
                let v = run.growth.shell.offset(&mut run.growth.rng);
                let mut q = *p;
                for i in 0..N {
                    q[i] += v[i] * (0.5 + rng.next_f64());
                }
                run.store.geom.wrap(&mut q);
                let want = run.store.conflicts(&q);
                let recent = run.store.conflicts_recent(&q, &mut run.growth.recent);
                assert_eq!(recent, want, "probe {q:?}");
                blocked += usize::from(want);
            }
        }
        blocked
    }

    #[test]
    fn remembered_blockers_give_the_grids_answer() {
        let cases = [
            recent_matches_grid(&Sampler::<1>::new(0.01).with_seed(1)),
            recent_matches_grid(&Sampler::<2>::new(0.03).with_k(5).with_periodic(true)),
            recent_matches_grid(&Sampler::<3>::new(0.08).with_seed(2)),
            recent_matches_grid(&Sampler::<3>::new(0.08).with_periodic(true)),
            recent_matches_grid(&Sampler::<3>::new(0.3).with_periodic_axes([true, false, true])),
            recent_matches_grid(&Sampler::<3>::new(0.1).with_ball([0.0; 3], 0.7)),
            recent_matches_grid(&Sampler::<4>::new(0.2).with_periodic(true)),
        ];
        assert!(
            cases.iter().all(|&n| n > 0),
            "blocked probes per case: {cases:?}"
        );
    }
}
