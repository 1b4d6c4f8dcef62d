//! Save and resume, driven as a user drives them: exact resumption in a fresh process,
//! crash safety under SIGKILL (the CSVs never ahead of the save), conversion of format 2.
//! Every run writes into a temporary folder. Broken saves: `tests/it/broken_saves.rs`.

use crate::common;

use common::{ok, sgim};

use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

use sgim::learner::{InverseRule, OperatorAnswer};
use sgim::session::{Scenario, Session, SessionStep, load, read_header, save};

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/saves")
        .join(name)
}

/// The state of a save (learner state and evaluations): the head's run folder
/// legitimately differs between a straight and a resumed run, and so do the segments the
/// autosaves fell into.
fn body(path: &Path) -> Vec<u8> {
    common::state_bytes(path)
}

#[test]
fn a_resumed_run_continues_exactly_like_the_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let (straight, split) = (dir.path().join("straight"), dir.path().join("split"));
    let (straight_save, split_save) = (
        dir.path().join("straight.save"),
        dir.path().join("split.save"),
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
    assert_eq!(body(&straight_save), body(&split_save));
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
    scenario.operator = sgim::learner::OperatorSettings::wait();
    let mut straight = Session::new(scenario.clone()).unwrap();
    let request = loop {
        match straight.step() {
            SessionStep::AwaitingOperator(request) => break request,
            SessionStep::Finished => panic!("no request in the whole run"),
            _ => {}
        }
    };
    let path = dir.path().join("pending.save");
    save(&straight, &path, None).unwrap();
    let mut restored = load(&path).unwrap().session;
    assert_eq!(
        restored.step(),
        SessionStep::AwaitingOperator(request.clone()),
        "the request is still open"
    );
    let drive = |session: &mut Session| {
        let mut events = Vec::new();
        for _ in 0..150 {
            let event = session.step();
            if let SessionStep::AwaitingOperator(_) = event {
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
    let path = dir.path().join("whole.save");
    save(&straight, &path, None).unwrap();
    let header = read_header(&path).unwrap();
    assert_eq!(
        header.scenario.learner.inverse,
        InverseRule::Nearest { k: 7 }
    );
    assert_eq!(header.episodes, 150);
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
        while events.last() != Some(&SessionStep::Finished) {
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
    let save_path = dir.path().join("crash.save");
    let out = dir.path().join("run");
    let mut kills = 0;
    for round in 0..8u64 {
        let mut child = common::command()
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
        // A kill mid-write may leave its temporary, never the save itself broken; the next
        // writer, holding the lock, removes it.
        assert!(leftovers.len() <= 1, "{leftovers:?}");
    }
    assert!(save_path.exists(), "some autosave happened in {kills} runs");
}

/// The run killed and resumed: 400 episodes of `quick`, evaluated every 50, saved every 20.
fn crash_run_args(dir: &Path) -> Vec<String> {
    [
        "run",
        "scenarios/quick.ron",
        "--episodes",
        "400",
        "--eval-every",
        "50",
        "--save-every",
        "20",
        "--out",
        dir.join("run").to_str().unwrap(),
        "--save",
        dir.join("run.save").to_str().unwrap(),
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// The first field of each data row of a CSV.
fn first_fields(text: &str) -> Vec<usize> {
    text.lines()
        .skip(1)
        .map(|line| line.split(',').next().unwrap().parse().unwrap())
        .collect()
}

/// Spawns `sgim` with `args` from the package root, quietly.
fn spawn(args: &[String]) -> std::process::Child {
    common::spawn_quiet(args)
}

use common::wait_for;

/// SIGKILL at 30 seeded random moments of a run, then `sgim resume`: every time, the CSVs
/// number their episodes and evaluations once each, in order, and equal the uninterrupted
/// run's byte for byte (every output but `summary.json`, which holds timings, and the
/// figures, which draw the same numbers). The moments are drawn over the run's life after
/// its first save (made before the first episode: before it there is nothing to resume).
#[test]
fn a_run_killed_at_random_moments_resumes_into_the_uninterrupted_runs_files() {
    let reference = tempfile::tempdir().unwrap();
    let mut child = spawn(&crash_run_args(reference.path()));
    wait_for(&reference.path().join("run.save"));
    let saved = Instant::now();
    assert!(child.wait().unwrap().success());
    let span_ms = saved.elapsed().as_millis() as u64 + 20;
    let deterministic = [
        "episodes.csv",
        "eval.csv",
        "strategy_choices.csv",
        "policy_sizes.csv",
    ];
    let expected: Vec<String> = deterministic
        .iter()
        .map(|f| read(&reference.path().join("run").join(f)))
        .collect();
    assert_eq!(first_fields(&expected[0]), (0..400).collect::<Vec<_>>());
    let expected_body = body(&reference.path().join("run.save"));

    let mut state = 7u64;
    let mut waits = Vec::new();
    for trial in 0..30 {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        let wait_ms = (state >> 33) % span_ms;
        waits.push(wait_ms);
        let dir = tempfile::tempdir().unwrap();
        let mut child = spawn(&crash_run_args(dir.path()));
        let save = dir.path().join("run.save");
        wait_for(&save);
        std::thread::sleep(Duration::from_millis(wait_ms));
        child.kill().unwrap(); // SIGKILL on Unix
        child.wait().unwrap();
        let output = sgim(&["resume", save.to_str().unwrap()]);
        assert!(
            output.status.success(),
            "trial {trial}, killed {wait_ms} ms after the first save: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let run = dir.path().join("run");
        let episodes = read(&run.join("episodes.csv"));
        assert_eq!(
            first_fields(&episodes),
            (0..400).collect::<Vec<_>>(),
            "trial {trial}, killed {wait_ms} ms after the first save"
        );
        let evaluated = first_fields(&read(&run.join("eval.csv")));
        assert_eq!(
            evaluated,
            (0..=8).map(|k| k * 50).collect::<Vec<_>>(),
            "trial {trial}, killed {wait_ms} ms after the first save"
        );
        for (file, expected) in deterministic.iter().zip(&expected) {
            assert_eq!(
                &read(&run.join(file)),
                expected,
                "trial {trial}, killed {wait_ms} ms after the first save: {file}"
            );
        }
        assert!(
            body(&save) == expected_body,
            "trial {trial}, killed {wait_ms} ms after the first save: the final save differs"
        );
        let leftovers: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".tmp"))
            .collect();
        assert!(leftovers.is_empty(), "trial {trial}: {leftovers:?}");
    }
    println!("killed 0 to {span_ms} ms after the first save: {waits:?}");
}

#[test]
fn a_format_2_save_is_converted_by_resume_and_its_outputs_written_anew() {
    let dir = tempfile::tempdir().unwrap();
    let save_path = dir.path().join("old.ron");
    std::fs::copy(fixture("valid.ron"), &save_path).unwrap();
    let out = dir.path().join("run");
    let output = ok(sgim(&[
        "resume",
        save_path.to_str().unwrap(),
        "--episodes",
        "10",
        "--out",
        out.to_str().unwrap(),
    ]));
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains(&format!(
            "{}: converted from format 2 to format 6",
            save_path.display()
        )),
        "{text}"
    );
    assert!(text.contains("now 30 episodes"), "{text}");
    let header = read_header(&save_path).unwrap();
    assert_eq!((header.format_version, header.episodes), (6, 30));
    assert_eq!(
        first_fields(&read(&out.join("episodes.csv"))),
        (0..30).collect::<Vec<_>>()
    );
}

#[test]
fn outputs_gone_from_the_run_folder_are_written_anew_from_the_save() {
    let dir = tempfile::tempdir().unwrap();
    let args = crash_run_args(dir.path());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    ok(sgim(&args));
    let run = dir.path().join("run");
    let before = read(&run.join("episodes.csv"));
    std::fs::remove_file(run.join("episodes.csv")).unwrap();
    let save = dir.path().join("run.save");
    let output = ok(sgim(&["resume", save.to_str().unwrap()]));
    assert!(
        String::from_utf8_lossy(&output.stdout).contains("(written anew from the save)"),
        "{}",
        String::from_utf8_lossy(&output.stdout)
    );
    assert_eq!(read(&run.join("episodes.csv")), before);
}

#[test]
fn an_episode_count_that_overflows_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let save_path = dir.path().join("old.ron");
    std::fs::copy(fixture("valid.ron"), &save_path).unwrap();
    let output = sgim(&[
        "resume",
        save_path.to_str().unwrap(),
        "--episodes",
        "18446744073709551615",
        "--out",
        dir.path().join("run").to_str().unwrap(),
    ]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("--episodes 18446744073709551615: with the 20 episodes saved"),
        "{message}"
    );
    assert!(!dir.path().join("run").exists());
    assert_eq!(
        std::fs::read(&save_path).unwrap(),
        std::fs::read(fixture("valid.ron")).unwrap()
    );
}
