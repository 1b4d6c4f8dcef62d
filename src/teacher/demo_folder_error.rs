//! Why a scenario's demonstration folder cannot be used, naming the folder or the file.

use thiserror::Error;

/// A demonstration folder that cannot be used.
#[derive(Debug, Error)]
pub enum DemoFolderError {
    /// The folder is not there.
    #[error(
        "{folder}: the demonstration folder does not exist; make it with `sgim demos --scenario FILE --out DIR`"
    )]
    MissingFolder { folder: String },
    /// A file cannot be read (missing, or not readable).
    #[error("{file}: cannot read the demonstrations: {cause}")]
    Read {
        file: String,
        /// Why (not a `source`, so that a chain of errors prints it once).
        cause: std::io::Error,
    },
    /// A file is not a demonstration set.
    #[error("{file}:{line}:{column}: not a demonstration set: {message}")]
    Parse {
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The reader's message.
        message: String,
    },
    /// A file holds another teacher's set.
    #[error("{file}: holds the set of {found}; expected {expected}")]
    WrongTeacher {
        file: String,
        /// The teacher the file names.
        found: String,
        /// The teacher its name stands for.
        expected: String,
    },
    /// A set with more demonstrations than a teacher is given (issue 21, class 6).
    #[error(
        "{file}: holds {count} demonstrations; a set may hold at most {limit} (the `teachers` reference replays each, and mimicry chooses among them)"
    )]
    TooMany {
        file: String,
        /// The demonstrations in the file.
        count: usize,
        /// The most a set may hold.
        limit: usize,
    },
    /// A set with no demonstration (a teacher could not answer).
    #[error("{file}: holds no demonstrations")]
    Empty { file: String },
    /// A demonstration made for an arm with another number of joints.
    #[error(
        "{file}: demonstration {index} has a primitive of {found} parameters; this arm's primitives have {expected} (2 per joint): the set was made for another arm"
    )]
    WrongArm {
        file: String,
        /// The demonstration, 0-based.
        index: usize,
        /// Its primitive's parameters.
        found: usize,
        /// The arm's.
        expected: usize,
    },
    /// A demonstration recording another number of outcome spaces.
    #[error(
        "{file}: demonstration {index} records {found} outcome spaces; the world has {expected}"
    )]
    WrongSpaces {
        file: String,
        /// The demonstration, 0-based.
        index: usize,
        /// Spaces recorded.
        found: usize,
        /// The world's.
        expected: usize,
    },
}
