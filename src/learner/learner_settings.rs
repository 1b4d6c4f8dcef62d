//! The learner's settings a scenario may change (`learner: (...)`): the size of random
//! policies, the operator strategies, the inverse model's rule, which built-in teachers
//! the learner has and the noise of its mimicry.

use serde::{Deserialize, Serialize};

use crate::learner::algorithm::Algorithm;
use crate::learner::inverse_rule::InverseRule;
use crate::learner::strategy::Strategy;
use crate::math::Real;
use crate::teacher::ProceduralTeacherId;

pub use crate::teacher::policy_teacher::DEFAULT_MIMICRY_NOISE;
/// Mimicry's noise before it was a setting (saves of format 4 and older ran with it, and
/// resume with it, so that they continue exactly).
pub const LEGACY_MIMICRY_NOISE: Real = 0.02;

/// Settings of the learner that scenarios may change.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LearnerSettings {
    /// Largest size of a random policy (the YuMi: 4; the planar arm: 1), at most
    /// [`crate::range::MAX_RANDOM_PRIMITIVES`].
    #[serde(deserialize_with = "crate::range::random_policy_size")]
    pub max_random_primitives: usize,
    /// Whether the operator strategies are offered.
    pub operator: bool,
    /// Which entries the inverse model compares: `WholeMemory` (the default, measured in
    /// `docs/learner.md`) or `Nearest(k: 10)` (SPEC 2.1's rule).
    pub inverse: InverseRule,
    /// Which of its algorithm's built-in teachers the learner has, by name
    /// (`PolicyTeacher0`, `ProceduralTeacher1`, ...): all of them when omitted, none with
    /// `Some([])` (a learner taught by the operator alone). Its strategies follow: a teacher
    /// left out is never mimicked or imitated.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub teachers: Option<Vec<String>>,
    /// The standard deviation, in normalised units, of the noise added to every parameter
    /// when the learner repeats a teacher's demonstration (SPEC 2.3): 0.01 by default, 0
    /// for the paper's literal "repeats", at most [`crate::range::MAX_MIMICRY_NOISE`].
    /// `sgim demos` and `sgim check --mimicry` measure the teachers at it.
    #[serde(deserialize_with = "crate::range::mimicry_noise")]
    pub mimicry_noise: Real,
}

impl LearnerSettings {
    /// Whether the learner keeps `strategy`: every strategy but the teachers' ones, and
    /// those of the teachers `teachers` names (all when it names none).
    pub fn has_teacher_of(&self, algorithm: Algorithm, strategy: Strategy) -> bool {
        let Some(names) = &self.teachers else {
            return true;
        };
        match teacher_name(algorithm, strategy) {
            Some(name) => names.contains(&name),
            None => true,
        }
    }

    /// A name in `teachers` that is none of the algorithm's teachers, if any.
    pub fn unknown_teacher(&self, algorithm: Algorithm, procedural: usize) -> Option<String> {
        let known: Vec<String> = algorithm
            .strategies(algorithm.policy_teacher_names().len(), procedural, false)
            .into_iter()
            .filter_map(|s| teacher_name(algorithm, s))
            .collect();
        let unknown = self
            .teachers
            .as_ref()?
            .iter()
            .find(|name| !known.contains(name))?;
        Some(format!(
            "{unknown:?} is not a teacher of {}; its teachers are {}",
            algorithm.name(),
            if known.is_empty() {
                "none".to_string()
            } else {
                known.join(", ")
            }
        ))
    }
}

/// The built-in teacher a strategy asks, by name; none for the learner's own strategies
/// and the operator's.
fn teacher_name(algorithm: Algorithm, strategy: Strategy) -> Option<String> {
    match strategy {
        Strategy::Mimicry(i) => algorithm
            .policy_teacher_names()
            .get(i)
            .map(|n| n.to_string()),
        Strategy::Imitation(i) => ProceduralTeacherId::new(i + 1).map(|id| id.to_string()),
        _ => None,
    }
}

impl Default for LearnerSettings {
    fn default() -> Self {
        Self {
            max_random_primitives: 4,
            operator: false,
            inverse: InverseRule::default(),
            teachers: None,
            mimicry_noise: DEFAULT_MIMICRY_NOISE,
        }
    }
}
