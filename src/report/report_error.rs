//! Why a report cannot be made; each names the file or folder.

use std::path::{Path, PathBuf};

use thiserror::Error;

/// A report cannot be made.
#[derive(Debug, Error)]
pub enum ReportError {
    /// A file or folder cannot be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// A run's file is not what a run writes.
    #[error("{}: {message}", path.display())]
    Invalid {
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// No run folder was found.
    #[error("no run folder (one holding summary.json) in {folders}")]
    NoRuns {
        /// The folders searched.
        folders: String,
    },
    /// The same run was found twice with different results.
    #[error(
        "{} and {} hold the same run ({run}) with different results: report one of them",
        first.display(),
        second.display()
    )]
    Conflict {
        run: String,
        /// One folder.
        first: PathBuf,
        /// The other.
        second: PathBuf,
    },
    /// A figure cannot be drawn or written.
    #[error("{0}")]
    Figure(String),
}

impl ReportError {
    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}
