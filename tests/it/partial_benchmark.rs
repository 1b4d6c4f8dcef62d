//! A benchmark that lacks a space's rows: that space is not evaluated, written empty in
//! `eval.csv`, `null` in `summary.json` and `n/a` on screen, never an error of 0.

use crate::common::{RunFolder, ok, sgim};

#[test]
fn a_space_without_benchmark_points_is_not_evaluated_rather_than_perfect() {
    let dir = tempfile::tempdir().unwrap();
    // omega0 and omega1 points only.
    let benchmark = dir.path().join("two_spaces.csv");
    std::fs::write(
        &benchmark,
        "space,x0,x1\nomega0,0.1,-0.05\nomega1,-0.2,0.15\n",
    )
    .unwrap();
    let run = RunFolder::new();
    let out = &run.out;
    let output = run.run([
        "scenarios/quick.ron",
        "--episodes",
        "100",
        "--benchmark",
        benchmark.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    for space in ["omega2", "omega3", "omega4"] {
        assert!(
            stdout.contains(&format!("final error {space:<8} n/a")),
            "{stdout}"
        );
    }
    assert!(!stdout.contains("final error omega0   n/a"), "{stdout}");
    let eval = std::fs::read_to_string(out.join("eval.csv")).unwrap();
    let header: Vec<&str> = eval.lines().next().unwrap().split(',').collect();
    for line in eval.lines().skip(1) {
        let fields: Vec<&str> = line.split(',').collect();
        for (name, field) in header.iter().zip(&fields) {
            let evaluated = name.starts_with("omega0")
                || name.starts_with("omega1")
                || *name == "episode"
                || *name == "global";
            assert_eq!(field.is_empty(), !evaluated, "{name} in {line}");
        }
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let errors = summary
        .get("final_errors")
        .expect("final_errors in summary.json");
    assert!(errors["omega2"].is_null(), "{errors}");
    assert!(errors["omega0"].is_number(), "{errors}");
    // A save holding spaces not evaluated passes its checks and resumes.
    ok(sgim(&[
        "resume",
        run.save.to_str().unwrap(),
        "--episodes",
        "20",
    ]));
}
