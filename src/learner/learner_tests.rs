//! Tests of the learner's strategies and state machine on small hand-built situations, in
//! the planar arm (fast, one space) unless a test needs the table.

use proptest::prelude::{ProptestConfig, prop, prop_assert, proptest};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::learner::interest::InterestPoint;
use crate::learner::{
    AnswerError, Departure, Episode, InboxEvent, InverseRule, LearnerRecord, OperatorAnswer,
    OperatorSettings, ProcedureStep,
};
use crate::space::OutcomeSpace;
use crate::world::planar_arm::{PlanarArm, PlanarArmSettings};
use crate::world::{Outcome, Primitive};

fn arm() -> PlanarArm {
    PlanarArm::new(PlanarArmSettings::default()).unwrap()
}

fn learner(world: &PlanarArm, algorithm: Algorithm, operator: bool) -> Learner {
    let settings = LearnerSettings {
        max_random_primitives: 4,
        operator,
        inverse: InverseRule::default(),
        teachers: None,
        mimicry_noise: crate::learner::DEFAULT_MIMICRY_NOISE,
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
            ComplexPolicy::single(known.clone())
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
    for (x, y) in policy.parameters().iter().zip(&known.0) {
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
        let policy = ComplexPolicy::single(Primitive(
            (0..7).map(|_| rng.random_range(-0.3..0.3)).collect(),
        ));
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
            procedure: Some(Procedure::pair(
                (0, reached.clone()),
                (0, mirror.into_vec()),
            )),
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
    let mut learner =
        learner(&world, Algorithm::SaggRiac, true).with_operator(OperatorSettings::wait());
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
    let policy = ComplexPolicy::single(Primitive(vec![0.0; 7]));
    let number = learner
        .answer(&world, OperatorAnswer::Policy(policy.clone()))
        .unwrap()
        .expect("an episode ran");
    let episode = &learner.memory().episodes()[number];
    assert!(episode.operator_made);
    assert_eq!(episode.policy, policy);
    assert_eq!(episode.goal, Some(request.episode_goal()));
    assert_eq!(learner.state.pending, None);
}

#[test]
fn a_decline_records_no_progress_and_runs_nothing() {
    let world = arm();
    let mut learner =
        learner(&world, Algorithm::SaggRiac, true).with_operator(OperatorSettings::wait());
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
                let policy = e.policy.parameters().iter().copied();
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
    let policy = ComplexPolicy::single(Primitive(vec![0.1, -0.2, 0.3, 0.0, 0.1, 0.2, -0.1]));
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
    let record: LearnerRecord = ron::from_str(&text).unwrap();
    let state = record.into_state(InverseRule::default());
    let mut restored = learner(&world, Algorithm::SaggRiac, false).with_state(state);
    for _ in 0..200 {
        assert_eq!(original.step(&world), restored.step(&world));
    }
    assert_eq!(original.memory().episodes(), restored.memory().episodes());
}

/// Two spaces, `a` = [0, 1]^2 and `b` = [0, 1]: a policy's first primitive `[ax, ay, b]`
/// reaches (ax, ay) in `a`, and b in `b` when b >= 0 (values may lie out of bounds).
struct EchoWorld(Vec<OutcomeSpace>);

impl EchoWorld {
    fn new() -> Self {
        Self(vec![
            OutcomeSpace::new("a", vec![0.0, 0.0], vec![1.0, 1.0]),
            OutcomeSpace::new("b", vec![0.0], vec![1.0]),
        ])
    }
}

impl World for EchoWorld {
    fn spaces(&self) -> &[OutcomeSpace] {
        &self.0
    }

    fn primitive_dims(&self) -> usize {
        3
    }

    fn execute(&self, policy: &ComplexPolicy) -> Outcome {
        let p = policy.primitive(0).unwrap();
        Outcome {
            points: vec![Some(vec![p[0], p[1]]), (p[2] >= 0.0).then(|| vec![p[2]])],
            cancelled: None,
            duration_s: None,
        }
    }
}

fn echo_learner(world: &EchoWorld) -> Learner {
    Learner::new(
        world,
        Algorithm::SaggRiac,
        LearnerSettings::default(),
        Vec::new(),
        Vec::new(),
        3,
    )
}

/// The last progress recorded for policy exploration in `space`.
fn last_progress(learner: &Learner, space: usize) -> Real {
    let tree = learner
        .state
        .interest
        .tree(space, Strategy::PolicyExploration)
        .unwrap();
    // One leaf (fewer than 51 points), its points oldest first.
    tree.leaves()
        .flat_map(|(_, region)| region.points.iter())
        .last()
        .unwrap()
        .progress
}

/// Runs `[ax, ay, b]` as a policy-exploration episode aiming at `goal`.
fn aim(
    learner: &mut Learner,
    world: &EchoWorld,
    goal: Option<(usize, Vec<Real>)>,
    reach: [Real; 3],
) {
    let goal = goal.map(|(space, point)| EpisodeGoal {
        goal: Goal { space, point },
        choice: ChoiceMode::Region,
    });
    let policy = ComplexPolicy::single(Primitive(reach.to_vec()));
    learner.execute(
        world,
        Strategy::PolicyExploration,
        goal,
        None,
        policy,
        false,
    );
}

#[test]
fn a_first_outcome_has_novelty_one_and_an_exact_repeat_zero() {
    let world = EchoWorld::new();
    let mut learner = echo_learner(&world);
    aim(&mut learner, &world, None, [0.2, 0.3, -1.0]);
    assert_eq!(last_progress(&learner, 0), 1.0, "the first outcome in a");
    aim(&mut learner, &world, None, [0.2, 0.3, -1.0]);
    assert_eq!(last_progress(&learner, 0), 0.0, "an exact repeat");
    aim(&mut learner, &world, None, [0.6, 0.3, 0.5]);
    // The plain distance to (0.2, 0.3), no gamma^n and no floor.
    let expected = (0.4f64 * 0.4 / 2.0).sqrt();
    assert!((last_progress(&learner, 0) - expected).abs() < 1e-12);
    assert_eq!(last_progress(&learner, 1), 1.0, "the first outcome in b");
}

#[test]
fn a_goal_in_a_space_still_unreached_gains_nothing_and_its_first_outcome_gains_much() {
    let world = EchoWorld::new();
    let mut learner = echo_learner(&world);
    aim(&mut learner, &world, Some((1, vec![0.5])), [0.2, 0.3, -1.0]);
    let tree = learner
        .state
        .interest
        .tree(1, Strategy::PolicyExploration)
        .unwrap();
    let points: Vec<&InterestPoint> = tree.leaves().flat_map(|(_, r)| r.points.iter()).collect();
    assert_eq!(
        points.len(),
        1,
        "only the goal's progress was recorded in b"
    );
    assert_eq!(points[0].progress, 0.0);
    assert_eq!(points[0].interest, 0.0);
    // The goal's space is reached for the first time, 0.1 from the goal: 1 - 0.1.
    aim(&mut learner, &world, Some((1, vec![0.5])), [0.2, 0.3, 0.4]);
    let tree = learner
        .state
        .interest
        .tree(1, Strategy::PolicyExploration)
        .unwrap();
    let progress: Vec<Real> = tree
        .leaves()
        .flat_map(|(_, r)| r.points.iter().map(|p| p.progress))
        .collect();
    assert_eq!(progress.len(), 3);
    assert!((progress[1] - 0.9).abs() < 1e-12, "{progress:?}");
    assert_eq!(progress[2], 1.0, "the novelty of b's first outcome");
}

#[test]
fn every_episode_with_a_goal_keeps_how_it_was_chosen() {
    let world = arm();
    let mut learner = learner(&world, Algorithm::SaggRiac, false);
    for _ in 0..300 {
        learner.step(&world);
    }
    let modes: Vec<ChoiceMode> = learner
        .memory()
        .episodes()
        .iter()
        .map(|e| e.goal.as_ref().expect("SAGG-RIAC always has a goal").choice)
        .collect();
    assert_eq!(
        modes[0],
        ChoiceMode::Uniform,
        "no interest before the first episode"
    );
    for mode in [
        ChoiceMode::Uniform,
        ChoiceMode::Region,
        ChoiceMode::BestPoint,
    ] {
        assert!(modes.contains(&mode), "{mode:?}");
    }
}

#[test]
fn a_reseeded_learner_keeps_its_memory_and_draws_another_stream_the_same_for_the_same_seed() {
    let world = arm();
    let steps = |learner: &mut Learner, n: usize| {
        for _ in 0..n {
            learner.step(&world);
        }
    };
    let goals = |learner: &Learner| -> Vec<Option<EpisodeGoal>> {
        learner
            .memory()
            .episodes()
            .iter()
            .map(|e| e.goal.clone())
            .collect()
    };
    let [mut kept, mut first, mut second] =
        [0; 3].map(|_| learner(&world, Algorithm::SaggRiac, false));
    for learner in [&mut kept, &mut first, &mut second] {
        steps(learner, 20);
    }
    first.reseed(5);
    second.reseed(5);
    assert_eq!(goals(&first), goals(&kept), "the memory is kept");
    for learner in [&mut kept, &mut first, &mut second] {
        steps(learner, 20);
    }
    assert_eq!(
        goals(&first),
        goals(&second),
        "the same seed, the same stream"
    );
    assert_eq!(goals(&first)[..20], goals(&kept)[..20]);
    assert_ne!(goals(&first)[20..], goals(&kept)[20..], "another stream");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn progress_and_interest_stay_within_minus_one_and_one(
        reaches in prop::collection::vec(prop::array::uniform3(-0.5..1.5f64), 1..60),
        goals in prop::collection::vec((0..2usize, 0.0..1.0f64, 0.0..1.0f64), 60),
    ) {
        let world = EchoWorld::new();
        let mut learner = echo_learner(&world);
        for (reach, (space, x, y)) in reaches.iter().zip(&goals) {
            let point = if *space == 0 { vec![*x, *y] } else { vec![*y] };
            aim(&mut learner, &world, Some((*space, point)), *reach);
        }
        for (space, strategy) in learner.state.interest.pairs().to_vec() {
            let tree = learner.state.interest.tree(space, strategy).unwrap();
            for (_, region) in tree.leaves() {
                for point in &region.points {
                    prop_assert!((-1.0..=1.0).contains(&point.progress), "{point:?}");
                    prop_assert!((-1.0..=1.0).contains(&point.interest), "{point:?}");
                }
            }
        }
    }
}

/// A learner with the inbox, stepped until its inbox holds `open` requests.
fn learner_with_inbox(world: &PlanarArm, open: usize) -> Learner {
    let mut learner = learner(world, Algorithm::SaggRiac, true);
    for _ in 0..10_000 {
        if learner.inbox().len() >= open {
            return learner;
        }
        assert!(
            matches!(learner.step(world), LearnerStep::Episode(_)),
            "the inbox never waits"
        );
    }
    panic!("the inbox never held {open} requests");
}

#[test]
fn a_drawn_operator_strategy_files_a_request_and_the_episode_runs_autonomously_at_once() {
    let world = arm();
    let mut learner = learner(&world, Algorithm::SaggRiac, true);
    let filed = loop {
        let before = learner.memory().len();
        let LearnerStep::Episode(number) = learner.step(&world) else {
            panic!("the learner waited");
        };
        assert_eq!(number, before, "every step is one episode");
        let events = learner.take_inbox_events();
        if let Some(InboxEvent::Filed(filed)) = events.first() {
            break filed.clone();
        }
    };
    assert_eq!(filed.id, 1);
    assert_eq!(filed.filed_at, learner.memory().len() - 1);
    assert!(matches!(
        filed.request.strategy,
        Strategy::OperatorPolicy | Strategy::OperatorProcedure
    ));
    // The episode ran toward the request's goal with an autonomous strategy.
    let episode = learner.memory().episodes().last().unwrap();
    assert_eq!(episode.strategy, filed.ran_as);
    assert_eq!(episode.strategy, Strategy::PolicyExploration);
    assert_eq!(episode.goal, Some(filed.request.episode_goal()));
    assert!(!episode.operator_made);
    assert_eq!(learner.inbox(), std::slice::from_ref(&filed));
    assert_eq!(learner.state.pending, None);
}

#[test]
fn an_answer_by_number_runs_toward_its_goal_credited_to_the_kind_given() {
    let world = arm();
    let mut learner = learner_with_inbox(&world, 2);
    let _ = learner.take_inbox_events();
    let chosen = learner.inbox()[1].clone();
    let policy = ComplexPolicy::single(Primitive(vec![0.0; 7]));
    assert_eq!(
        learner.answer_request(&world, 999, OperatorAnswer::Policy(policy.clone())),
        Err(AnswerError::NoSuchRequest(999))
    );
    let number = learner
        .answer_request(&world, chosen.id, OperatorAnswer::Policy(policy.clone()))
        .unwrap()
        .expect("an episode ran");
    let episode = &learner.memory().episodes()[number];
    assert_eq!(episode.strategy, Strategy::OperatorPolicy, "the kind given");
    assert!(episode.operator_made);
    assert_eq!(episode.goal, Some(chosen.request.episode_goal()));
    assert!(learner.inbox().iter().all(|r| r.id != chosen.id));
    assert_eq!(
        learner.take_inbox_events(),
        vec![InboxEvent::Left(chosen.clone(), Departure::Answered)]
    );
    // Its goal's progress went to the operator-policy tree of the goal's space.
    let tree = learner
        .state
        .interest
        .tree(0, Strategy::OperatorPolicy)
        .unwrap();
    assert!(tree.leaves().any(|(_, r)| !r.points.is_empty()));
}

#[test]
fn a_dismissal_costs_the_operator_strategy_its_interest_and_an_expiry_costs_nothing() {
    let world = arm();
    let mut learner = learner_with_inbox(&world, 1);
    let _ = learner.take_inbox_events();
    let first = learner.inbox()[0].clone();
    let strategy = first.request.strategy;
    let points = |learner: &Learner| -> usize {
        let tree = learner.state.interest.tree(0, strategy).unwrap();
        tree.leaves().map(|(_, r)| r.points.len()).sum()
    };
    let before = points(&learner);
    let episodes = learner.memory().len();
    learner.dismiss(&world, first.id).unwrap();
    assert_eq!(learner.memory().len(), episodes, "a dismissal runs nothing");
    assert_eq!(
        points(&learner),
        before + 1,
        "progress 0 recorded at its goal"
    );
    assert_eq!(
        learner.dismiss(&world, first.id),
        Err(AnswerError::NoSuchRequest(first.id))
    );
    // Requests expire after expire_episodes, and the trees do not change for it.
    let mut learner = learner_with_inbox(&world, 1).with_operator(OperatorSettings {
        expire_episodes: 3,
        ..OperatorSettings::default()
    });
    let _ = learner.take_inbox_events();
    let oldest = learner.inbox().last().unwrap().clone();
    let trees = learner.state.interest.clone();
    let mut expired = false;
    for _ in 0..3 {
        let _ = learner.step(&world);
        expired |= learner
            .take_inbox_events()
            .iter()
            .any(|e| *e == InboxEvent::Left(oldest.clone(), Departure::Expired));
    }
    assert!(expired, "the oldest request expired");
    let operator_trees = |model: &crate::learner::interest::InterestModel| {
        [Strategy::OperatorPolicy, Strategy::OperatorProcedure].map(|s| model.tree(0, s).cloned())
    };
    assert_eq!(
        operator_trees(&learner.state.interest),
        operator_trees(&trees)
    );
}
