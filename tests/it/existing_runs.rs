//! No run replaces a run already there without being told: `sgim run` into a save or a
//! run folder that holds episodes is refused before any work, naming `sgim resume`,
//! `--save` / `--out` and `--overwrite`, and leaves both byte for byte; `--overwrite`
//! replaces them but keeps an operator's journal (the console's question is tested in
//! `console_terminal` and beside its prompt).

use std::path::Path;

use crate::common::{self, RunFolder};

const ARGS: [&str; 5] = [
    "scenarios/quick.ron",
    "--episodes",
    "30",
    "--eval-every",
    "10",
];

fn bytes(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_second_run_into_the_same_save_and_folder_is_refused_and_changes_nothing() {
    let run = RunFolder::new();
    common::ok(run.run(ARGS));
    let (save, episodes) = (bytes(&run.save), bytes(&run.out.join("episodes.csv")));
    let output = run.run(ARGS);
    assert!(!output.status.success(), "a second run replaced the first");
    let message = String::from_utf8_lossy(&output.stderr);
    for part in [
        &format!("{} holds a saved run", run.save.display()),
        &format!("{} holds its episodes", run.out.display()),
        &format!("sgim resume {}", run.save.display()),
        &"--save and --out".to_string(),
        &"--overwrite".to_string(),
    ] {
        assert!(message.contains(part.as_str()), "no {part:?} in: {message}");
    }
    assert!(bytes(&run.save) == save, "the save changed");
    assert!(bytes(&run.out.join("episodes.csv")) == episodes);
}

#[test]
fn a_folder_with_only_a_journal_is_refused_too_and_overwrite_keeps_the_journal() {
    let run = RunFolder::new();
    std::fs::create_dir(&run.out).unwrap();
    let journal = run.out.join("operator_journal.ron");
    std::fs::write(&journal, "(answer: Decline, actions: [])\n").unwrap();
    let output = run.run(ARGS);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains("an operator's journal"), "{message}");
    assert!(!run.save.exists(), "the save was made before the refusal");
    let mut overwrite = ARGS.to_vec();
    overwrite.push("--overwrite");
    common::ok(run.run(&overwrite));
    assert_eq!(
        bytes(&journal),
        b"(answer: Decline, actions: [])\n",
        "the journal was replaced"
    );
    assert!(run.save.is_file());
    let episodes = std::fs::read_to_string(run.out.join("episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 31);
}

#[test]
fn overwrite_replaces_a_finished_run() {
    let run = RunFolder::new();
    common::ok(run.run(ARGS));
    let mut longer = [
        "scenarios/quick.ron",
        "--episodes",
        "40",
        "--eval-every",
        "10",
    ]
    .to_vec();
    longer.push("--overwrite");
    common::ok(run.run(&longer));
    let episodes = std::fs::read_to_string(run.out.join("episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 41);
}
