//! `sgim experiment` as a user drives it: plans and their shards, parallel runs that
//! resume after a kill without redoing what finished, a failing run that leaves the
//! others to finish, and reports over shards gathered from two places.

use crate::common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use common::{ok, sgim};

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Every file under `folder`, relative path -> bytes.
fn files(folder: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut found = BTreeMap::new();
    let mut stack = vec![folder.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let entry = entry.unwrap().path();
            if entry.is_dir() {
                stack.push(entry);
            } else {
                let bytes = std::fs::read(&entry).unwrap();
                found.insert(entry.strip_prefix(folder).unwrap().to_path_buf(), bytes);
            }
        }
    }
    found
}

fn record(folder: &Path, name: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(folder.join(name)).unwrap()).unwrap()
}

/// The statuses of the last invocation's runs in a record log.
fn statuses(log: &serde_json::Value) -> BTreeMap<String, String> {
    let sessions = log["sessions"].as_array().unwrap();
    sessions.last().unwrap()["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["id"].as_str().unwrap().to_string(),
                r["status"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn the_shards_of_a_plan_hold_every_run_exactly_once() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let plan = |extra: &[&str]| {
        let mut args = vec![
            "experiment",
            "--plan",
            "--seeds",
            "3",
            "--episodes",
            "50",
            "--eval-mode",
            "both",
            "--out",
            path(&out),
        ];
        args.extend_from_slice(extra);
        let output = ok(sgim(&args));
        text(&output.stdout)
            .lines()
            .map(str::to_string)
            .collect::<Vec<_>>()
    };
    let whole = plan(&[]);
    // 4 algorithms x 3 seeds x 2 modes, and the teachers in both modes.
    assert_eq!(whole.len(), 26);
    assert!(whole.iter().all(|line| line.starts_with("sgim run ")));
    let mut dealt: Vec<String> = Vec::new();
    for k in 1..=4 {
        let shard = format!("{k}/4");
        let lines = plan(&["--shard", &shard]);
        assert!(!lines.is_empty(), "shard {shard} is empty");
        dealt.extend(lines);
    }
    let mut sorted_whole = whole.clone();
    sorted_whole.sort();
    dealt.sort();
    assert_eq!(dealt, sorted_whole, "every run in exactly one shard");
    let bad = sgim(&[
        "experiment",
        "--plan",
        "--shard",
        "5/4",
        "--out",
        path(&out),
    ]);
    assert!(!bad.status.success());
    assert!(
        text(&bad.stderr).contains("`5/4` is not a shard"),
        "{}",
        text(&bad.stderr)
    );
}

#[test]
fn a_plan_line_makes_the_same_run_as_the_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let args = [
        "experiment",
        "--algorithms",
        "sgim-pb",
        "--seeds",
        "1",
        "--episodes",
        "300",
        "--no-teachers",
        "--out",
        path(&out),
    ];
    let mut planned = args.to_vec();
    planned.push("--plan");
    let plan = sgim(&planned);
    let line = text(&plan.stdout);
    let words = shlex::split(line.trim()).unwrap();
    assert_eq!(words[0], "sgim");
    ok(sgim(
        &words[1..].iter().map(String::as_str).collect::<Vec<_>>(),
    ));
    let folder = out.join("yumi_sgim_pb-sgim-pb-0-nn");
    let planned_files = files(&folder);
    std::fs::remove_dir_all(&folder).unwrap();
    ok(sgim(&args));
    let experiment_files = files(&folder);
    for name in [
        "episodes.csv",
        "eval.csv",
        "policy_sizes.csv",
        "strategy_choices.csv",
    ] {
        assert_eq!(
            planned_files[Path::new(name)],
            experiment_files[Path::new(name)],
            "{name}"
        );
    }
}

#[test]
#[allow(clippy::too_many_lines, clippy::cognitive_complexity)] // one user story, step by step: kill, resume, compare
fn a_killed_experiment_resumes_without_redoing_finished_runs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let args = [
        "experiment",
        "--seeds",
        "2",
        "--episodes",
        "4000",
        "--jobs",
        "1",
        "--out",
        path(&out),
    ];
    let mut child = common::spawn_quiet(args);
    // One run at a time: kill once a run is done and the next has begun writing.
    let started = Instant::now();
    loop {
        // Both seen in the same look at the folder.
        let (mut done, mut begun) = (false, false);
        for entry in std::fs::read_dir(&out).into_iter().flatten() {
            let folder = entry.unwrap().path();
            if folder.join("summary.json").exists() {
                done = true;
            } else if folder.join("episodes.csv").exists() {
                begun = true;
            }
        }
        if done && begun {
            break;
        }
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no run finished"
        );
        assert!(
            child.try_wait().unwrap().is_none(),
            "the experiment ended early"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let finished: Vec<PathBuf> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("summary.json").is_file())
        .collect();
    assert!(!finished.is_empty());
    assert!(finished.len() < 9, "the kill came after the end");
    let before: BTreeMap<PathBuf, Vec<u8>> = finished
        .iter()
        .map(|p| (p.clone(), std::fs::read(p.join("summary.json")).unwrap()))
        .collect();
    assert!(!out.join("experiment.json").exists());
    // A report made now leaves out the run the kill interrupted, and says so.
    let early = ok(sgim(&[
        "report",
        path(&out),
        "--out",
        path(&dir.path().join("early")),
    ]));
    assert!(
        text(&early.stderr).contains("left out, unfinished (no summary.json)"),
        "{}",
        text(&early.stderr)
    );
    let early = std::fs::read_to_string(dir.path().join("early/report.md")).unwrap();
    assert!(early.contains("1 unfinished run folders"), "{early}");

    ok(sgim(&args));
    let second = statuses(&record(&out, "experiment.json"));
    assert_eq!(second.len(), 9);
    for folder in &finished {
        let id = folder.file_name().unwrap().to_str().unwrap();
        assert_eq!(second[id], "skipped", "{id} was run again");
        assert_eq!(
            std::fs::read(folder.join("summary.json")).unwrap(),
            before[folder],
            "{id}'s outputs changed"
        );
    }
    assert_eq!(
        second.values().filter(|s| *s == "ran").count(),
        9 - finished.len()
    );
    // Now complete: a third time runs nothing, and its record follows the second's.
    let third = sgim(&args);
    assert!(third.status.success());
    let log = record(&out, "experiment.json");
    assert_eq!(log["sessions"].as_array().unwrap().len(), 2);
    assert!(statuses(&log).values().all(|s| s == "skipped"));
    assert!(
        text(&third.stdout).contains("0 ran, 9 already complete"),
        "{}",
        text(&third.stdout)
    );
}

