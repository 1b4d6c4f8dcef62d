//! Mimicry's noise (SPEC 2.3, 2.4) through the binary: `sgim check --mimicry` on the
//! embedded YuMi, a scenario at noise 0 repeating its teachers' demonstrations exactly,
//! `sgim demos` measuring at the scenario's noise, a bad noise refused naming the field,
//! and a save from before the setting resuming with the noise it ran with.

use crate::common;

use common::{RunFolder, ok, save_parts, sgim};

use std::path::Path;

use sgim::teacher::embedded_demo_sets;

fn stdout(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A scenario file `name.ron` in `dir` with the given learner fields.
fn scenario(dir: &Path, name: &str, algorithm: &str, learner: &str) -> std::path::PathBuf {
    let path = dir.join(format!("{name}.ron"));
    std::fs::write(
        &path,
        format!(
            "(name: \"{name}\", algorithm: \"{algorithm}\", episodes: 200, evaluation: (every: 100), learner: ({learner}))"
        ),
    )
    .unwrap();
    path
}

#[test]
fn check_mimicry_measures_every_embedded_teacher_above_the_floor_at_the_default_noise() {
    let output = ok(sgim(&["check", "--mimicry", "--json"]));
    let json: serde_json::Value = serde_json::from_str(stdout(&output).trim()).unwrap();
    assert_eq!(json["noise"], 0.01);
    assert_eq!(json["repetitions"], 400);
    for name in [
        "PolicyTeacher0",
        "PolicyTeacher1",
        "PolicyTeacher2",
        "PolicyTeacher34",
    ] {
        let teacher = &json["teachers"][name];
        let share = teacher["share"].as_f64().unwrap();
        assert!(share >= 0.7, "{name}: {share}");
        assert_eq!(teacher["by_noise"]["0.01"], teacher["share"], "{name}");
        // Without noise a repetition is the demonstration, which reaches its spaces.
        assert_eq!(teacher["by_noise"]["0"], 1.0, "{name}");
        let loud = teacher["by_noise"]["0.02"].as_f64().unwrap();
        assert!(loud < share, "{name}: {loud} at 0.02 against {share}");
    }
    // The two-object teacher at the old noise: mostly a miss (SPEC 2.3).
    assert!(
        json["teachers"]["PolicyTeacher34"]["by_noise"]["0.02"]
            .as_f64()
            .unwrap()
            < 0.5
    );
}

#[test]
fn check_mimicry_fails_naming_the_teachers_below_the_floor_at_a_loud_noise() {
    let dir = tempfile::tempdir().unwrap();
    let path = scenario(dir.path(), "loud", "sgim-acts", "mimicry_noise: 0.05");
    let output = sgim(&["check", "--mimicry", path.to_str().unwrap()]);
    assert!(!output.status.success());
    let text = stdout(&output);
    assert!(text.contains("mimicry's noise 0.05"), "{text}");
    assert!(text.contains("below the floor"), "{text}");
    let message = stderr(&output);
    assert!(
        message.starts_with(&format!(
            "sgim: {}: at mimicry noise 0.05, ",
            path.display()
        )) && message.contains("PolicyTeacher34")
            && message.contains("less than 70% of repetitions"),
        "{message}"
    );
}

/// What an `episodes.csv` line reached, per space (`None` where it missed).
fn reached(line: &str) -> Vec<Option<Vec<f64>>> {
    line.split(',')
        .skip(8)
        .map(|f| (!f.is_empty()).then(|| f.split(' ').map(|x| x.parse().unwrap()).collect()))
        .collect()
}

#[test]
fn at_noise_zero_every_mimicry_repeats_a_demonstration_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let path = scenario(dir.path(), "exact", "sgim-acts", "mimicry_noise: 0.0");
    let runs = RunFolder::new();
    ok(runs.run([path.to_str().unwrap(), "--episodes", "300"]));
    let outcomes: Vec<Vec<Option<Vec<f64>>>> = embedded_demo_sets()
        .unwrap()
        .into_iter()
        .flat_map(|set| set.demos.into_iter().map(|d| d.outcome))
        .collect();
    let text = std::fs::read_to_string(runs.out.join("episodes.csv")).unwrap();
    let mut mimicked = 0;
    for line in text.lines().skip(1) {
        let fields: Vec<&str> = line.split(',').collect();
        if !fields[1].starts_with("mimic:") {
            continue;
        }
        mimicked += 1;
        let reached: Vec<Option<Vec<f64>>> = fields[8..]
            .iter()
            .map(|f| (!f.is_empty()).then(|| f.split(' ').map(|x| x.parse().unwrap()).collect()))
            .collect();
        assert!(
            outcomes.contains(&reached),
            "episode {} reached {reached:?}, no demonstration's outcome",
            fields[0]
        );
    }
    assert!(mimicked > 100, "{mimicked} mimicry episodes");
    // At the default noise, mimicry lands elsewhere.
    let noisy = RunFolder::new();
    ok(noisy.run(["scenarios/yumi_sgim_acts.ron", "--episodes", "300"]));
    let text = std::fs::read_to_string(noisy.out.join("episodes.csv")).unwrap();
    let off = text
        .lines()
        .skip(1)
        .filter(|line| {
            line.split(',')
                .nth(1)
                .is_some_and(|s| s.starts_with("mimic:"))
        })
        .filter(|line| !outcomes.contains(&reached(line)))
        .count();
    assert!(
        off > 100,
        "{off} noisy mimicry episodes off every demonstration"
    );
}

