//! `sgim run` in a real terminal, through tmux: the progress bar is drawn on standard
//! error there (and nowhere else: `tests/it/run.rs` reads clean output from pipes).

use std::process::Command;
use std::time::{Duration, Instant};

fn tmux(args: &[&str]) -> String {
    let output = Command::new("tmux")
        .args(args)
        .output()
        .expect("tmux is installed (.ci/run installs it)");
    String::from_utf8_lossy(&output.stdout).into_owned()
}

#[test]
fn a_run_in_a_terminal_shows_its_progress_bar() {
    let dir = tempfile::tempdir().unwrap();
    let session = format!("sgim-test-{}", std::process::id());
    let command = format!(
        "{} run scenarios/yumi_sagg_riac.ron --episodes 200000 --eval-every 100000 --save-every 0 --save {} --out {}; sleep 30",
        crate::common::SGIM,
        dir.path().join("s.ron").display(),
        dir.path().join("run").display()
    );
    let started = Command::new("tmux")
        .args([
            "new-session",
            "-d",
            "-s",
            &session,
            "-x",
            "160",
            "-y",
            "20",
            "-c",
            env!("CARGO_MANIFEST_DIR"),
        ])
        .arg(&command)
        .status()
        .expect("tmux is installed (.ci/run installs it)");
    assert!(started.success());
    let deadline = Instant::now() + Duration::from_secs(20);
    let mut screen = String::new();
    while Instant::now() < deadline {
        screen = tmux(&["capture-pane", "-p", "-t", &session]);
        if screen.contains("episodes,") {
            break;
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    tmux(&["kill-session", "-t", &session]);
    assert!(
        screen.contains("/200000 episodes,"),
        "no progress bar on the screen:\n{screen}"
    );
}
