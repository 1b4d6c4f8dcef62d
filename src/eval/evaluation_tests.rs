//! Tests of `evaluation.rs`.

use std::cell::RefCell;

use rand::Rng;

use super::*;
use crate::eval::benchmark::BenchmarkPoint;
use crate::learner::{Episode, Strategy};
use crate::space::OutcomeSpace;
use crate::world::planar_arm::{PlanarArm, PlanarArmSettings};
use crate::world::table::Table;
use crate::world::yumi_world::yumi_spaces;
use crate::world::{Cancellation, ComplexPolicy, Outcome, Primitive, episode_noise_key};

/// Space `a` is [0, 2] x [0, 1], `b` is [0, 4], `c` is [0, 1] and has no benchmark point.
fn spaces() -> Vec<OutcomeSpace> {
    vec![
        OutcomeSpace::new("a", vec![0.0, 0.0], vec![2.0, 1.0]),
        OutcomeSpace::new("b", vec![0.0], vec![4.0]),
        OutcomeSpace::new("c", vec![0.0], vec![1.0]),
    ]
}

/// a: (0.5, 0.5) and (1.5, 0.5); b: 0.5, 1.5, 2.5, 3.5.
fn benchmark() -> Benchmark {
    Benchmark::grids(&spaces(), &[vec![2, 1], vec![4], vec![]]).unwrap()
}

/// An episode whose memory records `points` and whose policy is `policy`.
fn episode(points: Vec<Option<Vec<Real>>>, policy: ComplexPolicy) -> Episode {
    Episode {
        strategy: Strategy::RandomPolicy,
        goal: None,
        procedure: None,
        policy,
        outcome: Outcome {
            points,
            cancelled: None,
            duration_s: None,
        },
        operator_made: false,
    }
}

/// A world over [`spaces`] whose policy's first primitive `[ax, ay, b]` reaches
/// (ax, ay) in `a` and b in `b` (nothing there if b < 0); the empty policy is cancelled.
struct EchoWorld(Vec<OutcomeSpace>);

impl World for EchoWorld {
    fn spaces(&self) -> &[OutcomeSpace] {
        &self.0
    }

    fn primitive_dims(&self) -> usize {
        3
    }

    fn execute(&self, policy: &ComplexPolicy) -> Outcome {
        let Some(p) = policy.primitive(0) else {
            let why = Cancellation::TableBlocked { primitive: 0 };
            return Outcome::cancelled(3, why);
        };
        let b = (p[2] >= 0.0).then(|| vec![p[2]]);
        Outcome {
            points: vec![Some(vec![p[0], p[1]]), b, None],
            cancelled: None,
            duration_s: None,
        }
    }
}

/// Within 1e-12, or both not evaluated (NaN).
fn assert_close(found: &[Real], expected: &[Real]) {
    assert_eq!(found.len(), expected.len(), "{found:?} vs {expected:?}");
    for (f, e) in found.iter().zip(expected) {
        let both_nan = f.is_nan() && e.is_nan();
        assert!(
            both_nan || (f - e).abs() < 1e-12,
            "{found:?} vs {expected:?}"
        );
    }
}

#[test]
fn an_empty_memory_gives_the_unreached_error_everywhere() {
    let spaces = yumi_spaces(&Table::default());
    let benchmark = Benchmark::yumi(&spaces).unwrap();
    let memory = Memory::new(spaces);
    let evaluation = evaluate_nearest(&memory, &benchmark, 0);
    assert_eq!(
        evaluation,
        Evaluation {
            episode: 0,
            global: 5.0,
            per_space: vec![5.0; 5],
            per_space_raw: vec![5.0; 5],
        }
    );
}

#[test]
fn one_outcome_gives_zero_there_and_the_exact_means_elsewhere() {
    let mut memory = Memory::new(spaces());
    let points = vec![Some(vec![0.5, 0.5]), Some(vec![0.5]), None];
    memory.push(episode(points, ComplexPolicy::default()));
    let evaluation = evaluate_nearest(&memory, &benchmark(), 7);
    // a: 0 at (0.5, 0.5); at (1.5, 0.5) ||(0.5, 0)|| / sqrt 2, 1 metre raw.
    // b: 0, 0.25, 0.5, 0.75 normalised; 0, 1, 2, 3 raw. c: no point, 0.
    let a = 0.125_f64.sqrt();
    assert_eq!(evaluation.episode, 7);
    assert_close(&[evaluation.global], &[(a + 1.5) / 6.0]);
    assert_close(&evaluation.per_space, &[a / 2.0, 0.375, NOT_EVALUATED]);
    assert_close(&evaluation.per_space_raw, &[0.5, 1.5, NOT_EVALUATED]);
}

