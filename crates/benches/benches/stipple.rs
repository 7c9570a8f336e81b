//! Stippling: the seconds of `poisson_relax::stipple` (median of three runs) and the capacity
//! deviation it reaches, for each count, on one picture.
//!
//! `cargo bench -p poisson-benches --bench stipple -- [PICTURE] [N ...] [--threads T]`;
//! default picture `assets/images/sphere.png`, N = 20,000 and 100,000, the machine's threads.
//! The figures are on scikit-image's astronaut scaled to 1024 x 1024
//! (docs/plotting.md says how it is made).

use poisson_relax::stipple::{Stipple, stipple};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let mut picture = format!(
        "{}/../../assets/images/sphere.png",
        env!("CARGO_MANIFEST_DIR")
    );
    let (mut counts, mut threads) = (Vec::new(), 0);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--threads" => threads = it.next().expect("a value").parse().expect("a count"),
            n => match n.parse::<usize>() {
                Ok(n) => counts.push(n),
                Err(_) => picture = n.to_string(),
            },
        }
    }
    if counts.is_empty() {
        counts = vec![20_000, 100_000];
    }
    let bytes = std::fs::read(&picture).expect("the picture");
    let luma = poisson_io::read_picture(&bytes).expect("a picture");
    let (w, h) = (luma.width() as f64, luma.height() as f64);
    let bounds = [(0.0, w / w.max(h)), (0.0, h / w.max(h))];
    println!("{picture}: {}x{}", luma.width(), luma.height());
    println!("| N | seconds (median of 3) | runs | deviation start -> end |");
    println!("|---|---|---|---|");
    for n in counts {
        let mut opts = Stipple::new(n);
        opts.threads = threads;
        let mut times = Vec::new();
        let mut got = None;
        for _ in 0..3 {
            let t = Instant::now();
            got = Some(stipple(&luma, bounds, &opts).expect("stipples"));
            times.push(t.elapsed().as_secs_f64());
        }
        let runs: Vec<String> = times.iter().map(|t| format!("{t:.2}")).collect();
        times.sort_by(f64::total_cmp);
        let d = got.expect("three runs").deviation;
        println!(
            "| {n} | {:.2} | {} | {:.4} -> {:.4} |",
            times[1],
            runs.join(", "),
            d[0],
            d[d.len() - 1]
        );
    }
}
