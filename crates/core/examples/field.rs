//! The variable-radius benchmark of the density issue, in one run: time per sample of a
//! linear gradient field from `R_MIN` to `R_MAX` over the unit square against uniform Bridson
//! at `R_MIN`, both on one thread, medians of `REPS` seeds.
//! `cargo run --release -p poisson-core --example field -- [R_MIN R_MAX REPS]` (defaults
//! 0.002 0.02 5). Prints the sample counts, ns per sample, the ratio, and the peak of the
//! resident set afterwards (`VmHWM`, Linux).
use poisson_core::{Aabb, Sampler, field::LinearGradient, field::RadiusMap};
use std::time::Instant;

/// Median and minimum.
fn median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v[v.len() / 2], v[0])
}

fn main() {
    let arg = |i: usize, d: f64| {
        std::env::args()
            .nth(i)
            .and_then(|s| s.parse().ok())
            .unwrap_or(d)
    };
    let (r_min, r_max, reps) = (arg(1, 0.002), arg(2, 0.02), arg(3, 5.0) as u64);
    let (mut uniform, mut field) = (Vec::new(), Vec::new());
    let (mut nu, mut nf) = (0, 0);
    let mut cands = 0;
    let only_field = std::env::var_os("ONLY_FIELD").is_some();
    for seed in 0..reps.max(1) {
        let t = Instant::now();
        if only_field {
            uniform.push(1.0);
        } else {
            let pts = Sampler::<2>::new(r_min)
                .with_seed(seed)
                .with_threads(1)
                .generate()
                .expect("uniform run");
            uniform.push(t.elapsed().as_secs_f64() * 1e9 / pts.len() as f64);
            nu = pts.len();
        }
        let g =
            LinearGradient::along(0, &Aabb::UNIT, RadiusMap::new(r_min, r_max)).expect("gradient");
        let t = Instant::now();
        let pts = Sampler::<2>::new(r_min)
            .with_seed(seed)
            .with_radius_field(g, r_min, r_max)
            .generate_with(|p| cands = p.candidates, None)
            .expect("field run");
        field.push(t.elapsed().as_secs_f64() * 1e9 / pts.len() as f64);
        nf = pts.len();
    }
    let ((u, u_min), (f, f_min)) = (median(uniform), median(field));
    let hwm = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM"))
                .map(|l| l.trim_start_matches("VmHWM:").trim().to_string())
        })
        .unwrap_or_else(|| "?".into());
    println!(
        "uniform r {r_min}: {nu} samples, {u:.0} ns/sample (min {u_min:.0}); gradient \
         {r_min}..{r_max}: {nf} samples, {f:.0} ns/sample (min {f_min:.0}), {:.1} \
         candidates/sample; ratio of medians {:.2} (of minima {:.2}); peak RSS {hwm}",
        cands as f64 / nf as f64,
        f / u,
        f_min / u_min
    );
}
