//! A seeded Gaussian noise source that gives the same numbers on every
//! machine (method §11).

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

/// Standard normal samples from a seed, identical on every platform.
///
/// The uniform stream is ChaCha8 seeded with `seed_from_u64` (the stream
/// `rand_chacha` documents as portable: the same on every target and
/// endianness). Pairs of normals come from Marsaglia's polar method: draw
/// u, v uniform in (−1, 1) until s = u² + v² lies in (0, 1), then
/// u·√(−2 ln s / s) and v·√(−2 ln s / s) are independent N(0, 1). The
/// logarithm is the pure-Rust `libm` one (soft-float code, no platform maths
/// library and no fused multiply–add), and the square root is correctly
/// rounded by IEEE 754, so a seed gives bit-identical noise everywhere; a
/// generator calling the platform's `ln`/`exp` could differ in the last bit
/// between C libraries.
///
/// The second sample of each pair is kept for the next call.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GaussianNoise {
    rng: ChaCha8Rng,
    spare: Option<u64>,
}

impl GaussianNoise {
    /// The source for `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            spare: None,
        }
    }

    /// A uniform sample in [−1, 1): 53 random bits, exactly representable.
    fn symmetric_uniform(&mut self) -> f64 {
        let unit = (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        2.0 * unit - 1.0
    }

    /// The next N(0, 1) sample.
    pub fn next_standard_normal(&mut self) -> f64 {
        if let Some(bits) = self.spare.take() {
            return f64::from_bits(bits);
        }
        loop {
            let u = self.symmetric_uniform();
            let v = self.symmetric_uniform();
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let m = libm::sqrt(-2.0 * libm::log(s) / s);
                // Kept as bits so that the type stays `Eq` (it is compared
                // in tests of determinism).
                self.spare = Some((v * m).to_bits());
                return u * m;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream_and_unit_moments() {
        let mut a = GaussianNoise::new(7);
        let mut b = GaussianNoise::new(7);
        let n = 200_000;
        let (mut sum, mut sq) = (0.0, 0.0);
        for _ in 0..n {
            let x = a.next_standard_normal();
            assert_eq!(x.to_bits(), b.next_standard_normal().to_bits());
            sum += x;
            sq += x * x;
        }
        let mean = sum / n as f64;
        let var = sq / n as f64 - mean * mean;
        // Standard errors: 1/sqrt(n) = 2.2e-3 for the mean, sqrt(2/n) = 3.2e-3 for the variance.
        assert!(mean.abs() < 1e-2, "{mean}");
        assert!((var - 1.0).abs() < 1.5e-2, "{var}");
        assert_ne!(
            GaussianNoise::new(8).next_standard_normal(),
            GaussianNoise::new(7).next_standard_normal()
        );
    }

    #[test]
    fn the_stream_is_pinned() {
        // The first values for seed 0: a change of generator, seeding or
        // transform changes every noisy run, and must be deliberate.
        let mut g = GaussianNoise::new(0);
        let first: Vec<u64> = (0..4).map(|_| g.next_standard_normal().to_bits()).collect();
        assert_eq!(first, PINNED);
    }

    // As written by this implementation when it was introduced (≈ 1.8293, −0.2982, 0.1543, −0.3408).
    const PINNED: [u64; 4] = [
        4610917216754080763,
        13822414932015080010,
        4594726829371073393,
        13823182264554489783,
    ];
}
