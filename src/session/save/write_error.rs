//! Why a file cannot be written safely. The caller names the file as the user gave it;
//! these say the cause once (an I/O error is the source, not repeated in the message).

use std::path::PathBuf;

use thiserror::Error;

/// A refused or failed atomic write.
#[derive(Debug, Error)]
pub enum WriteError {
    /// The folder the file would go in does not exist.
    #[error("the folder {} does not exist; make it first", folder.display())]
    FolderMissing { folder: PathBuf },
    /// What should be the file's folder is something else.
    #[error("{} is not a folder", folder.display())]
    NotAFolder { folder: PathBuf },
    /// The path names a folder, a FIFO, a device or a socket: never replaced.
    #[error("it is {kind}; sgim writes only regular files")]
    NotRegular {
        /// "a folder", "a FIFO", ...
        kind: &'static str,
    },
    /// The file has no write permission bit (checked even as root, who bypasses them).
    #[error("it is read-only (no write permission bit); make it writable or save elsewhere")]
    ReadOnly,
    /// Another process holds the file's advisory lock.
    #[error(
        "another sgim process is writing this save (it holds its lock); wait for it to end or save elsewhere"
    )]
    Locked,
    /// The save this writer appends to was replaced or removed by someone else since its
    /// last write; the next save is written whole.
    #[error("the save was replaced since the last write; it will be written whole next time")]
    Replaced,
    /// Symbolic links that do not end.
    #[error("too many levels of symbolic links")]
    SymlinkLoop,
    /// An I/O step failed.
    #[error("cannot {action} {}", path.display())]
    Io {
        /// What was being done ("create a temporary file in", "rename into", ...).
        action: &'static str,
        /// On what.
        path: PathBuf,
        source: std::io::Error,
    },
}

impl WriteError {
    /// An I/O failure of `action` on `path`.
    pub fn io(
        action: &'static str,
        path: impl Into<PathBuf>,
    ) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Self::Io {
            action,
            path,
            source,
        }
    }
}
