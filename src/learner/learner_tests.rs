//! Tests of the learner's strategies and state machine on small hand-built situations, in
//! the planar arm (fast, one space) unless a test needs the table.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::learner::{Episode, ProcedureStep};
use crate::world::Primitive;
use crate::world::planar_arm::{PlanarArm, PlanarArmSettings};

fn arm() -> PlanarArm {
    PlanarArm::new(PlanarArmSettings::default())
}

fn learner(world: &PlanarArm, algorithm: Algorithm, operator: bool) -> Learner {
    let settings = LearnerSettings {
        max_random_primitives: 4,
        operator,
    };
    Learner::new(world, algorithm, settings, Vec::new(), Vec::new(), 11)
}

fn goal(point: [Real; 2]) -> Goal {
    Goal {
        space: 0,
        point: point.to_vec(),
    }
}

#[test]
fn policy_exploration_is_random_while_the_goal_space_holds_fewer_than_100_outcomes() {
    let world = arm();
    let mut learner = learner(&world, Algorithm::SaggRiac, false);
    for _ in 0..99 {
        let policy = learner.random_policy();
        learner.replay(&world, Strategy::PolicyExploration, policy);
    }
    let mut sizes = [0usize; 5];
    for _ in 0..400 {
        assert!(learner.random_first(&goal([0.5, 0.0])));
        sizes[learner.random_policy().len()] += 1;
    }
    // Sizes 1 to 4, each about a quarter.
    assert_eq!(sizes[0], 0);
    assert!(
        sizes[1..].iter().all(|&n| (60..140).contains(&n)),
        "{sizes:?}"
    );
}

#[test]
fn policy_exploration_turns_local_near_a_well_known_goal() {
    let world = arm();
    let mut learner = learner(&world, Algorithm::SaggRiac, false);
    // 400 outcomes, one of them exactly at the goal.
    let known = Primitive(vec![0.1, -0.2, 0.3, 0.0, 0.1, 0.2, -0.1]);
    for i in 0..400 {
        let policy = if i == 200 {
            ComplexPolicy(vec![known.clone()])
        } else {
            learner.random_policy()
        };
        learner.replay(&world, Strategy::PolicyExploration, policy);
    }
    // The outcome episode 200 remembers (executing `known` again would draw other noise).
    let target = learner.memory().episodes()[200].outcome.points[0]
        .clone()
        .unwrap();
    let at_goal = goal([target[0], target[1]]);
    let local = (0..1_000)
        .filter(|_| !learner.random_first(&at_goal))
        .count();
    // d_best = 0 gives P(random) = 0.1.
    assert!((850..950).contains(&local), "{local} local choices of 1000");
    let policy = learner.explore_policy_for_test(&at_goal);
    assert_eq!(policy.len(), 1, "L chose the size-1 policy at the goal");
    for (x, y) in policy.0[0].0.iter().zip(&known.0) {
        assert!((x - y).abs() < 0.5, "perturbed by N(0, 0.1^2): {x} vs {y}");
    }
}

#[test]
fn local_procedure_exploration_regresses_the_procedure_of_a_linear_relation() {
    let world = arm();
    let mut learner = learner(&world, Algorithm::SgimPb, false);
    let space = &world.spaces()[0];
    // Procedure-made episodes whose first step is the outcome itself and whose second is
    // its mirror: the regression from outcome to procedure is linear.
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..60 {
        let policy = ComplexPolicy(vec![Primitive(
            (0..7).map(|_| rng.random_range(-0.3..0.3)).collect(),
        )]);
        let outcome = world.execute(&policy);
        let reached = outcome.points[0].clone().unwrap();
        let mirror = space.denormalise(
            &space
                .normalise(&reached)
                .iter()
                .map(|u| 1.0 - u)
                .collect::<Vec<_>>(),
        );
        learner.state.memory.push(Episode {
            strategy: Strategy::ProcedureExploration,
            goal: None,
            procedure: Some(Procedure::pair((0, reached.clone()), (0, mirror))),
            policy,
            outcome,
            operator_made: false,
        });
    }
    let target = learner.state.memory.episodes()[7].outcome.points[0]
        .clone()
        .unwrap();
    let procedure = learner
        .regressed_procedure(&world, &goal([target[0], target[1]]))
        .expect("procedure-made outcomes exist");
    assert_eq!(procedure.spaces(), [0, 0]);
    let unit_target = space.normalise(&target);
    let first = space.normalise(&procedure.0[0].point);
    let second = space.normalise(&procedure.0[1].point);
    for d in 0..2 {
        // The fit plus N(0, 0.05^2) noise.
        assert!(
            (first[d] - unit_target[d]).abs() < 0.2,
            "{first:?} vs {unit_target:?}"
        );
        assert!(
            (second[d] - (1.0 - unit_target[d])).abs() < 0.2,
            "{second:?}"
        );
    }
}

