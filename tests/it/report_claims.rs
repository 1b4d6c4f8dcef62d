//! The paper's claims checked on hand-made run folders: one set where each claim holds,
//! one where none does, and one missing the runs a claim needs. The folders are written
//! as `sgim run` writes them (summary.json, eval.csv, policy_sizes.csv,
//! strategy_choices.csv, episodes.csv), so the report reads them as real runs.

use std::path::{Path, PathBuf};

use sgim::report::{ExperimentReport, Verdict};

const SPACES: [&str; 5] = ["omega0", "omega1", "omega2", "omega3", "omega4"];

/// One hand-made run.
struct Run {
    scenario: &'static str,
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
            scenario: "hand_made",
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
            "scenario": self.scenario,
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

/// sgim-pb's choices: mostly Omega3/Omega4 by procedures, autonomous policies more than
/// procedures on Omega0, the relevant teacher most drawn by interest in each space,
/// teachers 3 and 4 about as often on Omega4 (or, `contrary`, the opposite of each).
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
            ("omega4", "imitate:ProceduralTeacher3", 10, 35),
        ]
    } else {
        vec![
            ("omega0", "policy", 10, 10),
            ("omega0", "procedure", 30, 30),
            ("omega0", "mimic:PolicyTeacher0", 300, 300),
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
    write_world_with(root, contrary, |_| {});
}

/// [`write_world`] with every run made on `scenario`.
fn write_variant(root: &Path, contrary: bool, scenario: &'static str) {
    write_world_with(root, contrary, |_| {});
    for entry in std::fs::read_dir(root).unwrap() {
        let summary = entry.unwrap().path().join("summary.json");
        let text = std::fs::read_to_string(&summary).unwrap();
        let text = text.replace(
            "\"scenario\":\"hand_made\"",
            &format!("\"scenario\":\"{scenario}\""),
        );
        std::fs::write(&summary, text).unwrap();
    }
}

/// [`write_world`] with each sgim-pb run changed by `edit` before it is written.
fn write_world_with(root: &Path, contrary: bool, edit: impl Fn(&mut Run)) {
    let unreached = [4.58, 0.09, 5.0, 5.0, 5.0, 5.0];
    let (baseline, acts, pb, teachers) = if !contrary {
        (
            unreached,
            [0.060, 0.011, 0.018, 0.023, 0.082, 0.056],
            [0.052, 0.012, 0.019, 0.024, 0.043, 0.037],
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
        edit(&mut run);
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
        text.contains("### 2. sgim-pb and sgim-acts end below the teachers reference, and about the same as each other: **holds**"),
        "{text}"
    );
    assert!(
        text.contains("**Finding.** The teachers are noisy."),
        "{text}"
    );
    assert!(
        text.contains("| sgim-pb | nn | 3 | 0.0525 +- 0.0005 |"),
        "{text}"
    );
    assert!(
        text.contains("In short: 1 holds; 2 holds; 3 holds; 4 holds; 5 holds."),
        "{text}"
    );
}

/// The parts of claim `number` in the report of the world `edit` makes.
fn parts_of(number: usize, edit: impl Fn(&mut Run)) -> (Verdict, Vec<(String, bool)>) {
    let dir = tempfile::tempdir().unwrap();
    write_world_with(dir.path(), false, edit);
    let report = ExperimentReport::build(&[dir.path().to_path_buf()]).unwrap();
    let claim = &report.claims[number - 1];
    let parts = claim
        .parts
        .iter()
        .map(|p| (format!("\"{}\": {}", p.words, p.text), p.holds))
        .collect();
    (claim.verdict, parts)
}

/// The one part whose text contains `what`, and whether it holds.
fn part<'a>(parts: &'a [(String, bool)], what: &str) -> &'a (String, bool) {
    let found: Vec<&(String, bool)> = parts.iter().filter(|p| p.0.contains(what)).collect();
    assert_eq!(found.len(), 1, "{what}: {parts:#?}");
    found[0]
}

#[test]
fn claim_2_holds_in_part_when_sgim_pb_is_not_about_the_same_as_sgim_acts_globally() {
    let (verdict, parts) = parts_of(2, |_| {});
    assert_eq!(verdict, Verdict::Holds);
    let same = part(&parts, "global, about the same");
    assert!(same.1, "{same:?}");
    assert!(
        same.0.starts_with("\"both have about the same final evaluation, SGIM-PB even slightly outperforming SGIM-ACTS\": "),
        "{same:?}"
    );
    // 37% below sgim-acts: below the teachers still, but not about the same.
    let (verdict, parts) = parts_of(2, |run| {
        run.finals[0] = 0.037 * (1.0 + 0.01 * run.seed as f64);
    });
    assert_eq!(verdict, Verdict::Partly);
    let same = part(&parts, "global, about the same");
    assert!(
        !same.1 && same.0.contains("ratio 1.62 (at most 1.25"),
        "{same:?}"
    );
    assert!(part(&parts, "sgim-pb ends below the teachers").1);
}

