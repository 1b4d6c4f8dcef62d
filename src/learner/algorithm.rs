//! The algorithms a scenario may choose (SPEC 2.6) and the strategies each one uses.

use serde::{Deserialize, Serialize};

use crate::learner::strategy::Strategy;
use crate::learner::unknown_algorithm_error::UnknownAlgorithmError;

/// A learning algorithm. Scenarios write it as its name in a string (`"sgim-pb"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum Algorithm {
    /// Random policies only, no goals.
    RandomPolicy,
    /// Autonomous policy exploration with interest-driven goals.
    SaggRiac,
    /// Policy exploration and mimicry of every policy teacher.
    SgimActs,
    /// Policy and procedure exploration, mimicry of PolicyTeacher0, imitation of the four
    /// procedural teachers.
    SgimPb,
    /// Uniform goals, nearest-neighbour inverse plus exploration noise (the planar arm's
    /// classic baseline).
    GoalBabbling,
    /// Not a learner: the reference evaluation of a memory holding only the executed
    /// demonstrations of every policy teacher.
    Teachers,
}

/// Every algorithm, in the order names are listed in messages.
pub const ALGORITHMS: [Algorithm; 6] = [
    Algorithm::RandomPolicy,
    Algorithm::SaggRiac,
    Algorithm::SgimActs,
    Algorithm::SgimPb,
    Algorithm::GoalBabbling,
    Algorithm::Teachers,
];

impl TryFrom<String> for Algorithm {
    type Error = UnknownAlgorithmError;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        ALGORITHMS
            .into_iter()
            .find(|a| a.name() == name)
            .ok_or_else(|| UnknownAlgorithmError {
                name,
                expected: ALGORITHMS.map(|a| a.name()).join(", "),
            })
    }
}

impl From<Algorithm> for String {
    fn from(algorithm: Algorithm) -> String {
        algorithm.name().to_string()
    }
}

impl Algorithm {
    /// The name used in scenarios, files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::RandomPolicy => "random-policy",
            Self::SaggRiac => "sagg-riac",
            Self::SgimActs => "sgim-acts",
            Self::SgimPb => "sgim-pb",
            Self::GoalBabbling => "goal-babbling",
            Self::Teachers => "teachers",
        }
    }

    /// The strategies, given how many policy and procedural teachers the learner has and
    /// whether the operator takes part.
    pub fn strategies(
        self,
        policy_teachers: usize,
        procedural_teachers: usize,
        operator: bool,
    ) -> Vec<Strategy> {
        let mut strategies = match self {
            Self::RandomPolicy => vec![Strategy::RandomPolicy],
            Self::Teachers => (0..policy_teachers).map(Strategy::Mimicry).collect(),
            Self::GoalBabbling => vec![Strategy::GoalBabbling],
            Self::SaggRiac => vec![Strategy::PolicyExploration],
            Self::SgimActs => std::iter::once(Strategy::PolicyExploration)
                .chain((0..policy_teachers).map(Strategy::Mimicry))
                .collect(),
            Self::SgimPb => [Strategy::PolicyExploration, Strategy::ProcedureExploration]
                .into_iter()
                .chain((0..policy_teachers).map(Strategy::Mimicry))
                .chain((0..procedural_teachers).map(Strategy::Imitation))
                .collect(),
        };
        if operator && self.is_interest_driven() {
            strategies.push(Strategy::OperatorProcedure);
            strategies.push(Strategy::OperatorPolicy);
        }
        strategies
    }

    /// Names of the policy teachers the algorithm asks (`PolicyTeacherN`).
    pub fn policy_teacher_names(self) -> &'static [&'static str] {
        match self {
            Self::SgimActs | Self::Teachers => &[
                "PolicyTeacher0",
                "PolicyTeacher1",
                "PolicyTeacher2",
                "PolicyTeacher34",
            ],
            Self::SgimPb => &["PolicyTeacher0"],
            _ => &[],
        }
    }

    /// Whether the algorithm asks the procedural teachers.
    pub fn uses_procedural_teachers(self) -> bool {
        self == Self::SgimPb
    }

    /// Whether the algorithm chooses goals by interest (and so keeps an interest model).
    pub fn is_interest_driven(self) -> bool {
        matches!(self, Self::SaggRiac | Self::SgimActs | Self::SgimPb)
    }
}
