//! Why the learner refuses an operator's answer (a request stays open).

use thiserror::Error;

/// An answer that cannot be used; the request stays open.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum AnswerError {
    /// No request is open.
    #[error("no request is waiting for an answer")]
    NothingPending,
    /// The inbox holds no request of this number (answered, dismissed or expired).
    #[error("request #{0} is not in the inbox (answered, dismissed or expired)")]
    NoSuchRequest(usize),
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
