//! Why a save cannot be read or written; every message names the file.

use thiserror::Error;

use crate::session::session::SessionError;

/// A save that cannot be used, or written.
#[derive(Debug, Error)]
pub enum SaveError {
    /// The file cannot be read (missing, a folder, no permission).
    #[error("{file}: cannot read the save: {source}")]
    Read {
        /// The file.
        file: String,
        /// Why.
        source: std::io::Error,
    },
    /// The file is empty.
    #[error("{file}: the save is empty (a save starts with its format_version)")]
    Empty {
        /// The file.
        file: String,
    },
    /// The file is not a sgim save at all.
    #[error("{file}: not a sgim save: {reason}")]
    NotASave {
        /// The file.
        file: String,
        /// What was found instead.
        reason: String,
    },
    /// A newer sgim wrote it.
    #[error(
        "{file}: the save has format version {found}, newer than this sgim reads (up to {supported}); use a newer sgim"
    )]
    NewerVersion {
        /// The file.
        file: String,
        /// The version in the file.
        found: u32,
        /// The newest version this build reads.
        supported: u32,
    },
    /// An older sgim wrote it, in a format this build no longer reads.
    #[error(
        "{file}: the save has format version {found}, older than this sgim reads ({supported}); run its scenario again"
    )]
    OlderVersion {
        /// The file.
        file: String,
        /// The version in the file.
        found: u32,
        /// The version this build reads.
        supported: u32,
    },
    /// The body does not parse: truncated or corrupt.
    #[error("{file}:{line}:{column}: the save is truncated or corrupt: {message}")]
    Corrupt {
        /// The file.
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The reader's message.
        message: String,
    },
    /// The save's scenario no longer makes a world (its URDF is missing, say).
    #[error("{file}: the saved scenario cannot be set up: {source}")]
    Scenario {
        /// The file.
        file: String,
        /// Why.
        source: Box<SessionError>,
    },
    /// Writing the save failed; the previous save, if any, is untouched.
    #[error("{file}: cannot write the save: {source}")]
    Write {
        /// The file.
        file: String,
        /// Why.
        source: std::io::Error,
    },
}
