//! Claims 4 and 5: what SGIM-PB chose, its goal spaces and strategies, and the policy
//! sizes its inverse model picks.

use std::collections::BTreeMap;

use crate::report::claim_check::{ClaimCheck, ClaimPart};
use crate::report::claim_support::{
    CLAIM_4, CLAIM_5, SIMILAR_RATIO, WORDS_ALMOST_EQUALLY, WORDS_AUTONOMOUS, WORDS_MOST_TIME,
    WORDS_POLICIES_LOW, WORDS_PROCEDURES_HIGH, WORDS_RELEVANT_TEACHER, WORDS_SIZES_0,
    WORDS_SIZES_1, WORDS_SIZES_4, mean, space_names,
};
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
    parts.push(almost_equally_part(&runs, &spaces));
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

/// Most goals are in the two highest spaces, and most episodes with a goal are explored
/// autonomously (the paper says "most time", of the whole run).
fn goal_share_parts(runs: &[Draws], spaces: &[String]) -> Vec<ClaimPart> {
    let all = |d: &Draws| spaces.iter().map(|s| total(d, s, any, false)).sum::<f64>();
    let high = |d: &Draws| total(d, &spaces[3], any, false) + total(d, &spaces[4], any, false);
    let on_high = mean_over(runs, |d| high(d) / all(d).max(1.0));
    let auto = mean_over(runs, |d| {
        spaces
            .iter()
            .map(|s| total(d, s, autonomous, false))
            .sum::<f64>()
            / all(d).max(1.0)
    });
    vec![
        ClaimPart::new(
            WORDS_MOST_TIME,
            format!(
                "most goals in {} or {}: {:.1}% of the episodes with a goal",
                spaces[3],
                spaces[4],
                on_high * 100.0
            ),
            on_high > 0.5,
        ),
        ClaimPart::new(
            WORDS_AUTONOMOUS,
            format!(
                "mostly autonomous strategies: policy and procedure exploration in {:.1}% of the episodes with a goal",
                auto * 100.0
            ),
            auto > 0.5,
        ),
    ]
}

/// Procedures over policies on the two highest spaces; on the lowest, autonomous policy
/// exploration over procedure exploration (mimicry of a policy teacher is not the
/// learner's own policy exploration, so it is left out of both).
fn exploration_parts(runs: &[Draws], spaces: &[String]) -> Vec<ClaimPart> {
    let mut parts = Vec::new();
    for space in &spaces[3..] {
        let procedure = mean_over(runs, |d| total(d, space, |s| s == "procedure", false));
        let policy = mean_over(runs, |d| total(d, space, |s| s == "policy", false));
        parts.push(ClaimPart::new(
            WORDS_PROCEDURES_HIGH,
            format!("{space}, procedures more than policies: procedure exploration {procedure:.0} episodes, policy exploration {policy:.0} (means)"),
            procedure > policy,
        ));
    }
    let policies = mean_over(runs, |d| total(d, &spaces[0], |s| s == "policy", false));
    let procedures = mean_over(runs, |d| total(d, &spaces[0], |s| s == "procedure", false));
    let mimicry = mean_over(runs, |d| {
        total(d, &spaces[0], |s| s.starts_with("mimic:"), false)
    });
    parts.push(ClaimPart::new(
        WORDS_POLICIES_LOW,
        format!(
            "{}, policies more than procedures: autonomous policy exploration {policies:.0} episodes, procedure exploration {procedures:.0} (means; mimicry of PolicyTeacher0, {mimicry:.0}, counted in neither)",
            spaces[0]
        ),
        policies > procedures,
    ));
    parts
}

/// Per space, the teachers' interest-driven draws summed over the runs.
fn teacher_draws(runs: &[Draws], space: &str) -> BTreeMap<String, f64> {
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
    teachers
}

