//! Branching from a save (`sgim resume SAVE --save NEW`), driven as a user drives it: a
//! branch equals the straight run up to its branch point (and all along without a script
//! or a seed), leaves the save and its run folder byte for byte as they were, takes a new
//! random stream with `--seed`, applies an operator script from the branch point, and
//! refuses what would change the original. Every run writes into a temporary folder.

use crate::common;

use common::{ok, sgim};

use std::collections::BTreeMap;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Output, Stdio};

/// Episodes before the branch point (a multiple of quick.ron's evaluation period, so the
/// save's last evaluation is one the straight run makes too).
const K: usize = 100;
/// Episodes after it.
const MORE: &str = "100";

fn refused(output: Output) -> String {
    assert!(!output.status.success(), "accepted");
    assert_ne!(output.status.code(), Some(101), "a panic");
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn text(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// The first `rows` lines of a CSV after its header, with the header.
fn head(csv: &str, rows: usize) -> Vec<&str> {
    csv.lines().take(rows + 1).collect()
}

/// The rows of eval.csv up to episode `last`, with the header.
fn evaluations_up_to(csv: &str, last: usize) -> Vec<&str> {
    csv.lines()
        .enumerate()
        .filter(|(i, line)| {
            *i == 0 || line.split(',').next().unwrap().parse::<usize>().unwrap() <= last
        })
        .map(|(_, line)| line)
        .collect()
}

/// Every file under `folder` (recursively) and its bytes.
fn snapshot(folder: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = BTreeMap::new();
    let mut stack = vec![folder.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                files.insert(path.clone(), std::fs::read(&path).unwrap());
            }
        }
    }
    files
}

/// A temporary folder with quick.ron run straight for K + MORE episodes (`straight/`) and
/// for K episodes into `split.save` and `split/`, both with `extra` arguments.
struct Runs {
    dir: tempfile::TempDir,
}

impl Runs {
    fn new(extra: &[&str]) -> Self {
        let dir = tempfile::tempdir().unwrap();
        let runs = Self { dir };
        let total = (K + MORE.parse::<usize>().unwrap()).to_string();
        for (name, episodes) in [("straight", total.as_str()), ("split", &K.to_string())] {
            let (out, save) = (runs.path(name), runs.path(&format!("{name}.save")));
            let mut args = vec![
                "run",
                "scenarios/quick.ron",
                "--episodes",
                episodes,
                "--out",
                arg(&out),
                "--save",
                arg(&save),
                "--save-every",
                "0",
            ];
            args.extend(extra);
            ok(sgim(&args));
        }
        runs
    }

    fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    /// `sgim resume split.save --save NEW --out NEW_DIR --episodes MORE` and `extra`.
    fn branch(&self, name: &str, extra: &[&str]) -> Output {
        let (new, out) = (self.path(&format!("{name}.save")), self.path(name));
        let save = self.path("split.save");
        let mut args = vec![
            "resume",
            arg(&save),
            "--save",
            arg(&new),
            "--out",
            arg(&out),
            "--episodes",
            MORE,
        ];
        args.extend(extra);
        sgim(&args)
    }

    fn csv(&self, folder: &str, file: &str) -> String {
        text(&self.path(folder).join(file))
    }

    /// The split save and every file of its run folder.
    fn original(&self) -> BTreeMap<PathBuf, Vec<u8>> {
        let mut files = snapshot(&self.path("split"));
        let save = self.path("split.save");
        files.insert(save.clone(), std::fs::read(&save).unwrap());
        files
    }
}

