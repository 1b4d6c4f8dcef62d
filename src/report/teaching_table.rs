//! The report's teaching table (issue 22): for the arms of learners with the operator
//! strategies, what the operator's answers were worth: answers given, final errors per
//! space, episodes to the first outcome of each space, and the global error's reduction per
//! answer against the arm of the same algorithm and mode that got no answer.

use std::fmt::Write;

use crate::report::run_collection::{Arm, RunCollection};
use crate::report::run_record::RunRecord;
use crate::report::statistics::{Spread, welch_below};

/// The answers a run got: its episodes aiming at a goal with an operator strategy (an
/// answer runs toward its request's goal; an injection has none), from
/// `strategy_choices.csv`.
pub fn answers(run: &RunRecord) -> usize {
    run.choices
        .iter()
        .filter(|c| c.strategy.starts_with("operator-"))
        .map(|c| c.uniform + c.interest)
        .sum()
}

/// Whether the run's learner had the operator strategies (it chose among them, or a script
/// took the operator's part).
fn taught(run: &RunRecord) -> bool {
    run.summary.requests_filed.is_some() || run.summary.provenance.operator_script.is_some()
}

/// The section, or `None` when no arm has the operator strategies.
pub fn teaching_table(runs: &RunCollection) -> Option<String> {
    let arms: Vec<&Arm> = runs
        .arms
        .iter()
        .filter(|arm| arm.runs.iter().any(taught))
        .collect();
    if arms.is_empty() {
        return None;
    }
    let spaces: Vec<String> = arms
        .iter()
        .flat_map(|a| a.runs.first())
        .map(|r| r.spaces.clone())
        .max_by_key(Vec::len)
        .unwrap_or_default();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "## Teaching\n\nThe arms whose learner has the operator strategies. Answers: episodes \
         run toward a request's goal by the operator (mean over seeds). First reach: the \
         episode of each space's first outcome, per seed (`never` within the run). \
         Reduction per answer: the arm's global error below that of the arm of the same \
         algorithm and mode without answers, divided by its answers; p: one-sided Welch test \
         of the arm's global error below that arm's.\n"
    );
    let mut header = "| arm | mode | seeds | answers | global |".to_string();
    let mut rule = "|---|---|---|---|---|".to_string();
    for space in &spaces {
        let _ = write!(header, " {space} |");
        rule.push_str("---|");
    }
    for space in spaces.iter().skip(1) {
        let _ = write!(header, " first {space} |");
        rule.push_str("---|");
    }
    header.push_str(" reduction per answer | p |");
    rule.push_str("---|---|");
    let _ = writeln!(text, "{header}\n{rule}");
    for arm in &arms {
        let _ = writeln!(text, "{}", row(arm, &arms, &spaces));
    }
    text.push('\n');
    Some(text)
}

fn row(arm: &Arm, arms: &[&Arm], spaces: &[String]) -> String {
    let given: Vec<f64> = arm.runs.iter().map(|r| answers(r) as f64).collect();
    let given = Spread::of(&given).map_or(0.0, |s| s.mean);
    let mut row = format!(
        "| {} | {} | {} | {given:.1} |",
        arm.label,
        arm.mode,
        arm.runs.len()
    );
    for space in std::iter::once("global").chain(spaces.iter().map(String::as_str)) {
        let cell = Spread::of(&arm.final_errors(space)).map_or(String::new(), |s| s.text(4));
        let _ = write!(row, " {cell} |");
    }
    for (index, _) in spaces.iter().enumerate().skip(1) {
        let firsts: Vec<String> = arm
            .runs
            .iter()
            .map(|r| {
                r.episode_counts
                    .as_ref()
                    .and_then(|c| c.first_reached.get(index).copied().flatten())
                    .map_or("never".to_string(), |e| e.to_string())
            })
            .collect();
        let _ = write!(row, " {} |", firsts.join(", "));
    }
    let reference = arms.iter().find(|other| {
        other.algorithm == arm.algorithm
            && other.mode == arm.mode
            && other.runs.iter().all(|r| answers(r) == 0)
    });
    let (reduction, p) = match reference {
        Some(alone) if given > 0.0 => {
            let mine = arm.final_errors("global");
            let theirs = alone.final_errors("global");
            let mean = |v: &[f64]| Spread::of(v).map_or(f64::NAN, |s| s.mean);
            let reduction = (mean(&theirs) - mean(&mine)) / given;
            let p = welch_below(&mine, &theirs).map_or("-".to_string(), |p| format!("{p:.3}"));
            (format!("{reduction:.4}"), p)
        }
        _ => ("-".to_string(), "-".to_string()),
    };
    let _ = write!(row, " {reduction} | {p} |");
    row
}