/// The teachers whose rule serves the space at `index`: PolicyTeacher0 for Omega0, the
/// procedural teacher of its space for the others, and for Omega4 teacher 3 as well (the
/// paper: "those spaces are related").
fn relevant_teachers(index: usize) -> Vec<String> {
    let mut relevant = match ProceduralTeacherId::for_space(index) {
        Some(teacher) => vec![format!("imitate:{teacher}")],
        None => vec!["mimic:PolicyTeacher0".to_string()],
    };
    if index == 4
        && let Some(teacher) = ProceduralTeacherId::for_space(3)
    {
        relevant.insert(0, format!("imitate:{teacher}"));
    }
    relevant
}

/// In every space, the teacher the interest chooses most is one whose rule serves it.
fn relevant_teacher_part(runs: &[Draws], spaces: &[String]) -> ClaimPart {
    let mut chosen = Vec::new();
    let mut relevant_everywhere = true;
    for (index, space) in spaces.iter().enumerate() {
        let relevant = relevant_teachers(index);
        let teachers = teacher_draws(runs, space);
        let best = teachers
            .iter()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(name, count)| (name.clone(), *count));
        let interest_total: f64 = runs.iter().map(|d| total(d, space, any, true)).sum();
        let (name, count) = best.unwrap_or_default();
        relevant_everywhere &= relevant.contains(&name);
        chosen.push(format!(
            "{space} {name} ({:.0}% of its interest-driven draws; relevant: {})",
            100.0 * count / interest_total.max(1.0),
            relevant.join(" or ")
        ));
    }
    ClaimPart::new(
        WORDS_RELEVANT_TEACHER,
        format!(
            "the relevant teacher in every space: the one chosen most by interest is {}",
            chosen.join("; ")
        ),
        relevant_everywhere,
    )
}

/// On Omega4, ProceduralTeacher3 and 4 drawn by interest about as often: the larger count
/// at most [`SIMILAR_RATIO`] times the smaller.
fn almost_equally_part(runs: &[Draws], spaces: &[String]) -> ClaimPart {
    let teachers = teacher_draws(runs, &spaces[4]);
    let count = |index: usize| {
        ProceduralTeacherId::for_space(index)
            .and_then(|t| teachers.get(&format!("imitate:{t}")).copied())
            .unwrap_or(0.0)
    };
    let (three, four) = (count(3), count(4));
    let ratio = three.max(four) / three.min(four);
    let per_run = runs.len().max(1) as f64;
    ClaimPart::new(
        WORDS_ALMOST_EQUALLY,
        format!(
            "{}, ProceduralTeacher3 and 4 almost equally: interest-driven draws {:.0} and {:.0} (means), ratio {} (at most {SIMILAR_RATIO})",
            spaces[4],
            three / per_run,
            four / per_run,
            if ratio.is_finite() {
                format!("{ratio:.2}")
            } else {
                "infinite".to_string()
            }
        ),
        ratio <= SIMILAR_RATIO,
    )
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
        ClaimPart::new(
            WORDS_SIZES_0,
            format!(
                "{}, mostly sizes 1-2: {:.1}% of the benchmark",
                spaces[0],
                short * 100.0
            ),
            short > 0.5,
        ),
        ClaimPart::new(
            WORDS_SIZES_1,
            format!(
                "{}, mostly size 2: most chosen size {} ({:.1}%)",
                spaces[1],
                mode(&omega1),
                omega1.get(&mode(&omega1)).copied().unwrap_or(0.0) * 100.0
            ),
            mode(&omega1) == 2,
        ),
        ClaimPart::new(
            WORDS_SIZES_4,
            format!(
                "{}, mostly size 4: most chosen size {} ({:.1}%)",
                spaces[4],
                mode(&omega4),
                omega4.get(&mode(&omega4)).copied().unwrap_or(0.0) * 100.0
            ),
            mode(&omega4) == 4,
        ),
    ];
    ClaimCheck::of(5, CLAIM_5, parts, Vec::new())
}
