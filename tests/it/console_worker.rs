//! The console's worker, driven by operator actions at fixed episodes the way a person
//! would (answers, declines, an injection, a rule change), gives the same run as
//! `sgim run --operator` with the journal it wrote; and a console save resumed in the
//! console continues exactly.
// The console is the `tui` feature; without it (`--no-default-features`) there is none.
#![cfg(feature = "tui")]

use crate::common;
use std::path::Path;
use std::time::Duration;

use sgim::console::load_error::LoadError;
use sgim::console::{Command, Worker};
use sgim::run::Driver;
use sgim::run::prepared_run::{NewRun, PreparedRun, ResumeRun, prepare_new, prepare_resume};
use sgim::session::suggestion_preview::nearer_preview;
use sgim::session::{AnswerRule, OperatorAction, Scenario, ScriptAnswer};

const EPISODES: usize = 240;

/// The operator scenario, shortened, in the waiting protocol, written where both runs
/// read it.
fn scenario_file(dir: &Path) -> std::path::PathBuf {
    scenario_in(dir, "Wait")
}

/// The operator scenario, shortened, in `mode` (`Wait` or `Inbox`).
fn scenario_in(dir: &Path, mode: &str) -> std::path::PathBuf {
    let text = read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/yumi_operator.ron"))
        .replace("episodes: 25000,", &format!("episodes: {EPISODES},"))
        .replace("every: 250,", "every: 60,")
        .replace("mode: Inbox,", &format!("mode: {mode},"));
    assert!(text.contains(&format!("mode: {mode},")), "{text}");
    let path = dir.join(format!("operator_{mode}.ron"));
    std::fs::write(&path, text).unwrap();
    path
}

/// The person at the inbox: every 40 episodes answers the best-ranked request with the
/// teacher's suggestion (the kind previewed nearer), every 60 dismisses the last one; the
/// learner runs between, never waiting.
fn operate_inbox(worker: &mut Worker) -> (usize, usize) {
    let mut events = Vec::new();
    let mut acted = std::collections::BTreeSet::new();
    let (mut answered, mut dismissed) = (0, 0);
    loop {
        // The person reads the inbox as the console shows it: previewed.
        worker.preview_inbox(usize::MAX);
        let driver = worker.driver().unwrap();
        let episodes = driver.episodes();
        if worker.snapshot().state == sgim::console::RunState::Finished {
            return (answered, dismissed);
        }
        assert!(driver.pending_request().is_none(), "the inbox never waits");
        let inbox = driver.inbox();
        // An answer once the budget is spent is refused (a replay never reaches it).
        let fresh = episodes > 0 && episodes < EPISODES && !acted.contains(&episodes);
        let action = if fresh && episodes.is_multiple_of(40) && !inbox.is_empty() {
            let top = &inbox[0];
            let previews = top.previews.as_ref().expect("previewed in the console");
            let prefers_pointing = top.request.strategy == sgim::learner::Strategy::OperatorPolicy;
            let answer = nearer_preview(previews, prefers_pointing)
                .map_or(ScriptAnswer::Decline, |p| p.answer.clone());
            answered += 1;
            Some(OperatorAction::AnswerRequest(top.id().unwrap(), answer))
        } else if fresh && episodes.is_multiple_of(60) && inbox.len() > 1 {
            dismissed += 1;
            Some(OperatorAction::Dismiss(inbox.last().unwrap().id().unwrap()))
        } else {
            None
        };
        if action.is_some() {
            acted.insert(episodes);
        }
        act_or_step(worker, action, &mut events);
        events.clear();
    }
}

/// One move of the scripted person: the action, or else one episode (one at a time, so
/// every action lands at its episode).
fn act_or_step(
    worker: &mut Worker,
    action: Option<OperatorAction>,
    events: &mut Vec<sgim::console::WorkerEvent>,
) {
    match action {
        Some(action) => worker.handle(Command::Act(action), events),
        None => {
            worker.handle(Command::StepOnce, events);
            worker.work(Duration::from_secs(5), events);
        }
    }
}

fn worker_of(prepared: PreparedRun) -> Worker {
    let driver = Driver::new(prepared.session, prepared.settings, Some(prepared.writer)).unwrap();
    Worker::new(
        driver,
        Box::new(|_| Err(LoadError::Unavailable("no loading here"))),
    )
}

fn new_worker(scenario: &Path, out: &Path, save: &Path) -> Worker {
    let prepared = prepare_new(NewRun {
        scenario: Scenario::from_file(scenario).unwrap(),
        scenario_path: Some(scenario),
        operator: None,
        out: Some(out.to_path_buf()),
        save: Some(save.to_path_buf()),
        save_every: Some(0),
        live: true,
        overwrite: false,
    })
    .unwrap();
    worker_of(prepared)
}

