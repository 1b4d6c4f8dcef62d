//! The `sgim` binary driven the way a user drives it: help, check, bench, and refusals.

use crate::common;

use common::sgim;

use std::process::Output;

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn help_lists_the_subcommands_and_what_they_do() {
    let output = sgim(&["--help"]);
    assert!(output.status.success());
    let text = stdout(&output);
    assert!(
        text.contains("check") && text.contains("Validate a scenario"),
        "{text}"
    );
    assert!(
        text.contains("bench") && text.contains("Measure the speed"),
        "{text}"
    );
}

#[test]
fn without_a_command_a_mistyped_command_or_a_scenario_is_refused_as_a_command() {
    // `sgim` without a command takes the console's options but no scenario, so that a
    // mistyped command is refused as one rather than read as a scenario's path.
    for (word, scenario) in [("rnu", false), ("scenarios/quick.ron", true)] {
        let output = sgim(&[word]);
        assert_eq!(output.status.code(), Some(2), "{word}");
        let text = stderr(&output);
        assert!(
            text.contains(&format!("unrecognized subcommand '{word}'")),
            "{word}: {text}"
        );
        // A scenario gets a tip naming the commands that take one.
        assert_eq!(
            text.contains(&format!("`sgim console {word}`")) && text.contains("`sgim run"),
            scenario,
            "{word}: {text}"
        );
    }
    let output = sgim(&["--help"]);
    let text = stdout(&output);
    assert!(
        text.contains("--save <SAVE>") && text.contains("--resume <RESUME>"),
        "{text}"
    );
}

#[test]
fn check_of_the_default_scenario_reports_the_table_and_at_least_90_percent_reachability() {
    let output = sgim(&["check"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.contains("table: 0.60 m wide x 0.40 m deep"), "{text}");
    assert!(
        text.contains("x in [0.150, 0.550], y in [-0.425, 0.175]"),
        "{text}"
    );
    let line = text
        .lines()
        .find(|l| l.starts_with("reachability:"))
        .expect("reachability line");
    let reached: usize = line["reachability: ".len()..]
        .split('/')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(reached * 10 >= 1600 * 9, "{line}");
    assert!(!text.contains("warning"), "{text}");
}

#[test]
fn check_of_the_shipped_scenario_file_matches_the_embedded_default() {
    let file = sgim(&["check", "scenarios/yumi_sgim_pb.ron"]);
    let embedded = sgim(&["check"]);
    assert!(file.status.success(), "{}", stderr(&file));
    let strip = |text: String| text.lines().skip(1).collect::<Vec<_>>().join("\n");
    assert_eq!(strip(stdout(&file)), strip(stdout(&embedded)));
}

#[test]
fn check_of_a_missing_scenario_exits_non_zero_naming_the_file() {
    let output = sgim(&["check", "scenarios/no_such_scenario.ron"]);
    assert!(!output.status.success());
    let text = stderr(&output);
    assert!(
        text.contains("scenarios/no_such_scenario.ron: cannot read the scenario"),
        "{text}"
    );
}

#[test]
fn check_of_a_broken_scenario_exits_non_zero_with_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.ron");
    std::fs::write(
        &path,
        "(\n  name: \"broken\",\n  world: Yumi(dmp: (steps: 0)),\n)\n",
    )
    .unwrap();
    let output = sgim(&["check", path.to_str().unwrap()]);
    assert!(!output.status.success());
    let text = stderr(&output);
    let expected = format!("{}:3:", path.display());
    assert!(
        text.contains(&expected) && text.contains("out of range"),
        "{text}"
    );
}

