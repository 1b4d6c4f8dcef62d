//! A folder held by one writer: the advisory lock (`flock`) of the folder itself, taken
//! before the first byte is written into it and kept for as long as the writer lives, so
//! that a second process writing the same run folder (or the same experiment) is refused
//! at once instead of interleaving its rows with the first's (issue 21: two runs into one
//! folder left `episodes.csv` full of NUL bytes and a summary that contradicted the save).
//!
//! The lock is the folder's own, not a file in it: nothing is added to a run folder, and
//! the lock goes with the process, however it ends. The holder's process is named from
//! `/proc/locks` (Linux), which lists every `flock` with its process and inode.
//!
//! Shards of one experiment run at once on purpose (`--shard K/N`, one per machine or
//! task): they take the experiment folder's lock shared, and a whole experiment takes it
//! exclusive, so a whole experiment and a shard, or two whole experiments, exclude each
//! other while shards do not. Their runs' folders are locked one by one as they run.

use std::fs::{File, TryLockError};
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

use thiserror::Error;

/// A folder this process holds.
#[derive(Debug)]
pub struct FolderLock {
    /// The open folder, whose lock is held until it is dropped.
    _folder: File,
    path: PathBuf,
}

/// How a folder is held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LockKind {
    /// One writer only (a run folder, a whole experiment).
    Exclusive,
    /// Writers of disjoint parts (the shards of an experiment).
    Shared,
}

/// A folder that cannot be held.
#[derive(Debug, Error)]
pub enum FolderLockError {
    /// Another process holds it.
    #[error(
        "{path}: {what} is being written by another sgim ({holder}); wait for it to end, or give another folder"
    )]
    Held {
        path: String,
        /// What the folder is, e.g. "this run folder".
        what: &'static str,
        /// The holder, as it can be named.
        holder: String,
    },
    /// The folder cannot be opened or locked.
    #[error("{path}: cannot lock it")]
    Io {
        path: String,
        source: std::io::Error,
    },
}

impl FolderLock {
    /// Takes the lock of `folder` (which must exist), or says who holds it; `what` names
    /// the folder in the message.
    pub fn take(
        folder: &Path,
        kind: LockKind,
        what: &'static str,
    ) -> Result<Self, FolderLockError> {
        let io = |source| FolderLockError::Io {
            path: folder.display().to_string(),
            source,
        };
        let file = File::open(folder).map_err(io)?;
        let taken = match kind {
            LockKind::Exclusive => file.try_lock(),
            LockKind::Shared => file.try_lock_shared(),
        };
        match taken {
            Ok(()) => Ok(Self {
                _folder: file,
                path: folder.to_path_buf(),
            }),
            Err(TryLockError::WouldBlock) => Err(FolderLockError::Held {
                path: folder.display().to_string(),
                what,
                holder: holder(&file).map_or_else(
                    || "a process this one cannot see".to_string(),
                    |pid| format!("process {pid}"),
                ),
            }),
            Err(TryLockError::Error(source)) => Err(io(source)),
        }
    }

    /// The folder held.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// The process holding an `flock` on the file's inode, from `/proc/locks`, if it can be
/// read (another process's lock on the same inode; this process holds none yet).
fn holder(file: &File) -> Option<u32> {
    let meta = file.metadata().ok()?;
    let (major, minor) = (device_major(meta.dev()), device_minor(meta.dev()));
    let wanted = format!("{major:02x}:{minor:02x}:{}", meta.ino());
    let locks = std::fs::read_to_string("/proc/locks").ok()?;
    locks.lines().find_map(|line| {
        let fields: Vec<&str> = line.split_whitespace().collect();
        let at = fields.iter().position(|f| *f == "FLOCK")?;
        // "N: FLOCK ADVISORY WRITE PID MAJ:MIN:INODE START END"
        let pid = fields.get(at + 3)?.parse().ok()?;
        (fields.get(at + 4)? == &wanted).then_some(pid)
    })
}

/// Linux's major device number of a `st_dev`.
fn device_major(dev: u64) -> u64 {
    ((dev >> 32) & 0xffff_f000) | ((dev >> 8) & 0x0fff)
}

/// Linux's minor device number of a `st_dev`.
fn device_minor(dev: u64) -> u64 {
    ((dev >> 12) & 0xffff_ff00) | (dev & 0x00ff)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_folder_is_refused_naming_this_process_and_released_on_drop() {
        let dir = tempfile::tempdir().unwrap();
        let first = FolderLock::take(dir.path(), LockKind::Exclusive, "this run folder").unwrap();
        let refused = FolderLock::take(dir.path(), LockKind::Exclusive, "this run folder")
            .unwrap_err()
            .to_string();
        assert_eq!(
            refused,
            format!(
                "{}: this run folder is being written by another sgim (process {}); wait for it to end, or give another folder",
                dir.path().display(),
                std::process::id()
            )
        );
        drop(first);
        FolderLock::take(dir.path(), LockKind::Exclusive, "this run folder").unwrap();
    }

    #[test]
    fn shared_holders_exclude_an_exclusive_one_but_not_each_other() {
        let dir = tempfile::tempdir().unwrap();
        let a = FolderLock::take(dir.path(), LockKind::Shared, "this experiment").unwrap();
        let b = FolderLock::take(dir.path(), LockKind::Shared, "this experiment").unwrap();
        assert!(FolderLock::take(dir.path(), LockKind::Exclusive, "this experiment").is_err());
        drop((a, b));
        let whole = FolderLock::take(dir.path(), LockKind::Exclusive, "this experiment").unwrap();
        assert!(FolderLock::take(dir.path(), LockKind::Shared, "this experiment").is_err());
        assert_eq!(whole.path(), dir.path());
    }
}
