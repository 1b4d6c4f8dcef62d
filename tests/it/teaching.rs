//! Teaching by a person (SPEC 3), the parts that stand on their own: a learner whose only
//! teacher is the operator (`learner.teachers`), requests the teacher's suggestion can
//! answer once only touches are reached, and answers of either kind whatever the request
//! preferred, credited to the kind given.

use std::path::Path;

use sgim::learner::{OperatorAnswer, OperatorRequest, OperatorSettings, Strategy};
use sgim::session::request_view::RequestView;
use sgim::session::{Scenario, Session, SessionStep};
use sgim::world::World;
use sgim::world::touch_script::TouchScript;

use crate::common::{self, RunFolder};

/// A committed scenario in the waiting protocol, so that a test steps a session to a
/// request and looks at it (the inbox's own tests are in `inbox.rs`).
fn scenario(name: &str) -> Scenario {
    let mut scenario = Scenario::from_file(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name),
    )
    .unwrap();
    scenario.operator = OperatorSettings::wait();
    scenario
}

/// Steps `session` (declining every request that `take` does not want) until `take` wants
/// one; `None` once the budget is spent.
fn next_request(
    session: &mut Session,
    mut take: impl FnMut(&Session, &OperatorRequest) -> bool,
) -> Option<OperatorRequest> {
    loop {
        match session.step() {
            SessionStep::AwaitingOperator(request) => {
                if take(session, &request) {
                    return Some(request);
                }
                session.answer(OperatorAnswer::Decline).unwrap();
            }
            SessionStep::Finished => return None,
            _ => {}
        }
    }
}

#[test]
fn a_learner_without_teachers_never_mimics_or_imitates() {
    let run = RunFolder::new();
    common::ok(run.run(["scenarios/yumi_operator_only.ron", "--episodes", "400"]));
    let episodes = std::fs::read_to_string(run.out.join("episodes.csv")).unwrap();
    let strategies: std::collections::BTreeSet<&str> = episodes
        .lines()
        .skip(1)
        .filter_map(|line| line.split(',').nth(1))
        .collect();
    assert!(!strategies.is_empty());
    for strategy in &strategies {
        assert!(
            [
                "policy",
                "procedure",
                "operator-procedure",
                "operator-policy"
            ]
            .contains(strategy),
            "{strategy} in {strategies:?}"
        );
    }
    let session = Session::new(scenario("yumi_operator_only.ron")).unwrap();
    assert_eq!(
        session.learner().strategies(),
        [
            Strategy::PolicyExploration,
            Strategy::ProcedureExploration,
            Strategy::OperatorProcedure,
            Strategy::OperatorPolicy
        ]
    );
}

#[test]
fn a_teacher_the_algorithm_does_not_have_is_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad_teacher.ron");
    std::fs::write(
        &file,
        "(name: \"bad_teacher\", algorithm: \"sgim-pb\", learner: (teachers: Some([\"PolicyTeacher34\"])))",
    )
    .unwrap();
    let output = common::sgim(&["check", file.to_str().unwrap()]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains("bad_teacher.ron"), "{message}");
    assert!(message.contains("learner.teachers"), "{message}");
    assert!(
        message.contains("\"PolicyTeacher34\" is not a teacher of sgim-pb; its teachers are PolicyTeacher0, ProceduralTeacher1"),
        "{message}"
    );
}

#[test]
fn one_named_teacher_keeps_its_strategy_and_drops_the_others() {
    let mut chosen = scenario("yumi_operator.ron");
    chosen.learner.teachers = Some(vec!["ProceduralTeacher3".to_string()]);
    let session = Session::new(chosen).unwrap();
    let strategies = session.learner().strategies();
    assert!(
        strategies.contains(&Strategy::Imitation(2)),
        "{strategies:?}"
    );
    assert!(
        !strategies
            .iter()
            .any(|s| matches!(s, Strategy::Mimicry(_) | Strategy::Imitation(0 | 1 | 3))),
        "{strategies:?}"
    );
    assert_eq!(
        session.learner().strategy_name(Strategy::Imitation(2)),
        "imitate:ProceduralTeacher3"
    );
}

