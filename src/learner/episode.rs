//! One episode of the learner's memory: what was aimed at, how, and what was reached.

use serde::{Deserialize, Serialize};

use crate::goal::Goal;
use crate::learner::interest::ChoiceMode;
use crate::learner::strategy::Strategy;
use crate::procedure::Procedure;
use crate::world::{ComplexPolicy, Outcome};

/// An episode's goal and how the learner chose it (with its strategy).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpisodeGoal {
    pub goal: Goal,
    /// How the (space, strategy, goal) was drawn: uniformly or by interest (SPEC 2.5).
    /// Goal babbling's uniform goals are `Uniform`; an operator answer keeps its request's.
    pub choice: ChoiceMode,
}

/// Everything kept of an episode (SPEC 2.1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Episode {
    /// The strategy that built the policy.
    pub strategy: Strategy,
    /// The goal and how it was chosen, if the strategy had one.
    pub goal: Option<EpisodeGoal>,
    /// The procedure the policy was adapted from, if any.
    pub procedure: Option<Procedure>,
    /// The executed complex policy.
    pub policy: ComplexPolicy,
    /// What it reached (and whether it was cancelled).
    pub outcome: Outcome,
    /// Whether the operator made it (an answer or an injection).
    pub operator_made: bool,
}
