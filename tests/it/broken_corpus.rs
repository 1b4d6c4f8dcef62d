//! The broken-input corpus (`tests/fixtures/broken/`): every scenario and URDF there is
//! refused by `sgim check` (an operator script by `sgim run --operator`) with a non-zero exit and one line on standard error that holds
//! the file's expected message (its first line, `// expect: ...` or
//! `<!-- expect: ... -->`) exactly once, and names the file.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common;

fn corpus(kind: &str) -> Vec<PathBuf> {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/broken")
        .join(kind);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
}

/// The expected message written on the file's first line.
fn expected(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let first = text.lines().next().unwrap_or_default();
    let expect = first
        .trim_start_matches("// expect: ")
        .trim_start_matches("<!-- expect: ")
        .trim_end_matches(" -->");
    assert_ne!(expect, first, "{} has no expect line", path.display());
    expect.to_string()
}

fn refused(scenario: &Path, named: &Path, expect: &str) {
    let output = common::sgim(&["check", scenario.to_str().unwrap()]);
    refused_with(output, named, expect);
}

fn refused_with(output: std::process::Output, named: &Path, expect: &str) {
    let stderr = String::from_utf8_lossy(&output.stderr);
    let case = named.display();
    assert!(!output.status.success(), "{case} was accepted");
    assert_eq!(stderr.lines().count(), 1, "{case}: {stderr}");
    assert!(stderr.starts_with("sgim: "), "{case}: {stderr}");
    assert_eq!(
        stderr.matches(expect).count(),
        1,
        "{case}: expected `{expect}` once in {stderr}"
    );
    let name = named.file_name().unwrap().to_string_lossy();
    assert!(
        stderr.contains(name.as_ref()),
        "{case}: the message names the file: {stderr}"
    );
}

#[test]
fn every_broken_scenario_is_refused_with_its_message() {
    let files = corpus("scenarios");
    assert!(files.len() >= 14);
    for path in files {
        refused(&path, &path, &expected(&path));
    }
}

#[test]
fn every_broken_urdf_is_refused_with_its_message() {
    let files = corpus("urdf");
    assert!(files.len() >= 9);
    let dir = tempfile::tempdir().unwrap();
    for path in files {
        let scenario = dir.path().join("on_broken_urdf.ron");
        std::fs::write(
            &scenario,
            format!("(world: Arm(urdf: Some({:?})))", path.display()),
        )
        .unwrap();
        refused(&scenario, &path, &expected(&path));
    }
}

#[test]
fn every_broken_operator_script_is_refused_before_the_run_starts() {
    let files = corpus("operator");
    assert!(files.len() >= 5);
    let run = common::RunFolder::new();
    for path in files {
        let out = &run.out;
        let output = run.run(["--operator", path.to_str().unwrap()]);
        refused_with(output, &path, &expected(&path));
        assert!(
            !out.join("episodes.csv").exists(),
            "{}: the run started",
            path.display()
        );
    }
}

#[test]
fn a_closed_standard_error_loses_the_message_but_never_panics() {
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/broken/scenarios/escaping_name.ron");
    let output = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "{:?} check {:?} 2>&-; echo \"exit $?\"",
            common::SGIM,
            scenario
        ))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    // 1 is the refusal; a panic would exit 101.
    assert_eq!(stdout.trim(), "exit 1", "{stdout}");
}
