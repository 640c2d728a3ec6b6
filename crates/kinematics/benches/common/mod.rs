//! Shared by the benches: the fixed-seed random numbers their random poses come from.

/// A uniform sampler `(lo, hi) → [lo, hi)` from SplitMix64 seeded with `seed` (as
/// tests/common's `Rng`), so every run and machine times the same poses.
pub fn uniform(seed: u64) -> impl FnMut(f64, f64) -> f64 {
    let mut state = seed;
    move |lo, hi| {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * ((z >> 11) as f64 / (1u64 << 53) as f64)
    }
}
