//! The five claims of the paper's section IV (`docs/results/paper-claims.md`), each
//! checked against the runs of a report, with the thresholds said here and in the report.

use std::collections::BTreeMap;

use crate::report::claim_check::{ClaimCheck, ClaimPart};
use crate::report::run_collection::{Arm, RunCollection};
use crate::report::statistics::{ALPHA, Spread, below_reference, welch_below, welch_differ};

/// Below this share of its episodes, a learner "barely" reaches a space.
pub const BARELY: f64 = 0.01;
/// Two mean errors are "similar" when the larger is at most this times the smaller.
pub const SIMILAR_RATIO: f64 = 1.25;
/// The error of a space never reached (SPEC 2.7).
const UNREACHED: f64 = 5.0;

const CLAIM_1: &str = "random-policy and sagg-riac end with higher errors than the SGIM learners, and do not (or barely) reach Omega1-Omega4";
const CLAIM_2: &str = "sgim-pb and sgim-acts end below the teachers reference";
const CLAIM_3: &str =
    "sgim-pb is at least as good as sgim-acts on Omega3 and Omega4, and similar on Omega0-Omega2";
const CLAIM_4: &str = "sgim-pb spends most of its episodes on Omega3 and Omega4, mostly with autonomous strategies, procedures more than policies on Omega3/Omega4 and policies more on Omega0, and picks the relevant teacher for each space";
const CLAIM_5: &str =
    "the sizes L chooses: mostly 1-2 primitives for Omega0, 2 for Omega1, 4 for Omega4";

/// The thresholds, as the report states them.
pub fn thresholds() -> String {
    format!(
        "Comparisons of mean final errors over seeds use one-sided Welch t tests (a learner \
         against the teachers' single reference run: a one-sample t test) at p < {ALPHA}; with \
         one seed, the means alone decide. \"Barely reaches\": in less than {:.0}% of its \
         episodes. \"Similar\": the larger mean at most {SIMILAR_RATIO} times the smaller. \
         Shares of episodes and of policy sizes are means over seeds. Claims use the nn \
         evaluation when the report has it.",
        BARELY * 100.0
    )
}

/// Checks every claim on `runs`.
pub fn check_claims(runs: &RunCollection) -> Vec<ClaimCheck> {
    let arms = Arms {
        mode: runs.modes().into_iter().next().unwrap_or_default(),
        runs,
    };
    vec![
        claim_1(&arms),
        claim_2(&arms),
        claim_3(&arms),
        claim_4(arms.get("sgim-pb")),
        claim_5(arms.get("sgim-pb")),
    ]
}

/// The arms of the mode the claims are checked in.
struct Arms<'a> {
    runs: &'a RunCollection,
    mode: String,
}

impl<'a> Arms<'a> {
    fn get(&self, label: &str) -> Option<&'a Arm> {
        self.runs.arm(label, &self.mode)
    }
}

fn missing(labels: &[&str], arms: &Arms<'_>) -> Option<String> {
    let absent: Vec<&str> = labels
        .iter()
        .copied()
        .filter(|l| arms.get(l).is_none())
        .collect();
    (!absent.is_empty()).then(|| format!("no runs of {} in the report", absent.join(", ")))
}

fn p_text(p: Option<f64>) -> String {
    p.map_or_else(
        || "one seed, no test".to_string(),
        |p| format!("p = {p:.3}"),
    )
}

fn spread(values: &[f64]) -> String {
    Spread::of(values).map_or_else(|| "none".to_string(), |s| s.text(4))
}

fn mean(values: &[f64]) -> f64 {
    Spread::of(values).map_or(f64::NAN, |s| s.mean)
}

/// Space names of the arm's runs (the YuMi's `omega0`..`omega4`).
fn space_names(arm: &Arm) -> Vec<String> {
    arm.runs
        .first()
        .map(|r| r.spaces.clone())
        .unwrap_or_default()
}