#[test]
fn a_failing_run_is_reported_and_the_others_go_on() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    std::fs::create_dir_all(&out).unwrap();
    // A file where a run's folder should be.
    let blocker = out.join("yumi_sgim_pb-sagg-riac-0-nn");
    std::fs::write(&blocker, "not a folder").unwrap();
    let output = sgim(&[
        "experiment",
        "--algorithms",
        "random-policy,sagg-riac",
        "--seeds",
        "2",
        "--episodes",
        "200",
        "--out",
        path(&out),
    ]);
    assert_eq!(output.status.code(), Some(1));
    let stderr = text(&output.stderr);
    assert!(
        stderr.contains("run yumi_sgim_pb-sagg-riac-0-nn failed")
            && stderr.contains(path(&blocker)),
        "{stderr}"
    );
    let record = record(&out, "experiment.json");
    let statuses = statuses(&record);
    assert_eq!(statuses["yumi_sgim_pb-sagg-riac-0-nn"], "failed");
    assert_eq!(statuses.values().filter(|s| *s == "ran").count(), 4);
    assert_eq!(std::fs::read(&blocker).unwrap(), b"not a folder");
}

#[test]
fn bad_experiments_stop_before_any_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let planar = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/planar_arm.ron");
    let cases: [(&[&str], &str); 4] = [
        (
            &["--algorithms", "sgim-pb,nonsense"],
            "unknown algorithm `nonsense`",
        ),
        (&["--seeds", "0"], "--seeds: 0 seeds"),
        (
            &[planar, "--algorithms", "sgim-pb"],
            "algorithm: sgim-pb needs the YuMi world",
        ),
        (&["/nonexistent/x.ron"], "/nonexistent/x.ron"),
    ];
    for (extra, expected) in cases {
        let mut args = vec!["experiment", "--episodes", "10", "--out", path(&out)];
        args.extend_from_slice(extra);
        let output = sgim(&args);
        assert!(!output.status.success(), "{extra:?}");
        assert!(
            text(&output.stderr).contains(expected),
            "{extra:?}: {}",
            text(&output.stderr)
        );
        assert!(!out.join("experiment.json").exists());
    }
}

