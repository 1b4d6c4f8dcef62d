//! The report reads its inputs as every other loader does (issue 21, class 4), through the
//! binary: a FIFO or `/dev/zero` in place of a run's file, or a policy size no run makes,
//! is refused naming the file, at once, without a panic.

use crate::common;

use common::{RunFolder, ok, sgim_with};

use std::ffi::OsString;
use std::path::Path;
use std::time::{Duration, Instant};

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// `sgim report FOLDER --out OUT` (with `extra`), timed.
fn report(folder: &Path, out: &Path, extra: &[OsString]) -> (std::process::Output, Duration) {
    let mut args: Vec<OsString> = vec!["report".into(), folder.into(), "--out".into(), out.into()];
    args.extend(extra.iter().cloned());
    let started = Instant::now();
    let output = sgim_with(args);
    (output, started.elapsed())
}

fn mkfifo(path: &Path) {
    let status = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .unwrap();
    assert!(status.success());
}

#[test]
fn a_fifo_a_device_or_an_impossible_size_among_a_runs_files_is_refused_naming_it() {
    let runs = RunFolder::new();
    ok(runs.run(["scenarios/quick.ron", "--episodes", "200"]));
    let out = runs.dir.path().join("report");
    let (fine, _) = report(&runs.out, &out, &[]);
    assert!(fine.status.success(), "{}", stderr(&fine));
    let keep = |name: &str| std::fs::read(runs.out.join(name)).unwrap();
    let restore = |name: &str, bytes: &[u8]| {
        let path = runs.out.join(name);
        let _ = std::fs::remove_file(&path);
        std::fs::write(path, bytes).unwrap();
    };
    // The examples: a FIFO (it hung for ever) and a link to /dev/zero (a 4 GB allocation).
    for name in ["eval.csv", "strategy_choices.csv", "episodes.csv"] {
        let bytes = keep(name);
        let path = runs.out.join(name);
        std::fs::remove_file(&path).unwrap();
        mkfifo(&path);
        let (output, took) = report(&runs.out, &out, &[]);
        assert!(!output.status.success(), "{name}");
        assert!(took < Duration::from_secs(30), "{name}: {took:?}");
        assert_eq!(
            stderr(&output),
            format!(
                "sgim: {}: it is not a regular file (a FIFO)\n",
                path.display()
            ),
            "{name}"
        );
        std::fs::remove_file(&path).unwrap();
        std::os::unix::fs::symlink("/dev/zero", &path).unwrap();
        let (output, _) = report(&runs.out, &out, &[]);
        assert!(!output.status.success(), "{name}");
        assert_eq!(
            stderr(&output),
            format!(
                "sgim: {}: it is not a regular file (a device)\n",
                path.display()
            ),
            "{name}"
        );
        restore(name, &bytes);
    }
    // A policy size of 2^64 - 1 (it panicked), and 10^8 (it grew to 2.9 GB).
    let sizes = keep("policy_sizes.csv");
    for size in ["18446744073709551615", "100000000"] {
        restore(
            "policy_sizes.csv",
            format!("space,size,share\nomega0,{size},0.5\n").as_bytes(),
        );
        let (output, _) = report(&runs.out, &out, &[]);
        assert!(!output.status.success(), "{size}");
        assert_eq!(
            stderr(&output),
            format!(
                "sgim: {}: row 2: size {size} with share 0.5: a size is at most 1000 primitives and a share between 0 and 1\n",
                runs.out.join("policy_sizes.csv").display()
            )
        );
    }
    restore("policy_sizes.csv", &sizes);
    // The findings file too.
    let findings = runs.dir.path().join("findings.md");
    mkfifo(&findings);
    let (output, _) = report(
        &runs.out,
        &out,
        &["--findings".into(), findings.clone().into()],
    );
    assert!(!output.status.success());
    assert_eq!(
        stderr(&output),
        format!(
            "sgim: {}: it is not a regular file (a FIFO)\n",
            findings.display()
        )
    );
}