#[test]
fn an_operator_request_waits_and_a_bad_answer_keeps_it_open() {
    let world = arm();
    let mut learner = learner(&world, Algorithm::SaggRiac, true);
    let request = loop {
        match learner.step(&world) {
            LearnerStep::AwaitingOperator(request) => break request,
            LearnerStep::Episode(_) => {}
        }
    };
    let episodes = learner.memory().len();
    // The same request again until it is answered.
    assert_eq!(
        learner.step(&world),
        LearnerStep::AwaitingOperator(request.clone())
    );
    let off = Procedure(vec![ProcedureStep {
        space: 0,
        point: vec![5.0, 0.0],
    }]);
    let refused = learner.answer(&world, OperatorAnswer::Procedure(off));
    assert!(
        matches!(refused, Err(AnswerError::OutOfBounds { step: 1, .. })),
        "{refused:?}"
    );
    let wrong = Procedure(vec![ProcedureStep {
        space: 3,
        point: vec![0.0],
    }]);
    assert!(matches!(
        learner.answer(&world, OperatorAnswer::Procedure(wrong)),
        Err(AnswerError::UnknownSpace { step: 1, space: 3 })
    ));
    assert_eq!(learner.state.pending, Some(request.clone()));
    assert_eq!(learner.memory().len(), episodes, "nothing ran");
    let policy = ComplexPolicy(vec![Primitive(vec![0.0; 7])]);
    let number = learner
        .answer(&world, OperatorAnswer::Policy(policy.clone()))
        .unwrap()
        .expect("an episode ran");
    let episode = &learner.memory().episodes()[number];
    assert!(episode.operator_made);
    assert_eq!(episode.policy, policy);
    assert_eq!(episode.goal.as_ref(), Some(&request.goal));
    assert_eq!(learner.state.pending, None);
}

#[test]
fn a_decline_records_no_progress_and_runs_nothing() {
    let world = arm();
    let mut learner = learner(&world, Algorithm::SaggRiac, true);
    let request = loop {
        if let LearnerStep::AwaitingOperator(request) = learner.step(&world) {
            break request;
        }
    };
    let episodes = learner.memory().len();
    assert_eq!(learner.answer(&world, OperatorAnswer::Decline), Ok(None));
    assert_eq!(learner.memory().len(), episodes);
    let tree = learner.state.interest.tree(0, request.strategy).unwrap();
    let last = tree
        .leaves()
        .flat_map(|(_, r)| r.points.iter())
        .last()
        .unwrap();
    assert_eq!(last.progress, 0.0);
    assert_eq!(
        learner.answer(&world, OperatorAnswer::Decline),
        Err(AnswerError::NothingPending)
    );
}

#[test]
fn the_same_seed_gives_the_same_episodes_bit_for_bit() {
    let world = arm();
    // Policies and noisy outcomes, as bits.
    let bits = |episodes: &[Episode]| -> Vec<u64> {
        episodes
            .iter()
            .flat_map(|e| {
                let policy = e.policy.0.iter().flat_map(|p| p.0.clone());
                let outcome = e.outcome.points.iter().flatten().flatten().copied();
                policy.chain(outcome).map(Real::to_bits).collect::<Vec<_>>()
            })
            .collect()
    };
    for algorithm in [Algorithm::SaggRiac, Algorithm::GoalBabbling] {
        let run = || {
            let mut learner = learner(&world, algorithm, false);
            for _ in 0..500 {
                learner.step(&world);
            }
            learner.state.memory.episodes().to_vec()
        };
        let (first, second) = (run(), run());
        assert_eq!(first, second, "{algorithm:?}");
        assert_eq!(bits(&first), bits(&second), "{algorithm:?}");
    }
}

#[test]
fn a_repeated_policy_gets_fresh_noise_keyed_by_the_seed_and_the_episode() {
    let world = arm();
    let policy = ComplexPolicy(vec![Primitive(vec![0.1, -0.2, 0.3, 0.0, 0.1, 0.2, -0.1])]);
    let replays = |seed: u64| {
        let settings = LearnerSettings::default();
        let mut learner = Learner::new(&world, Algorithm::SaggRiac, settings, vec![], vec![], seed);
        (0..3)
            .map(|_| {
                let number = learner.replay(&world, Strategy::PolicyExploration, policy.clone());
                learner.memory().episodes()[number].outcome.clone()
            })
            .collect::<Vec<_>>()
    };
    let outcomes = replays(11);
    for (number, outcome) in outcomes.iter().enumerate() {
        let expected = world.execute_keyed(&policy, episode_noise_key(11, number));
        assert_eq!(outcome, &expected, "episode {number}");
    }
    assert!(outcomes[0] != outcomes[1] && outcomes[1] != outcomes[2]);
    assert!(outcomes[0] != outcomes[2]);
    // Another seed, other noise at the same episodes.
    let other = replays(12);
    assert!(outcomes.iter().zip(&other).all(|(a, b)| a != b));
}

#[test]
fn a_restored_state_continues_exactly_like_the_original() {
    let world = arm();
    let mut original = learner(&world, Algorithm::SaggRiac, false);
    for _ in 0..300 {
        original.step(&world);
    }
    let text = ron::to_string(&original.state).unwrap();
    let state: LearnerState = ron::from_str(&text).unwrap();
    let mut restored = learner(&world, Algorithm::SaggRiac, false).with_state(state);
    for _ in 0..200 {
        assert_eq!(original.step(&world), restored.step(&world));
    }
    assert_eq!(original.memory().episodes(), restored.memory().episodes());
}
