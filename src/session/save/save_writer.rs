//! The writer of one save for the length of a run: it checks the path once before any
//! work, holds the save's advisory lock (`File::try_lock`, an `flock` on Linux) from then
//! on, and writes each snapshot atomically. A second process that tries to write the same
//! save is refused at once.
//!
//! A rename gives the save a new inode, and a lock belongs to an inode, so each new file
//! is locked before it is renamed into place and the old lock is dropped after: the name
//! never points at an unlocked save while a writer lives. A process that locked an inode
//! just replaced checks that it still is the one under the name.
//!
//! Autosaves are written behind ([`SaveWriter::write_behind`]): the caller encodes the
//! snapshot, a thread writes, syncs and renames it while learning goes on, and the next
//! save (or [`SaveWriter::finish`]) waits for it and reports its error. Syncing 25 MB
//! costs tens of milliseconds that the learner need not wait for (docs/performance.md).

use std::fs::{File, TryLockError};
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};
use std::thread::JoinHandle;

use crate::session::save::atomic_write::{WriteTarget, remove_stale_temporaries, write_atomically};
use crate::session::save::encoded_save::EncodedSave;
use crate::session::save::postcard_body::EncodedEpisodes;
use crate::session::save::save_error::SaveError;
use crate::session::save::write_error::WriteError;

/// Tries at taking the lock of a file that writers keep replacing.
const LOCK_TRIES: usize = 3;

/// A save being written by this process.
#[derive(Debug)]
pub struct SaveWriter {
    path: PathBuf,
    lock: Option<File>,
    episodes: EncodedEpisodes,
    behind: Option<JoinHandle<WriteOutcome>>,
}

/// What a write behind gives back: the lock it ends with, the encoded episodes for the
/// next save, and how it went.
type WriteOutcome = (Option<File>, EncodedEpisodes, Result<(), SaveError>);

impl SaveWriter {
    /// Checks `path` (a writable regular file, or nothing yet, in a folder that exists;
    /// symbolic links followed) and takes the lock of the save already there.
    pub fn open(path: &Path) -> Result<Self, SaveError> {
        let target = WriteTarget::check(path).map_err(|source| write_error(path, source))?;
        // A folder that refuses new files is found now, before any work, not at the
        // first autosave.
        tempfile::tempfile_in(target.folder()).map_err(|source| {
            write_error(
                path,
                WriteError::io("create a file in", target.folder())(source),
            )
        })?;
        let lock = if target.exists() {
            let file = lock_existing(&target).map_err(|source| write_error(path, source))?;
            remove_stale_temporaries(&target);
            Some(file)
        } else {
            None
        };
        Ok(Self {
            path: path.to_path_buf(),
            lock,
            episodes: EncodedEpisodes::default(),
            behind: None,
        })
    }

    /// The save's path, as given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The episodes encoded by the previous save of this writer, to encode the next save
    /// with (once any write behind has ended, whose error is returned instead).
    pub fn take_episodes(&mut self) -> Result<EncodedEpisodes, SaveError> {
        self.finish()?;
        Ok(std::mem::take(&mut self.episodes))
    }

    /// Replaces the save with `save` on a thread of its own, which checksums and lays it
    /// out too, after the write behind before it has ended (whose error, if any, is
    /// returned instead).
    pub fn write_behind(&mut self, save: EncodedSave) -> Result<(), SaveError> {
        self.finish()?;
        let path = self.path.clone();
        let lock = self.lock.take();
        self.behind = Some(std::thread::spawn(move || {
            let mut writer = SaveWriter {
                path,
                lock,
                episodes: EncodedEpisodes::default(),
                behind: None,
            };
            let result = writer.write_encoded(save);
            let episodes = std::mem::take(&mut writer.episodes);
            (writer.lock.take(), episodes, result)
        }));
        Ok(())
    }

    /// Replaces the save with `save` now, keeping its encoded episodes for the next one.
    pub fn write_encoded(&mut self, save: EncodedSave) -> Result<(), SaveError> {
        self.finish()?;
        let (head, state, episodes) = save.into_parts()?;
        let result = self.write_now(&[&head, &state, episodes.bytes()]);
        self.episodes = episodes;
        result
    }

    /// Waits for the write behind, if any, and returns how it went.
    pub fn finish(&mut self) -> Result<(), SaveError> {
        let Some(handle) = self.behind.take() else {
            return Ok(());
        };
        match handle.join() {
            Ok((lock, episodes, result)) => {
                self.lock = lock;
                self.episodes = episodes;
                result
            }
            Err(_) => Err(SaveError::WriterStopped {
                file: self.path.display().to_string(),
            }),
        }
    }

    /// Replaces the save with `bytes`, atomically, once any write behind has ended; on
    /// failure the previous save is kept.
    pub fn write(&mut self, bytes: &[u8]) -> Result<(), SaveError> {
        self.finish()?;
        self.write_now(&[bytes])
    }

    fn write_now(&mut self, parts: &[&[u8]]) -> Result<(), SaveError> {
        let path = self.path.clone();
        let error = |source| write_error(&path, source);
        // Checked again: the path may have been replaced since the last write.
        let target = WriteTarget::check(&self.path).map_err(error)?;
        if self.lock.is_none() && target.exists() {
            // Another process made the save since this one opened it.
            self.lock = Some(lock_existing(&target).map_err(error)?);
        }
        let file = write_atomically(&target, parts, true).map_err(error)?;
        self.lock = Some(file);
        Ok(())
    }
}

impl Drop for SaveWriter {
    /// A write behind is completed, never abandoned half-way by the process ending.
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

fn write_error(path: &Path, source: WriteError) -> SaveError {
    SaveError::Write {
        file: path.display().to_string(),
        source,
    }
}

/// Opens the file of `target` and takes its lock without waiting; the lock must be on the
/// file that the name still points at.
fn lock_existing(target: &WriteTarget) -> Result<File, WriteError> {
    let path = target.resolved();
    for _ in 0..LOCK_TRIES {
        let file = File::open(path).map_err(WriteError::io("open", path))?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => return Err(WriteError::Locked),
            Err(TryLockError::Error(error)) => return Err(WriteError::io("lock", path)(error)),
        }
        let locked = file.metadata().map_err(WriteError::io("examine", path))?;
        let current = std::fs::metadata(path).map_err(WriteError::io("examine", path))?;
        if (locked.dev(), locked.ino()) == (current.dev(), current.ino()) {
            return Ok(file);
        }
    }
    Err(WriteError::Locked)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_writer_of_the_same_save_is_refused_until_the_first_ends() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.save");
        let mut first = SaveWriter::open(&path).unwrap();
        first.write(b"one").unwrap();
        let refused = SaveWriter::open(&path).unwrap_err();
        assert!(
            matches!(
                refused,
                SaveError::Write {
                    source: WriteError::Locked,
                    ..
                }
            ),
            "{refused:?}"
        );
        first.write(b"two").unwrap();
        assert!(
            SaveWriter::open(&path).is_err(),
            "the new file is locked too"
        );
        drop(first);
        let mut second = SaveWriter::open(&path).unwrap();
        second.write(b"three").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"three");
    }

    #[test]
    fn a_writer_that_finds_the_save_made_by_another_takes_its_lock_or_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.save");
        let mut late = SaveWriter::open(&path).unwrap();
        let mut early = SaveWriter::open(&path).unwrap();
        early.write(b"early").unwrap();
        assert!(late.write(b"late").is_err());
        assert_eq!(std::fs::read(&path).unwrap(), b"early");
    }
}
