//! The variants of one comparison side by side: when the runs hold the same algorithms on
//! several scenarios (an ablation: the paper's comparison with one setting changed per
//! scenario), each scenario is a variant, its runs checked against the claims on their
//! own, and two tables put the variants in columns: the final errors, and what every part
//! of every claim does in each.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use crate::report::claim_check::ClaimCheck;
use crate::report::claims::check_claims;
use crate::report::run_collection::RunCollection;
use crate::report::statistics::Spread;

/// One scenario's runs and their claims.
#[derive(Clone, Debug, PartialEq)]
pub struct Variant {
    /// The scenario's name.
    pub scenario: String,
    /// Its runs, named as if alone.
    pub runs: RunCollection,
    /// The claims checked on them.
    pub claims: Vec<ClaimCheck>,
}

/// The variants of `runs`: one per scenario when some algorithm ran on more than one
/// scenario, else none (a plain comparison).
pub fn variants(runs: &RunCollection) -> Vec<Variant> {
    let scenarios = runs.scenarios();
    let mut by_algorithm: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for arm in &runs.arms {
        for run in &arm.runs {
            by_algorithm
                .entry(arm.algorithm.as_str())
                .or_default()
                .insert(run.summary.scenario.as_str());
        }
    }
    let shared = by_algorithm.values().any(|s| s.len() > 1);
    if scenarios.len() < 2 || !shared {
        return Vec::new();
    }
    scenarios
        .into_iter()
        .map(|scenario| {
            let runs = runs.of_scenario(&scenario);
            let claims = check_claims(&runs);
            Variant {
                scenario,
                runs,
                claims,
            }
        })
        .collect()
}

/// The two tables, Markdown.
pub fn variant_tables(variants: &[Variant]) -> String {
    let mut text = String::new();
    let names: Vec<&str> = variants.iter().map(|v| v.scenario.as_str()).collect();
    let _ = writeln!(
        text,
        "## Variants side by side\n\nEach scenario is a variant of one comparison; its runs \
         are checked against the claims on their own. Final errors, mean +- standard \
         deviation over seeds, in the first mode of each variant:\n"
    );
    let _ = writeln!(
        text,
        "| algorithm | space | {} |\n|---|---|{}",
        names.join(" | "),
        "---|".repeat(names.len())
    );
    errors_rows(variants, &mut text);
    let _ = writeln!(
        text,
        "\nWhat each claim does in each variant (every part, as the claims section words \
         it):\n\n| claim | part | {} |\n|---|---|{}",
        names.join(" | "),
        "---|".repeat(names.len())
    );
    claim_rows(variants, &mut text);
    text.push('\n');
    text
}

/// One row per arm and space (global first), one column per variant.
fn errors_rows(variants: &[Variant], text: &mut String) {
    let mut labels: Vec<String> = Vec::new();
    for variant in variants {
        for arm in &variant.runs.arms {
            if !labels.contains(&arm.label) {
                labels.push(arm.label.clone());
            }
        }
    }
    for label in &labels {
        let spaces = variants
            .iter()
            .flat_map(|v| v.runs.arms.iter())
            .find(|a| &a.label == label)
            .and_then(|a| a.runs.first())
            .map(|r| r.spaces.clone())
            .unwrap_or_default();
        for space in std::iter::once("global".to_string()).chain(spaces) {
            let cells: Vec<String> = variants
                .iter()
                .map(|v| {
                    let mode = v.runs.modes().into_iter().next().unwrap_or_default();
                    v.runs
                        .arm(label, &mode)
                        .and_then(|a| Spread::of(&a.final_errors(&space)))
                        .map_or_else(|| "-".to_string(), |s| s.text(4))
                })
                .collect();
            let _ = writeln!(text, "| {label} | {space} | {} |", cells.join(" | "));
        }
    }
}

/// Per claim, its verdict and then each part, one column per variant (the parts in the
/// first variant's order, which every variant of the same algorithms shares).
fn claim_rows(variants: &[Variant], text: &mut String) {
    let Some(first) = variants.first() else {
        return;
    };
    for (index, claim) in first.claims.iter().enumerate() {
        let verdicts: Vec<String> = variants
            .iter()
            .map(|v| {
                v.claims
                    .get(index)
                    .map_or("-".to_string(), |c| format!("**{}**", c.verdict))
            })
            .collect();
        let _ = writeln!(
            text,
            "| {} | the claim | {} |",
            claim.number,
            verdicts.join(" | ")
        );
        for (part_index, part) in claim.parts.iter().enumerate() {
            let cells: Vec<String> = variants
                .iter()
                .map(|v| {
                    v.claims
                        .get(index)
                        .and_then(|c| c.parts.get(part_index))
                        .map_or("-".to_string(), |p| {
                            if p.holds { "holds" } else { "does not hold" }.to_string()
                        })
                })
                .collect();
            let what = part.text.split(':').next().unwrap_or(&part.text);
            let _ = writeln!(
                text,
                "| {} | {what} | {} |",
                claim.number,
                cells.join(" | ")
            );
        }
    }
}
