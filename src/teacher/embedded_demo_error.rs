//! An embedded demonstration set that does not read (a build defect, caught by a test).

use thiserror::Error;

/// The embedded file and RON's message.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error("{file}: {reason}")]
pub struct EmbeddedDemoError {
    /// The file as the repository names it.
    pub file: String,
    /// Why it does not read.
    pub reason: String,
}
