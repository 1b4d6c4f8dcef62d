//! What the learner asks of the operator, and what the operator may answer (SPEC 3).

use serde::{Deserialize, Serialize};

use crate::goal::Goal;
use crate::learner::episode::EpisodeGoal;
use crate::learner::interest::ChoiceMode;
use crate::learner::strategy::Strategy;
use crate::procedure::Procedure;
use crate::world::ComplexPolicy;

/// An open request: the episode waits for the operator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OperatorRequest {
    /// `OperatorProcedure` or `OperatorPolicy`.
    pub strategy: Strategy,
    /// The goal the learner wants help with.
    pub goal: Goal,
    /// How the learner chose the strategy and goal (kept in the answer's episode).
    pub choice: ChoiceMode,
}

impl OperatorRequest {
    /// The goal as the answer's episode records it.
    pub fn episode_goal(&self) -> EpisodeGoal {
        EpisodeGoal {
            goal: self.goal.clone(),
            choice: self.choice,
        }
    }
}

/// The operator's answer to a request, or an injection.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum OperatorAnswer {
    /// A procedure (any size), adapted and executed like a teacher's.
    Procedure(Procedure),
    /// A complex policy (the pointing already turned into primitives).
    Policy(ComplexPolicy),
    /// No answer: the strategy loses interest, nothing else changes.
    Decline,
}

impl OperatorAnswer {
    /// The operator strategy an answer is credited to: the kind given, whatever the
    /// request preferred (SPEC 3).
    pub fn credited_strategy(&self) -> Strategy {
        match self {
            Self::Procedure(_) => Strategy::OperatorProcedure,
            Self::Policy(_) | Self::Decline => Strategy::OperatorPolicy,
        }
    }
}
