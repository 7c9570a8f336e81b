//! The relaxation study's charts (`relax.png`) and its section of `summary.md`: the low band,
//! rho and the effective Nyquist frequency against the time a set takes, one series per
//! sampler, each dot noted with its k or its iteration count.

use super::{Point, add_apart, degenerate, note};
use poisson_plot::chart::{Chart, Mark, Scale};
use std::fmt::Write as _;

/// Milliseconds a set took (the median time per sample times the median count).
fn ms(p: &Point) -> f64 {
    p.ns_per_sample * p.samples * 1e-6
}

/// The samplers in the order met.
fn samplers(points: &[Point]) -> Vec<&'static str> {
    let mut names: Vec<&'static str> = Vec::new();
    for p in points {
        if !names.contains(&p.algorithm) {
            names.push(p.algorithm);
        }
    }
    names
}

/// A chart's title, y label, y scale and the measure it draws.
type Axis = (&'static str, &'static str, Scale, fn(&Point) -> f64);

/// Three charts: the low band (log), rho and the effective Nyquist frequency, each against
/// milliseconds per set (log).
pub(super) fn charts(points: &[Point]) -> Vec<Chart> {
    let axes: [Axis; 3] = [
        (
            "2D: low band against time (lower is bluer)",
            "low band (white noise 1)",
            Scale::Log,
            |p| p.low_band,
        ),
        ("2D: rho against time", "rho", Scale::Linear, |p| p.rho),
        (
            "2D: effective Nyquist against time",
            "effective Nyquist (sqrt N)",
            Scale::Linear,
            |p| p.effective_nyquist,
        ),
    ];
    let mut out = Vec::new();
    let degenerate = degenerate(points);
    for (title, y, scale, value) in axes {
        let mut c = Chart::new(title, "ms per set", y, Scale::Log, scale);
        for name in samplers(points) {
            let mut pts: Vec<&Point> = points
                .iter()
                .filter(|p| p.algorithm == name && !degenerate(p))
                .collect();
            pts.sort_by(|a, b| ms(a).total_cmp(&ms(b)));
            let mark = if pts.len() > 1 {
                Mark::LineDots
            } else {
                Mark::Dots
            };
            c.add_noted(
                name,
                pts.iter().map(|p| (ms(p), value(p))).collect(),
                pts.iter().map(|p| note(p)).collect(),
                mark,
            );
        }
        add_apart(&mut c, points.iter().filter(|p| degenerate(p)), |p| {
            (ms(p), value(p))
        });
        out.push(c);
    }
    out
}

/// The study's section of the summary (nothing when it did not run).
pub(super) fn section(s: &mut String, points: &[Point]) {
    let Some(first) = points.first() else {
        return;
    };
    let _ = writeln!(
        s,
        "\n## Relaxation: the best samplers' accuracy against time (2D, r = {})\n",
        first.radius
    );
    let _ = writeln!(
        s,
        "Bridson's sets at each k, the maximal and phases sets, and Bridson's k = 30 set \
         relaxed to Gaussian blue noise keeping the radius (`gbn`, its time includes Bridson's), \
         all in the unit square. The low band is the radial power's mean over 0 < f < 0.4 \
         sqrt(N) and the effective Nyquist frequency is where the power first reaches 0.1 \
         (in units of sqrt(N)), by the PSA analysis of Hann-windowed crops.\n"
    );
    let _ = writeln!(s, "![relaxation](relax.png)\n");
    let _ = writeln!(
        s,
        "| sampler | k or iterations | samples | ms per set | rho | low band | effective Nyquist | violations |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    for p in points {
        let _ = writeln!(
            s,
            "| {} | {} | {:.0} | {:.1} | {:.4} | {:.3e} | {:.3} | {} |",
            p.algorithm,
            note(p),
            p.samples,
            ms(p),
            p.rho,
            p.low_band,
            p.effective_nyquist,
            p.violations
        );
    }
}