#[test]
fn a_point_on_an_outcome_has_error_zero_and_unreached_spaces_five() {
    let mut memory = Memory::new(spaces());
    memory.push(episode(
        vec![Some(vec![1.5, 0.5]), None, None],
        ComplexPolicy::default(),
    ));
    let only_a = Benchmark {
        points: vec![BenchmarkPoint {
            space: 0,
            point: vec![1.5, 0.5],
        }],
    };
    let evaluation = evaluate_nearest(&memory, &only_a, 1);
    assert_eq!(evaluation.global, 0.0);
    assert_close(&evaluation.per_space, &[0.0, NOT_EVALUATED, NOT_EVALUATED]);
    let evaluation = evaluate_nearest(&memory, &benchmark(), 1);
    assert_close(
        &evaluation.per_space,
        &[0.125_f64.sqrt() / 2.0, 5.0, NOT_EVALUATED],
    );
    assert_close(&evaluation.per_space_raw, &[0.5, 5.0, NOT_EVALUATED]);
    assert_close(&[evaluation.global], &[(0.125_f64.sqrt() + 20.0) / 6.0]);
}

#[test]
fn points_that_do_not_fit_the_spaces_are_left_out() {
    let memory = Memory::new(spaces());
    let mut odd = benchmark();
    odd.points.push(BenchmarkPoint {
        space: 9,
        point: vec![0.0],
    });
    odd.points.push(BenchmarkPoint {
        space: 0,
        point: vec![0.0, 0.0, 0.0],
    });
    assert_eq!(
        evaluate_nearest(&memory, &odd, 0),
        evaluate_nearest(&memory, &benchmark(), 0)
    );
    let world = EchoWorld(spaces());
    let empty = Benchmark::default();
    let evaluation = evaluate_execution(&memory, &world, &empty, 10, 0, 0);
    // Nothing to evaluate: not evaluated, not perfect.
    assert!(evaluation.global.is_nan());
    assert_close(&evaluation.per_space, &[NOT_EVALUATED; 3]);
}

#[test]
fn execution_measures_what_the_policy_reaches() {
    let mut memory = Memory::new(spaces());
    // Memory says b = 0.5, but the policy reaches b = 1.5.
    let policy = ComplexPolicy::single(Primitive(vec![0.5, 0.5, 1.5]));
    memory.push(episode(
        vec![Some(vec![0.5, 0.5]), Some(vec![0.5]), None],
        policy,
    ));
    let world = EchoWorld(spaces());
    let evaluation = evaluate_execution(&memory, &world, &benchmark(), 100, 3, 2);
    let a = 0.125_f64.sqrt();
    // b: |p - 1.5| / 4 = 0.25, 0, 0.25, 0.5; raw 1, 0, 1, 2.
    assert_eq!(evaluation.episode, 2);
    assert_close(&evaluation.per_space, &[a / 2.0, 0.25, NOT_EVALUATED]);
    assert_close(&evaluation.per_space_raw, &[0.5, 1.0, NOT_EVALUATED]);
    assert_close(&[evaluation.global], &[(a + 1.0) / 6.0]);
}

#[test]
fn cancelled_or_missing_outcomes_count_as_unreached() {
    let mut memory = Memory::new(spaces());
    // The empty policy is cancelled; the other one does not reach b.
    memory.push(episode(
        vec![Some(vec![0.5, 0.5]), None, None],
        ComplexPolicy::default(),
    ));
    let misses_b = ComplexPolicy::single(Primitive(vec![1.5, 0.5, -1.0]));
    memory.push(episode(vec![None, Some(vec![2.5]), None], misses_b));
    let world = EchoWorld(spaces());
    let evaluation = evaluate_execution(&memory, &world, &benchmark(), 100, 0, 0);
    assert_close(&evaluation.per_space, &[5.0, 5.0, NOT_EVALUATED]);
    assert_close(&evaluation.per_space_raw, &[5.0, 5.0, NOT_EVALUATED]);
    assert_eq!(evaluation.global, 5.0);
}

