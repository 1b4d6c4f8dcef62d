//! Tests of the inverse model's two rules on hand-built memories, and of both against a
//! linear scan of their definitions.

use super::*;
use crate::learner::outcome_index::OutcomeIndex;
use crate::learner::{Episode, Strategy};
use crate::space::OutcomeSpace;
use crate::world::{ComplexPolicy, Outcome};

/// A memory over one space, [0, 1]^2, under `rule`.
fn memory(rule: InverseRule) -> Memory {
    let mut memory = Memory::new(vec![OutcomeSpace::new("a", vec![0.0, 0.0], vec![1.0, 1.0])]);
    memory.set_inverse_rule(rule);
    memory
}

/// Remembers an episode of `size` primitives that reached `point`; returns its number.
fn reach(memory: &mut Memory, point: [Real; 2], size: usize) -> usize {
    memory.push(Episode {
        strategy: Strategy::PolicyExploration,
        goal: None,
        procedure: None,
        policy: ComplexPolicy::from_fn(size, 1, || 0.0),
        outcome: Outcome {
            points: vec![Some(point.to_vec())],
            cancelled: None,
            duration_s: None,
        },
        operator_made: false,
    })
}

/// Normalised distance in [0, 1]^2.
fn distance(a: [Real; 2], b: [Real; 2]) -> Real {
    (((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)) / 2.0).sqrt()
}

/// Around (0.5, 0.5): nine policies of 25 primitives within 1% (perf 0.954), the tenth
/// nearest of 20 at d = 0.0141 (0.542), an eleventh of 17 at d = 0.0212 (0.471), and a
/// single primitive far away at d = 0.3 (0.36), the best of all.
fn crowded(memory: &mut Memory) -> (usize, usize, usize) {
    for i in 0..9 {
        reach(memory, [0.5 + 0.001 * (i + 1) as Real, 0.5], 25);
    }
    let tenth = reach(memory, [0.5, 0.52], 20);
    let eleventh = reach(memory, [0.5, 0.53], 17);
    let far = reach(memory, [0.8, 0.8], 1);
    (tenth, eleventh, far)
}

#[test]
fn nearest_takes_the_lowest_performance_among_the_k_nearest_entries_only() {
    let mut memory = memory(InverseRule::Nearest { k: 10 });
    let (tenth, eleventh, far) = crowded(&mut memory);
    let target = [0.5, 0.5];
    let choice = memory.inverse(0, &target).unwrap();
    assert_eq!(choice.episode, tenth);
    let expected = distance(target, [0.5, 0.52]) * GAMMA.powi(20);
    assert!((choice.performance - expected).abs() < 1e-12);
    // Both better ones lie outside the 10 nearest.
    for other in [eleventh, far] {
        let outcome = memory.episodes()[other].outcome.points[0].clone().unwrap();
        let size = memory.episodes()[other].policy.len();
        let perf = distance(target, [outcome[0], outcome[1]]) * GAMMA.powi(size as i32);
        assert!(perf < choice.performance, "episode {other}: {perf}");
    }
    // One more neighbour brings the eleventh in.
    memory.set_inverse_rule(InverseRule::Nearest { k: 11 });
    assert_eq!(memory.inverse(0, &target).unwrap().episode, eleventh);
}

#[test]
fn whole_memory_takes_the_exact_minimum_however_far() {
    let mut memory = memory(InverseRule::WholeMemory);
    let (_, _, far) = crowded(&mut memory);
    let choice = memory.inverse(0, &[0.5, 0.5]).unwrap();
    assert_eq!(choice.episode, far);
    let expected = distance([0.5, 0.5], [0.8, 0.8]) * GAMMA;
    assert!((choice.performance - expected).abs() < 1e-12);
}

#[test]
fn an_outcome_reached_by_many_episodes_counts_once_per_episode() {
    let mut memory = memory(InverseRule::Nearest { k: 10 });
    // Ten policies of 12 primitives reach the target exactly (perf 0.0892); a single
    // primitive lies just beyond, within the floor (0.012).
    for _ in 0..10 {
        reach(&mut memory, [0.5, 0.5], 12);
    }
    let beyond = reach(&mut memory, [0.5, 0.51], 1);
    assert_eq!(memory.inverse(0, &[0.5, 0.5]).unwrap().episode, 0);
    // The shortest policy of a point is its best entry, whatever its age (0.0144).
    let short = reach(&mut memory, [0.5, 0.5], 2);
    assert_eq!(memory.inverse(0, &[0.5, 0.5]).unwrap().episode, short);
    // The point now holds 11 entries; the twelfth nearest is the one beyond.
    memory.set_inverse_rule(InverseRule::Nearest { k: 11 });
    assert_eq!(memory.inverse(0, &[0.5, 0.5]).unwrap().episode, short);
    memory.set_inverse_rule(InverseRule::Nearest { k: 12 });
    assert_eq!(memory.inverse(0, &[0.5, 0.5]).unwrap().episode, beyond);
}

