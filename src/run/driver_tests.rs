use std::path::Path;

use super::*;
use crate::session::operator_action::ScriptAnswer;
use crate::session::{Scenario, SessionEvent};

fn driver(dir: &Path, every: usize, live: bool, script: Option<OperatorScript>) -> Driver {
    let mut scenario = Scenario::embedded_default();
    scenario.episodes = 40;
    scenario.evaluation.every = every;
    scenario.learner.operator = true;
    // These tests are of the waiting protocol (the inbox's are in tests/it/inbox.rs and
    // console_worker.rs).
    scenario.operator = crate::learner::OperatorSettings::wait();
    let settings = DriverSettings {
        out: dir.to_path_buf(),
        start: OutputStart::Fresh,
        operator: script,
        live,
        save_every: 0,
        save_at_start: false,
        provenance: Default::default(),
    };
    Driver::new(Session::new(scenario).unwrap(), settings, None).unwrap()
}

#[test]
fn an_action_at_a_multiple_of_every_comes_after_that_evaluation() {
    let dir = tempfile::tempdir().unwrap();
    let mut driver = driver(dir.path(), 10, false, None);
    let mut events = Vec::new();
    while driver.episodes() < 10 {
        driver.step(&mut events).unwrap();
    }
    assert!(driver.session().evaluation_due());
    events.clear();
    let inject = OperatorAction::Inject(ScriptAnswer::Pointing(vec![[-0.12, 0.0]]));
    driver.apply(inject, &mut events).unwrap();
    match events.as_slice() {
        [
            SessionEvent::Evaluated(e),
            SessionEvent::Injected { episode: 10 },
            SessionEvent::Episode(r),
        ] => {
            assert_eq!(
                e.episode, 10,
                "evaluated on the 10 episodes before the injection"
            );
            assert!(r.operator_made);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_refused_action_changes_nothing_and_says_why() {
    let dir = tempfile::tempdir().unwrap();
    let mut driver = driver(dir.path(), 100, true, None);
    let mut events = Vec::new();
    let before = driver.episodes();
    let error = driver
        .apply(OperatorAction::Decline, &mut events)
        .unwrap_err();
    assert_eq!(error.to_string(), "no request is waiting for an answer");
    let error = driver
        .apply(OperatorAction::Budget(10_usize.pow(12)), &mut events)
        .unwrap_err();
    assert_eq!(
        error.to_string(),
        "budget 1000000000000: give a total between the 0 episodes already run and 100000000"
    );
    let error = driver
        .apply(OperatorAction::Save(None), &mut events)
        .unwrap_err();
    assert!(matches!(error, ActionError::NoSaveFile));
    assert_eq!(driver.episodes(), before);
    // Only the journal's start is written: nothing refused was journaled.
    assert!(driver.journal().unwrap().script().actions.is_empty());
}

#[test]
fn a_live_request_waits_and_a_scripted_answer_waits_for_its_request() {
    let dir = tempfile::tempdir().unwrap();
    let mut live = driver(dir.path(), 100, true, None);
    let mut events = Vec::new();
    let mut waited = false;
    for _ in 0..200 {
        if live.step(&mut events).unwrap() == Progress::Waiting {
            waited = true;
            break;
        }
    }
    assert!(waited, "SGIM-PB with the operator asks within 200 steps");
    let opened = events
        .iter()
        .filter(|e| matches!(e, SessionEvent::RequestOpened(_)))
        .count();
    assert_eq!(opened, 1);
    let at = live.episodes();
    // Asked again, it still waits and does not announce the request twice.
    assert_eq!(live.step(&mut events).unwrap(), Progress::Waiting);
    assert_eq!(
        events
            .iter()
            .filter(|e| matches!(e, SessionEvent::RequestOpened(_)))
            .count(),
        1
    );
    live.apply(OperatorAction::Decline, &mut events).unwrap();
    let journal = live.journal().unwrap().script().actions.clone();
    assert_eq!(journal, vec![TimedAction::at(at, OperatorAction::Decline)]);

    // The journal replayed headless: the decline waits for the request at `at`.
    let dir = tempfile::tempdir().unwrap();
    let script = OperatorScript::new(AnswerRule::Ask, journal);
    let mut replay = driver(dir.path(), 100, false, Some(script));
    let mut replayed = Vec::new();
    while replay.episodes() <= at && replay.step(&mut replayed).unwrap() == Progress::Ran {
        if replayed
            .iter()
            .any(|e| matches!(e, SessionEvent::Declined(DeclinedBy::Operator)))
        {
            break;
        }
    }
    assert_eq!(replay.episodes(), at);
    assert!(
        !replayed.iter().any(|e| matches!(e, SessionEvent::Error(_))),
        "{replayed:?}"
    );
}

#[test]
fn a_save_named_while_the_run_goes_never_replaces_a_journal_or_an_output() {
    let dir = tempfile::tempdir().unwrap();
    let mut driver = driver(dir.path(), 100, true, None);
    let mut events = Vec::new();
    driver.step(&mut events).unwrap();
    let journal = dir.path().join("operator_journal.ron");
    let before = std::fs::read(&journal).unwrap();
    for (target, what) in [
        (journal.clone(), "the operator's journal"),
        (
            dir.path().join("operator_journal.3.ron"),
            "the operator's journal",
        ),
        (dir.path().join("eval.csv"), "the run's output"),
    ] {
        let error = driver
            .apply(
                OperatorAction::Save(Some(target.display().to_string())),
                &mut events,
            )
            .unwrap_err();
        assert_eq!(
            error.to_string(),
            format!(
                "{}: the save would replace {what} {}; name another save file",
                target.display(),
                target.display()
            )
        );
    }
    assert_eq!(std::fs::read(&journal).unwrap(), before);
    // Elsewhere, the save is written.
    let elsewhere = dir.path().join("elsewhere.save");
    driver
        .apply(
            OperatorAction::Save(Some(elsewhere.display().to_string())),
            &mut events,
        )
        .unwrap();
    assert!(elsewhere.is_file());
}