fn claim_1(arms: &Arms<'_>) -> ClaimCheck {
    if let Some(why) = missing(
        &["random-policy", "sagg-riac", "sgim-acts", "sgim-pb"],
        arms,
    ) {
        return ClaimCheck::cannot(1, CLAIM_1, why);
    }
    let (Some(acts), Some(pb)) = (arms.get("sgim-acts"), arms.get("sgim-pb")) else {
        return ClaimCheck::cannot(1, CLAIM_1, "no SGIM learner".to_string());
    };
    let mut parts = Vec::new();
    for baseline in ["random-policy", "sagg-riac"]
        .iter()
        .filter_map(|l| arms.get(l))
    {
        let base = baseline.final_errors("global");
        for learner in [acts, pb] {
            let own = learner.final_errors("global");
            let p = welch_below(&own, &base);
            parts.push(ClaimPart {
                text: format!(
                    "{} ends higher than {}: global {} against {} ({})",
                    baseline.label,
                    learner.label,
                    spread(&base),
                    spread(&own),
                    p_text(p)
                ),
                holds: mean(&base) > mean(&own) && p.is_none_or(|p| p < ALPHA),
            });
        }
        let spaces = space_names(baseline);
        let mut reach = Vec::new();
        let mut barely = true;
        for space in spaces.iter().skip(1) {
            let index = spaces.iter().position(|s| s == space).unwrap_or(0);
            let shares: Vec<f64> = baseline
                .runs
                .iter()
                .map(|run| match &run.episode_counts {
                    Some(counts) => counts.reached[index] as f64 / counts.episodes.max(1) as f64,
                    // Without episodes.csv only "never reached" is known.
                    None if run.final_error(space) == Some(UNREACHED) => 0.0,
                    None => 1.0,
                })
                .collect();
            barely &= mean(&shares) < BARELY;
            reach.push(format!("{space} {:.2}%", mean(&shares) * 100.0));
        }
        parts.push(ClaimPart {
            text: format!(
                "{} barely reaches Omega1-Omega4 (share of its episodes reaching each): {}",
                baseline.label,
                reach.join(", ")
            ),
            holds: barely,
        });
    }
    ClaimCheck::of(1, CLAIM_1, parts, Vec::new())
}

fn claim_2(arms: &Arms<'_>) -> ClaimCheck {
    if let Some(why) = missing(&["teachers", "sgim-acts", "sgim-pb"], arms) {
        return ClaimCheck::cannot(2, CLAIM_2, why);
    }
    let reference = arms
        .get("teachers")
        .map_or(f64::NAN, |t| mean(&t.final_errors("global")));
    let parts = ["sgim-pb", "sgim-acts"]
        .iter()
        .filter_map(|l| arms.get(l))
        .map(|learner| {
            let own = learner.final_errors("global");
            let p = below_reference(&own, reference);
            ClaimPart {
                text: format!(
                    "{} ends below the teachers: global {} against {reference:.4} ({})",
                    learner.label,
                    spread(&own),
                    p_text(p)
                ),
                holds: mean(&own) < reference && p.is_none_or(|p| p < ALPHA),
            }
        })
        .collect();
    ClaimCheck::of(2, CLAIM_2, parts, Vec::new())
}

fn claim_3(arms: &Arms<'_>) -> ClaimCheck {
    let (Some(acts), Some(pb)) = (arms.get("sgim-acts"), arms.get("sgim-pb")) else {
        return ClaimCheck::cannot(
            3,
            CLAIM_3,
            missing(&["sgim-acts", "sgim-pb"], arms).unwrap_or_default(),
        );
    };
    let spaces = space_names(pb);
    let mut parts = Vec::new();
    for (index, space) in spaces.iter().enumerate() {
        let (a, b) = (pb.final_errors(space), acts.final_errors(space));
        let (ma, mb) = (mean(&a), mean(&b));
        if index >= 3 {
            // At least as good: sgim-acts not significantly below sgim-pb.
            let p = welch_below(&b, &a);
            parts.push(ClaimPart {
                text: format!(
                    "{space}, at least as good: sgim-pb {} against sgim-acts {} (test that sgim-acts is lower: {})",
                    spread(&a),
                    spread(&b),
                    p_text(p)
                ),
                holds: ma <= mb || p.is_some_and(|p| p >= ALPHA),
            });
        } else {
            let ratio = ma.max(mb) / ma.min(mb);
            parts.push(ClaimPart {
                text: format!(
                    "{space}, similar: sgim-pb {} against sgim-acts {}, ratio {ratio:.2} (at most {SIMILAR_RATIO}; test that they differ: {})",
                    spread(&a),
                    spread(&b),
                    p_text(welch_differ(&a, &b))
                ),
                holds: ratio <= SIMILAR_RATIO,
            });
        }
    }
    // How many different outcomes each reached: where procedures adapt known outcomes
    // exactly, a learner can reach a space often at few distinct points.
    let mut notes = Vec::new();
    for learner in [pb, acts] {
        if learner.runs.iter().all(|r| r.episode_counts.is_none()) {
            continue;
        }
        let per_space: Vec<String> = spaces
            .iter()
            .enumerate()
            .map(|(index, space)| {
                let reached: Vec<f64> = learner
                    .runs
                    .iter()
                    .filter_map(|r| r.episode_counts.as_ref())
                    .map(|c| c.reached[index] as f64)
                    .collect();
                let distinct: Vec<f64> = learner
                    .runs
                    .iter()
                    .filter_map(|r| r.episode_counts.as_ref())
                    .map(|c| c.distinct[index] as f64)
                    .collect();
                format!(
                    "{space} {:.0} ({:.0} distinct)",
                    mean(&reached),
                    mean(&distinct)
                )
            })
            .collect();
        notes.push(format!(
            "{}: episodes reaching each space, mean over seeds: {}",
            learner.label,
            per_space.join(", ")
        ));
    }
    ClaimCheck::of(3, CLAIM_3, parts, notes)
}

