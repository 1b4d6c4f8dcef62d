//! The operator's inbox headless (SPEC 3): the stand-in operator `Top(every, max)` answers
//! the best-ranked request on its schedule and no more; a run resumed with open requests
//! continues exactly; summary.json counts the inbox.

use std::path::Path;

use crate::common::{self, RunFolder};

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// An operator script in `dir`.
fn script(dir: &Path, text: &str) -> std::path::PathBuf {
    let path = dir.join("operator.ron");
    std::fs::write(&path, text).unwrap();
    path
}

/// The episode numbers the operator made, from episodes.csv.
fn taught(episodes: &str) -> Vec<usize> {
    episodes
        .lines()
        .skip(1)
        .filter(|l| l.contains(",operator-policy,") || l.contains(",operator-procedure,"))
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect()
}

#[test]
fn the_stand_in_operator_answers_the_top_request_every_k_episodes_at_most_m_times() {
    let run = RunFolder::new();
    let top = script(run.dir.path(), "(answer: Top(every: 300, max: 3))");
    common::ok(run.run([
        "scenarios/yumi_operator_only.ron",
        "--episodes",
        "1500",
        "--operator",
        top.to_str().unwrap(),
    ]));
    let episodes = read(&run.out.join("episodes.csv"));
    assert_eq!(
        taught(&episodes),
        vec![300, 600, 900],
        "three answers, on time"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&read(&run.out.join("summary.json"))).unwrap();
    let filed = summary["requests_filed"].as_u64().unwrap();
    let expired = summary["requests_expired"].as_u64().unwrap();
    let mean = summary["inbox_mean"].as_f64().unwrap();
    assert!(filed > 100, "{summary}");
    // Every request filed is answered, expired or still open (at most 5).
    assert!(
        expired + 3 <= filed && filed <= expired + 3 + 5,
        "{summary}"
    );
    assert!((0.0..=5.0).contains(&mean), "{summary}");
    // Nothing waited: the run made exactly its budget of episodes.
    assert_eq!(episodes.lines().count(), 1501);
}

#[test]
fn a_run_resumed_with_open_requests_continues_as_the_straight_run() {
    let straight = RunFolder::new();
    let top = script(straight.dir.path(), "(answer: Top(every: 250, max: 4))");
    let top = top.to_str().unwrap();
    common::ok(straight.run([
        "scenarios/yumi_operator_only.ron",
        "--episodes",
        "1200",
        "--operator",
        top,
    ]));
    let split = RunFolder::new();
    common::ok(split.run([
        "scenarios/yumi_operator_only.ron",
        "--episodes",
        "620",
        "--operator",
        top,
    ]));
    let saved = sgim::session::read_unchecked(&split.save).unwrap();
    assert!(
        !saved.state.inbox.requests().is_empty(),
        "the save holds open requests"
    );
    common::ok(common::sgim(&[
        "resume",
        split.save.to_str().unwrap(),
        "--episodes",
        "580",
        "--operator",
        top,
    ]));
    assert_eq!(
        read(&straight.out.join("episodes.csv")),
        read(&split.out.join("episodes.csv")),
    );
    // The same evaluations, but for the one the split run made when it stopped at 620.
    let evaluations = |text: String| -> Vec<String> {
        text.lines()
            .filter(|l| !l.starts_with("620,"))
            .map(String::from)
            .collect()
    };
    assert_eq!(
        evaluations(read(&straight.out.join("eval.csv"))),
        evaluations(read(&split.out.join("eval.csv")))
    );
    assert_eq!(
        taught(&read(&straight.out.join("episodes.csv"))),
        vec![250, 500, 750, 1000]
    );
    let a = sgim::session::load(&straight.save).unwrap().session;
    let b = sgim::session::load(&split.save).unwrap().session;
    assert_eq!(a.learner().state.inbox, b.learner().state.inbox);
    assert_eq!(a.learner().state.rng, b.learner().state.rng);
}

#[test]
fn a_broken_inbox_setting_is_refused_naming_its_field() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.ron");
    std::fs::write(
        &path,
        "(name: \"bad\", learner: (operator: true), operator: (inbox: 0))",
    )
    .unwrap();
    let output = common::sgim(&["check", path.to_str().unwrap()]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("operator.inbox"), "{stderr}");
    let top = dir.path().join("top.ron");
    std::fs::write(&top, "(answer: Top(every: 0, max: 3))").unwrap();
    let output = common::sgim(&[
        "run",
        "scenarios/quick.ron",
        "--operator",
        top.to_str().unwrap(),
        "--out",
        dir.path().join("run").to_str().unwrap(),
    ]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("answer.Top.every"), "{stderr}");
}

#[test]
fn an_experiment_with_operator_scripts_and_its_report_say_what_the_answers_were_worth() {
    let dir = tempfile::tempdir().unwrap();
    let top = script(dir.path(), "(answer: Top(every: 200, max: 2))");
    let out = dir.path().join("experiment");
    common::ok(common::sgim(&[
        "experiment",
        "scenarios/yumi_operator_only.ron",
        "--seeds",
        "2",
        "--episodes",
        "600",
        "--operator",
        top.to_str().unwrap(),
        "--no-teachers",
        "--jobs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]));
    for id in [
        "yumi_operator_only-sgim-pb-alone-0-nn",
        "yumi_operator_only-sgim-pb-operator-1-nn",
    ] {
        assert!(out.join(id).join("summary.json").is_file(), "no run {id}");
    }
    let episodes = read(&out.join("yumi_operator_only-sgim-pb-operator-0-nn/episodes.csv"));
    assert_eq!(taught(&episodes), vec![200, 400]);
    let report = dir.path().join("report");
    common::ok(common::sgim(&[
        "report",
        out.to_str().unwrap(),
        "--out",
        report.to_str().unwrap(),
    ]));
    let text = read(&report.join("report.md"));
    let section = text
        .split("## Teaching")
        .nth(1)
        .and_then(|rest| rest.split("\n## ").next())
        .unwrap_or_else(|| panic!("no teaching table:\n{text}"));
    let rows: Vec<&str> = section
        .lines()
        .filter(|l| l.starts_with("| sgim-pb"))
        .collect();
    assert_eq!(rows.len(), 2, "{section}");
    // The arm without answers first: 0.0 answers, no reduction; the taught arm 2.0.
    assert!(
        rows[0].contains("| 0.0 |") && rows[0].ends_with("| - | - |"),
        "{}",
        rows[0]
    );
    assert!(rows[1].contains("| 2.0 |"), "{}", rows[1]);
    assert!(section.contains("first omega1"), "{section}");
}