#[test]
fn claim_4_on_omega0_compares_autonomous_policy_exploration_with_procedures_without_mimicry() {
    let (_, parts) = parts_of(4, |_| {});
    let omega0 = part(&parts, "omega0, policies more than procedures");
    assert!(omega0.1, "{omega0:?}");
    assert!(
        omega0.0.starts_with(
            "\"while more relying on policy exploration for the least complex outcome space Ω0\": "
        ),
        "{omega0:?}"
    );
    // Mimicry of PolicyTeacher0 outnumbers procedures, the learner's own policies do not:
    // the part fails (it passed when mimicry was counted as policy exploration).
    let (verdict, parts) = parts_of(4, |run| {
        for choice in &mut run.choices {
            match (choice.0, choice.1) {
                ("omega0", "policy") => (choice.2, choice.3) = (10, 10),
                ("omega0", "mimic:PolicyTeacher0") => (choice.2, choice.3) = (100, 100),
                ("omega0", "procedure") => (choice.2, choice.3) = (30, 30),
                _ => {}
            }
        }
    });
    assert_eq!(verdict, Verdict::Partly);
    let omega0 = part(&parts, "omega0, policies more than procedures");
    assert!(!omega0.1, "{omega0:?}");
    assert!(
        omega0.0.contains("autonomous policy exploration 20 episodes, procedure exploration 60 (means; mimicry of PolicyTeacher0, 200, counted in neither)"),
        "{omega0:?}"
    );
}

#[test]
fn claim_4_asks_teachers_3_and_4_almost_equally_on_omega4_and_takes_either_as_relevant() {
    let (_, parts) = parts_of(4, |_| {});
    let equal = part(&parts, "ProceduralTeacher3 and 4 almost equally");
    assert!(
        equal.1 && equal.0.contains("35 and 40 (means), ratio 1.14"),
        "{equal:?}"
    );
    // Teacher 3 drawn 20 times as often as teacher 4: the most chosen on Omega4 is still a
    // relevant one (the paper: "those spaces are related"), but not almost equally.
    let (verdict, parts) = parts_of(4, |run| {
        for choice in &mut run.choices {
            match (choice.0, choice.1) {
                ("omega4", "imitate:ProceduralTeacher3") => (choice.2, choice.3) = (10, 400),
                ("omega4", "imitate:ProceduralTeacher4") => (choice.2, choice.3) = (10, 20),
                _ => {}
            }
        }
    });
    assert_eq!(verdict, Verdict::Partly);
    let equal = part(&parts, "ProceduralTeacher3 and 4 almost equally");
    assert!(!equal.1 && equal.0.contains("ratio 20.00"), "{equal:?}");
    assert!(
        equal
            .0
            .starts_with("\"it used almost equally ProceduralTeacher 3 and 4 for the Ω4 space"),
        "{equal:?}"
    );
    let relevant = part(&parts, "the relevant teacher in every space");
    assert!(
        relevant.1 && relevant.0.contains("omega4 imitate:ProceduralTeacher3"),
        "{relevant:?}"
    );
}

#[test]
fn the_same_algorithms_on_several_scenarios_are_variants_each_checked_on_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    write_variant(&a, false, "noise_a");
    write_variant(&b, true, "noise_b");
    let report = ExperimentReport::build(&[a, b]).unwrap();
    assert!(report.claims.is_empty());
    let names: Vec<&str> = report
        .variants
        .iter()
        .map(|v| v.scenario.as_str())
        .collect();
    assert_eq!(names, ["noise_a", "noise_b"]);
    let verdicts = |i: usize| -> Vec<Verdict> {
        report.variants[i]
            .claims
            .iter()
            .map(|c| c.verdict)
            .collect()
    };
    assert_eq!(verdicts(0), [Verdict::Holds; 5]);
    assert_eq!(verdicts(1), [Verdict::DoesNotHold; 5]);
    let out = dir.path().join("report");
    report
        .write(&out, &sgim::report::Findings::default())
        .unwrap();
    let text = std::fs::read_to_string(out.join("report.md")).unwrap();
    for line in [
        "| algorithm | space | noise_a | noise_b |",
        "| sgim-pb | global | 0.0525 +- 0.0005 | 0.2020 +- 0.0020 |",
        "| 2 | the claim | **holds** | **does not hold** |",
        "| 3 | omega0, similar | holds | does not hold |",
        "### Variant noise_b",
        "#### 4. sgim-pb spends most of its episodes",
    ] {
        assert!(text.contains(line), "{line}\n{text}");
    }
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
