//! Save and resume, driven as a user drives them: exact resumption in a fresh process,
//! crash safety under SIGKILL, and the refusals of broken saves.

mod common;

use common::sgim;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

use sgim::learner::{InverseRule, OperatorAnswer};
use sgim::session::{Scenario, Session, SessionEvent, load, save};

fn ok(output: Output) -> Output {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/saves")
        .join(name)
}

/// The learner state and evaluations of a save: everything after the scenario and the run
/// folder, which legitimately differ between a straight and a resumed run.
fn state_part(save: &str) -> &str {
    &save[save.find(",evaluations:").expect("a save")..]
}

#[test]
fn a_resumed_run_continues_exactly_like_the_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let (straight, split) = (dir.path().join("straight"), dir.path().join("split"));
    let (straight_save, split_save) = (
        dir.path().join("straight.ron"),
        dir.path().join("split.ron"),
    );
    let path = |p: &Path| p.to_str().unwrap().to_string();
    ok(sgim(&[
        "run",
        "scenarios/quick.ron",
        "--episodes",
        "300",
        "--out",
        &path(&straight),
        "--save",
        &path(&straight_save),
        "--save-every",
        "0",
    ]));
    ok(sgim(&[
        "run",
        "scenarios/quick.ron",
        "--episodes",
        "200",
        "--out",
        &path(&split),
        "--save",
        &path(&split_save),
        "--save-every",
        "50",
    ]));
    // A fresh process picks the run up and appends to its own folder.
    let resumed = ok(sgim(&["resume", &path(&split_save), "--episodes", "100"]));
    assert!(String::from_utf8_lossy(&resumed.stdout).contains("(appended)"));
    for file in ["episodes.csv", "eval.csv"] {
        assert_eq!(
            read(&straight.join(file)),
            read(&split.join(file)),
            "{file}"
        );
    }
    assert_eq!(read(&straight.join("episodes.csv")).lines().count(), 301);
    assert_eq!(
        state_part(&read(&straight_save)),
        state_part(&read(&split_save))
    );
}

#[test]
fn a_pending_operator_request_is_saved_and_answered_after_loading() {
    let dir = tempfile::tempdir().unwrap();
    let mut scenario = Scenario::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/quick.ron"
    )))
    .unwrap();
    scenario.learner.operator = true;
    let mut straight = Session::new(scenario.clone()).unwrap();
    let request = loop {
        match straight.step() {
            SessionEvent::AwaitingOperator(request) => break request,
            SessionEvent::Finished => panic!("no request in the whole run"),
            _ => {}
        }
    };
    let path = dir.path().join("pending.ron");
    save(&straight, &path, None).unwrap();
    let mut restored = load(&path).unwrap().session;
    assert_eq!(
        restored.step(),
        SessionEvent::AwaitingOperator(request.clone()),
        "the request is still open"
    );
    let drive = |session: &mut Session| {
        let mut events = Vec::new();
        for _ in 0..150 {
            let event = session.step();
            if let SessionEvent::AwaitingOperator(_) = event {
                session.answer(OperatorAnswer::Decline).unwrap();
            }
            events.push(event);
        }
        events
    };
    assert_eq!(drive(&mut straight), drive(&mut restored));
    assert_eq!(
        straight.learner().memory().episodes(),
        restored.learner().memory().episodes()
    );
}

#[test]
fn the_inverse_rule_goes_from_the_scenario_file_into_the_save_and_back() {
    let dir = tempfile::tempdir().unwrap();
    let scenario_file = dir.path().join("whole.ron");
    std::fs::write(
        &scenario_file,
        "(name: \"whole\", algorithm: \"sgim-pb\", seed: 7, episodes: 300,\n \
         evaluation: (every: 1000), learner: (inverse: Nearest(k: 7)))\n",
    )
    .unwrap();
    let scenario = Scenario::from_file(&scenario_file).unwrap();
    assert_eq!(scenario.learner.inverse, InverseRule::Nearest { k: 7 });
    let mut straight = Session::new(scenario).unwrap();
    assert_eq!(
        straight.learner().memory().inverse_rule(),
        InverseRule::Nearest { k: 7 }
    );
    while straight.learner().memory().len() < 150 {
        straight.step();
    }
    let path = dir.path().join("whole-save.ron");
    save(&straight, &path, None).unwrap();
    assert!(read(&path).contains("inverse:Nearest"));
    let mut restored = load(&path).unwrap().session;
    assert_eq!(
        restored.scenario().learner.inverse,
        InverseRule::Nearest { k: 7 }
    );
    assert_eq!(
        restored.learner().memory().inverse_rule(),
        InverseRule::Nearest { k: 7 },
        "the restored memory's L follows the saved scenario"
    );
    let drive = |session: &mut Session| {
        let mut events = Vec::new();
        while events.last() != Some(&SessionEvent::Finished) {
            events.push(session.step());
        }
        events
    };
    assert_eq!(drive(&mut straight), drive(&mut restored));
    assert_eq!(
        straight.learner().memory().episodes(),
        restored.learner().memory().episodes()
    );
}

#[test]
fn killing_the_process_while_it_autosaves_always_leaves_a_loadable_save() {
    let dir = tempfile::tempdir().unwrap();
    let save_path = dir.path().join("crash.ron");
    let out = dir.path().join("run");
    let mut kills = 0;
    for round in 0..8u64 {
        let mut child = Command::new(env!("CARGO_BIN_EXE_sgim"))
            .args([
                "run",
                "scenarios/quick.ron",
                "--episodes",
                "100000",
                "--save-every",
                "3",
            ])
            .arg("--save")
            .arg(&save_path)
            .arg("--out")
            .arg(&out)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(150 + 97 * round));
        child.kill().unwrap(); // SIGKILL on Unix
        child.wait().unwrap();
        kills += 1;
        if !save_path.exists() {
            continue;
        }
        let inspected = sgim(&["inspect", save_path.to_str().unwrap()]);
        assert!(
            inspected.status.success(),
            "after kill {kills}: {}",
            String::from_utf8_lossy(&inspected.stderr)
        );
        let leftovers: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".tmp"))
            .collect();
        // A temporary may be left by a kill mid-write, never the save itself broken.
        assert!(leftovers.len() <= 1, "{leftovers:?}");
    }
    assert!(save_path.exists(), "some autosave happened in {kills} runs");
}
