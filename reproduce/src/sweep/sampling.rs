//! The values of one sample, from (seed, sample index) alone.
//!
//! Sample i of seed s reads ChaCha8 stream i under the key made of s (8
//! bytes, little-endian) and a fixed 24-byte tag; the j-th varied key takes
//! the j-th 64-bit word w of that stream, as
//! lo + (hi − lo)·u with u = ⌊w / 2¹¹⌋ · 2⁻⁵³ ∈ [0, 1). No state is shared
//! between samples, so a sample's values do not depend on which thread runs
//! it, in which order, or in which shard; and adding a key at the end of the
//! list leaves the values of the keys before it unchanged.

use super::VaryRange;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

/// The 24 bytes after the seed in the ChaCha key (a version tag: changing
/// it changes every sweep).
const KEY_TAG: &[u8; 24] = b"dobc sweep sampling v1\0\0";

/// The values of sample `index` of a sweep seeded `seed`, one per range.
pub fn draw(seed: u64, index: u64, ranges: &[VaryRange]) -> Vec<f64> {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..].copy_from_slice(KEY_TAG);
    let mut rng = ChaCha8Rng::from_seed(key);
    rng.set_stream(index);
    ranges
        .iter()
        .map(|r| {
            let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
            if r.lo == r.hi { r.lo } else { r.lo + (r.hi - r.lo) * u }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ranges() -> Vec<VaryRange> {
        vec![
            VaryRange {
                key: "a".into(),
                lo: -1.0,
                hi: 1.0,
            },
            VaryRange {
                key: "b".into(),
                lo: 0.0,
                hi: 0.4,
            },
        ]
    }

    #[test]
    fn values_lie_in_their_ranges_and_depend_on_seed_and_index() {
        let r = ranges();
        let mut seen = std::collections::HashSet::new();
        for i in 0..2000 {
            let v = draw(7, i, &r);
            assert!((-1.0..1.0).contains(&v[0]) && (0.0..0.4).contains(&v[1]), "{v:?}");
            assert!(seen.insert(v[0].to_bits()), "sample {i} repeats a value");
            assert_eq!(v, draw(7, i, &r), "same (seed, index), same values");
            assert_ne!(v, draw(8, i, &r));
        }
        // Roughly uniform: the mean of 2000 draws on [-1, 1) is within 4 sigma of 0.
        let mean: f64 = (0..2000).map(|i| draw(7, i, &r)[0]).sum::<f64>() / 2000.0;
        assert!(mean.abs() < 4.0 * (1.0f64 / 3.0 / 2000.0).sqrt(), "{mean}");
    }

    #[test]
    fn a_key_added_at_the_end_leaves_the_others_unchanged() {
        let r = ranges();
        let one = draw(3, 41, &r[..1]);
        let two = draw(3, 41, &r);
        assert_eq!(one[0], two[0]);
        let fixed = [VaryRange {
            key: "c".into(),
            lo: 0.5,
            hi: 0.5,
        }];
        assert_eq!(draw(3, 41, &fixed), vec![0.5]);
    }
}
