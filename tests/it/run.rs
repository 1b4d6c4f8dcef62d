//! `sgim run` driven as a user drives it: outputs, determinism, arguments, refusals.

use crate::common;

use common::sgim;

use std::path::Path;
use std::process::Output;

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Runs into `dir`, saving there too: tests running at once on one scenario and seed would
/// otherwise share the default save `saves/<scenario>-<seed>.ron` and its lock.
fn run_into(dir: &Path, args: &[&str]) -> Output {
    let save = dir.join("run.save");
    let mut all = vec!["run"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--out", dir.to_str().unwrap()]);
    all.extend_from_slice(&["--save", save.to_str().unwrap()]);
    let output = sgim(&all);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

#[test]
#[allow(clippy::cognitive_complexity)] // one check per output file, in the order SPEC 5 lists them
fn a_run_writes_every_output_with_the_specified_headers() {
    let dir = tempfile::tempdir().unwrap();
    run_into(
        dir.path(),
        &[
            "scenarios/yumi_sagg_riac.ron",
            "--episodes",
            "250",
            "--eval-every",
            "100",
        ],
    );
    let eval = read(&dir.path().join("eval.csv"));
    let lines: Vec<&str> = eval.lines().collect();
    assert_eq!(
        lines[0],
        "episode,global,omega0,omega1,omega2,omega3,omega4,omega0_raw,omega1_raw,omega2_raw,omega3_raw,omega4_raw"
    );
    let episodes_evaluated: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(episodes_evaluated, ["0", "100", "200", "250"]);
    assert!(
        lines[1].starts_with("0,5,5,5,5,5,5,"),
        "nothing is reached before the first episode"
    );
    let episodes = read(&dir.path().join("episodes.csv"));
    let rows: Vec<&str> = episodes.lines().collect();
    assert_eq!(
        rows[0],
        "episode,strategy,goal_space,goal,procedure,policy_size,duration_s,cancelled,omega0,omega1,omega2,omega3,omega4"
    );
    assert_eq!(rows.len(), 251);
    for (i, row) in rows[1..].iter().enumerate() {
        let fields: Vec<&str> = row.split(',').collect();
        assert_eq!(fields.len(), 13, "{row}");
        assert_eq!(fields[0], i.to_string());
        assert_eq!(fields[1], "policy");
        // Robot time: at least the nominal second per primitive started.
        let seconds: f64 = fields[6].parse().expect("a duration");
        assert!(seconds > 0.0, "{row}");
        assert!(fields[7] == "true" || fields[7] == "false");
        if fields[7] == "true" {
            assert!(
                fields[8..].iter().all(|f| f.is_empty()),
                "a cancelled episode reaches nothing: {row}"
            );
        }
    }
    let sizes = read(&dir.path().join("policy_sizes.csv"));
    assert!(sizes.starts_with("space,size,share\n"), "{sizes}");
    let choices = read(&dir.path().join("strategy_choices.csv"));
    assert!(
        choices.starts_with("space,strategy,uniform,interest\n"),
        "{choices}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&read(&dir.path().join("summary.json"))).unwrap();
    assert_eq!(summary["scenario"], "yumi_sagg_riac");
    assert_eq!(summary["algorithm"], "sagg-riac");
    assert_eq!(summary["episodes"], 250);
    assert!(summary["episodes_per_second"].as_f64().unwrap() > 0.0);
    assert_eq!(summary["geometry"]["table_width"], 0.6);
    assert_eq!(summary["geometry"]["object_radius"], 0.04);
    for space in ["global", "omega0", "omega4"] {
        assert!(summary["final_errors"][space].is_number(), "{summary}");
    }
    assert!(
        summary["interest_shares"]["omega0"].is_object(),
        "{summary}"
    );
    for figure in ["evaluation.svg", "strategies.svg", "policy_sizes.svg"] {
        assert!(
            read(&dir.path().join(figure)).starts_with("<svg"),
            "{figure}"
        );
    }
}

#[test]
fn the_same_seed_gives_the_same_files_and_another_seed_does_not() {
    let (a, b, c) = (
        tempfile::tempdir().unwrap(),
        tempfile::tempdir().unwrap(),
        tempfile::tempdir().unwrap(),
    );
    let args = [
        "scenarios/yumi_sagg_riac.ron",
        "--episodes",
        "300",
        "--eval-every",
        "100",
        "--seed",
        "4",
    ];
    run_into(a.path(), &args);
    run_into(b.path(), &args);
    run_into(
        c.path(),
        &[
            "scenarios/yumi_sagg_riac.ron",
            "--episodes",
            "300",
            "--eval-every",
            "100",
            "--seed",
            "5",
        ],
    );
    for file in ["episodes.csv", "eval.csv", "policy_sizes.csv"] {
        assert_eq!(
            read(&a.path().join(file)),
            read(&b.path().join(file)),
            "{file}"
        );
    }
    assert_ne!(
        read(&a.path().join("episodes.csv")),
        read(&c.path().join("episodes.csv"))
    );
}

#[test]
fn strategy_choices_count_every_episode_with_a_goal_and_the_shares_follow_the_interest() {
    let dir = tempfile::tempdir().unwrap();
    run_into(dir.path(), &["scenarios/quick.ron", "--eval-every", "300"]);
    let choices = read(&dir.path().join("strategy_choices.csv"));
    let mut lines = choices.lines();
    assert_eq!(lines.next(), Some("space,strategy,uniform,interest"));
    // (space, strategy) -> (uniform, interest)
    let mut counts = std::collections::BTreeMap::new();
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 4, "{line}");
        let parse = |f: &str| f.parse::<usize>().unwrap();
        let cell = (parse(fields[2]), parse(fields[3]));
        assert!(
            counts
                .insert((fields[0].to_string(), fields[1].to_string()), cell)
                .is_none()
        );
    }
    // Every space and every SGIM-PB strategy has its row, zeros included.
    assert_eq!(counts.len(), 5 * 7, "{choices}");
    let mut with_goal = std::collections::BTreeMap::new();
    for row in read(&dir.path().join("episodes.csv")).lines().skip(1) {
        let fields: Vec<&str> = row.split(',').collect();
        if !fields[2].is_empty() {
            *with_goal
                .entry((fields[2].to_string(), fields[1].to_string()))
                .or_insert(0usize) += 1;
        }
    }
    assert_eq!(
        with_goal.values().sum::<usize>(),
        300,
        "SGIM-PB always has a goal"
    );
    for (key, (uniform, interest)) in &counts {
        assert_eq!(
            uniform + interest,
            with_goal.get(key).copied().unwrap_or(0),
            "{key:?}"
        );
    }
    let interest_total: usize = counts.values().map(|c| c.1).sum();
    assert!(
        interest_total > 0,
        "some draws followed the interest: {choices}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&read(&dir.path().join("summary.json"))).unwrap();
    let shares = summary["interest_shares"].as_object().unwrap();
    assert_eq!(shares.len(), 5, "{summary}");
    for (space, per_strategy) in shares {
        let space_total: usize = counts
            .iter()
            .filter(|((s, _), _)| s == space)
            .map(|(_, c)| c.1)
            .sum();
        let per_strategy = per_strategy.as_object().unwrap();
        if space_total == 0 {
            assert!(per_strategy.is_empty(), "{space}: {per_strategy:?}");
            continue;
        }
        let mut sum = 0.0;
        for (strategy, share) in per_strategy {
            let share = share.as_f64().unwrap();
            let count = counts[&(space.clone(), strategy.clone())].1;
            assert!((share - count as f64 / space_total as f64).abs() < 1e-12);
            sum += share;
        }
        assert!((sum - 1.0).abs() < 1e-12, "{space}: {sum}");
    }
}

#[test]
fn the_planar_arm_with_goal_babbling_learns_its_hand_space() {
    let dir = tempfile::tempdir().unwrap();
    run_into(
        dir.path(),
        &["scenarios/planar_arm.ron", "--episodes", "2000"],
    );
    let eval = read(&dir.path().join("eval.csv"));
    assert!(eval.starts_with("episode,global,hand,hand_raw\n"), "{eval}");
    let last: Vec<f64> = eval
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(last[0], 2000.0);
    assert!(
        last[1] < 0.05,
        "goal babbling covers the hand space: {eval}"
    );
}

#[test]
fn an_execution_evaluation_and_a_csv_benchmark_are_taken_from_the_arguments() {
    let dir = tempfile::tempdir().unwrap();
    run_into(
        dir.path(),
        &[
            "scenarios/yumi_sagg_riac.ron",
            "--episodes",
            "200",
            "--eval-every",
            "200",
            "--eval-mode",
            "exec",
            "--benchmark",
            "tests/fixtures/benchmarks/good.csv",
        ],
    );
    let eval = read(&dir.path().join("eval.csv"));
    assert_eq!(eval.lines().count(), 3, "{eval}");
}

#[test]
fn an_operator_script_injects_and_stops_the_run() {
    let dir = tempfile::tempdir().unwrap();
    run_into(
        dir.path(),
        &[
            "scenarios/yumi_sagg_riac.ron",
            "--episodes",
            "500",
            "--eval-every",
            "100",
            "--operator",
            "tests/fixtures/operator/teacher_and_injection.ron",
        ],
    );
    let episodes = read(&dir.path().join("episodes.csv"));
    assert_eq!(episodes.lines().count(), 121, "stopped at episode 120");
    let injected = episodes.lines().nth(21).unwrap();
    assert!(injected.starts_with("20,operator-policy,,"), "{injected}");
    let fields: Vec<&str> = injected.split(',').collect();
    assert!(
        !fields[9].is_empty(),
        "the pointing moved object 1: {injected}"
    );
    let eval = read(&dir.path().join("eval.csv"));
    assert!(eval.lines().last().unwrap().starts_with("120,"), "{eval}");
}

#[test]
fn bad_arguments_stop_the_run_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let out = out.to_str().unwrap();
    let save = dir.path().join("never.save");
    let save = save.to_str().unwrap();
    for mut args in [
        vec!["run", "--eval-every", "0", "--out", out],
        vec!["run", "--eval-mode", "fast", "--out", out],
        vec!["run", "scenarios/missing.ron", "--out", out],
        vec![
            "run",
            "--benchmark",
            "tests/fixtures/benchmarks/unknown_space.csv",
            "--out",
            out,
        ],
        vec![
            "run",
            "--operator",
            "tests/fixtures/scenarios/syntax_error.ron",
            "--out",
            out,
        ],
    ] {
        args.extend(["--save", save]);
        let output = sgim(&args);
        assert!(!output.status.success(), "{args:?}");
        assert!(!output.stderr.is_empty(), "{args:?}");
        assert!(!Path::new(out).exists(), "{args:?} wrote before refusing");
        assert!(!Path::new(save).exists(), "{args:?} saved before refusing");
    }
}

#[test]
fn an_output_folder_that_cannot_be_made_is_refused_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a_file");
    std::fs::write(&file, "").unwrap();
    let save = dir.path().join("run.save");
    let run = |out: &Path| {
        sgim(&[
            "run",
            "scenarios/yumi_sagg_riac.ron",
            "--episodes",
            "5",
            "--out",
            out.to_str().unwrap(),
            "--save",
            save.to_str().unwrap(),
        ])
    };
    let output = run(&file.join("run"));
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains(file.to_str().unwrap()), "{message}");
    let output = run(&file);
    assert!(!output.status.success());
    assert_eq!(
        String::from_utf8_lossy(&output.stderr).trim_end(),
        format!(
            "sgim: {}: is a file; --out names the run's folder",
            file.display()
        )
    );
    assert!(!save.exists(), "nothing saved");
}

#[test]
fn the_teachers_reference_replays_every_demonstration_once() {
    let dir = tempfile::tempdir().unwrap();
    run_into(dir.path(), &["scenarios/yumi_teachers.ron"]);
    let episodes = read(&dir.path().join("episodes.csv"));
    let strategies: Vec<&str> = episodes
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(strategies.len(), 11 + 10 + 8 + 73);
    assert!(
        strategies[..11]
            .iter()
            .all(|s| *s == "mimic:PolicyTeacher0")
    );
    assert!(
        strategies[29..]
            .iter()
            .all(|s| *s == "mimic:PolicyTeacher34")
    );
    let eval = read(&dir.path().join("eval.csv"));
    let last: Vec<f64> = eval
        .lines()
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(last[0], 102.0);
    assert!(
        last[2..7].iter().all(|e| *e < 0.2),
        "every space reached by the demonstrations: {eval}"
    );
}
