//! The `sgim` binary driven the way a user drives it: help, check, bench, and refusals.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // tests assert with them

mod common;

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
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_sgim"))
        .args(["check"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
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
