//! Work split over threads in fixed ranges, the results in order: the same on any thread
//! count (the phases steps, the elimination's neighbour lists), and the one reading of a
//! thread count (0: every core) for the core's threaded runs.

/// A thread count: `threads`, or every core for 0.
pub(crate) fn resolve(threads: usize) -> usize {
    match threads {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        t => t,
    }
}

/// `work(a, b)` over `0..n`, split into `threads` ranges (on the calling thread below `from`
/// items), the results in order: the same on any thread count when the ranges' work does not
/// depend on each other's.
pub(crate) fn on_threads<T: Send>(
    threads: usize,
    n: u64,
    from: u64,
    work: impl Fn(u64, u64) -> Vec<T> + Sync,
) -> Vec<T> {
    if threads <= 1 || n < from {
        return work(0, n);
    }
    let chunk = n.div_ceil(threads as u64);
    let work = &work;
    std::thread::scope(|s| {
        let parts: Vec<_> = (0..threads as u64)
            .map(|t| {
                let (a, b) = ((t * chunk).min(n), ((t + 1) * chunk).min(n));
                s.spawn(move || work(a, b))
            })
            .collect();
        parts
            .into_iter()
            .flat_map(|p| p.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .collect()
    })
}