#[test]
fn a_decomposed_suggestion_builds_when_only_touches_are_reached() {
    let mut session = Session::new(scenario("yumi_operator_only.ron")).unwrap();
    // A procedure request for a space above the touches, while only touches are reached.
    let request = next_request(&mut session, |session, request| {
        let memory = session.learner().memory();
        request.strategy == Strategy::OperatorProcedure
            && request.goal.space > 0
            && memory.reached(0)
            && (1..5).all(|space| !memory.reached(space))
    })
    .expect("such a request within the budget");
    let view = RequestView::previewed(&request, session.learner(), session.world());
    assert!(view.answerable, "{view:?}");
    let (procedure, pointing) = view.previews.clone().unwrap();
    assert!(procedure.buildable(), "{procedure:?}");
    let sgim::session::ScriptAnswer::Procedure(steps) = &procedure.answer else {
        panic!("a procedure: {procedure:?}");
    };
    assert!(
        steps.len() >= 2 && steps.iter().all(|(space, _)| space == "omega0"),
        "{steps:?}"
    );
    // The pointing of the same touch points lands in the goal's space nearer than the
    // procedure adapted to the few touches known, or at least as near.
    assert!(pointing.buildable(), "{pointing:?}");
    if let (Some(by_pointing), Some(by_procedure)) = (pointing.landing, procedure.landing) {
        assert!(
            by_pointing <= by_procedure + 1e-9,
            "{by_pointing} > {by_procedure}"
        );
    }
}

#[test]
fn either_kind_answers_any_request_and_is_credited_to_the_kind_given() {
    let mut session = Session::new(scenario("yumi_operator.ron")).unwrap();
    // A procedure request answered by pointing at the goal's touch points.
    let request = next_request(&mut session, |session, request| {
        request.strategy == Strategy::OperatorProcedure && session.learner().memory().reached(0)
    })
    .unwrap();
    let view = RequestView::previewed(&request, session.learner(), session.world());
    let (_, pointing) = view.previews.unwrap();
    let sgim::session::ScriptAnswer::Pointing(points) = &pointing.answer else {
        panic!("a pointing: {pointing:?}");
    };
    let yumi = session.world().yumi().unwrap();
    let policy = TouchScript::through(yumi, points).unwrap();
    let number = session
        .answer(OperatorAnswer::Policy(policy))
        .unwrap()
        .unwrap();
    let episode = &session.learner().memory().episodes()[number];
    assert_eq!(episode.strategy, Strategy::OperatorPolicy);
    // A pointing request answered by a procedure of touches.
    let request = next_request(&mut session, |_, request| {
        request.strategy == Strategy::OperatorPolicy
    })
    .unwrap();
    let view = RequestView::previewed(&request, session.learner(), session.world());
    let (procedure, _) = view.previews.unwrap();
    assert!(procedure.buildable(), "{procedure:?}");
    let sgim::session::ScriptAnswer::Procedure(steps) = &procedure.answer else {
        panic!("a procedure: {procedure:?}");
    };
    let spaces = session.world().spaces().to_vec();
    let steps = steps
        .iter()
        .map(|(name, point)| sgim::procedure::ProcedureStep {
            space: spaces.iter().position(|s| s.name == *name).unwrap(),
            point: point.clone(),
        })
        .collect();
    let number = session
        .answer(OperatorAnswer::Procedure(sgim::procedure::Procedure(steps)))
        .unwrap()
        .unwrap();
    let episode = &session.learner().memory().episodes()[number];
    assert_eq!(episode.strategy, Strategy::OperatorProcedure);
}

#[test]
fn an_operator_run_says_how_many_requests_it_filed_and_how_many_could_be_answered() {
    let run = RunFolder::new();
    common::ok(run.run(["scenarios/yumi_operator.ron", "--episodes", "1500"]));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.out.join("summary.json")).unwrap())
            .unwrap();
    let filed = summary["requests_filed"].as_u64().unwrap();
    assert!(filed > 0, "{summary}");
    for key in ["answerable_share", "answerable_share_after_1000"] {
        let share = summary[key].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&share), "{key}: {share}");
    }
    // A learner without the operator strategies files none, and says nothing of them.
    let plain = RunFolder::new();
    common::ok(plain.run(["scenarios/quick.ron", "--episodes", "50"]));
    let summary = std::fs::read_to_string(plain.out.join("summary.json")).unwrap();
    assert!(!summary.contains("requests_filed"), "{summary}");
    assert!(!summary.contains("answerable_share"), "{summary}");
}
