//! How every random stream of a run derives from its seed, in one place below both the
//! simulator (`cosim`: start offsets, solver seeds) and the optimizer (`optim`: swarms, moves,
//! evaluation seeds), so neither depends on the other for it.
//!
//! Nothing random comes from a generator that lives across iterations: every stream is ChaCha8
//! keyed by [`mix`] of (run seed, purpose, index, ...). So a checkpoint needs no RNG state, a
//! resumed run draws exactly the numbers the uninterrupted one drew, and no number depends on
//! which worker thread drew it.
//!
//! Both [`mix`] and ChaCha8 (from `rand_chacha`) are fixed algorithms, so recorded results stay
//! reproducible across crate versions (unlike `StdRng`, whose algorithm may change).

#![warn(missing_docs)]

pub use rand_chacha::rand_core::RngCore;
use rand_chacha::rand_core::SeedableRng;
pub use rand_chacha::ChaCha8Rng;

/// One round of SplitMix64's output function: a bijection of `u64` with good avalanche.
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Hashes a sequence of words into one seed. Order matters (`[a, b]` and `[b, a]` differ) and
/// the length is absorbed, so `[a]` and `[a, 0]` differ too. Stable: never change it, recorded
/// runs depend on it.
pub fn mix(words: &[u64]) -> u64 {
    let mut h = splitmix64(words.len() as u64);
    for &w in words {
        h = splitmix64(h ^ w);
    }
    h
}

/// A ChaCha8 generator keyed by [`mix`]`(words)`.
pub fn rng(words: &[u64]) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(mix(words))
}

/// A uniform number in `[0, 1)` from the top 53 bits of one `u64` (written here rather than
/// taken from a distribution crate, so that it can never change under us).
pub fn unit(rng: &mut impl RngCore) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal number (Box-Muller from two [`unit()`] draws; the cosine branch only, so
/// each call consumes exactly two `u64`s and the stream stays easy to reason about).
pub fn normal(rng: &mut impl RngCore) -> f64 {
    // 1 - u is in (0, 1], so the logarithm is finite.
    let radius = (-2.0 * (1.0 - unit(rng)).ln()).sqrt();
    radius * (2.0 * std::f64::consts::PI * unit(rng)).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mix_separates_order_and_length() {
        assert_ne!(mix(&[1, 2]), mix(&[2, 1]));
        assert_ne!(mix(&[1]), mix(&[1, 0]));
        assert_eq!(mix(&[7, 8, 9]), mix(&[7, 8, 9]));
    }

    #[test]
    fn unit_is_in_half_open_interval_and_roughly_uniform() {
        let mut r = rng(&[42]);
        let n = 20_000;
        let xs: Vec<f64> = (0..n).map(|_| unit(&mut r)).collect();
        assert!(xs.iter().all(|&x| (0.0..1.0).contains(&x)));
        let mean = xs.iter().sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 0.01, "mean {mean}");
    }

    #[test]
    fn normal_has_zero_mean_and_unit_variance() {
        let mut r = rng(&[7]);
        let n = 40_000;
        let xs: Vec<f64> = (0..n).map(|_| normal(&mut r)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.02, "mean {mean}");
        assert!((var - 1.0).abs() < 0.03, "variance {var}");
        // Tails: about 4.6 % of a normal lies beyond 2 standard deviations.
        let tail = xs.iter().filter(|x| x.abs() > 2.0).count() as f64 / n as f64;
        assert!((tail - 0.0455).abs() < 0.005, "tail {tail}");
    }
}
