//! The seeds of a surface run's generators.

/// The seed of chunk `chunk`'s generator: the SplitMix64 finaliser of the run's seed mixed
/// with the chunk number, so neighbouring chunks' streams are unrelated.
pub(super) fn chunk_seed(seed: u64, chunk: u64) -> u64 {
    let mut z = seed ^ chunk.wrapping_add(1).wrapping_mul(0xD1B5_4A32_D192_ED03);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
