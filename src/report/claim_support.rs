//! What the claim checks share: the claims' words, the thresholds, the arms of the mode
//! checked, and the numbers' wording.

use crate::report::run_collection::{Arm, RunCollection};
use crate::report::statistics::Spread;

/// Below this share of its episodes, a learner "barely" reaches a space.
pub const BARELY: f64 = 0.01;
/// Two mean errors are "similar" when the larger is at most this times the smaller.
pub const SIMILAR_RATIO: f64 = 1.25;

pub(crate) const CLAIM_1: &str = "random-policy and sagg-riac end with higher errors than the SGIM learners, and do not (or barely) reach Omega1-Omega4";
pub(crate) const CLAIM_2: &str =
    "sgim-pb and sgim-acts end below the teachers reference, and about the same as each other";
pub(crate) const CLAIM_3: &str =
    "sgim-pb is at least as good as sgim-acts on Omega3 and Omega4, and similar on Omega0-Omega2";
pub(crate) const CLAIM_4: &str = "sgim-pb spends most of its episodes on Omega3 and Omega4 and most with autonomous strategies, explores procedures more than policies on Omega3/Omega4 and policies more than procedures on Omega0, picks the relevant teacher for each space, and ProceduralTeacher3 and 4 almost equally on Omega4";
/// The paper's words each part tests (section IV), quoted in the report.
pub(crate) const WORDS_HIGHER: &str = "both autonomous learners (Random-Policy and SAGG-RIAC) have higher final levels of error than the others";
pub(crate) const WORDS_NO_OBJECTS: &str = "both autonomous learners were not able to move any of the objects as they did not reach any of the complex outcome spaces";
pub(crate) const WORDS_BELOW_TEACHERS: &str = "both the SGIM-PB and the SGIM-ACTS learners have errors dropping lower than the Teachers result";
pub(crate) const WORDS_ABOUT_THE_SAME: &str =
    "both have about the same final evaluation, SGIM-PB even slightly outperforming SGIM-ACTS";
pub(crate) const WORDS_SIMILAR_LOW: &str =
    "both SGIM learners have similar final evaluation measures for the Ω0, Ω1, Ω2 spaces";
pub(crate) const WORDS_OUTPERFORMS_HIGH: &str =
    "SGIM-PB outperforms SGIM-ACTS on the most complex tasks Ω3, Ω4";
pub(crate) const WORDS_MOST_TIME: &str =
    "the learner spent most of its time learning the most complex outcome spaces Ω3, Ω4";
pub(crate) const WORDS_AUTONOMOUS: &str =
    "the learner spent most time using autonomous exploration strategies";
pub(crate) const WORDS_PROCEDURES_HIGH: &str =
    "the learner explored mostly the procedural space for the most complex outcome spaces Ω3, Ω4";
pub(crate) const WORDS_POLICIES_LOW: &str =
    "while more relying on policy exploration for the least complex outcome space Ω0";
pub(crate) const WORDS_RELEVANT_TEACHER: &str =
    "the learner figured on the overall which teacher was more appropriate for each outcome space";
pub(crate) const WORDS_ALMOST_EQUALLY: &str =
    "it used almost equally ProceduralTeacher 3 and 4 for the Ω4 space as those spaces are related";
pub(crate) const WORDS_SIZES_0: &str =
    "using mostly primitive policies and 2-primitive policies for Ω0";
pub(crate) const WORDS_SIZES_1: &str = "2-primitive policies for Ω1";
pub(crate) const WORDS_SIZES_4: &str = "and 4-primitive policies for Ω4";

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
