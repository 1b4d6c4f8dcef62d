//! Why a findings file cannot be read as sections per claim; each names its line.

use thiserror::Error;

/// A findings file that does not parse.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum FindingsError {
    /// A `## ` heading that names no claim.
    #[error("line {line}: heading `{heading}`: expected `## Claim 1` to `## Claim 5`")]
    Heading {
        /// 1-based line.
        line: usize,
        /// The heading as written.
        heading: String,
    },
    /// A claim with two sections.
    #[error("line {line}: claim {claim} has a second section")]
    Repeated {
        /// 1-based line of the second heading.
        line: usize,
        claim: usize,
    },
}