/// Per run, per space, per strategy: (all draws, interest-driven draws).
type Draws = BTreeMap<String, BTreeMap<String, (f64, f64)>>;

fn draws(arm: &Arm) -> Vec<Draws> {
    arm.runs
        .iter()
        .map(|run| {
            let mut draws = Draws::new();
            for choice in &run.choices {
                draws.entry(choice.space.clone()).or_default().insert(
                    choice.strategy.clone(),
                    (
                        (choice.uniform + choice.interest) as f64,
                        choice.interest as f64,
                    ),
                );
            }
            draws
        })
        .collect()
}

fn total(draws: &Draws, space: &str, keep: impl Fn(&str) -> bool, interest: bool) -> f64 {
    draws.get(space).map_or(0.0, |strategies| {
        strategies
            .iter()
            .filter(|(name, _)| keep(name))
            .map(|(_, (all, by_interest))| if interest { *by_interest } else { *all })
            .sum()
    })
}

fn claim_4(pb: Option<&Arm>) -> ClaimCheck {
    let Some(pb) = pb else {
        return ClaimCheck::cannot(4, CLAIM_4, "no runs of sgim-pb in the report".to_string());
    };
    let spaces = space_names(pb);
    if spaces.len() != 5 {
        return ClaimCheck::cannot(
            4,
            CLAIM_4,
            "sgim-pb's runs are not in the YuMi's five spaces".to_string(),
        );
    }
    let runs = draws(pb);
    let any = |_: &str| true;
    let autonomous = |s: &str| s == "policy" || s == "procedure";
    let share =
        |f: &dyn Fn(&Draws) -> f64| -> f64 { mean(&runs.iter().map(f).collect::<Vec<_>>()) };
    let all = |d: &Draws| spaces.iter().map(|s| total(d, s, any, false)).sum::<f64>();
    let high = |d: &Draws| total(d, &spaces[3], any, false) + total(d, &spaces[4], any, false);
    let on_high = share(&|d| high(d) / all(d).max(1.0));
    let auto_high = share(&|d| {
        (total(d, &spaces[3], autonomous, false) + total(d, &spaces[4], autonomous, false))
            / high(d).max(1.0)
    });
    let mut parts = vec![
        ClaimPart {
            text: format!(
                "episodes aiming at {} or {}: {:.1}% of those with a goal",
                spaces[3],
                spaces[4],
                on_high * 100.0
            ),
            holds: on_high > 0.5,
        },
        ClaimPart {
            text: format!(
                "autonomous strategies (policy and procedure exploration) on those: {:.1}%",
                auto_high * 100.0
            ),
            holds: auto_high > 0.5,
        },
    ];
    for space in &spaces[3..] {
        let procedure = share(&|d| total(d, space, |s| s == "procedure", false));
        let policy = share(&|d| total(d, space, |s| s == "policy", false));
        parts.push(ClaimPart {
            text: format!("{space}: procedure exploration {procedure:.0} episodes, policy exploration {policy:.0} (means)"),
            holds: procedure > policy,
        });
    }
    let policy_based = |s: &str| s == "policy" || s.starts_with("mimic:");
    let policies = share(&|d| total(d, &spaces[0], policy_based, false));
    let procedures = share(&|d| total(d, &spaces[0], |s| s == "procedure", false));
    parts.push(ClaimPart {
        text: format!(
            "{}: policy exploration and mimicry {policies:.0} episodes, procedure exploration {procedures:.0} (means)",
            spaces[0]
        ),
        holds: policies > procedures,
    });
    let mut chosen = Vec::new();
    let mut relevant_everywhere = true;
    for (index, space) in spaces.iter().enumerate() {
        let relevant = if index == 0 {
            "mimic:PolicyTeacher0".to_string()
        } else {
            format!("imitate:ProceduralTeacher{index}")
        };
        let mut teachers: BTreeMap<String, f64> = BTreeMap::new();
        for d in &runs {
            if let Some(strategies) = d.get(space) {
                for (name, (_, by_interest)) in strategies {
                    if name.starts_with("mimic:") || name.starts_with("imitate:") {
                        *teachers.entry(name.clone()).or_default() += by_interest;
                    }
                }
            }
        }
        let best = teachers
            .iter()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(name, count)| (name.clone(), *count));
        let interest_total: f64 = runs.iter().map(|d| total(d, space, any, true)).sum();
        let (name, count) = best.unwrap_or_default();
        relevant_everywhere &= name == relevant;
        chosen.push(format!(
            "{space} {name} ({:.0}% of its interest-driven draws; {relevant} {:.0}%)",
            100.0 * count / interest_total.max(1.0),
            100.0 * teachers.get(&relevant).copied().unwrap_or(0.0) / interest_total.max(1.0)
        ));
    }
    parts.push(ClaimPart {
        text: format!(
            "the teacher chosen most by interest is the relevant one in every space: {}",
            chosen.join("; ")
        ),
        holds: relevant_everywhere,
    });
    ClaimCheck::of(4, CLAIM_4, parts, Vec::new())
}

