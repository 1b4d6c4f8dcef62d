//! Which policy sizes the inverse model chooses over the benchmark (SPEC 2.7, the paper's
//! Fig. 7): the evidence that SGIM-PB learns to use longer policies only for the outcomes
//! that need them (one primitive for a touch, several to move both objects).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::eval::benchmark::Benchmark;
use crate::learner::memory::Memory;
use crate::math::Real;

/// The share of a space's benchmark points for which L chooses a policy of one size.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolicySizeShare {
    /// Index of the outcome space.
    pub space: usize,
    /// Number of primitives of the chosen policy.
    pub size: usize,
    /// Share of the space's benchmark points, in `(0, 1]`.
    pub share: Real,
}

/// For each space of `spaces_of_interest` (in the order given), the share of its benchmark
/// points for which the inverse model L chooses a policy of each size, sizes ascending and
/// only those that occur; the shares of one space sum to 1. A space never reached, with no
/// benchmark point, or not a space of the memory contributes nothing; benchmark points that
/// do not fit their space are left out.
pub fn policy_size_shares(
    memory: &Memory,
    benchmark: &Benchmark,
    spaces_of_interest: &[usize],
) -> Vec<PolicySizeShare> {
    let spaces = memory.spaces();
    let mut shares = Vec::new();
    for &space in spaces_of_interest {
        let mut counts: BTreeMap<usize, usize> = BTreeMap::new();
        let points = benchmark
            .points
            .iter()
            .filter(|point| point.space == space && point.fits(spaces));
        for point in points {
            if let Some(policy) = memory.inverse_policy(space, &point.point) {
                *counts.entry(policy.len()).or_default() += 1;
            }
        }
        let total: usize = counts.values().sum();
        shares.extend(counts.into_iter().map(|(size, count)| PolicySizeShare {
            space,
            size,
            share: count as Real / total as Real,
        }));
    }
    shares
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learner::{Episode, Strategy};
    use crate::space::OutcomeSpace;
    use crate::world::table::Table;
    use crate::world::yumi_world::yumi_spaces;
    use crate::world::{ComplexPolicy, Outcome};

    /// An episode that reached `points` with a policy of `size` primitives.
    fn episode(points: Vec<Option<Vec<Real>>>, size: usize) -> Episode {
        Episode {
            strategy: Strategy::PolicyExploration,
            goal: None,
            procedure: None,
            policy: ComplexPolicy::from_fn(size, 14, || 0.0),
            outcome: Outcome {
                points,
                cancelled: None,
                duration_s: None,
            },
            operator_made: false,
        }
    }

    #[test]
    fn shares_follow_the_inverse_models_choice() {
        let spaces = vec![
            OutcomeSpace::new("a", vec![0.0, 0.0], vec![2.0, 1.0]),
            OutcomeSpace::new("b", vec![0.0], vec![1.0]),
        ];
        // a: x = 0.25, 0.75, 1.25, 1.75 at y = 0.5.
        let benchmark = Benchmark::grids(&spaces, &[vec![4, 1], vec![3]]).unwrap();
        let mut memory = Memory::new(spaces);
        memory.push(episode(vec![Some(vec![0.25, 0.5]), None], 1));
        memory.push(episode(vec![Some(vec![1.75, 0.5]), None], 5));
        // At x = 1.25: 0.354 * 1.2 = 0.424 for size 1 beats 0.177 * 1.2^5 = 0.440.
        let shares = policy_size_shares(&memory, &benchmark, &[0, 1, 7]);
        assert_eq!(
            shares,
            vec![
                PolicySizeShare {
                    space: 0,
                    size: 1,
                    share: 0.75,
                },
                PolicySizeShare {
                    space: 0,
                    size: 5,
                    share: 0.25,
                },
            ]
        );
    }

    #[test]
    fn shares_of_a_space_sum_to_one_and_sizes_ascend() {
        let spaces = yumi_spaces(&Table::default());
        let benchmark = Benchmark::yumi(&spaces).unwrap();
        let mut memory = Memory::new(spaces);
        for (number, x) in [-0.25, -0.1, 0.0, 0.1, 0.25].into_iter().enumerate() {
            let both = vec![x, 0.1, -x, -0.1];
            let sound = vec![x, -x, 0.5];
            let points = vec![Some(vec![x, 0.1]), None, None, Some(both), Some(sound)];
            memory.push(episode(points, 3 - number % 3));
        }
        memory.push(episode(
            vec![Some(vec![0.0, 0.0]), None, None, None, None],
            0,
        ));
        let shares = policy_size_shares(&memory, &benchmark, &[0, 1, 4]);
        assert!(shares.iter().all(|share| share.space != 1));
        for space in [0, 4] {
            let of_space: Vec<&PolicySizeShare> =
                shares.iter().filter(|share| share.space == space).collect();
            assert!(of_space.len() >= 2, "{of_space:?}");
            assert!(of_space.windows(2).all(|pair| pair[0].size < pair[1].size));
            let sum: Real = of_space.iter().map(|share| share.share).sum();
            assert!((sum - 1.0).abs() < 1e-12, "{sum}");
        }
        assert_eq!(
            policy_size_shares(
                &Memory::new(yumi_spaces(&Table::default())),
                &benchmark,
                &[0, 4]
            ),
            vec![]
        );
    }
}
