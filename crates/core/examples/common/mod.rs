//! What the timing examples share: a set's hash, a median, arguments, the peak resident
//! memory, and the 1-against-2-threads timing of issue 30's figures.
#![allow(dead_code, reason = "each example uses a part")]

/// FNV-1a over the bits of every coordinate: two builds' sets compare by it.
pub fn hash<const N: usize>(points: &[[f64; N]]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for x in points.iter().flatten() {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3);
        }
    }
    h
}

/// The median of a few timings.
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Command-line argument `i` parsed, or `default`.
pub fn arg<T: std::str::FromStr>(i: usize, default: T) -> T {
    std::env::args()
        .nth(i)
        .and_then(|a| a.parse().ok())
        .unwrap_or(default)
}

/// The process's peak resident memory (`VmHWM`, Linux) in MiB; NaN where it is not known.
pub fn peak_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

/// A run timed on 1 and on 2 threads.
pub struct Timed {
    /// Median seconds on 1 and on 2 threads.
    pub one: f64,
    pub two: f64,
    /// The last set of each.
    pub sets: [Vec<[f64; 2]>; 2],
}

impl Timed {
    /// `run(threads)` on 1 and on 2 threads, alternated `reps` times.
    pub fn of(reps: usize, mut run: impl FnMut(usize) -> Vec<[f64; 2]>) -> Self {
        let mut times = [Vec::new(), Vec::new()];
        let mut sets = [Vec::new(), Vec::new()];
        for _ in 0..reps.max(1) {
            for (k, threads) in [1usize, 2].into_iter().enumerate() {
                let t = std::time::Instant::now();
                sets[k] = run(threads);
                times[k].push(t.elapsed().as_secs_f64());
            }
        }
        let [a, b] = times;
        Self {
            one: median(a),
            two: median(b),
            sets,
        }
    }

    /// The figure's line: times, speed-up and whether the two sets' hashes agree.
    pub fn line(&self) -> String {
        let (a, b) = (hash(&self.sets[0]), hash(&self.sets[1]));
        format!(
            "{} samples; 1 thread {:.3} s, 2 threads {:.3} s, speed-up {:.2} (2 cores); \
             hashes {a:016x} {b:016x} ({})",
            self.sets[0].len(),
            self.one,
            self.two,
            self.one / self.two,
            if a == b { "equal" } else { "DIFFER" }
        )
    }
}
