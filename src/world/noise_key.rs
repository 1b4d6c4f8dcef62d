//! Noise keys: the number a noisy world draws one execution's noise from (see
//! [`World::execute_keyed`](crate::world::World::execute_keyed)). A run derives one key per
//! execution from its seed, so the noise is fresh at every execution (as explauto draws it)
//! and yet a run with the same seed repeats bit for bit. The learner's episodes and the
//! execution evaluation take their keys from separate streams, so an evaluation never
//! replays the noise an episode saw.

/// Tag of the learner's stream of keys, one per episode.
const EPISODE_STREAM: u64 = 0x6570_6973_6f64_6573;
/// Tag of the execution evaluation's stream of keys, one per evaluation and point.
const EVALUATION_STREAM: u64 = 0x6576_616c_7561_7465;

/// The key of the execution of episode `episode` (its number in memory) in a run seeded
/// with `seed`.
pub fn episode_noise_key(seed: u64, episode: usize) -> u64 {
    mix(&[EPISODE_STREAM, seed, episode as u64])
}

/// The key of the execution of benchmark point `point` (its index in the benchmark) by
/// the execution evaluation made after `episode` episodes of a run seeded with `seed`.
pub fn evaluation_noise_key(seed: u64, episode: usize, point: usize) -> u64 {
    mix(&[EVALUATION_STREAM, seed, episode as u64, point as u64])
}

/// splitmix64 chained over `parts`: each step is a bijection of the state, so keys that
/// differ in one part differ (up to 64-bit coincidences elsewhere).
pub(crate) fn mix(parts: &[u64]) -> u64 {
    parts.iter().fold(0, |state, part| splitmix64(state ^ part))
}

/// One step of splitmix64: a well-mixed 64-bit hash of `x`.
pub(crate) fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    use super::*;

    #[test]
    fn keys_are_pure_functions_of_their_parts() {
        assert_eq!(episode_noise_key(7, 12), episode_noise_key(7, 12));
        assert_eq!(
            evaluation_noise_key(7, 1000, 3),
            evaluation_noise_key(7, 1000, 3)
        );
        // splitmix64's first output from 0 (the published reference value).
        assert_eq!(splitmix64(0), 0xe220_a839_7b1d_cdaf);
    }

    #[test]
    fn keys_differ_across_seeds_episodes_points_and_streams() {
        let mut keys = BTreeSet::new();
        for seed in 0..4 {
            for episode in 0..50 {
                assert!(keys.insert(episode_noise_key(seed, episode)));
                for point in 0..20 {
                    assert!(keys.insert(evaluation_noise_key(seed, episode, point)));
                }
            }
        }
        assert_eq!(keys.len(), 4 * 50 * 21);
    }
}