fn claim_5(pb: Option<&Arm>) -> ClaimCheck {
    let Some(pb) = pb else {
        return ClaimCheck::cannot(5, CLAIM_5, "no runs of sgim-pb in the report".to_string());
    };
    let spaces = space_names(pb);
    if spaces.len() != 5 {
        return ClaimCheck::cannot(
            5,
            CLAIM_5,
            "sgim-pb's runs are not in the YuMi's five spaces".to_string(),
        );
    }
    // Mean share of each size over seeds.
    let sizes = |space: &str| -> BTreeMap<usize, f64> {
        let mut shares: BTreeMap<usize, f64> = BTreeMap::new();
        for run in &pb.runs {
            for ((s, size), share) in &run.policy_sizes {
                if s == space {
                    *shares.entry(*size).or_default() += share / pb.runs.len() as f64;
                }
            }
        }
        shares
    };
    let mode = |shares: &BTreeMap<usize, f64>| {
        shares
            .iter()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(size, _)| *size)
    };
    let omega0 = sizes(&spaces[0]);
    let short = omega0.get(&1).copied().unwrap_or(0.0) + omega0.get(&2).copied().unwrap_or(0.0);
    let omega1 = sizes(&spaces[1]);
    let omega4 = sizes(&spaces[4]);
    let parts = vec![
        ClaimPart {
            text: format!(
                "{}: sizes 1-2 for {:.1}% of the benchmark",
                spaces[0],
                short * 100.0
            ),
            holds: short > 0.5,
        },
        ClaimPart {
            text: format!(
                "{}: most chosen size {} ({:.1}%)",
                spaces[1],
                mode(&omega1),
                omega1.get(&mode(&omega1)).copied().unwrap_or(0.0) * 100.0
            ),
            holds: mode(&omega1) == 2,
        },
        ClaimPart {
            text: format!(
                "{}: most chosen size {} ({:.1}%)",
                spaces[4],
                mode(&omega4),
                omega4.get(&mode(&omega4)).copied().unwrap_or(0.0) * 100.0
            ),
            holds: mode(&omega4) == 4,
        },
    ];
    ClaimCheck::of(5, CLAIM_5, parts, Vec::new())
}
