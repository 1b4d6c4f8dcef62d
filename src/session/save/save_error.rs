//! Why a save cannot be read or written; every message names the file and says the cause
//! once (an I/O or write error is the source, shown after the message, not inside it).

use thiserror::Error;

use crate::session::save::save_check_error::SaveCheckError;
use crate::session::save::write_error::WriteError;
use crate::session::session_error::SessionError;

/// A save that cannot be used, or written.
#[derive(Debug, Error)]
pub enum SaveError {
    /// The file cannot be read (missing, no permission).
    #[error("{file}: cannot read the save")]
    Read {
        file: String,
        source: std::io::Error,
    },
    /// The path is a folder, a FIFO, a device: only regular files are read.
    #[error("{file}: cannot read the save: it is {kind}, not a save file")]
    NotAFile {
        file: String,
        /// "a folder", "a FIFO", ...
        kind: &'static str,
    },
    /// The file is larger than any save sgim writes.
    #[error("{file}: cannot read the save: {bytes} bytes is more than a save can be ({limit})")]
    TooLarge {
        file: String,
        /// Its size.
        bytes: u64,
        /// The largest save read.
        limit: u64,
    },
    /// The file is empty.
    #[error("{file}: the save is empty (a save starts with its format_version)")]
    Empty { file: String },
    /// The file is not a sgim save at all.
    #[error("{file}: not a sgim save: {reason}")]
    NotASave {
        file: String,
        /// What was found instead.
        reason: String,
    },
    /// A newer sgim wrote it.
    #[error(
        "{file}: the save has format version {found}, newer than this sgim reads (up to {supported}); use a newer sgim"
    )]
    NewerVersion {
        file: String,
        /// The version in the file.
        found: u32,
        /// The newest version this build reads.
        supported: u32,
    },
    /// An older sgim wrote it, in a format this build no longer reads.
    #[error(
        "{file}: the save has format version {found}, older than this sgim reads ({oldest} to {supported}); run its scenario again"
    )]
    OlderVersion {
        file: String,
        /// The version in the file.
        found: u32,
        /// The oldest version this build reads.
        oldest: u32,
        /// The version this build writes.
        supported: u32,
    },
    /// RON text (a format-2 save, or a format-3 header) does not parse.
    #[error("{file}:{line}:{column}: the save is truncated or corrupt: {message}")]
    Corrupt {
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The reader's message.
        message: String,
    },
    /// A format-3 header that parses as RON but is not a save header (an unknown or a
    /// missing key, a value of the wrong kind).
    #[error("{file}:{line}:{column}: the save's header is not valid: {message}")]
    BadHeader {
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The reader's message.
        message: String,
    },
    /// A format-3 save whose checksums, lengths or body do not hold.
    #[error("{file}: the save is damaged: {reason}")]
    Damaged {
        file: String,
        /// What does not hold.
        reason: String,
    },
    /// The save reads, but its content disagrees with its world or with itself.
    #[error(transparent)]
    Invalid(#[from] SaveCheckError),
    /// The save's scenario no longer makes a world (its URDF is missing, say).
    #[error("{file}: the saved scenario cannot be set up")]
    Scenario {
        file: String,
        source: Box<SessionError>,
    },
    /// A file the saved world, teachers or benchmark were built from changed since the
    /// save (issue 21, class 7): the run would carry on in another world.
    #[error(
        "{file}: resuming would carry on in another world: {changes}; nothing was resumed: put the files back as they were, or resume with --accept-changed to carry on with the files as they are now (the run's summary.json records it)"
    )]
    SourcesChanged {
        file: String,
        /// Each file and what changed, `; ` between them.
        changes: String,
    },
    /// The session does not serialise (a defect, reported instead of a panic).
    #[error("{file}: cannot encode the save: {reason}")]
    Encode {
        file: String,
        /// The encoder's message.
        reason: String,
    },
    /// The thread writing the save behind ended without saying how it went (a defect).
    #[error("{file}: the thread writing the save stopped before it ended")]
    WriterStopped { file: String },
    /// Writing the save was refused or failed; the previous save, if any, is untouched.
    #[error("{file}: cannot write the save")]
    Write {
        /// The file as given.
        file: String,
        source: WriteError,
    },
}
