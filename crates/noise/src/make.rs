//! Making masks on the CPU: one, or several side by side.

use crate::error::Result;
use crate::mask::Mask;
use crate::plan::Plan;
use crate::rank;
use crate::settings::Settings;

/// Makes the mask `settings` describes. `threads` (at least 1) only changes the time: the
/// ranks are the same on any count.
///
/// # Errors
/// None beyond those of building `settings`; the result keeps the signature of the other
/// front-end calls.
pub fn generate(settings: &Settings, threads: usize) -> Result<Mask> {
    let plan = Plan::new(settings);
    let (removed, added) = rank::void_and_cluster(&plan, threads.max(1));
    plan.ranks(&removed, &added)
}

/// `channels` independent masks (seeds `seed`, `seed + 1`, ...), made side by side on up to
/// `threads` threads; the same masks on any count.
///
/// # Errors
/// As [`generate`].
pub fn generate_channels(
    settings: &Settings,
    channels: usize,
    threads: usize,
) -> Result<Vec<Mask>> {
    let threads = threads.max(1);
    let each =
        |c: usize, t: usize| generate(&settings.with_seed(settings.seed.wrapping_add(c as u64)), t);
    if threads == 1 || channels <= 1 {
        return (0..channels).map(|c| each(c, threads)).collect();
    }
    let mut out: Vec<Option<Result<Mask>>> = vec![None; channels];
    std::thread::scope(|s| {
        for group in out.chunks_mut(channels.div_ceil(threads)).enumerate() {
            let (g, slots) = group;
            let first = g * channels.div_ceil(threads);
            s.spawn(move || {
                for (j, slot) in slots.iter_mut().enumerate() {
                    *slot = Some(each(first + j, 1));
                }
            });
        }
    });
    out.into_iter()
        .map(|m| m.expect("every channel is made"))
        .collect()
}
