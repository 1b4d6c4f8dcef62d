//! Two processes on one run folder, or on one experiment (issue 21, class 1), through the
//! binary: the second is refused at once, naming the first's process, and the first's
//! outputs are left whole; shards of one experiment still run side by side.

use crate::common;

use common::{sgim_with, spawn_quiet, wait_for};

use std::ffi::OsString;
use std::path::Path;
use std::process::Child;

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Kills the first writer and waits for it.
fn stop(mut child: Child) {
    let _ = child.kill();
    let _ = child.wait();
}

/// `sgim run scenarios/quick.ron --episodes N --out OUT --save SAVE EXTRA...`.
fn run_args(episodes: &str, out: &Path, save: &Path, extra: &[&str]) -> Vec<OsString> {
    let mut args: Vec<OsString> = [
        "run",
        "scenarios/quick.ron",
        "--episodes",
        episodes,
        "--out",
    ]
    .iter()
    .map(OsString::from)
    .collect();
    args.push(out.into());
    args.push("--save".into());
    args.push(save.into());
    args.extend(extra.iter().map(OsString::from));
    args
}

#[test]
fn a_second_run_into_a_run_folder_being_written_is_refused_naming_the_writer() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let (a, b) = (dir.path().join("a.save"), dir.path().join("b.save"));
    let first = spawn_quiet(run_args("1000000", &out, &a, &[]));
    wait_for(&out.join("episodes.csv"));
    // The example of the issue, and --overwrite, which asks to replace a run, not to write
    // into one that is running.
    for extra in [&[][..], &["--overwrite"][..]] {
        let second = sgim_with(run_args("2000", &out, &b, extra));
        assert!(!second.status.success());
        let message = stderr(&second);
        if extra.is_empty() && message.contains("holds its episodes") {
            // Refused as an existing run already; the lock is tested with --overwrite.
            continue;
        }
        assert_eq!(
            message,
            format!(
                "sgim: {}: this run folder is being written by another sgim (process {}); wait for it to end, or give another folder\n",
                out.display(),
                first.id()
            )
        );
    }
    let pid = first.id();
    stop(first);
    assert!(!b.exists(), "the refused run wrote its save");
    let episodes = std::fs::read(out.join("episodes.csv")).unwrap();
    assert!(
        !episodes.contains(&0),
        "NUL bytes in the first run's episodes.csv"
    );
    // The lock went with the writer: the folder can be written again.
    let again = sgim_with(run_args("100", &out, &b, &["--overwrite"]));
    assert!(
        again.status.success(),
        "after process {pid}: {}",
        stderr(&again)
    );
}

#[test]
fn a_second_experiment_in_a_folder_being_written_is_refused_but_shards_share_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("experiment");
    let experiment = |extra: &[&str]| {
        let mut args: Vec<String> = [
            "experiment",
            "scenarios/quick.ron",
            "--episodes",
            "1000000",
            "--seeds",
            "2",
            "--no-teachers",
            "--jobs",
            "1",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        args.push(out.display().to_string());
        args.extend(extra.iter().map(|s| s.to_string()));
        args
    };
    let first = spawn_quiet(experiment(&["--shard", "1/2"]));
    wait_for(&out.join("quick-sgim-pb-0-nn/episodes.csv"));
    // A whole experiment over the same folder: refused at once.
    let whole = sgim_with(experiment(&[]));
    assert!(!whole.status.success());
    assert_eq!(
        stderr(&whole),
        format!(
            "sgim: {}: this experiment is being written by another sgim (process {}); wait for it to end, or give another folder\n",
            out.display(),
            first.id()
        )
    );
    // The other shard runs beside it (its own runs; a short budget so that it ends).
    let mut other = experiment(&["--shard", "2/2"]);
    let at = other.iter().position(|a| a == "1000000").unwrap();
    other[at] = "200".to_string();
    let shard = sgim_with(other);
    assert!(shard.status.success(), "{}", stderr(&shard));
    assert!(out.join("quick-sgim-pb-1-nn/summary.json").is_file());
    stop(first);
}