#[test]
fn an_exact_outcome_still_loses_to_a_shorter_policy_within_the_floor() {
    // Without the 1% floor the exact long policy would win at d = 0.
    let mut memory = memory(InverseRule::Nearest { k: 10 });
    reach(&mut memory, [0.5, 0.5], 8);
    let short = reach(&mut memory, [0.5, 0.505], 1);
    let choice = memory.inverse(0, &[0.5, 0.5]).unwrap();
    assert_eq!(choice.episode, short);
    assert!((choice.performance - PERFORMANCE_FLOOR * GAMMA).abs() < 1e-15);
}

#[test]
fn both_rules_agree_with_a_linear_scan_of_their_definition() {
    let hash = |n: usize| -> Real {
        let mut z = (n as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        z ^= z >> 29;
        z = z.wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z ^= z >> 32;
        (z >> 11) as Real / (1u64 << 53) as Real
    };
    let points: Vec<([Real; 2], usize)> = (0..600)
        .map(|i| {
            // Every fifth episode repeats an earlier outcome.
            let j = if i % 5 == 4 { i / 2 } else { i };
            (
                [hash(3 * j), hash(3 * j + 1)],
                1 + (hash(3 * i + 2) * 8.0) as usize,
            )
        })
        .collect();
    for rule in [
        InverseRule::WholeMemory,
        InverseRule::Nearest { k: 1 },
        InverseRule::Nearest { k: 10 },
    ] {
        let mut memory = memory(rule);
        for (point, size) in &points {
            reach(&mut memory, *point, *size);
        }
        for q in 0..40 {
            let target = [hash(10_000 + 2 * q), hash(10_001 + 2 * q)];
            // Entries nearest first (ties: the earlier episode).
            let mut entries: Vec<(Real, usize, usize)> = points
                .iter()
                .enumerate()
                .map(|(e, (p, size))| (distance(target, *p), e, *size))
                .collect();
            entries.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            let compared = match rule {
                InverseRule::WholeMemory => entries.len(),
                // The first k, and every entry tied with the k-th.
                InverseRule::Nearest { k } => {
                    let kth = entries[k - 1].0;
                    entries.iter().take_while(|e| e.0 <= kth).count()
                }
            };
            let expected = entries[..compared]
                .iter()
                .map(|(d, e, size)| (performance(*d, *size), *e))
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
                .unwrap();
            let choice = memory.inverse(0, &target).unwrap();
            assert_eq!(choice.episode, expected.1, "{rule:?}, query {q}");
            assert!((choice.performance - expected.0).abs() < 1e-12);
        }
    }
}

#[test]
fn the_indices_by_size_equal_one_index_per_size_built_alone_when_a_second_size_arrives_late() {
    let mut memory = memory(InverseRule::WholeMemory);
    // Size 1 only, with repeats; then sizes 2 and 1 mixed, a size-1 point repeated after.
    let mut script: Vec<([Real; 2], usize)> = (0..30)
        .map(|i| ([(i % 7) as Real / 7.0, (i % 5) as Real / 5.0], 1))
        .collect();
    script.push(([0.9, 0.1], 2));
    script.extend((0..20).map(|i| ([(i % 3) as Real / 3.0, 0.3], 1 + i % 2)));
    let mut alone: std::collections::BTreeMap<usize, OutcomeIndex> = Default::default();
    for (point, size) in &script {
        let number = reach(&mut memory, *point, *size);
        alone
            .entry(*size)
            .or_insert_with(|| OutcomeIndex::new(2))
            .insert(point, number);
        let kept: Vec<_> = memory.indices_by_size(0).collect();
        assert_eq!(
            kept.iter().map(|(s, _)| *s).collect::<Vec<_>>(),
            alone.keys().copied().collect::<Vec<_>>()
        );
        for (size, index) in kept {
            let own = &alone[&size];
            assert_eq!((index.distinct(), index.len()), (own.distinct(), own.len()));
            for id in 0..own.distinct() {
                assert_eq!(index.point(id), own.point(id));
                assert_eq!(index.entries(id), own.entries(id));
            }
            for query in [[0.0, 0.0], [0.5, 0.31], [1.0, 0.2]] {
                assert_eq!(index.nearest(&query, 3), own.nearest(&query, 3));
            }
        }
    }
}
