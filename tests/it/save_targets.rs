//! Every way of naming a save target passes one check (issue 21, class 2), through the
//! binary: a script's `Save(Some(FILE))` naming the scenario, an output of the run or an
//! operator's journal is refused before any work, naming both files, and nothing is
//! written; the same for a resumed run's script.

use crate::common;

use common::{RunFolder, ok, sgim_with};

use std::ffi::OsString;
use std::path::Path;

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A script saving into `file` at episode 10.
fn script(dir: &Path, file: &Path) -> std::path::PathBuf {
    let path = dir.join("s.ron");
    std::fs::write(
        &path,
        format!(
            "(actions: [(episode: 10, action: Save(Some({:?})))])",
            file.display().to_string()
        ),
    )
    .unwrap();
    path
}

#[test]
fn a_script_saving_onto_the_scenario_an_output_or_a_journal_is_refused_before_any_work() {
    let runs = RunFolder::new();
    let dir = runs.dir.path();
    let scenario = dir.join("q.ron");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/quick.ron"),
        &scenario,
    )
    .unwrap();
    let text = std::fs::read(&scenario).unwrap();
    for (target, what) in [
        (scenario.clone(), "the scenario"),
        (runs.out.join("eval.csv"), "the run's output"),
        (
            runs.out.join("operator_journal.ron"),
            "the operator's journal",
        ),
    ] {
        let script = script(dir, &target);
        let output = runs.run([
            OsString::from(&scenario),
            "--episodes".into(),
            "50".into(),
            "--operator".into(),
            script.clone().into(),
        ]);
        assert!(!output.status.success(), "{}", target.display());
        let shown = target.display().to_string();
        let other = if what == "the scenario" {
            scenario.display().to_string()
        } else {
            shown.clone()
        };
        assert_eq!(
            stderr(&output),
            format!(
                "sgim: {shown}: the save would replace {what} {other}; name another save file\n"
            )
        );
        assert!(!runs.out.exists(), "the refused run made its folder");
        assert!(!runs.save.exists(), "the refused run wrote its save");
    }
    assert_eq!(
        std::fs::read(&scenario).unwrap(),
        text,
        "the scenario changed"
    );
}

#[test]
fn a_resumed_run_whose_script_saves_onto_its_own_output_is_refused() {
    let runs = RunFolder::new();
    ok(runs.run(["scenarios/quick.ron", "--episodes", "30"]));
    let before = std::fs::read(runs.out.join("episodes.csv")).unwrap();
    let script = script(runs.dir.path(), &runs.out.join("episodes.csv"));
    let output = sgim_with([
        OsString::from("resume"),
        runs.save.clone().into(),
        "--episodes".into(),
        "20".into(),
        "--operator".into(),
        script.into(),
    ]);
    assert!(!output.status.success());
    assert!(
        stderr(&output).contains("the save would replace the run's output"),
        "{}",
        stderr(&output)
    );
    assert_eq!(
        std::fs::read(runs.out.join("episodes.csv")).unwrap(),
        before
    );
}
