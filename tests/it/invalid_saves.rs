//! Saves that read (their text parses, their checksums hold) but whose content cannot be
//! used: each once panicked, looped for ever or aborted in `sgim resume` or `sgim inspect`
//! (issue 7). Format 2: one-token edits of `valid.ron`, fixtures in `tests/fixtures/saves/`
//! with their expected message. Format 3: the same faults made in a [`SaveRecord`] read from
//! `valid.save` and encoded by the save writer, checksums correct, so only the checks
//! against the world can refuse them.

use crate::common;

use common::assert_refused;

use std::path::{Path, PathBuf};

use sgim::learner::Goal;
use sgim::learner::interest::{ChoiceMode, InterestModel};
use sgim::learner::{Algorithm, Episode, OperatorRequest, Strategy};
use sgim::range::MAX_EPISODES;
use sgim::session::{
    EncodedSave, SaveCheckError, SaveError, SaveRecord, SessionStep, load, read_unchecked,
};
use sgim::world::ComplexPolicy;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/saves")
        .join(name)
}

/// Every format-2 fixture: the edit made to `valid.ron`, the message expected after the
/// file name.
const FORMAT_2: &[(&str, &str, &str)] = &[
    (
        "outcome_dims.ron",
        "an omega0 outcome of 3 values (outcome_index.rs indexed past the key)",
        ": state.memory.episodes[0].outcome.points[0]: 3 values where 2 are expected",
    ),
    (
        "outcome_extra_space.ron",
        "a sixth outcome point in a world of 5 spaces (memory.rs indexed the spaces)",
        ": state.memory.episodes[0].outcome.points: 6 values where 5 are expected",
    ),
    (
        "outcome_nan.ron",
        "NaN in an outcome (kiddo panicked on it)",
        ": state.memory.episodes[0].outcome.points[0]: NaN is not a finite number",
    ),
    (
        "outcome_huge.ron",
        "1e300 in an outcome (squared distances overflow)",
        ": state.memory.episodes[0].outcome.points[0]: 1e300 is out of range (within 1e6 widths of omega0)",
    ),
    (
        "algorithm_edited.ron",
        "the scenario's algorithm sgim-pb edited to sgim-acts (exploration.rs indexed the teachers)",
        ": state.interest: 35 (space, strategy) pairs where 25 are expected; the scenario's algorithm sgim-acts does not match the learner state",
    ),
    (
        "teacher_index.ron",
        "Imitation(3) edited to Imitation(9): no such procedural teacher",
        ": state.memory.episodes[0].strategy: Imitation(9) is not a strategy of sgim-pb here",
    ),
    (
        "goal_space.ron",
        "a goal in space 7 of 5",
        ": state.memory.episodes[0].goal.goal: there is no outcome space 7 (the world has 5)",
    ),
    (
        "goal_dims.ron",
        "a goal of 3 values in a 2-dimensional space",
        ": state.memory.episodes[0].goal.goal: 3 values where 2 are expected",
    ),
    (
        "primitive_size.ron",
        "a policy of primitives of 13 parameters where the YuMi takes 14 (each primitive's first value removed)",
        ": state.memory.episodes[0].policy[0]: 13 values where 14 are expected",
    ),
    (
        "primitive_ragged.ron",
        "a policy's first primitive of 13 parameters, the others of 14 (a flat policy cannot hold it)",
        ":1:1890: the save is truncated or corrupt: primitive 1 of a policy holds 14 values where the primitives before it hold 13: every primitive of a policy has the same number of parameters",
    ),
    (
        "procedure_dims.ron",
        "a procedure step of 1 value in a 2-dimensional space (regression.rs indexed past a row)",
        ": state.memory.episodes[0].procedure[0]: 1 values where 2 are expected",
    ),
    (
        "tree_loop.ron",
        "split:Some((left:0,right:0)) on the root (add looped for ever)",
        ": state.interest.trees[0].regions[0]: child 0 must come after its parent and before the end (1 regions)",
    ),
    (
        "tree_child.ron",
        "a split to regions 7 and 8 of 1 (region_tree.rs indexed the arena)",
        ": state.interest.trees[0].regions[0]: child 7 must come after its parent and before the end (1 regions)",
    ),
    (
        "tree_dim.ron",
        "a split on dimension 2 of 2 (region_tree.rs indexed the point)",
        ": state.interest.trees[0].regions[0]: split dimension 2 of a 2-dimensional space",
    ),
    (
        "interest_nan.ron",
        "NaN progress at an interest point",
        ": state.interest.trees[1].regions[0]: point 0 holds NaN, not a finite number",
    ),
    (
        "interest_pairs.ron",
        "a pair more than trees (interest_model.rs indexed the trees)",
        ": state.interest: 36 (space, strategy) pairs where 35 are expected; the scenario's algorithm sgim-pb does not match the learner state",
    ),
    (
        "evaluation_spaces.ron",
        "an evaluation of 1 space in a world of 5 (run_outputs.rs wrote a short row)",
        ": evaluations[0].per_space: 1 values where 5 are expected",
    ),
    (
        "evaluation_nan.ron",
        "a NaN global error",
        ": evaluations[0].global: NaN is not a finite number",
    ),
    (
        "evaluation_ahead.ron",
        "an evaluation at episode 2000 of a memory of 20",
        ": evaluations[2]: made at episode 2000 of a memory of 20",
    ),
    (
        "settings_every.ron",
        "evaluation.every: 0 (evaluated at every step, for ever)",
        ": scenario.evaluation.every: 0 is out of range: evaluate every 1 episode or more",
    ),
    (
        "pending_strategy.ron",
        "an open request of a strategy that is not the operator's",
        ": state.pending: a request of PolicyExploration, which sgim-pb does not ask here (operator strategies: off)",
    ),
    (
        "spaces_edited.ron",
        "omega4's upper bound edited",
        ": state.memory.spaces: space 4 is omega4 [-1.0, -1.0, 0.05] to [1.0, 1.0, 2.0] where the world's omega4 is [-1.0, -1.0, 0.05] to [1.0, 1.0, 1.0]",
    ),
    (
        "random_primitives_huge.ron",
        "max_random_primitives: 2^64 - 1 (a random policy's allocation overflowed its capacity)",
        ":1:457: the save is truncated or corrupt: 18446744073709551615 is out of range: a random policy has 1 to 64 primitives",
    ),
    (
        "budget_huge.ron",
        "budget: 2^64 - 1 (a resume without --episodes ran for ever)",
        ": budget: 18446744073709551615 is out of range: a save's budget is at most 100000000 episodes",
    ),
];