#[test]
fn demos_measure_their_share_at_the_scenario_noise_and_refuse_a_set_below_the_floor() {
    let dir = tempfile::tempdir().unwrap();
    let share_line = |output: &std::process::Output| -> String {
        stdout(output)
            .lines()
            .find(|l| l.starts_with("PolicyTeacher34: 400 noisy repetitions"))
            .unwrap_or_else(|| panic!("{}", stdout(output)))
            .to_string()
    };
    let quiet = scenario(dir.path(), "quiet", "sgim-acts", "mimicry_noise: 0.005");
    let out = dir.path().join("quiet_demos");
    let made = sgim(&[
        "demos",
        "--scenario",
        quiet.to_str().unwrap(),
        "--quick",
        "--out",
        out.to_str().unwrap(),
        "--accept-below",
    ]);
    assert!(made.status.success(), "{}", stderr(&made));
    let quiet_line = share_line(&made);
    assert!(quiet_line.contains("N(0, 0.005^2)"), "{quiet_line}");
    assert!(out.join("policy_teacher_34.ron").is_file());
    // Louder: another measured share, and below the floor the sets are not written.
    let loud = scenario(dir.path(), "loud", "sgim-acts", "mimicry_noise: 0.08");
    let loud_out = dir.path().join("loud_demos");
    let refused = sgim(&[
        "demos",
        "--scenario",
        loud.to_str().unwrap(),
        "--quick",
        "--out",
        loud_out.to_str().unwrap(),
    ]);
    assert!(!refused.status.success());
    let loud_line = share_line(&refused);
    assert!(loud_line.contains("N(0, 0.08^2)"), "{loud_line}");
    let share = |line: &str| -> String {
        line.split("reach its spaces ")
            .nth(1)
            .unwrap()
            .split('%')
            .next()
            .unwrap()
            .to_string()
    };
    assert_ne!(
        share(&quiet_line),
        share(&loud_line),
        "{quiet_line}\n{loud_line}"
    );
    let message = stderr(&refused);
    assert!(
        message.starts_with(&format!(
            "sgim: {}: not written: at mimicry noise 0.08, ",
            loud_out.display()
        )) && message.contains("--accept-below"),
        "{message}"
    );
    assert!(!loud_out.join("policy_teacher_34.ron").exists());
}

#[test]
fn a_mimicry_noise_out_of_range_is_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    for bad in ["-0.01", "2.0", "inf"] {
        let path = scenario(
            dir.path(),
            "bad",
            "sgim-acts",
            &format!("mimicry_noise: {bad}"),
        );
        let output = sgim(&["check", path.to_str().unwrap()]);
        assert!(!output.status.success(), "{bad}");
        let message = stderr(&output);
        assert!(
            message.contains(&path.display().to_string())
                && message.contains("mimicry_noise")
                && message.contains("expected a noise between 0 and 1"),
            "{bad}: {message}"
        );
    }
}

#[test]
fn a_save_from_before_the_setting_resumes_with_the_noise_it_ran_with() {
    let runs = RunFolder::new();
    ok(runs.run(["scenarios/yumi_sgim_acts.ron", "--episodes", "50"]));
    let current = sgim::session::save::read_unchecked(&runs.save).unwrap();
    assert_eq!(current.scenario.learner.mimicry_noise, 0.01);
    // A format-3 save (the fixture) has no mimicry_noise in its scenario: it ran with
    // 0.02, and is read with it.
    let old_save = runs.dir.path().join("old.save");
    std::fs::copy(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/fixtures/saves/valid.save"
        ),
        &old_save,
    )
    .unwrap();
    let (header, _) = save_parts(&std::fs::read(&old_save).unwrap());
    assert!(!header.contains("mimicry_noise"), "{header}");
    let record = sgim::session::save::read_unchecked(&old_save).unwrap();
    assert_eq!(record.format_version, 3);
    assert_eq!(record.scenario.learner.mimicry_noise, 0.02);
    // It resumes, and its next save says the noise it ran with.
    let out = runs.dir.path().join("resumed");
    ok(sgim(&[
        "resume",
        old_save.to_str().unwrap(),
        "--episodes",
        "10",
        "--out",
        out.to_str().unwrap(),
    ]));
    let resumed = sgim::session::save::read_unchecked(&old_save).unwrap();
    assert_eq!(
        (
            resumed.format_version,
            resumed.scenario.learner.mimicry_noise
        ),
        (6, 0.02)
    );
}
