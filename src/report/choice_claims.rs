//! Claims 4 and 5: what SGIM-PB chose, its goal spaces and strategies, and the policy
//! sizes its inverse model picks.

use std::collections::BTreeMap;

use crate::report::claim_check::{ClaimCheck, ClaimPart};
use crate::report::claim_support::{CLAIM_4, CLAIM_5, mean, space_names};
use crate::report::run_collection::Arm;
use crate::teacher::ProceduralTeacherId;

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

pub(crate) fn claim_4(pb: Option<&Arm>) -> ClaimCheck {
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
    let mut parts = goal_share_parts(&runs, &spaces);
    parts.extend(exploration_parts(&runs, &spaces));
    parts.push(relevant_teacher_part(&runs, &spaces));
    ClaimCheck::of(4, CLAIM_4, parts, Vec::new())
}

/// The mean over runs of `figure`.
fn mean_over(runs: &[Draws], figure: impl Fn(&Draws) -> f64) -> f64 {
    mean(&runs.iter().map(figure).collect::<Vec<_>>())
}

fn any(_: &str) -> bool {
    true
}

fn autonomous(strategy: &str) -> bool {
    strategy == "policy" || strategy == "procedure"
}

/// Most goals are in the two highest spaces, and most of those are explored autonomously.
fn goal_share_parts(runs: &[Draws], spaces: &[String]) -> Vec<ClaimPart> {
    let all = |d: &Draws| spaces.iter().map(|s| total(d, s, any, false)).sum::<f64>();
    let high = |d: &Draws| total(d, &spaces[3], any, false) + total(d, &spaces[4], any, false);
    let on_high = mean_over(runs, |d| high(d) / all(d).max(1.0));
    let auto_high = mean_over(runs, |d| {
        (total(d, &spaces[3], autonomous, false) + total(d, &spaces[4], autonomous, false))
            / high(d).max(1.0)
    });
    vec![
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
    ]
}

/// Procedures over policies on the two highest spaces, policies over procedures on the
/// lowest.
fn exploration_parts(runs: &[Draws], spaces: &[String]) -> Vec<ClaimPart> {
    let mut parts = Vec::new();
    for space in &spaces[3..] {
        let procedure = mean_over(runs, |d| total(d, space, |s| s == "procedure", false));
        let policy = mean_over(runs, |d| total(d, space, |s| s == "policy", false));
        parts.push(ClaimPart {
            text: format!("{space}: procedure exploration {procedure:.0} episodes, policy exploration {policy:.0} (means)"),
            holds: procedure > policy,
        });
    }
    let policy_based = |s: &str| s == "policy" || s.starts_with("mimic:");
    let policies = mean_over(runs, |d| total(d, &spaces[0], policy_based, false));
    let procedures = mean_over(runs, |d| total(d, &spaces[0], |s| s == "procedure", false));
    parts.push(ClaimPart {
        text: format!(
            "{}: policy exploration and mimicry {policies:.0} episodes, procedure exploration {procedures:.0} (means)",
            spaces[0]
        ),
        holds: policies > procedures,
    });
    parts
}

/// In every space, the teacher the interest chooses most is the one whose rule serves it.
fn relevant_teacher_part(runs: &[Draws], spaces: &[String]) -> ClaimPart {
    let mut chosen = Vec::new();
    let mut relevant_everywhere = true;
    for (index, space) in spaces.iter().enumerate() {
        let relevant = match ProceduralTeacherId::for_space(index) {
            Some(teacher) => format!("imitate:{teacher}"),
            None => "mimic:PolicyTeacher0".to_string(),
        };
        let mut teachers: BTreeMap<String, f64> = BTreeMap::new();
        for d in runs {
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
    ClaimPart {
        text: format!(
            "the teacher chosen most by interest is the relevant one in every space: {}",
            chosen.join("; ")
        ),
        holds: relevant_everywhere,
    }
}

pub(crate) fn claim_5(pb: Option<&Arm>) -> ClaimCheck {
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