/// The person: injects a pointing at episode 30, switches to ProceduralTeacher2's rule at
/// 120 and back to asking at 160, answers requests opened at an even episode count with
/// the teacher's suggestion and declines the others; stops at `until` episodes.
fn operate(worker: &mut Worker, until: usize) {
    let mut events = Vec::new();
    let mut done_at = std::collections::BTreeSet::new();
    loop {
        let driver = worker.driver().unwrap();
        let episodes = driver.episodes();
        if episodes >= until || worker.snapshot().state == sgim::console::RunState::Finished {
            return;
        }
        let once = |at: usize| episodes == at && !done_at.contains(&at);
        let action = if once(30) {
            Some(OperatorAction::Inject(ScriptAnswer::Pointing(vec![
                [-0.12, 0.0],
                [0.1, 0.1],
            ])))
        } else if once(120) {
            Some(OperatorAction::Rule(AnswerRule::Teacher(
                "ProceduralTeacher2".parse().unwrap(),
            )))
        } else if once(160) {
            Some(OperatorAction::Rule(AnswerRule::Ask))
        } else if let Some(request) = driver.pending_request() {
            // An answer the learner refuses (a space not reached yet) leaves the request
            // open, as in the console; the person then declines.
            let refused = events
                .iter()
                .any(|e| matches!(e, sgim::console::WorkerEvent::Refused(_)));
            events.clear();
            Some(match (&request.suggestion, request.episode % 2, refused) {
                (Some(answer), 0, false) => OperatorAction::Answer(answer.clone()),
                _ => OperatorAction::Decline,
            })
        } else {
            None
        };
        if matches!(
            action,
            Some(OperatorAction::Inject(_) | OperatorAction::Rule(_))
        ) {
            done_at.insert(episodes);
        }
        // After an action its events are kept: the next turn reads whether it was refused.
        let stepping = action.is_none();
        act_or_step(worker, action, &mut events);
        if stepping {
            events.clear();
        }
    }
}

fn finish(worker: &mut Worker) {
    let mut events = Vec::new();
    worker.handle(Command::Quit, &mut events);
    assert!(worker.ended());
}

/// `sgim run SCENARIO --operator FOLDER/operator_journal.ron` into `dir/replay`; the
/// replay's folder.
fn replay_journal(scenario: &Path, folder: &Path, dir: &Path) -> std::path::PathBuf {
    let replay = dir.join("replay");
    common::ok(common::sgim(&[
        "run",
        scenario.to_str().unwrap(),
        "--operator",
        folder.join("operator_journal.ron").to_str().unwrap(),
        "--out",
        replay.to_str().unwrap(),
        "--save",
        dir.join("replay.save").to_str().unwrap(),
    ]));
    replay
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_console_session_and_the_replay_of_its_journal_are_the_same_run() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario_file(dir.path());
    let console = dir.path().join("console");
    let mut worker = new_worker(&scenario, &console, &dir.path().join("console.save"));
    operate(&mut worker, usize::MAX);
    finish(&mut worker);
    let journal = read(&console.join("operator_journal.ron"));
    assert!(journal.contains("Inject(Pointing("), "{journal}");
    assert!(journal.contains("Answer("), "{journal}");
    assert!(journal.contains("Decline"), "{journal}");
    assert!(
        journal.contains("Rule(Teacher(\"ProceduralTeacher2\"))"),
        "{journal}"
    );

    let replay = replay_journal(&scenario, &console, dir.path());
    for file in [
        "episodes.csv",
        "eval.csv",
        "strategy_choices.csv",
        "policy_sizes.csv",
    ] {
        assert_eq!(
            read(&console.join(file)),
            read(&replay.join(file)),
            "{file} differs"
        );
    }
    let episodes = read(&console.join("episodes.csv"));
    assert_eq!(episodes.lines().count(), EPISODES + 1);
    assert!(
        episodes.contains(",operator-procedure,"),
        "the operator answered some requests"
    );

    let a = sgim::session::load(&dir.path().join("console.save"))
        .unwrap()
        .session;
    let b = sgim::session::load(&dir.path().join("replay.save"))
        .unwrap()
        .session;
    assert_eq!(
        a.learner().memory().episodes(),
        b.learner().memory().episodes()
    );
    assert_eq!(a.learner().state.rng, b.learner().state.rng);
    assert_eq!(a.learner().state.interest, b.learner().state.interest);
    assert_eq!(a.learner().state.pending, b.learner().state.pending);
    assert_eq!(a.evaluations(), b.evaluations());
}

