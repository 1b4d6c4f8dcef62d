//! What the learner asks of the operator, and what the operator may answer (SPEC 3).

use serde::{Deserialize, Serialize};
use thiserror::Error;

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

/// An answer that cannot be used; the request stays open.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum AnswerError {
    /// No request is open.
    #[error("no request is waiting for an answer")]
    NothingPending,
    /// A step names a space the world does not have.
    #[error("step {step}: there is no outcome space number {space}")]
    UnknownSpace {
        /// 1-based step.
        step: usize,
        /// The space given.
        space: usize,
    },
    /// A step has the wrong number of values.
    #[error("step {step}: {space} takes {expected} values, got {found}")]
    WrongArity {
        /// 1-based step.
        step: usize,
        /// The space's name.
        space: String,
        /// Values it takes.
        expected: usize,
        /// Values given.
        found: usize,
    },
    /// A step lies outside its space (off the table, say).
    #[error("step {step}: {point:?} lies outside {space}")]
    OutOfBounds {
        /// 1-based step.
        step: usize,
        /// The space's name.
        space: String,
        /// The point given.
        point: Vec<f64>,
    },
    /// A step's space was never reached, so the procedure cannot be built.
    #[error("step {step}: {space} was never reached, so the procedure cannot be built yet")]
    Unreached {
        /// 1-based step.
        step: usize,
        /// The space's name.
        space: String,
    },
    /// An empty procedure or policy.
    #[error("the answer is empty")]
    Empty,
    /// A policy's primitive has the wrong size.
    #[error("primitive {primitive}: {found} parameters where the world takes {expected}")]
    WrongPrimitive {
        /// 1-based primitive.
        primitive: usize,
        /// Parameters the world takes.
        expected: usize,
        /// Parameters given.
        found: usize,
    },
}