#[test]
fn execution_samples_are_seeded_and_capped_per_space() {
    let mut memory = Memory::new(spaces());
    let policy = ComplexPolicy::single(Primitive(vec![0.5, 0.5, 0.5]));
    memory.push(episode(
        vec![Some(vec![0.5, 0.5]), Some(vec![0.5]), None],
        policy,
    ));
    let world = EchoWorld(spaces());
    let benchmark = benchmark();
    let first = evaluate_execution(&memory, &world, &benchmark, 2, 11, 0);
    assert_eq!(
        first,
        evaluate_execution(&memory, &world, &benchmark, 2, 11, 0)
    );
    // Space a has only 2 points, so both are used; b's mean is over 2 of 0, .25, .5, .75.
    assert_close(&first.per_space[..1], &[0.125_f64.sqrt() / 2.0]);
    let quarters = first.per_space[1] * 2.0 / 0.25;
    assert!((quarters - quarters.round()).abs() < 1e-12 && (1.0..=5.0).contains(&quarters));
    let raw_b = first.per_space_raw[1];
    assert!((raw_b - first.per_space[1] * 4.0).abs() < 1e-12);
    // With the whole benchmark and a faithful memory, both modes agree.
    let whole = evaluate_execution(&memory, &world, &benchmark, 4, 11, 0);
    let nearest = evaluate_nearest(&memory, &benchmark, 0);
    assert_close(&[whole.global], &[nearest.global]);
    assert_close(&whole.per_space, &nearest.per_space);
    assert_close(&whole.per_space_raw, &nearest.per_space_raw);
}

/// An [`EchoWorld`] that records the noise key of every execution.
struct KeyRecorder(EchoWorld, RefCell<Vec<u64>>);

impl World for KeyRecorder {
    fn spaces(&self) -> &[OutcomeSpace] {
        self.0.spaces()
    }

    fn primitive_dims(&self) -> usize {
        self.0.primitive_dims()
    }

    fn execute(&self, _: &ComplexPolicy) -> Outcome {
        unreachable!("the execution evaluation always passes a key")
    }

    fn execute_keyed(&self, policy: &ComplexPolicy, noise_key: u64) -> Outcome {
        self.1.borrow_mut().push(noise_key);
        self.0.execute(policy)
    }
}

#[test]
fn every_point_and_every_evaluation_gets_its_own_noise_key() {
    let mut memory = Memory::new(spaces());
    let policy = ComplexPolicy::single(Primitive(vec![0.5, 0.5, 0.5]));
    memory.push(episode(
        vec![Some(vec![0.5, 0.5]), Some(vec![0.5]), None],
        policy,
    ));
    let world = KeyRecorder(EchoWorld(spaces()), RefCell::new(Vec::new()));
    let benchmark = benchmark();
    let keys = |seed: u64, episode: usize| {
        world.1.borrow_mut().clear();
        evaluate_execution(&memory, &world, &benchmark, 100, seed, episode);
        world.1.borrow().clone()
    };
    // Every point of a and b, in benchmark order.
    let expected: Vec<u64> = (0..6).map(|n| evaluation_noise_key(7, 300, n)).collect();
    assert_eq!(keys(7, 300), expected);
    let mut all: Vec<u64> = [keys(7, 300), keys(7, 400), keys(8, 300)].concat();
    all.sort_unstable();
    all.dedup();
    assert_eq!(all.len(), 18, "fresh keys per point, evaluation and seed");
}

/// A memory of `episodes` random planar arm episodes, executed as the learner would.
fn planar_memory(arm: &PlanarArm, episodes: usize) -> Memory {
    let mut memory = Memory::new(arm.spaces().to_vec());
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for number in 0..episodes {
        let policy = ComplexPolicy::single(Primitive(
            (0..7).map(|_| rng.random_range(-1.0..=1.0)).collect(),
        ));
        let outcome = arm.execute_keyed(&policy, episode_noise_key(4, number));
        memory.push(episode(outcome.points, policy));
    }
    memory
}

fn bits(evaluation: &Evaluation) -> Vec<u64> {
    [evaluation.global]
        .iter()
        .chain(&evaluation.per_space)
        .chain(&evaluation.per_space_raw)
        .map(|value| value.to_bits())
        .collect()
}

#[test]
fn execution_on_the_planar_arm_is_deterministic_for_a_seed_and_fresh_per_evaluation() {
    let arm = PlanarArm::new(PlanarArmSettings::default()).unwrap();
    let memory = planar_memory(&arm, 500);
    let benchmark = Benchmark::planar(arm.spaces()).unwrap();
    let evaluate = |seed: u64, episode: usize| {
        evaluate_execution(&memory, &arm, &benchmark, 200, seed, episode)
    };
    let first = evaluate(4, 500);
    assert_eq!(bits(&first), bits(&evaluate(4, 500)));
    // Another evaluation of the same memory re-executes with other noise.
    assert_ne!(first.global, evaluate(4, 600).global);
    // Without noise, only the seed's choice of points matters.
    let quiet = PlanarArm::new(PlanarArmSettings {
        noise: 0.0,
        ..PlanarArmSettings::default()
    })
    .unwrap();
    let at = |episode: usize| evaluate_execution(&memory, &quiet, &benchmark, 200, 4, episode);
    assert_eq!(bits(&at(500)), bits(&at(600)));
}
