//! `sgim demos --scenario FILE` and a scenario's `world.demos` folder, driven through the
//! binary: sets generated for a scenario's arm into a temporary folder, a run that mimics
//! them, and every refusal (a folder that is not there, a broken file, an arm of its own
//! with no folder) with its message once.

use crate::common;

use common::sgim;

use std::path::{Path, PathBuf};
use std::process::Output;

use sgim::teacher::demo_generation::write_demo_sets;
use sgim::teacher::{DemoFolder, embedded_demo_sets};

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The YuMi's URDF as a file of the scenario's own (so the scenario names an arm).
fn urdf() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/yumi_right_arm.urdf")
}

/// Writes a scenario into `dir` with the given algorithm and `world` fields.
fn scenario(dir: &Path, name: &str, algorithm: &str, world: &str) -> PathBuf {
    let path = dir.join(format!("{name}.ron"));
    let text = format!(
        "(name: \"{name}\", algorithm: \"{algorithm}\", episodes: 300, evaluation: (every: 100), world: Yumi(urdf: Some({:?}), {world}))",
        urdf().display().to_string()
    );
    std::fs::write(&path, text).unwrap();
    path
}

/// `sgim run` of a scenario into `dir`.
fn run(dir: &Path, scenario: &Path, extra: &[&str]) -> Output {
    let out = dir.join("run");
    let save = dir.join("save.ron");
    let mut args = vec![
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--save",
        save.to_str().unwrap(),
    ];
    args.extend(extra);
    sgim(&args)
}

#[test]
fn demos_for_a_scenario_go_to_its_folder_and_a_run_mimics_them() {
    let dir = tempfile::tempdir().unwrap();
    let path = scenario(dir.path(), "own_arm", "sgim-acts", "demos: Some(\"demos\")");
    // The quick budget's two PolicyTeacher34 demonstrations fall below the 70% floor (they
    // are for trials, not experiments): written only when told, with a warning.
    let refused = sgim(&["demos", "--scenario", path.to_str().unwrap(), "--quick"]);
    assert!(!refused.status.success());
    assert!(
        stderr(&refused).contains("not written"),
        "{}",
        stderr(&refused)
    );
    assert!(!dir.path().join("demos").exists());
    let made = sgim(&[
        "demos",
        "--scenario",
        path.to_str().unwrap(),
        "--quick",
        "--accept-below",
    ]);
    assert!(made.status.success(), "{}", stderr(&made));
    assert!(
        stderr(&made).contains("written below the 70% floor (--accept-below): PolicyTeacher34"),
        "{}",
        stderr(&made)
    );
    let text = stdout(&made);
    let folder = dir.path().join("demos");
    for line in [
        "PolicyTeacher0: 3 demonstrations\n",
        "PolicyTeacher1: 2 demonstrations\n",
        "PolicyTeacher2: 2 demonstrations\n",
        "PolicyTeacher34: 2 demonstrations\n",
    ] {
        assert!(text.contains(line), "{text}");
    }
    assert!(
        text.contains(&format!(
            "scenario {}, seed 0, quick budget, ",
            path.display()
        )) && text.ends_with(&format!("written to {}\n", folder.display())),
        "{text}"
    );
    let sets = DemoFolder::new(&folder)
        .load(14, 5)
        .expect("the sets read back");
    let sizes: Vec<usize> = sets.iter().map(|s| s.demos.len()).collect();
    assert_eq!(sizes, [3, 2, 2, 2]);
    // The sets are made afresh, not copied from the embedded ones.
    assert_ne!(sets, embedded_demo_sets().unwrap());

    let output = run(dir.path(), &path, &[]);
    assert!(output.status.success(), "{}", stderr(&output));
    let episodes = std::fs::read_to_string(dir.path().join("run/episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 301);
    for teacher in [
        "PolicyTeacher0",
        "PolicyTeacher1",
        "PolicyTeacher2",
        "PolicyTeacher34",
    ] {
        assert!(
            episodes.contains(&format!(",mimic:{teacher},")),
            "no mimicry of {teacher}"
        );
    }
}

#[test]
fn an_arm_of_its_own_without_demos_runs_random_policy_and_refuses_sgim_acts_once() {
    let dir = tempfile::tempdir().unwrap();
    let random = scenario(dir.path(), "own_random", "random-policy", "");
    let output = run(dir.path(), &random, &["--episodes", "20"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let acts = scenario(dir.path(), "own_acts", "sgim-acts", "");
    let output = run(dir.path(), &acts, &[]);
    assert!(!output.status.success());
    let file = acts.display();
    assert_eq!(
        stderr(&output),
        format!(
            "sgim: {file}: world.demos: sgim-acts needs policy-teacher demonstrations made for this scenario's arm (world.urdf {}); generate them with `sgim demos --scenario {file} --out DIR` and set `demos: Some(\"DIR\")` in the scenario's world\n",
            urdf().display()
        )
    );
}

#[test]
fn a_demos_folder_that_does_not_exist_is_refused_naming_it_once() {
    let dir = tempfile::tempdir().unwrap();
    let path = scenario(dir.path(), "nowhere", "sgim-pb", "demos: Some(\"nowhere\")");
    let output = run(dir.path(), &path, &[]);
    assert!(!output.status.success());
    let folder = dir.path().join("nowhere");
    assert_eq!(
        stderr(&output),
        format!(
            "sgim: {}: world.demos: {}: the demonstration folder does not exist; make it with `sgim demos --scenario FILE --out DIR`\n",
            path.display(),
            folder.display()
        )
    );
    assert!(!dir.path().join("run").exists());
}

#[test]
fn a_broken_or_missing_demo_file_is_refused_naming_it_once() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("demos");
    write_demo_sets(&embedded_demo_sets().unwrap(), &folder).unwrap();
    let path = scenario(dir.path(), "broken", "sgim-acts", "demos: Some(\"demos\")");
    let broken = folder.join("policy_teacher_2.ron");
    std::fs::write(
        &broken,
        "(teacher: \"PolicyTeacher2\",\n spaces: [\"omega2\"],\n demos: [oops],\n)",
    )
    .unwrap();
    let output = run(dir.path(), &path, &[]);
    assert!(!output.status.success());
    let message = stderr(&output);
    let expected = format!(
        "sgim: {}: world.demos: {}:3:",
        path.display(),
        broken.display()
    );
    assert!(message.starts_with(&expected), "{message}");
    assert!(message.contains("not a demonstration set"), "{message}");
    assert_eq!(
        message.matches(&broken.display().to_string()).count(),
        1,
        "{message}"
    );
    assert_eq!(message.lines().count(), 1, "{message}");

    std::fs::remove_file(&broken).unwrap();
    let output = run(dir.path(), &path, &[]);
    assert!(!output.status.success());
    assert_eq!(
        stderr(&output),
        format!(
            "sgim: {}: world.demos: {}: cannot read the demonstrations: No such file or directory (os error 2)\n",
            path.display(),
            broken.display()
        )
    );
}

#[test]
fn demos_for_a_scenario_without_a_folder_needs_out() {
    let dir = tempfile::tempdir().unwrap();
    let path = scenario(dir.path(), "no_folder", "sgim-pb", "");
    let output = sgim(&["demos", "--scenario", path.to_str().unwrap(), "--quick"]);
    assert!(!output.status.success());
    assert_eq!(
        stderr(&output),
        format!(
            "sgim: {}: names no world.demos folder; give --out DIR (and set `demos: Some(\"DIR\")` in the scenario's world to use the sets)\n",
            path.display()
        )
    );
}
