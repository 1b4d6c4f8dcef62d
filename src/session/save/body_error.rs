//! Why a save's postcard body cannot be encoded or decoded. The messages of postcard's own
//! errors are kept as text, so postcard stays inside `postcard_body.rs`; the save's error
//! names the file around them.

use thiserror::Error;

/// A body that does not encode or decode.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum BodyError {
    /// A value refused to serialise (a defect, reported instead of a panic).
    #[error("{0}")]
    Encode(String),
    /// The state part does not decode.
    #[error("{0}")]
    Decode(String),
    /// The bytes end before the episodes the state part counts.
    #[error("the body ends after {read} of its {count} episodes")]
    Truncated {
        /// Episodes read.
        read: u64,
        /// Episodes counted.
        count: u64,
    },
    /// An episode does not decode.
    #[error("episode {number}: {reason}")]
    Episode {
        /// Its 0-based number.
        number: u64,
        /// Postcard's message.
        reason: String,
    },
    /// Bytes follow the last episode.
    #[error("{0} bytes follow the last episode")]
    Trailing(usize),
}