#[test]
fn every_format_2_edit_is_refused_with_its_message() {
    for (name, _edit, message) in FORMAT_2 {
        let file = fixture(name);
        let expected = format!("sgim: {}{message}", file.display());
        assert_refused(&file, &[&expected]);
    }
}

#[test]
fn the_loader_reports_a_typed_check_error_that_says_its_cause_once() {
    let Err(error) = load(&fixture("tree_loop.ron")) else {
        panic!("accepted");
    };
    assert!(
        matches!(
            error,
            SaveError::Invalid(SaveCheckError::RegionTree {
                tree: 0,
                region: 0,
                ..
            })
        ),
        "{error:?}"
    );
    assert!(std::error::Error::source(&error).is_none());
}

/// The valid format-3 save as plain data.
fn valid_record() -> SaveRecord {
    read_unchecked(&fixture("valid.save")).unwrap()
}

/// The region trees with one text edit made to their RON (their fields are private, as
/// they should be; a save editor would go through text too).
fn edited_interest(interest: &InterestModel, from: &str, to: &str) -> InterestModel {
    let text = ron::to_string(interest).unwrap();
    assert!(text.contains(from), "{from} in {text}");
    ron::from_str(&text.replacen(from, to, 1)).unwrap()
}

fn first_episode(record: &mut SaveRecord) -> &mut Episode {
    &mut record.state.memory.episodes[0]
}

/// Format-3 faults: a name, how the record is damaged, the message expected after the
/// file name.
type Damage = fn(&mut SaveRecord);