#[test]
fn bench_world_json_has_every_key_with_sane_values() {
    let output = sgim(&["bench", "world", "--primitives", "300", "--json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let report: serde_json::Value = serde_json::from_str(stdout(&output).trim()).unwrap();
    for key in [
        "primitives_per_second",
        "step_ns",
        "fk_ns",
        "step_to_fk_ratio",
    ] {
        assert!(report[key].as_f64().unwrap() > 0.0, "{key}: {report}");
    }
    for key in ["touch_share", "pick_share", "collision_share"] {
        let share = report[key].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&share), "{key}: {report}");
    }
    assert_eq!(report["primitives"], 300);
}

/// `sgim bench` without a target, small: 60 episodes of quick.ron in segments of 30, 200
/// random primitives.
fn bench_all(json: bool) -> Output {
    let mut args = vec![
        "bench",
        "--scenario",
        "scenarios/quick.ron",
        "--episodes",
        "60",
        "--segment",
        "30",
        "--primitives",
        "200",
    ];
    if json {
        args.push("--json");
    }
    let output = sgim(&args);
    assert!(output.status.success(), "{}", stderr(&output));
    output
}

#[test]
fn bench_without_a_target_reports_every_benchmark_under_its_key() {
    let report: serde_json::Value = serde_json::from_str(stdout(&bench_all(true)).trim()).unwrap();
    let mut keys = vec!["learner", "save", "world"];
    if cfg!(feature = "tui") {
        keys.insert(0, "console");
    }
    let mut found: Vec<&str> = report
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    found.sort_unstable();
    assert_eq!(found, keys, "{report}");
    let positive = |bench: &str, key: &str| {
        let value = report[bench][key].as_f64().unwrap();
        assert!(value > 0.0, "{bench}.{key}: {value}");
    };
    positive("world", "primitives_per_second");
    positive("world", "step_ns");
    positive("learner", "episodes_per_second");
    positive("learner", "us_per_episode");
    positive("save", "bytes");
    positive("save", "load_seconds");
    positive("save", "save_seconds");
    assert_eq!(report["world"]["primitives"], 200);
    assert_eq!(report["learner"]["episodes"], 60);
    assert_eq!(report["learner"]["segments"].as_array().unwrap().len(), 2);
    assert_eq!(
        report["save"]["episodes"], 60,
        "the learner's session saved"
    );
    assert_eq!(report["save"]["input_format"], 6);
    if cfg!(feature = "tui") {
        positive("console", "headless_episodes_per_second");
        positive("console", "console_episodes_per_second");
        assert_eq!(report["console"]["episodes"], 60);
    }
}

#[test]
fn a_repeated_learner_benchmark_reports_every_run_and_the_median_one() {
    let args = [
        "bench",
        "learner",
        "scenarios/quick.ron",
        "--episodes",
        "40",
        "--segment",
        "20",
        "--repeat",
        "3",
    ];
    let output = sgim(&[&args[..], &["--json"]].concat());
    assert!(output.status.success(), "{}", stderr(&output));
    let report: serde_json::Value = serde_json::from_str(stdout(&output).trim()).unwrap();
    let runs: Vec<f64> = report["runs_us_per_episode"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_f64().unwrap())
        .collect();
    assert_eq!(runs.len(), 3, "{report}");
    let mut sorted = runs.clone();
    sorted.sort_by(f64::total_cmp);
    assert_eq!(
        report["us_per_episode"].as_f64(),
        Some(sorted[1]),
        "{report}"
    );
    assert_eq!(report["min_us_per_episode"].as_f64(), Some(sorted[0]));
    assert_eq!(report["episodes"], 40);
    assert_eq!(report["segments"].as_array().unwrap().len(), 2);

    let text = stdout(&sgim(&args));
    let line = text
        .lines()
        .find(|l| l.starts_with("runs "))
        .unwrap_or_else(|| panic!("no line of runs in:\n{text}"));
    let figures: Vec<f64> = line
        .split_whitespace()
        .skip(1)
        .take_while(|word| *word != "us")
        .map(|word| word.parse().unwrap())
        .collect();
    assert_eq!(figures.len(), 3, "{line}");
}

