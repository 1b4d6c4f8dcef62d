//! The five claims of the paper's section IV (`docs/results/paper-claims.md`), each
//! checked against the runs of a report, with the thresholds said here and in the report.

use crate::report::choice_claims::{claim_4, claim_5};
use crate::report::claim_check::ClaimCheck;
use crate::report::claim_support::{Arms, BARELY, SIMILAR_RATIO};
use crate::report::error_claims::{claim_1, claim_2, claim_3};
use crate::report::run_collection::RunCollection;
use crate::report::statistics::ALPHA;

/// The thresholds, as the report states them.
pub fn thresholds() -> String {
    format!(
        "Comparisons of mean final errors over seeds use one-sided Welch t tests (a learner \
         against the teachers' single reference run: a one-sample t test) at p < {ALPHA}; with \
         one seed, the means alone decide. \"Barely reaches\": in less than {:.0}% of its \
         episodes. \"Similar\", \"about the same\" and \"almost equally\": the larger mean (or \
         count) at most {SIMILAR_RATIO} times the smaller. Shares of episodes and of policy \
         sizes are means over seeds. Each part quotes the paper's words it tests (section \
         IV); a claim holds when every part holds, holds in part when some do. Claims use \
         the nn evaluation when the report has it.",
        BARELY * 100.0
    )
}

/// Checks every claim on `runs`.
pub fn check_claims(runs: &RunCollection) -> Vec<ClaimCheck> {
    let arms = Arms::new(runs, runs.modes().into_iter().next().unwrap_or_default());
    vec![
        claim_1(&arms),
        claim_2(&arms),
        claim_3(&arms),
        claim_4(arms.get("sgim-pb")),
        claim_5(arms.get("sgim-pb")),
    ]
}
