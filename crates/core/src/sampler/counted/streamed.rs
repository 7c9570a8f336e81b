//! A large count that streams ([`RunKind::CountStream`]): the
//! radius is searched on tiled runs that only count their samples (nothing is kept), then
//! the run at the radius found is made once more, bit for bit the same, and each tile trims
//! its share of the surplus by weighted sample elimination (Yuksel 2015) among its own
//! samples before it is handed on. Memory is the tiled run's band of rows, whatever the
//! count; the count is hit exactly.

use super::super::{Progress, RunKind, Sampler};
use crate::eliminate::{Space, eliminate};
use crate::limits::STREAM_COUNT_FROM;
use poisson_geom::domain::Aabb;
use poisson_geom::error::{Error, Result};
use std::sync::atomic::AtomicBool;

/// A streamed count's runs aim this far above the count: each tile trims about this share.
const OVERSHOOT: f64 = 0.01;
/// The largest surplus a streamed count's run may have, as a fraction of the count.
const ACCEPT: f64 = 0.025;
/// Counting runs at most before the closest count above is taken.
const MAX_RUNS: usize = 12;

impl<const N: usize> Sampler<N> {
    /// Whether `s`'s count streams: a count of [`STREAM_COUNT_FROM`] or more with nothing else
    /// wrapped (no progressive order, per-axis radii, initial points or radius field), whose run
    /// at the first radius tried is tiled.
    pub(in crate::sampler) fn count_streams(&self) -> bool {
        let Some(n) = self.count else {
            return false;
        };
        if n < STREAM_COUNT_FROM
            || self.progressive
            || self.axis_radii.is_some()
            || self.initial.is_some()
            || self.field.is_some()
        {
            return false;
        }
        let mut plain = self.plain();
        plain.radius = self.count_guess(n, OVERSHOOT).0;
        matches!(plain.run_kind(), Ok(RunKind::Tiled))
    }

    /// The streamed count of `n` samples (see the module): hands them to `sink` tile by tile;
    /// returns how many, the radius they keep and the runs made.
    ///
    /// # Errors
    /// A count below 1, a radius that cannot run ([`Error::Parameter`], `count`), `sink`'s
    /// errors and [`Error::Cancelled`].
    pub(in crate::sampler) fn stream_count(
        &self,
        n: usize,
        sink: &mut dyn FnMut(&[[f64; N]]) -> Result<()>,
        progress: &mut dyn FnMut(&Progress),
        cancel: Option<&AtomicBool>,
    ) -> Result<(usize, f64, usize)> {
        if n == 0 {
            return Err(Error::parameter_error("count", "must be at least 1, got 0"));
        }
        let (mut r, volume) = self.count_guess(n, OVERSHOOT);
        let goal = n as f64 * (1.0 + OVERSHOOT);
        let upto = (n as f64 * (1.0 + ACCEPT)).ceil() as usize;
        let at = |r: f64| {
            let mut p = self.plain();
            p.radius = r;
            p
        };
        // The largest radius known to give at least n (with its count), the smallest known to
        // give fewer.
        let (mut enough, mut short): (Option<(f64, usize)>, Option<f64>) = (None, None);
        let mut runs = 0;
        let (r, c) = loop {
            let mut c = 0usize;
            at(r)
                .stream_with(
                    |tile| {
                        c += tile.len();
                        Ok(())
                    },
                    &mut *progress,
                    cancel,
                )
                .map_err(|e| cannot_run(e, n, r))?;
            runs += 1;
            if c >= n {
                if c <= upto {
                    break (r, c);
                }
                enough = Some(enough.map_or((r, c), |e| if r > e.0 { (r, c) } else { e }));
            } else {
                short = Some(short.map_or(r, |e: f64| e.min(r)));
            }
            // The count goes as r^-N: aim at the goal, inside the bracket known.
            let f = libm::pow(c.max(1) as f64 / goal, 1.0 / N as f64).clamp(0.5, 2.0);
            let mut next = r * f;
            if let (Some((a, _)), Some(b)) = (enough, short) {
                if b / a - 1.0 < 1e-9 {
                    break (a, enough.map_or(0, |e| e.1));
                }
                if !(next > a && next < b) {
                    next = (a * b).sqrt();
                }
            }
            if runs >= MAX_RUNS {
                match enough {
                    Some(e) => break e,
                    None => {
                        return Err(Error::parameter_error(
                            "count",
                            format!("no radius found for {n} samples in {runs} runs"),
                        ));
                    }
                }
            }
            r = next;
        };
        // The final run, the same as the counting run at r: each tile drops its share of the
        // surplus, so the shares sum to it exactly.
        let surplus = (c - n) as u128;
        let total = c as u128;
        let per_sample = volume / c as f64;
        let (mut seen, mut handed) = (0u128, 0usize);
        at(r)
            .stream_with(
                |tile| {
                    let after = seen + tile.len() as u128;
                    let drop = (after * surplus / total - seen * surplus / total) as usize;
                    seen = after;
                    if drop == 0 {
                        handed += tile.len();
                        return sink(tile);
                    }
                    let kept = trim(tile, drop, per_sample);
                    handed += kept.len();
                    sink(&kept)
                },
                &mut *progress,
                cancel,
            )
            .map_err(|e| cannot_run(e, n, r))?;
        debug_assert_eq!(seen, total, "the final run repeats the counting run");
        Ok((handed, r, runs + 1))
    }
}

