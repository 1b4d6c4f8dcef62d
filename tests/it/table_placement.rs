//! `sgim check --place-table` and the reachability warning of `sgim check`, driven through
//! the binary; every file is written into a temporary folder.

use crate::common;

use common::sgim;

use std::process::Output;

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The reached count of `sgim check`'s reachability line.
fn reached(check: &str) -> usize {
    let line = check
        .lines()
        .find(|l| l.starts_with("reachability: "))
        .expect("a reachability line");
    line["reachability: ".len()..]
        .split('/')
        .next()
        .and_then(|n| n.parse().ok())
        .expect("a count")
}

#[test]
fn place_table_prints_the_best_placement_as_text_and_json_and_its_fragment_pastes() {
    // The search is about half a minute: text and JSON run side by side.
    let json = std::thread::spawn(|| sgim(&["check", "--place-table", "--json"]));
    let text = sgim(&["check", "--place-table"]);
    let json = json.join().expect("the JSON run");
    assert!(json.status.success(), "{}", stderr(&json));
    assert!(text.status.success(), "{}", stderr(&text));
    let report: serde_json::Value = serde_json::from_str(stdout(&json).trim()).unwrap();
    // The embedded scenario's own placement, as `sgim check` measures it.
    assert_eq!(
        report["current"]["centre"],
        serde_json::json!([0.35, -0.125])
    );
    assert_eq!(report["current"]["reached"], 1475);
    assert_eq!(report["grid"], 40);
    assert_eq!(report["points"], 1600);
    // The search is deterministic: the same best placement on every run.
    assert_eq!(report["best"]["centre"], serde_json::json!([0.37, -0.125]));
    assert_eq!(report["best"]["reached"], 1483);
    assert_eq!(report["best"]["share"], 1483.0 / 1600.0);
    let fragment = report["fragment"].as_str().unwrap();
    assert_eq!(
        fragment,
        "table: (centre: (0.37, -0.125), width: 0.6, depth: 0.4, object_radius: 0.04, object_starts: ((-0.12, 0.0), (0.12, 0.0))),"
    );
    let text = stdout(&text);
    assert!(
        text.starts_with(
            "table placement for scenario yumi_sgim_pb (embedded:scenarios/yumi_sgim_pb.ron): arm reach "
        ),
        "{text}"
    );
    assert!(
        text.contains("current: centre (0.35, -0.125): 1475/1600 points (92.2%)\n"),
        "{text}"
    );
    assert!(
        text.contains("best:    centre (0.37, -0.125): 1483/1600 points (92.7%)\n"),
        "{text}"
    );
    assert!(text.ends_with(&format!("\n    {fragment}\n")), "{text}");
    // Pasted into a scenario, the placement gives `sgim check` the figure reported.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("placed.ron");
    std::fs::write(
        &path,
        format!("(name: \"placed\", world: Yumi({fragment}))"),
    )
    .unwrap();
    let check = sgim(&["check", path.to_str().unwrap()]);
    assert!(check.status.success(), "{}", stderr(&check));
    assert_eq!(reached(&stdout(&check)), 1483);
    assert!(!stderr(&check).contains("warning"), "{}", stderr(&check));
}

#[test]
fn check_warns_on_stderr_below_90_percent_naming_the_scenario_and_place_table() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("far_table.ron");
    std::fs::write(
        &path,
        "(name: \"far_table\", world: Yumi(table: (centre: (0.62, -0.125))))",
    )
    .unwrap();
    let output = sgim(&["check", path.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(reached(&stdout(&output)), 515);
    assert!(!stdout(&output).contains("warning"), "{}", stdout(&output));
    let file = path.display();
    assert_eq!(
        stderr(&output),
        format!(
            "sgim: warning: scenario far_table ({file}): 32.2% of the table's grid is reachable, below 90%; `sgim check --place-table {file}` searches a better placement\n"
        )
    );
}

#[test]
fn place_table_and_compose_are_one_or_the_other_and_json_needs_one() {
    assert!(
        !sgim(&["check", "--place-table", "--compose"])
            .status
            .success()
    );
    assert!(!sgim(&["check", "--json"]).status.success());
}

#[test]
fn place_table_on_the_planar_arm_is_refused_naming_the_scenario() {
    let output = sgim(&["check", "--place-table", "scenarios/planar_arm.ron"]);
    assert!(!output.status.success());
    assert_eq!(
        stderr(&output),
        "sgim: scenarios/planar_arm.ron: world: this needs the YuMi world, not the planar arm\n"
    );
}