#[test]
fn a_report_over_two_shards_equals_the_report_over_one_folder() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b, merged) = (
        dir.path().join("a"),
        dir.path().join("b"),
        dir.path().join("c"),
    );
    for (shard, out) in [("1/2", &a), ("2/2", &b)] {
        ok(sgim(&[
            "experiment",
            "--seeds",
            "2",
            "--episodes",
            "300",
            "--jobs",
            "2",
            "--shard",
            shard,
            "--out",
            path(out),
        ]));
    }
    std::fs::create_dir_all(&merged).unwrap();
    for (from, bytes) in files(&a).into_iter().chain(files(&b)) {
        let to = merged.join(from);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::write(to, bytes).unwrap();
    }
    let (r1, r2, r3) = (
        dir.path().join("r1"),
        dir.path().join("r2"),
        dir.path().join("r3"),
    );
    ok(sgim(&["report", path(&a), path(&b), "--out", path(&r1)]));
    ok(sgim(&["report", path(&merged), "--out", path(&r2)]));
    // The order the folders are given in does not matter either.
    ok(sgim(&["report", path(&b), path(&a), "--out", path(&r3)]));
    let (f1, f2, f3) = (files(&r1), files(&r2), files(&r3));
    assert_eq!(f1, f2);
    assert_eq!(f1, f3);
    assert!(f1.contains_key(Path::new("report.md")));
    assert!(f1.contains_key(Path::new("fig4_global_nn.svg")));
    let report = text(&f1[Path::new("report.md")]);
    assert!(report.contains("| sgim-pb | nn | 2 |"), "{report}");
    assert!(
        report.contains("| 1/2 | 2 |") && report.contains("| 2/2 | 2 |"),
        "{report}"
    );
    // The same shard twice is the same runs, counted once.
    ok(sgim(&[
        "report",
        path(&a),
        path(&merged),
        "--out",
        path(&r3),
    ]));
    assert_eq!(files(&r3), f1);
}

#[test]
fn a_report_refuses_what_is_not_runs() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let output = sgim(&["report", path(&empty), "--out", path(&dir.path().join("r"))]);
    assert!(!output.status.success());
    assert!(
        text(&output.stderr).contains("no run folder"),
        "{}",
        text(&output.stderr)
    );
    let broken = dir.path().join("broken");
    std::fs::create_dir_all(&broken).unwrap();
    std::fs::write(broken.join("summary.json"), "{ not json").unwrap();
    let output = sgim(&[
        "report",
        path(&broken),
        "--out",
        path(&dir.path().join("r")),
    ]);
    assert!(!output.status.success());
    let stderr = text(&output.stderr);
    assert!(stderr.contains("broken/summary.json"), "{stderr}");
    // A record that is not one is named, not skipped.
    let with_record = dir.path().join("with-record");
    ok(sgim(&[
        "experiment",
        "--algorithms",
        "random-policy",
        "--seeds",
        "1",
        "--episodes",
        "50",
        "--no-teachers",
        "--out",
        path(&with_record),
    ]));
    std::fs::write(with_record.join("experiment.json"), "[1, 2").unwrap();
    let output = sgim(&[
        "report",
        path(&with_record),
        "--out",
        path(&dir.path().join("r")),
    ]);
    assert!(!output.status.success());
    let stderr = text(&output.stderr);
    assert!(stderr.contains("with-record/experiment.json"), "{stderr}");
    // And an experiment does not write over it.
    let again = sgim(&[
        "experiment",
        "--algorithms",
        "random-policy",
        "--seeds",
        "1",
        "--episodes",
        "50",
        "--no-teachers",
        "--out",
        path(&with_record),
    ]);
    assert!(!again.status.success());
    assert!(
        text(&again.stderr).contains("not an experiment record"),
        "{}",
        text(&again.stderr)
    );
    assert_eq!(
        std::fs::read(with_record.join("experiment.json")).unwrap(),
        b"[1, 2"
    );
}