/// `tile` less its `drop` most crowded samples (weighted sample elimination among the
/// tile's own samples, each standing for `per_sample` of the domain's volume).
fn trim<const N: usize>(tile: &[[f64; N]], drop: usize, per_sample: f64) -> Vec<[f64; N]> {
    let b = crate::packing::bounding_box(tile.as_flattened(), N);
    let bounds = Aabb {
        min: core::array::from_fn(|i| b[i].0),
        max: core::array::from_fn(|i| b[i].1.next_up()),
    };
    let mut alive = vec![true; tile.len()];
    let volume = per_sample * tile.len() as f64;
    let keep = tile.len() - drop.min(tile.len());
    let space = Space {
        bounds,
        periodic: [false; N],
        volume,
        threads: 1,
    };
    eliminate(tile, &mut alive, &space, keep, 0);
    tile.iter()
        .zip(&alive)
        .filter(|(_, a)| **a)
        .map(|(p, _)| *p)
        .collect()
}

/// A run's error under a count: the count and the radius it needed, unless cancelled or the
/// sink's own.
fn cannot_run(e: Error, n: usize, r: f64) -> Error {
    match e {
        Error::Parameter { .. } | Error::OverBudget { .. } | Error::EmptyDomain { .. } => {
            Error::parameter_error(
                "count",
                format!("{n} samples need a radius near {r:e}, which cannot run here: {e}"),
            )
        }
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use crate::sampler::Sampler;

    /// The streamed count hits the count exactly, keeps the radius, repeats itself, and is
    /// the same on 1 and 3 threads; small counts here (the threshold is for the public path).
    #[test]
    fn a_streamed_count_is_exact_and_the_same_on_every_thread_count() {
        for (n, periodic) in [(20_000usize, false), (9_999, true)] {
            let s = Sampler::<2>::new(0.1)
                .with_tile_size(300)
                .with_periodic(periodic)
                .with_seed(3);
            let run = |threads: usize| {
                let mut pts = Vec::new();
                let mut calls = 0;
                let got = s
                    .clone()
                    .with_threads(threads)
                    .stream_count(
                        n,
                        &mut |t| {
                            calls += 1;
                            pts.extend_from_slice(t);
                            Ok(())
                        },
                        &mut |_| {},
                        None,
                    )
                    .unwrap();
                (pts, got, calls)
            };
            let (pts, got, calls) = run(1);
            assert_eq!(pts.len(), n);
            assert_eq!(got.0, n);
            assert!(calls > 10, "{calls} tiles");
            let (three, got3, _) = run(3);
            assert!(pts == three, "1 and 3 threads differ");
            assert_eq!(got, got3);
            let r = got.1;
            let mut sorted = pts.clone();
            sorted.sort_by(|a, b| a[0].total_cmp(&b[0]));
            for (i, a) in sorted.iter().enumerate() {
                for b in &sorted[i + 1..] {
                    if b[0] - a[0] >= r {
                        break;
                    }
                    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
                    let d2 = dx * dx + dy * dy;
                    assert!(d2 >= r * r, "{a:?} {b:?} closer than {r}");
                }
            }
        }
    }
}
