//! The paper's claims checked on hand-made run folders: one set where each claim holds,
//! one where none does, and one missing the runs a claim needs. The folders are written
//! as `sgim run` writes them (summary.json, eval.csv, policy_sizes.csv,
//! strategy_choices.csv, episodes.csv), so the report reads them as real runs.

use std::path::{Path, PathBuf};

use sgim::report::{ExperimentReport, Verdict};

const SPACES: [&str; 5] = ["omega0", "omega1", "omega2", "omega3", "omega4"];

/// One hand-made run.
struct Run {
    algorithm: &'static str,
    seed: u64,
    /// Final errors: global, then each space.
    finals: [f64; 6],
    /// (space, strategy, uniform draws, interest-driven draws).
    choices: Vec<(&'static str, &'static str, usize, usize)>,
    /// (space, size, share).
    sizes: Vec<(&'static str, usize, f64)>,
    /// Per space, how many of the 1,000 episodes reach it.
    reached: [usize; 5],
}

impl Run {
    fn new(algorithm: &'static str, seed: u64, finals: [f64; 6]) -> Self {
        Self {
            algorithm,
            seed,
            finals,
            choices: Vec::new(),
            sizes: Vec::new(),
            reached: [1000, 0, 0, 0, 0],
        }
    }

    fn write(&self, root: &Path) -> PathBuf {
        let folder = root.join(format!("{}-{}", self.algorithm, self.seed));
        std::fs::create_dir_all(&folder).unwrap();
        let mut final_errors = serde_json::Map::new();
        final_errors.insert("global".into(), self.finals[0].into());
        for (space, error) in SPACES.iter().zip(&self.finals[1..]) {
            final_errors.insert((*space).into(), (*error).into());
        }
        let summary = serde_json::json!({
            "scenario": "hand_made",
            "algorithm": self.algorithm,
            "seed": self.seed,
            "eval_mode": "nn",
            "episodes": 1000,
            "seconds": 1.0,
            "save_seconds": 0.0,
            "episodes_per_second": 1000.0,
            "final_errors": final_errors,
            "interest_shares": {},
            "world": "yumi",
            "geometry": null,
        });
        std::fs::write(folder.join("summary.json"), summary.to_string()).unwrap();
        let mut eval = String::from("episode,global");
        for space in SPACES {
            eval.push_str(&format!(",{space}"));
        }
        for space in SPACES {
            eval.push_str(&format!(",{space}_raw"));
        }
        eval.push_str("\n0,5,5,5,5,5,5,5,5,5,5,5\n1000");
        for value in self.finals.iter().chain(&self.finals[1..]) {
            eval.push_str(&format!(",{value}"));
        }
        eval.push('\n');
        std::fs::write(folder.join("eval.csv"), eval).unwrap();
        let mut sizes = String::from("space,size,share\n");
        for (space, size, share) in &self.sizes {
            sizes.push_str(&format!("{space},{size},{share}\n"));
        }
        std::fs::write(folder.join("policy_sizes.csv"), sizes).unwrap();
        let mut choices = String::from("space,strategy,uniform,interest\n");
        for (space, strategy, uniform, interest) in &self.choices {
            choices.push_str(&format!("{space},{strategy},{uniform},{interest}\n"));
        }
        std::fs::write(folder.join("strategy_choices.csv"), choices).unwrap();
        let mut episodes = String::from(
            "episode,strategy,goal_space,goal,procedure,policy_size,duration_s,cancelled",
        );
        for space in SPACES {
            episodes.push_str(&format!(",{space}"));
        }
        episodes.push('\n');
        for e in 0..1000 {
            episodes.push_str(&format!("{},policy,omega0,0.1 0.1,,1,1.0,false", e + 1));
            for (s, reached) in self.reached.iter().enumerate() {
                if e < *reached {
                    episodes.push_str(&format!(",{}.{e} 0.{s}", s));
                } else {
                    episodes.push(',');
                }
            }
            episodes.push('\n');
        }
        std::fs::write(folder.join("episodes.csv"), episodes).unwrap();
        folder
    }
}

/// A little difference between seeds, so the tests have a spread.
fn jitter(seed: u64, values: [f64; 6]) -> [f64; 6] {
    values.map(|v| v * (1.0 + 0.01 * seed as f64))
}

/// sgim-pb's choices: mostly Omega3/Omega4 by procedures, policies more on Omega0, the
/// relevant teacher most drawn by interest in each space (or, `contrary`, the opposite).
fn pb_choices(contrary: bool) -> Vec<(&'static str, &'static str, usize, usize)> {
    if !contrary {
        vec![
            ("omega0", "policy", 30, 30),
            ("omega0", "mimic:PolicyTeacher0", 10, 40),
            ("omega0", "procedure", 20, 20),
            ("omega1", "procedure", 20, 20),
            ("omega1", "imitate:ProceduralTeacher1", 10, 30),
            ("omega2", "procedure", 20, 20),
            ("omega2", "imitate:ProceduralTeacher2", 10, 30),
            ("omega3", "procedure", 200, 300),
            ("omega3", "policy", 10, 10),
            ("omega3", "imitate:ProceduralTeacher3", 10, 40),
            ("omega4", "procedure", 150, 250),
            ("omega4", "policy", 10, 10),
            ("omega4", "imitate:ProceduralTeacher4", 10, 40),
            ("omega4", "imitate:ProceduralTeacher3", 10, 5),
        ]
    } else {
        vec![
            ("omega0", "policy", 10, 10),
            ("omega0", "procedure", 300, 300),
            ("omega0", "mimic:PolicyTeacher0", 5, 5),
            ("omega1", "imitate:ProceduralTeacher2", 10, 30),
            ("omega1", "imitate:ProceduralTeacher1", 10, 5),
            ("omega3", "policy", 20, 20),
            ("omega3", "procedure", 10, 10),
            ("omega3", "imitate:ProceduralTeacher4", 40, 40),
            ("omega4", "policy", 20, 20),
            ("omega4", "procedure", 10, 10),
            ("omega4", "imitate:ProceduralTeacher3", 40, 40),
        ]
    }
}

fn write_world(root: &Path, contrary: bool) {
    let unreached = [4.58, 0.09, 5.0, 5.0, 5.0, 5.0];
    let (baseline, acts, pb, teachers) = if !contrary {
        (
            unreached,
            [0.060, 0.011, 0.018, 0.023, 0.082, 0.056],
            [0.037, 0.012, 0.019, 0.024, 0.043, 0.037],
            [0.107, 0.049, 0.057, 0.067, 0.132, 0.102],
        )
    } else {
        (
            [0.030, 0.010, 0.02, 0.03, 0.04, 0.04],
            [0.060, 0.011, 0.018, 0.023, 0.030, 0.030],
            [0.200, 0.050, 0.090, 0.100, 0.300, 0.300],
            [0.010, 0.005, 0.005, 0.005, 0.01, 0.01],
        )
    };
    for seed in 0..3 {
        for algorithm in ["random-policy", "sagg-riac"] {
            let mut run = Run::new(algorithm, seed, jitter(seed, baseline));
            if contrary {
                run.reached = [1000, 300, 200, 100, 100];
            }
            run.write(root);
        }
        let mut run = Run::new("sgim-acts", seed, jitter(seed, acts));
        run.reached = [1000, 600, 500, 300, 300];
        run.write(root);
        let mut run = Run::new("sgim-pb", seed, jitter(seed, pb));
        run.reached = [1000, 600, 500, 300, 300];
        run.choices = pb_choices(contrary);
        run.sizes = if !contrary {
            vec![
                ("omega0", 1, 0.7),
                ("omega0", 2, 0.1),
                ("omega0", 5, 0.2),
                ("omega1", 2, 0.8),
                ("omega1", 3, 0.2),
                ("omega4", 4, 0.9),
                ("omega4", 6, 0.1),
            ]
        } else {
            vec![
                ("omega0", 1, 0.2),
                ("omega0", 5, 0.8),
                ("omega1", 2, 0.3),
                ("omega1", 3, 0.7),
                ("omega4", 4, 0.1),
                ("omega4", 7, 0.9),
            ]
        };
        run.write(root);
    }
    Run::new("teachers", 0, teachers).write(root);
}

fn verdicts(report: &ExperimentReport) -> Vec<Verdict> {
    report.claims.iter().map(|c| c.verdict).collect()
}

#[test]
fn every_claim_holds_on_runs_made_to_hold_it() {
    let dir = tempfile::tempdir().unwrap();
    write_world(dir.path(), false);
    let report = ExperimentReport::build(&[dir.path().to_path_buf()]).unwrap();
    for claim in &report.claims {
        assert_eq!(
            claim.verdict,
            Verdict::Holds,
            "claim {}: {:#?}",
            claim.number,
            claim.parts
        );
    }
    assert_eq!(report.claims.len(), 5);
}

#[test]
fn no_claim_holds_on_runs_made_to_break_it() {
    let dir = tempfile::tempdir().unwrap();
    write_world(dir.path(), true);
    let report = ExperimentReport::build(&[dir.path().to_path_buf()]).unwrap();
    for claim in &report.claims {
        assert_eq!(
            claim.verdict,
            Verdict::DoesNotHold,
            "claim {}: {:#?}",
            claim.number,
            claim.parts
        );
    }
}

#[test]
fn a_claim_without_its_runs_cannot_be_checked_and_says_which_are_missing() {
    let dir = tempfile::tempdir().unwrap();
    write_world(dir.path(), false);
    for seed in 0..3 {
        std::fs::remove_dir_all(dir.path().join(format!("sagg-riac-{seed}"))).unwrap();
    }
    std::fs::remove_dir_all(dir.path().join("teachers-0")).unwrap();
    let report = ExperimentReport::build(&[dir.path().to_path_buf()]).unwrap();
    assert_eq!(
        verdicts(&report),
        [
            Verdict::CannotCheck,
            Verdict::CannotCheck,
            Verdict::Holds,
            Verdict::Holds,
            Verdict::Holds
        ]
    );
    assert_eq!(
        report.claims[0].notes,
        ["no runs of sagg-riac in the report"]
    );
    assert_eq!(
        report.claims[1].notes,
        ["no runs of teachers in the report"]
    );
}

#[test]
fn the_report_says_each_verdict_with_its_numbers_and_the_findings() {
    let dir = tempfile::tempdir().unwrap();
    write_world(dir.path(), false);
    let report = ExperimentReport::build(&[dir.path().to_path_buf()]).unwrap();
    let findings = sgim::report::Findings::parse("## Claim 2\nThe teachers are noisy.\n").unwrap();
    let out = dir.path().join("report");
    report.write(&out, &findings).unwrap();
    let text = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(
        text.contains("### 2. sgim-pb and sgim-acts end below the teachers reference: **holds**"),
        "{text}"
    );
    assert!(
        text.contains("**Finding.** The teachers are noisy."),
        "{text}"
    );
    assert!(
        text.contains("| sgim-pb | nn | 3 | 0.0374 +- 0.0004 |"),
        "{text}"
    );
    assert!(
        text.contains("In short: 1 holds; 2 holds; 3 holds; 4 holds; 5 holds."),
        "{text}"
    );
}

#[test]
fn the_same_run_with_different_results_in_two_folders_is_refused_naming_both() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let first = Run::new("sgim-pb", 0, [0.04, 0.02, 0.03, 0.03, 0.04, 0.04]).write(&a);
    let second = Run::new("sgim-pb", 0, [0.05, 0.02, 0.03, 0.03, 0.04, 0.04]).write(&b);
    let error = ExperimentReport::build(&[a.clone(), b.clone()])
        .unwrap_err()
        .to_string();
    assert!(
        error.contains(first.to_str().unwrap()) && error.contains(second.to_str().unwrap()),
        "{error}"
    );
    assert!(
        error.contains("hold the same run (hand_made sgim-pb seed 0 nn)"),
        "{error}"
    );
    // The same results twice are one run.
    let again = Run::new("sgim-pb", 0, [0.05, 0.02, 0.03, 0.03, 0.04, 0.04]).write(&a.join("copy"));
    let report = ExperimentReport::build(&[b, again]).unwrap();
    assert_eq!(report.runs.arms[0].runs.len(), 1);
}