#[allow(clippy::too_many_lines)] // a table of cases, one damage per entry
fn format_3_cases() -> Vec<(&'static str, Damage, &'static str)> {
    vec![
        (
            "outcome_dims",
            |r| first_episode(r).outcome.points[0] = Some(vec![0.1, 0.1, 0.1]),
            ": state.memory.episodes[0].outcome.points[0]: 3 values where 2 are expected",
        ),
        (
            "outcome_extra_space",
            |r| first_episode(r).outcome.points.push(Some(vec![0.1])),
            ": state.memory.episodes[0].outcome.points: 6 values where 5 are expected",
        ),
        (
            "outcome_nan",
            |r| first_episode(r).outcome.points[0] = Some(vec![f64::NAN, 0.1]),
            ": state.memory.episodes[0].outcome.points[0]: NaN is not a finite number",
        ),
        (
            "outcome_infinite",
            |r| first_episode(r).outcome.points[3] = Some(vec![0.0, f64::INFINITY, 0.0, 0.0]),
            ": state.memory.episodes[0].outcome.points[3]: inf is not a finite number",
        ),
        (
            "algorithm_edited",
            |r| r.scenario.algorithm = Algorithm::SgimActs,
            ": state.interest: 35 (space, strategy) pairs where 25 are expected; the scenario's algorithm sgim-acts does not match the learner state",
        ),
        (
            "algorithm_random",
            |r| r.scenario.algorithm = Algorithm::RandomPolicy,
            ": state.interest: 35 (space, strategy) pairs where 0 are expected; the scenario's algorithm random-policy does not match the learner state",
        ),
        (
            "teacher_index",
            |r| first_episode(r).strategy = Strategy::Mimicry(3),
            ": state.memory.episodes[0].strategy: Mimicry(3) is not a strategy of sgim-pb here",
        ),
        (
            "goal_space",
            |r| {
                if let Some(goal) = first_episode(r).goal.as_mut() {
                    goal.goal.space = 7;
                }
            },
            ": state.memory.episodes[0].goal.goal: there is no outcome space 7 (the world has 5)",
        ),
        (
            "primitive_size",
            |r| {
                // Every primitive one value short: a flat policy cannot be ragged.
                let policy = &mut first_episode(r).policy;
                let short = policy.primitives().map(|p| &p[..p.len() - 1]);
                *policy = ComplexPolicy::from_primitives(short).unwrap();
            },
            ": state.memory.episodes[0].policy[0]: 13 values where 14 are expected",
        ),
        (
            "primitive_nan",
            |r| first_episode(r).policy.parameters_mut()[5] = f64::NAN,
            ": state.memory.episodes[0].policy[0]: NaN is not a finite number",
        ),
        (
            "tree_loop",
            |r| {
                r.state.interest = edited_interest(
                    &r.state.interest,
                    "split:None",
                    "split:Some((dim:0,cut:0.5,left:0,right:0))",
                )
            },
            ": state.interest.trees[0].regions[0]: child 0 must come after its parent and before the end (1 regions)",
        ),
        (
            "tree_dim",
            |r| {
                r.state.interest = edited_interest(
                    &r.state.interest,
                    "upper:[1.0,1.0],points:[],split:None,retry_at:51,interest:0.0)",
                    "upper:[1.0,1.0],points:[],split:Some((dim:2,cut:0.5,left:1,right:2)),retry_at:51,interest:0.0),\
                     (lower:[0.0,0.0],upper:[0.5,1.0],points:[],split:None,retry_at:51,interest:0.0),\
                     (lower:[0.5,0.0],upper:[1.0,1.0],points:[],split:None,retry_at:51,interest:0.0)",
                )
            },
            ": state.interest.trees[0].regions[0]: split dimension 2 of a 2-dimensional space",
        ),
        (
            "tree_child_bounds",
            |r| {
                r.state.interest = edited_interest(
                    &r.state.interest,
                    "upper:[1.0,1.0],points:[],split:None,retry_at:51,interest:0.0)",
                    "upper:[1.0,1.0],points:[],split:Some((dim:0,cut:0.5,left:1,right:2)),retry_at:51,interest:0.0),\
                     (lower:[0.0,0.0],upper:[0.5,1.0],points:[],split:None,retry_at:51,interest:0.0),\
                     (lower:[0.4,0.0],upper:[1.0,1.0],points:[],split:None,retry_at:51,interest:0.0)",
                )
            },
            ": state.interest.trees[0].regions[2]: the right child of region 0 spans [0.4, 0.0] to [1.0, 1.0], not its part [0.5, 0.0] to [1.0, 1.0]",
        ),
        (
            "interest_infinite",
            |r| {
                r.state.interest =
                    edited_interest(&r.state.interest, "progress:0.0,", "progress:inf,")
            },
            ": state.interest.trees[1].regions[0]: point 0 holds inf, not a finite number",
        ),
        (
            "evaluation_spaces",
            |r| r.evaluations[0].per_space_raw.truncate(1),
            ": evaluations[0].per_space_raw: 1 values where 5 are expected",
        ),
        (
            "evaluation_nan",
            |r| r.evaluations[1].per_space[2] = f64::INFINITY,
            ": evaluations[1].per_space: inf is not a finite number",
        ),
        (
            "settings_every",
            |r| r.scenario.evaluation.every = 0,
            ": scenario.evaluation.every: 0 is out of range: evaluate every 1 episode or more",
        ),
        (
            "pending_strategy",
            |r| {
                r.state.pending = Some(OperatorRequest {
                    strategy: Strategy::OperatorPolicy,
                    goal: Goal {
                        space: 0,
                        point: vec![0.0, 0.0],
                    },
                    choice: ChoiceMode::Uniform,
                })
            },
            ": state.pending: a request of OperatorPolicy, which sgim-pb does not ask here (operator strategies: off)",
        ),
        (
            "spaces_edited",
            |r| r.state.memory.spaces[0].upper[0] = 0.4,
            ": state.memory.spaces: space 0 is omega0 [-0.3, -0.2] to [0.4, 0.2] where the world's omega0 is [-0.3, -0.2] to [0.3, 0.2]",
        ),
        (
            "budget_huge",
            |r| r.budget = usize::MAX,
            ": budget: 18446744073709551615 is out of range: a save's budget is at most 100000000 episodes",
        ),
        (
            "budget_above_the_bound",
            |r| r.budget = MAX_EPISODES + 1,
            ": budget: 100000001 is out of range: a save's budget is at most 100000000 episodes",
        ),
    ]
}