#[test]
fn a_console_session_answering_from_the_inbox_and_its_journal_replay_are_the_same_run() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario_in(dir.path(), "Inbox");
    let console = dir.path().join("console");
    let mut worker = new_worker(&scenario, &console, &dir.path().join("console.save"));
    let (answered, dismissed) = operate_inbox(&mut worker);
    finish(&mut worker);
    assert!(answered >= 3 && dismissed >= 1, "{answered} {dismissed}");
    let journal = read(&console.join("operator_journal.ron"));
    assert_eq!(
        journal.matches("AnswerRequest(").count(),
        answered,
        "{journal}"
    );
    assert_eq!(journal.matches("Dismiss(").count(), dismissed, "{journal}");

    let replay = replay_journal(&scenario, &console, dir.path());
    for file in ["episodes.csv", "eval.csv", "strategy_choices.csv"] {
        assert_eq!(
            read(&console.join(file)),
            read(&replay.join(file)),
            "{file} differs"
        );
    }
    let episodes = read(&console.join("episodes.csv"));
    let taught = episodes
        .lines()
        .filter(|l| l.contains(",operator-policy,") || l.contains(",operator-procedure,"))
        .count();
    assert_eq!(taught, answered, "each answer is one operator episode");
    let a = sgim::session::load(&dir.path().join("console.save"))
        .unwrap()
        .session;
    let b = sgim::session::load(&dir.path().join("replay.save"))
        .unwrap()
        .session;
    assert_eq!(a.learner().state.inbox, b.learner().state.inbox);
    assert_eq!(a.learner().state.interest, b.learner().state.interest);
}

#[test]
fn a_console_save_resumed_in_the_console_continues_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario_file(dir.path());
    let whole = dir.path().join("whole");
    let mut worker = new_worker(&scenario, &whole, &dir.path().join("whole.save"));
    operate(&mut worker, usize::MAX);
    finish(&mut worker);

    let parts = dir.path().join("parts");
    let save = dir.path().join("parts.save");
    let mut worker = new_worker(&scenario, &parts, &save);
    operate(&mut worker, 100);
    let mut events = Vec::new();
    worker.handle(Command::Act(OperatorAction::Save(None)), &mut events);
    drop(worker);
    let mut worker = worker_of(
        prepare_resume(ResumeRun {
            live: true,
            ..ResumeRun::of(&save)
        })
        .unwrap(),
    );
    assert_eq!(worker.driver().unwrap().episodes(), 100);
    operate(&mut worker, usize::MAX);
    finish(&mut worker);
    assert_eq!(
        read(&whole.join("episodes.csv")),
        read(&parts.join("episodes.csv"))
    );
    assert_eq!(read(&whole.join("eval.csv")), read(&parts.join("eval.csv")));
    // The resumed session continued the journal (with the save the person made at 100),
    // so replaying it gives the whole run again.
    let journal = read(&parts.join("operator_journal.ron"));
    assert!(journal.contains("Save(None)"), "{journal}");
    let replay = replay_journal(&scenario, &parts, dir.path());
    assert_eq!(
        read(&whole.join("episodes.csv")),
        read(&replay.join("episodes.csv"))
    );
}

/// `sgim bench console ARGS --json` run in `dir`, its report.
fn console_bench(args: &[&str], dir: &Path) -> serde_json::Value {
    let output = common::ok(
        common::command()
            .args(["bench", "console"])
            .args(args)
            .arg("--json")
            .current_dir(dir)
            .output()
            .unwrap(),
    );
    serde_json::from_slice(&output.stdout).unwrap()
}

/// Each key of `report` holds a number above 0.
fn assert_positive(report: &serde_json::Value, keys: &[&str]) {
    for key in keys {
        assert!(
            report[key].as_f64().is_some_and(|v| v > 0.0),
            "{key}: {report}"
        );
    }
}

#[test]
fn the_console_benchmark_reports_its_keys() {
    let dir = tempfile::tempdir().unwrap();
    let report = console_bench(&["--episodes", "300"], dir.path());
    assert_positive(
        &report,
        &[
            "headless_episodes_per_second",
            "console_episodes_per_second",
            "ratio",
            "frame_ms_p50",
            "frame_ms_p99",
        ],
    );
    // A short run may end before the first key (one every 100 ms).
    assert!(
        report["key_to_frame_ms_p99"]
            .as_f64()
            .is_some_and(|v| v >= 0.0)
    );
    assert_eq!(report["episodes"], 300);
    assert!(
        report.get("requests_filed").is_none(),
        "no operator, no inbox: {report}"
    );
}

#[test]
fn the_console_benchmark_of_an_operator_scenario_reports_the_inbox_and_the_pace_without_it() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario_in(dir.path(), "Inbox");
    let report = console_bench(
        &[scenario.to_str().unwrap(), "--episodes", "300"],
        dir.path(),
    );
    assert_positive(
        &report,
        &[
            "console_without_operator_episodes_per_second",
            "operator_pace_ratio",
            "inbox_mean",
        ],
    );
    let filed = report["requests_filed"].as_u64().unwrap();
    let expired = report["requests_expired"].as_u64().unwrap();
    assert!(filed > 0 && expired <= filed, "{report}");
}
