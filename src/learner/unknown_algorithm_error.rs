//! A name that is none of the algorithms (scenarios and `--algorithm` name them).

use thiserror::Error;

/// The name given, which names no algorithm, and the names there are.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("unknown algorithm `{name}`; expected one of {expected}")]
pub struct UnknownAlgorithmError {
    /// The name given.
    pub name: String,
    /// The algorithms' names, separated by commas.
    pub expected: String,
}
