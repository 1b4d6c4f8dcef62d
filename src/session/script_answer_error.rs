//! Why an answer given as the operator gives it (space names, table points, a teacher's
//! name: a script, the console's command line or form) cannot be turned into one the
//! learner takes, or why the learner refuses it. The learner's own refusals stay the
//! learner's ([`AnswerError`]); these are the session's.

use thiserror::Error;

use crate::learner::AnswerError;

/// An operator's answer that cannot be used; a request stays open.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ScriptAnswerError {
    /// The learner refuses it.
    #[error(transparent)]
    Learner(#[from] AnswerError),
    /// A step names a space by a name the world does not have.
    #[error("step {step}: there is no outcome space named `{name}`")]
    UnknownSpaceName {
        /// 1-based step.
        step: usize,
        /// The name given.
        name: String,
    },
    /// A pointed point lies off the table.
    #[error("point {point}: ({}, {}) lies off the table", at[0], at[1])]
    OffTable {
        /// 1-based point.
        point: usize,
        /// The point.
        at: [f64; 2],
    },
    /// The arm cannot reach a pointed point.
    #[error("the arm cannot reach every pointed point")]
    Unreachable,
    /// The arm cannot reach this pointed point (after the ones before it).
    #[error("point {point}: the arm cannot reach ({}, {})", at[0], at[1])]
    UnreachablePoint {
        /// 1-based point.
        point: usize,
        /// The point.
        at: [f64; 2],
    },
    /// Pointing and teachers need the YuMi table.
    #[error("pointing and procedural teachers need the YuMi world's table")]
    NeedsTable,
    /// More steps or points than an answer may have.
    #[error("{count} {what}: an answer may have at most {limit}")]
    TooLong {
        /// `procedure steps` or `pointed points`.
        what: &'static str,
        /// How many were given.
        count: usize,
        /// [`crate::session::operator_script::MAX_ANSWER_STEPS`].
        limit: usize,
    },
}