#[test]
#[allow(clippy::too_many_lines)] // one user story, step by step: branch every arm, check each
fn an_experiment_from_a_save_runs_every_arm_on_every_seed_and_leaves_the_save_alone() {
    let dir = tempfile::tempdir().unwrap();
    let base = dir.path().join("base.save");
    ok(sgim(&[
        "run",
        "--episodes",
        "300",
        "--save",
        path(&base),
        "--out",
        path(&dir.path().join("base")),
    ]));
    let script = dir.path().join("teach.ron");
    std::fs::write(
        &script,
        "(answer: Decline, actions: [(episode: 300, action: Inject(Procedure([(\"omega1\", [0.12, 0.1])])))])",
    )
    .unwrap();
    let before = std::fs::read(&base).unwrap();
    let base_folder = files(&dir.path().join("base"));
    let out = dir.path().join("what-if");
    let args = [
        "experiment",
        "--from",
        path(&base),
        "--operator",
        path(&script),
        "--seeds",
        "2",
        "--episodes",
        "200",
        "--out",
        path(&out),
    ];
    let mut planned = args.to_vec();
    planned.push("--plan");
    let plan = text(&sgim(&planned).stdout);
    let lines: Vec<&str> = plan.lines().collect();
    assert_eq!(lines.len(), 4, "{plan}");
    assert!(
        lines.iter().all(|l| l.starts_with("sgim resume ")),
        "{plan}"
    );
    assert!(
        lines[2].contains("--operator") && lines[2].contains("--seed 0"),
        "{plan}"
    );

    ok(sgim(&args));
    assert_eq!(
        std::fs::read(&base).unwrap(),
        before,
        "the save branched from changed"
    );
    assert_eq!(
        files(&dir.path().join("base")),
        base_folder,
        "its run folder changed"
    );
    let statuses = statuses(&record(&out, "experiment.json"));
    let ids: Vec<&str> = statuses.keys().map(String::as_str).collect();
    assert_eq!(
        ids,
        [
            "base-alone-0-nn",
            "base-alone-1-nn",
            "base-teach-0-nn",
            "base-teach-1-nn"
        ]
    );
    // Each branch starts with the saved history; the taught arm's episode 300 is the
    // operator's.
    let history = |id: &str| {
        let episodes = std::fs::read_to_string(out.join(id).join("episodes.csv")).unwrap();
        episodes.lines().map(str::to_string).collect::<Vec<_>>()
    };
    let straight = history("base-alone-0-nn");
    let taught = history("base-teach-0-nn");
    assert_eq!(straight.len(), 501);
    assert_eq!(straight[..301], taught[..301]);
    assert!(
        taught[301].starts_with("300,operator-procedure,"),
        "{}",
        taught[301]
    );
    assert_ne!(
        history("base-alone-1-nn")[302..],
        straight[302..],
        "seeds differ"
    );

    // The report keeps the arms apart.
    let report_dir = dir.path().join("report");
    ok(sgim(&["report", path(&out), "--out", path(&report_dir)]));
    let report = std::fs::read_to_string(report_dir.join("report.md")).unwrap();
    assert!(
        report.contains("| sgim-pb from base | nn | 2 |"),
        "{report}"
    );
    assert!(
        report.contains("| sgim-pb + teach from base | nn | 2 |"),
        "{report}"
    );

    // Killed or not, a second time runs nothing.
    let again = sgim(&args);
    assert!(
        text(&again.stdout).contains("0 ran, 4 already complete"),
        "{}",
        text(&again.stdout)
    );
    // Options that do not fit a branch are refused.
    let mut bad = args.to_vec();
    bad.extend(["--eval-mode", "exec"]);
    let refused = sgim(&bad);
    assert!(!refused.status.success());
    assert!(
        text(&refused.stderr).contains("--eval-mode: a branch keeps"),
        "{}",
        text(&refused.stderr)
    );
}

/// A path that is no UTF-8 text is refused before anything is made, naming its option and
/// its bytes: `--plan` printed it with U+FFFD in their place, a command for another file.
#[test]
fn paths_that_are_not_text_are_refused_naming_the_option() {
    use std::ffi::OsStr;
    use std::os::unix::ffi::OsStrExt;
    let dir = tempfile::tempdir().unwrap();
    let odd = dir.path().join(OsStr::from_bytes(b"runs-\xff\xfe"));
    std::fs::create_dir(&odd).unwrap();
    let scenario = odd.join("quick.ron");
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/quick.ron"),
        &scenario,
    )
    .unwrap();
    let out = dir.path().join("out");
    let cases: [(Vec<&OsStr>, &str); 2] = [
        (
            vec![scenario.as_os_str(), "--out".as_ref(), out.as_os_str()],
            "a scenario: the path",
        ),
        (
            vec![
                "scenarios/quick.ron".as_ref(),
                "--out".as_ref(),
                odd.join("out").into_os_string().leak(),
            ],
            "--out: the path",
        ),
    ];
    for (args, expected) in cases {
        let output = common::command()
            .arg("experiment")
            .args(&args)
            .args(["--seeds", "1", "--plan"])
            .output()
            .unwrap();
        assert!(!output.status.success());
        let message = text(&output.stderr);
        assert!(message.contains(expected), "{message}");
        assert!(message.contains(r"runs-\xff\xfe"), "{message}");
        assert!(message.contains("is not UTF-8 text"), "{message}");
        assert!(!message.contains('\u{fffd}'), "{message}");
    }
    assert!(!out.exists() && !odd.join("out").exists(), "nothing made");
}
