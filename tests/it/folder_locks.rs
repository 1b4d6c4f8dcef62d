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

/// Starts one `sgim` per argument list, all at once, and waits for them: their process ids
/// and outputs, in order.
fn at_once(commands: impl Iterator<Item = Vec<OsString>>) -> (Vec<u32>, Vec<std::process::Output>) {
    let children: Vec<Child> = commands
        .map(|args| {
            common::command()
                .args(args)
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    let ids = children.iter().map(Child::id).collect();
    let outputs = children
        .into_iter()
        .map(|child| child.wait_with_output().unwrap())
        .collect();
    (ids, outputs)
}

/// Two runs started at once on one run folder, 20 times: exactly one runs, the other is
/// refused (naming the first's process, or, when it came after the first had ended, the
/// run the folder holds) and writes no save, and the one that ran wrote what a run alone
/// writes, byte for byte.
#[test]
fn two_runs_started_at_once_on_one_folder_make_one_run_alone_twenty_times() {
    let dir = tempfile::tempdir().unwrap();
    let alone = dir.path().join("alone");
    let alone_save = dir.path().join("alone.save");
    let output = sgim_with(run_args("300", &alone, &alone_save, &[]));
    assert!(output.status.success(), "{}", stderr(&output));
    let mut locked = 0;
    for round in 0..20 {
        let out = dir.path().join(format!("run-{round}"));
        let saves = [
            dir.path().join(format!("a-{round}.save")),
            dir.path().join(format!("b-{round}.save")),
        ];
        let (ids, outputs) = at_once(saves.iter().map(|save| run_args("300", &out, save, &[])));
        let ran: Vec<usize> = (0..2).filter(|&i| outputs[i].status.success()).collect();
        assert_eq!(ran.len(), 1, "round {round}: {ran:?} ran");
        let (winner, loser) = (ran[0], 1 - ran[0]);
        let message = stderr(&outputs[loser]);
        // Refused by the lock, naming the first's process, or saying it cannot see the
        // holder (the first released the lock between the refusal and the look in
        // /proc/locks); never naming another process.
        let by_lock = message.contains(&format!(
            "being written by another sgim (process {})",
            ids[winner]
        )) || message
            .contains("being written by another sgim (a process this one cannot see)");
        locked += usize::from(by_lock);
        assert!(
            by_lock || message.contains("holds its episodes"),
            "round {round}: {message}"
        );
        assert!(
            !saves[loser].exists(),
            "round {round}: the refused run saved"
        );
        for csv in ["episodes.csv", "eval.csv", "policy_sizes.csv"] {
            assert_eq!(
                std::fs::read(out.join(csv)).unwrap(),
                std::fs::read(alone.join(csv)).unwrap(),
                "round {round}: {csv}"
            );
        }
        assert_eq!(
            common::state_bytes(&saves[winner]),
            common::state_bytes(&alone_save),
            "round {round}: the save"
        );
    }
    // How many rounds the lock decided (the others: the second came after the first).
    eprintln!("{locked} of 20 rounds refused by the folder's lock");
}

/// Two whole experiments started at once on one `--out`, 20 times: one makes the run, the
/// other is refused naming the first's process (or, when it came after the first had
/// ended, finds the run complete and makes none), and the run is what an experiment alone
/// makes, byte for byte.
#[test]
fn two_experiments_started_at_once_on_one_out_make_one_experiment_alone_twenty_times() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = |out: &Path| -> Vec<OsString> {
        let mut args: Vec<OsString> = [
            "experiment",
            "scenarios/quick.ron",
            "--algorithms",
            "sgim-pb",
            "--episodes",
            "200",
            "--seeds",
            "1",
            "--no-teachers",
            "--jobs",
            "1",
            "--out",
        ]
        .iter()
        .map(OsString::from)
        .collect();
        args.push(out.into());
        args
    };
    let alone = dir.path().join("alone");
    let output = sgim_with(experiment(&alone));
    assert!(output.status.success(), "{}", stderr(&output));
    let run = "quick-sgim-pb-0-nn";
    for round in 0..20 {
        let out = dir.path().join(format!("experiment-{round}"));
        let (ids, outputs) = at_once((0..2).map(|_| experiment(&out)));
        let made: Vec<usize> = (0..2)
            .filter(|&i| String::from_utf8_lossy(&outputs[i].stdout).contains("1 ran"))
            .collect();
        assert_eq!(made.len(), 1, "round {round}: {made:?} made the run");
        let (winner, other) = (made[0], 1 - made[0]);
        let message = stderr(&outputs[other]);
        let refused = message.contains(&format!(
            "this experiment is being written by another sgim (process {})",
            ids[winner]
        )) || message
            .contains("being written by another sgim (a process this one cannot see)");
        let found_complete =
            String::from_utf8_lossy(&outputs[other].stdout).contains("0 ran, 1 already complete");
        assert!(
            (refused && !outputs[other].status.success()) || found_complete,
            "round {round}: {}",
            stderr(&outputs[other])
        );
        for csv in ["episodes.csv", "eval.csv", "policy_sizes.csv"] {
            assert_eq!(
                std::fs::read(out.join(run).join(csv)).unwrap(),
                std::fs::read(alone.join(run).join(csv)).unwrap(),
                "round {round}: {csv}"
            );
        }
    }
}