#[test]
fn every_format_3_fault_with_correct_checksums_is_refused_by_the_checks() {
    let dir = tempfile::tempdir().unwrap();
    for (name, damage, message) in format_3_cases() {
        let mut record = valid_record();
        damage(&mut record);
        let path = dir.path().join(format!("{name}.save"));
        let bytes = EncodedSave::of_record(&record, &path.display().to_string())
            .unwrap()
            .into_bytes()
            .unwrap();
        std::fs::write(&path, bytes).unwrap();
        let expected = format!("sgim: {}{message}", path.display());
        assert_refused(&path, &[&expected]);
    }
}

#[test]
fn the_valid_record_written_again_loads() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("again.save");
    let bytes = EncodedSave::of_record(&valid_record(), "again.save")
        .unwrap()
        .into_bytes()
        .unwrap();
    std::fs::write(&path, bytes).unwrap();
    let restored = load(&path).unwrap();
    assert_eq!(restored.session.learner().memory().len(), 20);
}

/// Writes `record` as a format-3 save in `dir` and loads it.
fn written_and_loaded(record: &SaveRecord, dir: &Path, name: &str) -> sgim::session::Restored {
    let path = dir.join(name);
    let bytes = EncodedSave::of_record(record, &path.display().to_string())
        .unwrap()
        .into_bytes()
        .unwrap();
    std::fs::write(&path, bytes).unwrap();
    load(&path).unwrap()
}

#[test]
fn a_budget_at_the_bound_loads() {
    let dir = tempfile::tempdir().unwrap();
    let mut record = valid_record();
    record.budget = MAX_EPISODES;
    let restored = written_and_loaded(&record, dir.path(), "most.save");
    assert_eq!(restored.session.budget(), MAX_EPISODES);
}

/// A run whose operator script injects at its last episode saves more episodes than its
/// budget (`sgim run` of budget 10 injecting twice at episode 10 saves "12 of a budget of
/// 10"): the budget check must not refuse the program's own save, which resumes finished.
#[test]
fn a_save_with_more_episodes_than_its_budget_loads_finished() {
    let dir = tempfile::tempdir().unwrap();
    let mut record = valid_record();
    record.budget = 5;
    let mut restored = written_and_loaded(&record, dir.path(), "past_budget.save");
    assert_eq!(restored.session.learner().memory().len(), 20);
    let mut finished = false;
    for _ in 0..3 {
        match restored.session.step() {
            SessionStep::Finished => {
                finished = true;
                break;
            }
            SessionStep::Evaluation(_) => {}
            other => panic!("stepped on past the budget: {other:?}"),
        }
    }
    assert!(finished);
    assert_eq!(restored.session.learner().memory().len(), 20);
}
