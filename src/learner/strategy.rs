//! The strategies a learner may choose (SPEC 2.3), with their costs.

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::teacher::ProceduralTeacherId;

/// How an episode builds its policy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Strategy {
    /// Autonomous exploration of the policy space (random or local around L(goal)).
    PolicyExploration,
    /// Autonomous exploration of size-2 procedures (random or by local regression).
    ProcedureExploration,
    /// Mimicry of the policy teacher of this index (in the learner's teacher list).
    Mimicry(usize),
    /// Imitation of the procedural teacher of this index.
    Imitation(usize),
    /// Asking the operator for a procedure.
    OperatorProcedure,
    /// Asking the operator for a policy (by pointing).
    OperatorPolicy,
    /// Random policies with no goal (the random-policy baseline).
    RandomPolicy,
    /// Goal babbling: uniform goals, nearest-neighbour inverse plus noise.
    GoalBabbling,
}

impl Strategy {
    /// The strategic cost K.
    pub fn cost(self) -> Real {
        match self {
            Self::PolicyExploration
            | Self::ProcedureExploration
            | Self::RandomPolicy
            | Self::GoalBabbling => 1.0,
            Self::Mimicry(_) | Self::OperatorPolicy => 10.0,
            Self::Imitation(_) | Self::OperatorProcedure => 5.0,
        }
    }

    /// The name in files and on screen (`policy`, `procedure`, `mimic:PolicyTeacher0`,
    /// `imitate:ProceduralTeacher1`, ...), given the names of the policy teachers the
    /// mimicry indices refer to (the algorithm's, `Algorithm::policy_teacher_names`).
    pub fn label(self, policy_teachers: &[&str]) -> String {
        match self {
            Self::PolicyExploration => "policy".into(),
            Self::ProcedureExploration => "procedure".into(),
            Self::Mimicry(i) => match policy_teachers.get(i) {
                Some(name) => format!("mimic:{name}"),
                None => format!("mimic:{i}"),
            },
            Self::Imitation(i) => match ProceduralTeacherId::new(i + 1) {
                Some(teacher) => format!("imitate:{teacher}"),
                None => format!("imitate:{i}"),
            },
            Self::OperatorProcedure => "operator-procedure".into(),
            Self::OperatorPolicy => "operator-policy".into(),
            Self::RandomPolicy => "random".into(),
            Self::GoalBabbling => "goal-babbling".into(),
        }
    }
}