#[test]
fn bench_without_a_target_prints_one_line_per_figure() {
    let text = stdout(&bench_all(false));
    let lines: Vec<Vec<&str>> = text
        .lines()
        .map(|l| l.split_whitespace().collect())
        .collect();
    assert_eq!(lines[0], ["benchmark", "figure", "value", "unit"]);
    let mut figures = Vec::new();
    for line in &lines[1..] {
        let [benchmark, figure, value, _unit] = line.as_slice() else {
            panic!("not four columns: {line:?}");
        };
        assert!(value.parse::<f64>().is_ok(), "{line:?}");
        figures.push(format!("{benchmark} {figure}"));
    }
    let mut expected = vec![
        "world primitives_per_second",
        "world step_ns",
        "world collision_share",
        "learner episodes_per_second",
        "learner us_per_episode",
        "learner us_per_episode[0..30]",
        "learner us_per_episode[30..60]",
        "save bytes",
        "save load_seconds",
        "save ron_save_seconds",
    ];
    if cfg!(feature = "tui") {
        expected.extend(["console ratio", "console key_to_frame_ms_p99"]);
    }
    for figure in expected {
        assert_eq!(
            figures.iter().filter(|f| *f == figure).count(),
            1,
            "{figure} once in:\n{text}"
        );
    }
    let per_benchmark = |name: &str| figures.iter().filter(|f| f.starts_with(name)).count();
    assert_eq!(per_benchmark("world "), 9);
    assert_eq!(per_benchmark("learner "), 6 + 2);
    assert_eq!(per_benchmark("save "), 9);
    let console = if cfg!(feature = "tui") { 9 } else { 0 };
    assert_eq!(per_benchmark("console "), console);
    assert_eq!(lines.len(), 1 + 9 + 8 + 9 + console);
}

#[test]
fn bench_without_a_target_takes_no_target_option() {
    let output = sgim(&["bench", "--episodes", "5", "world"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("cannot be used with"));
}

#[test]
fn bench_world_shares_are_fixed_by_the_seed() {
    let run = || {
        let output = sgim(&[
            "bench",
            "world",
            "--primitives",
            "200",
            "--seed",
            "7",
            "--json",
        ]);
        let report: serde_json::Value = serde_json::from_str(stdout(&output).trim()).unwrap();
        (
            report["steps"].clone(),
            report["touch_share"].clone(),
            report["collision_share"].clone(),
        )
    };
    assert_eq!(run(), run());
}

#[test]
fn a_reader_that_stops_early_does_not_make_sgim_panic() {
    use std::io::{BufRead, BufReader};
    use std::process::Stdio;
    let mut child = common::command()
        .args(["check"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    // The pipe is closed here, like `sgim check | head -1`.
    let output = child.wait_with_output().unwrap();
    assert!(first.starts_with("scenario yumi_sgim_pb"), "{first}");
    let errors = String::from_utf8_lossy(&output.stderr);
    assert!(!errors.contains("panicked"), "{errors}");
    assert!(output.status.success());
}

#[test]
fn check_compose_reports_the_share_of_demonstration_pairs_that_move_both_objects() {
    let output = sgim(&["check", "--compose", "--json"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let report: serde_json::Value = serde_json::from_str(stdout(&output).trim()).unwrap();
    // 10 PolicyTeacher1 x 8 PolicyTeacher2 demonstrations, in both orders.
    assert_eq!(report["pairs"], 160);
    let both = report["both_moved"].as_u64().unwrap();
    let share = report["compose_share"].as_f64().unwrap();
    assert_eq!(share, both as f64 / 160.0);
    assert!(share >= 0.7, "{share}");
    let text = stdout(&sgim(&["check", "--compose"]));
    assert!(
        text.contains(&format!("composition: {both} of 160 ")),
        "{text}"
    );
    // --json needs --compose.
    assert!(!sgim(&["check", "--json"]).status.success());
}
