//! Nothing of an operator script is dropped in silence (issue 21, class 9), through the
//! binary: several actions at one episode apply in order, actions the run never reaches
//! are said, and the teachers reference says it ignores `--episodes`.

use crate::common;

use common::{RunFolder, ok};

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn actions_at_one_episode_all_apply_in_order_and_those_never_reached_are_said() {
    let runs = RunFolder::new();
    let script = runs.dir.path().join("s.ron");
    std::fs::write(
        &script,
        "(actions: [
            (episode: 5, action: Inject(Pointing([(-0.12, 0.0)]))),
            (episode: 5, action: Inject(Pointing([(0.12, 0.0)]))),
            (episode: 5, action: Budget(60)),
            (episode: 500, action: Inject(Pointing([(0.1, 0.0)]))),
            (episode: 700, action: Stop),
        ])",
    )
    .unwrap();
    let output = ok(runs.run([
        "scenarios/quick.ron".as_ref(),
        "--episodes".as_ref(),
        "50".as_ref(),
        "--operator".as_ref(),
        script.as_os_str(),
    ]));
    let episodes = std::fs::read_to_string(runs.out.join("episodes.csv")).unwrap();
    let rows: Vec<&str> = episodes.lines().collect();
    // Both injections ran, as episodes 5 and 6, in the script's order.
    assert!(rows[6].starts_with("5,operator-policy,"), "{}", rows[6]);
    assert!(rows[6].contains(",-0.12"), "{}", rows[6]);
    assert!(rows[7].starts_with("6,operator-policy,"), "{}", rows[7]);
    assert!(rows[7].contains(",0.12"), "{}", rows[7]);
    // And the budget after them.
    assert_eq!(rows.len(), 61, "60 episodes and the header");
    let message = stderr(&output);
    assert!(!message.contains("dropped"), "{message}");
    assert!(
        message.contains(
            "sgim: operator script: 2 actions from episode 500 on not applied: the run ended at episode 60"
        ),
        "{message}"
    );
}

#[test]
fn the_teachers_reference_says_it_ignores_episodes() {
    let runs = RunFolder::new();
    let output = ok(runs.run(["scenarios/yumi_teachers.ron", "--episodes", "262"]));
    assert!(
        stderr(&output).starts_with(
            "sgim: the teachers reference replays its 102 demonstrations once, whatever --episodes says (262 ignored)\n"
        ),
        "{}",
        stderr(&output)
    );
}