#[test]
fn a_branch_without_script_or_seed_equals_the_straight_run() {
    let runs = Runs::new(&[]);
    let output = ok(runs.branch("what_if", &[]));
    let said = String::from_utf8_lossy(&output.stdout);
    assert!(
        said.contains("branched") && said.contains("at episode 100 into"),
        "{said}"
    );
    for file in ["episodes.csv", "eval.csv"] {
        let (straight, branch) = (runs.csv("straight", file), runs.csv("what_if", file));
        assert_eq!(branch, straight, "{file}");
    }
    let episodes = runs.csv("what_if", "episodes.csv");
    assert_eq!(episodes.lines().count(), 201);
    assert_eq!(
        head(&episodes, K),
        head(&runs.csv("split", "episodes.csv"), K),
        "the saved history comes first"
    );
    assert!(runs.path("what_if/summary.json").is_file());
    let header = sgim::session::read_header(&runs.path("what_if.save")).unwrap();
    assert_eq!(header.episodes, 200);
}

#[test]
fn branching_leaves_the_save_and_its_run_folder_byte_for_byte_unchanged() {
    let runs = Runs::new(&[]);
    let before = runs.original();
    // Another process holds the save's lock, as a plain resume of it would: a branch
    // neither needs nor takes it.
    let locked = File::open(runs.path("split.save")).unwrap();
    locked.try_lock().unwrap();
    let spawn = |name: &str| {
        common::command()
            .args(["resume", arg(&runs.path("split.save")), "--save"])
            .arg(runs.path(&format!("{name}.save")))
            .arg("--out")
            .arg(runs.path(name))
            .args(["--episodes", MORE])
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    // Two branches of one save at the same time, as an experiment runs its arms.
    let (first, second) = (spawn("first"), spawn("second"));
    for child in [first, second] {
        ok(child.wait_with_output().unwrap());
    }
    let plain = sgim(&["resume", arg(&runs.path("split.save"))]);
    assert!(refused(plain).contains("split.save"), "the lock is held");
    drop(locked);
    assert_eq!(runs.original(), before, "the original is untouched");
    assert_eq!(
        runs.csv("first", "episodes.csv"),
        runs.csv("second", "episodes.csv")
    );
}

#[test]
fn a_seeded_branch_keeps_the_history_continues_otherwise_and_the_same_seed_alike() {
    let runs = Runs::new(&[]);
    ok(runs.branch("seed_3", &["--seed", "3"]));
    ok(runs.branch("seed_3_again", &["--seed", "3"]));
    ok(runs.branch("seed_4", &["--seed", "4"]));
    let straight = runs.csv("straight", "episodes.csv");
    let seeded = runs.csv("seed_3", "episodes.csv");
    assert_eq!(head(&seeded, K), head(&straight, K));
    assert_eq!(seeded.lines().count(), straight.lines().count());
    assert_ne!(seeded, straight, "another continuation");
    assert_ne!(seeded, runs.csv("seed_4", "episodes.csv"));
    assert_eq!(
        evaluations_up_to(&runs.csv("seed_3", "eval.csv"), K),
        evaluations_up_to(&runs.csv("straight", "eval.csv"), K)
    );
    for file in ["episodes.csv", "eval.csv"] {
        assert_eq!(
            runs.csv("seed_3", file),
            runs.csv("seed_3_again", file),
            "{file}"
        );
    }
}

#[test]
fn a_branch_into_an_existing_save_is_refused_naming_it() {
    let runs = Runs::new(&[]);
    let before = runs.original();
    let other = runs.path("other.save");
    std::fs::write(&other, "another run's save").unwrap();
    let message = refused(runs.branch("other", &[]));
    assert!(
        message.contains(&other.display().to_string()) && message.contains("already exists"),
        "{message}"
    );
    assert_eq!(std::fs::read(&other).unwrap(), b"another run's save");
    assert!(!runs.path("other").exists(), "no run folder made");
    assert_eq!(runs.original(), before);
}

#[test]
fn a_branch_into_the_saves_own_run_folder_is_refused() {
    let runs = Runs::new(&[]);
    let before = runs.original();
    let own = runs.path("split");
    let new = runs.path("new.save");
    let output = sgim(&[
        "resume",
        arg(&runs.path("split.save")),
        "--save",
        arg(&new),
        "--out",
        &format!("{}/.", own.display()),
    ]);
    let message = refused(output);
    assert!(
        message.contains("is the run folder of") && message.contains(arg(&own)),
        "{message}"
    );
    assert!(!new.exists());
    assert_eq!(runs.original(), before);
}

#[test]
fn a_branch_with_a_broken_script_is_refused_naming_it() {
    let runs = Runs::new(&[]);
    let before = runs.original();
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/broken/operator/syntax_error.ron");
    let message = refused(runs.branch("broken", &["--operator", arg(&script)]));
    assert!(message.contains("syntax_error.ron:2:"), "{message}");
    assert!(!runs.path("broken.save").exists());
    assert_eq!(runs.original(), before);
}

#[test]
fn a_new_seed_needs_a_new_save() {
    let runs = Runs::new(&[]);
    let before = runs.original();
    let save = runs.path("split.save");
    let output = sgim(&["resume", arg(&save), "--seed", "3"]);
    assert_eq!(output.status.code(), Some(2), "a usage error");
    assert!(String::from_utf8_lossy(&output.stderr).contains("--save <NEW>"));
    let message = refused(sgim(&[
        "resume",
        arg(&save),
        "--save",
        arg(&save),
        "--seed",
        "3",
    ]));
    assert!(
        message.contains("--seed 3") && message.contains(arg(&save)),
        "{message}"
    );
    assert_eq!(runs.original(), before);
}

#[test]
fn a_branch_into_the_save_itself_is_a_plain_resume() {
    let runs = Runs::new(&[]);
    let save = runs.path("split.save");
    let output = ok(sgim(&[
        "resume",
        arg(&save),
        "--save",
        arg(&save),
        "--episodes",
        MORE,
    ]));
    assert!(String::from_utf8_lossy(&output.stdout).contains("(appended)"));
    assert_eq!(
        runs.csv("split", "episodes.csv"),
        runs.csv("straight", "episodes.csv")
    );
}

#[test]
fn a_script_that_answers_requests_is_refused_for_a_learner_without_operator_strategies() {
    let runs = Runs::new(&[]);
    let before = runs.original();
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/operator/teacher_and_injection.ron");
    let message = refused(runs.branch("taught", &["--operator", arg(&script)]));
    assert!(
        message.contains("teacher_and_injection.ron: `answer` answers the learner's requests")
            && message.contains("without the operator strategies"),
        "{message}"
    );
    assert!(!runs.path("taught.save").exists());
    assert_eq!(runs.original(), before);
}

#[test]
fn a_branch_script_acts_from_the_branch_point_and_past_actions_are_skipped_with_one_warning() {
    let dir = tempfile::tempdir().unwrap();
    let decline = dir.path().join("decline.ron");
    std::fs::write(&decline, "(answer: Decline)").unwrap();
    // The learner of these runs has the operator strategies (its requests declined).
    let runs = Runs::new(&["--operator", arg(&decline)]);
    let before = runs.original();
    let script = dir.path().join("teach.ron");
    std::fs::write(
        &script,
        "(answer: Teacher(\"ProceduralTeacher1\"), actions: [\n\
         (episode: 20, action: Inject(Pointing([(-0.12, 0.0)]))),\n\
         (episode: 50, action: Stop),\n\
         (episode: 150, action: Inject(Pointing([(-0.12, 0.0), (0.1, 0.1)]))),\n\
         ])",
    )
    .unwrap();
    let output = ok(runs.branch("taught", &["--operator", arg(&script)]));
    let warnings = String::from_utf8_lossy(&output.stderr);
    let skipped = "teach.ron: 2 timed actions before episode 100 (where";
    assert_eq!(warnings.matches(skipped).count(), 1, "{warnings}");
    let taught = runs.csv("taught", "episodes.csv");
    let straight = runs.csv("straight", "episodes.csv");
    assert_eq!(head(&taught, K), head(&straight, K));
    let row = taught.lines().nth(151).unwrap();
    assert!(row.starts_with("150,operator-policy,"), "{row}");
    assert_eq!(
        taught.lines().count(),
        201,
        "the injection counts in the budget"
    );
    assert_eq!(runs.original(), before);
}
