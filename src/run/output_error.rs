//! Why a run's outputs cannot be written; the I/O or CSV error is the source, so the
//! message says its cause once.

use thiserror::Error;

/// A run's outputs cannot be written.
#[derive(Debug, Error)]
pub enum OutputError {
    /// A file or folder (the I/O error, its source, says why).
    #[error("{path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    /// A CSV record.
    #[error("{path}")]
    Csv { path: String, source: csv::Error },
    /// A file written atomically (the operator journal).
    #[error("{path}: {source}")]
    Write {
        path: String,
        source: crate::session::WriteError,
    },
    /// A figure.
    #[error("{0}")]
    Figure(String),
    /// The operator's journal of a resumed run cannot be read; it is left as it is.
    #[error(
        "{path}: the operator's journal cannot be read, so the session is not resumed and the file is left as it is: {reason}; repair it or move it aside, then resume again"
    )]
    UnreadableJournal { path: String, reason: String },
    /// An output of the run is a symbolic link: outputs are the run's own files.
    #[error(
        "{path}: is a symbolic link; a run writes only its own files, never through a link: remove it or give another --out"
    )]
    Link { path: String },
    /// The output folder given is a file.
    #[error("{path}: is a file; --out names the run's folder")]
    NotAFolder { path: String },
    /// A growing output is shorter than the save recorded: it was cut or replaced.
    #[error(
        "{path}: {length} bytes, fewer than the {mark} the save recorded; resume into another folder with --out"
    )]
    Behind {
        path: String,
        /// Its length now.
        length: u64,
        /// The length recorded.
        mark: u64,
    },
    /// An autosave.
    #[error(transparent)]
    Save(#[from] crate::session::SaveError),
    /// Another process writes the run folder.
    #[error(transparent)]
    Lock(#[from] crate::run::folder_lock::FolderLockError),
}
