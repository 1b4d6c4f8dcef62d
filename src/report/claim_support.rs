//! What the claim checks share: the claims' words, the thresholds, the arms of the mode
//! checked, and the numbers' wording.

use crate::report::run_collection::{Arm, RunCollection};
use crate::report::statistics::Spread;

/// Below this share of its episodes, a learner "barely" reaches a space.
pub const BARELY: f64 = 0.01;
/// Two mean errors are "similar" when the larger is at most this times the smaller.
pub const SIMILAR_RATIO: f64 = 1.25;

pub(crate) const CLAIM_1: &str = "random-policy and sagg-riac end with higher errors than the SGIM learners, and do not (or barely) reach Omega1-Omega4";
pub(crate) const CLAIM_2: &str = "sgim-pb and sgim-acts end below the teachers reference";
pub(crate) const CLAIM_3: &str =
    "sgim-pb is at least as good as sgim-acts on Omega3 and Omega4, and similar on Omega0-Omega2";
pub(crate) const CLAIM_4: &str = "sgim-pb spends most of its episodes on Omega3 and Omega4, mostly with autonomous strategies, procedures more than policies on Omega3/Omega4 and policies more on Omega0, and picks the relevant teacher for each space";
pub(crate) const CLAIM_5: &str =
    "the sizes L chooses: mostly 1-2 primitives for Omega0, 2 for Omega1, 4 for Omega4";

/// The arms of the mode the claims are checked in.
pub(crate) struct Arms<'a> {
    runs: &'a RunCollection,
    mode: String,
}

impl<'a> Arms<'a> {
    /// The arms of `runs` in `mode`.
    pub(crate) fn new(runs: &'a RunCollection, mode: String) -> Self {
        Self { runs, mode }
    }

    pub(crate) fn get(&self, label: &str) -> Option<&'a Arm> {
        self.runs.arm(label, &self.mode)
    }
}

pub(crate) fn missing(labels: &[&str], arms: &Arms<'_>) -> Option<String> {
    let absent: Vec<&str> = labels
        .iter()
        .copied()
        .filter(|l| arms.get(l).is_none())
        .collect();
    (!absent.is_empty()).then(|| format!("no runs of {} in the report", absent.join(", ")))
}

pub(crate) fn p_text(p: Option<f64>) -> String {
    p.map_or_else(
        || "one seed, no test".to_string(),
        |p| format!("p = {p:.3}"),
    )
}

pub(crate) fn spread(values: &[f64]) -> String {
    Spread::of(values).map_or_else(|| "none".to_string(), |s| s.text(4))
}

pub(crate) fn mean(values: &[f64]) -> f64 {
    Spread::of(values).map_or(f64::NAN, |s| s.mean)
}

/// Space names of the arm's runs (the YuMi's `omega0`..`omega4`).
pub(crate) fn space_names(arm: &Arm) -> Vec<String> {
    arm.runs
        .first()
        .map(|r| r.spaces.clone())
        .unwrap_or_default()
}
