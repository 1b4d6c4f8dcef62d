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
//!
//! After its first write the writer appends (format 6, issue 20): a save encoded as a
//! segment is written at the end of the file the writer made, which it holds open and
//! locked, then synced; a process killed meanwhile leaves a cut segment that the reader
//! sets aside, so the save is the one before. A failed append is cut off again and the
//! next save is written whole, atomically, as is any save after the file was replaced.

use std::fs::{File, TryLockError};
use std::os::unix::fs::{FileExt, MetadataExt};
use std::path::{Path, PathBuf};
use std::thread::JoinHandle;

use crate::session::save::atomic_write::{WriteTarget, remove_stale_temporaries, write_atomically};
use crate::session::save::encoded_save::{EncodedSave, LaidOut};
use crate::session::save::save_error::SaveError;
use crate::session::save::save_mark::SaveMark;
use crate::session::save::save_record::SegmentLayout;
use crate::session::save::write_error::WriteError;

/// Tries at taking the lock of a file that writers keep replacing.
const LOCK_TRIES: usize = 3;

/// A save being written by this process.
#[derive(Debug)]
pub struct SaveWriter {
    path: PathBuf,
    lock: Option<File>,
    /// What the file holds, when this writer wrote it last and the write succeeded.
    mark: Option<SaveMark>,
    /// Bytes written by this writer's successful writes (whole files and segments).
    written: u64,
    behind: Option<JoinHandle<WriteOutcome>>,
}

/// What a write behind gives back: the lock it ends with, what the file then holds, the
/// bytes it wrote, and how it went.
type WriteOutcome = (Option<File>, Option<SaveMark>, u64, Result<(), SaveError>);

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
            mark: None,
            written: 0,
            behind: None,
        })
    }

    /// Bytes written by this writer so far (whole files and appended segments), once any
    /// write behind has ended.
    pub fn bytes_written(&self) -> u64 {
        self.written
    }

    /// The save's path, as given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Takes the file as loaded, laid out as `layout`, to append to: `mark` says what it
    /// holds (the session restored from it). Only if the file is still the length it was
    /// read at (nobody wrote it since); else the next save is written whole, as always
    /// after an open.
    pub fn adopt(&mut self, mark: SaveMark, layout: SegmentLayout) {
        let unchanged = std::fs::metadata(&self.path).is_ok_and(|m| m.len() == layout.file_bytes);
        if unchanged && self.lock.is_some() && self.behind.is_none() {
            self.mark = Some(mark);
        }
    }

    /// What the file holds after this writer's last write, to encode the next save with
    /// (once any write behind has ended, whose error is returned instead); `None` before
    /// the first write and after a failed one, when the next save is written whole.
    pub fn take_mark(&mut self) -> Result<Option<SaveMark>, SaveError> {
        self.finish()?;
        Ok(self.mark.take())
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
                mark: None,
                written: 0,
                behind: None,
            };
            let result = writer.write_encoded(save);
            (
                writer.lock.take(),
                writer.mark.take(),
                writer.written,
                result,
            )
        }));
        Ok(())
    }

    /// Writes `save` now: replaces the file with it, or appends its segment; on success
    /// the writer knows what the file holds, for the next save.
    pub fn write_encoded(&mut self, save: EncodedSave) -> Result<(), SaveError> {
        self.finish()?;
        self.mark = None;
        let laid: LaidOut = save.lay_out()?;
        if laid.append {
            self.append_now(&laid)?;
        } else {
            self.write_now(&[&laid.head, &laid.frame, &laid.payload])?;
        }
        self.written += (laid.head.len() + laid.frame.len() + laid.payload.len()) as u64;
        self.mark = Some(laid.mark);
        Ok(())
    }

    /// Waits for the write behind, if any, and returns how it went.
    pub fn finish(&mut self) -> Result<(), SaveError> {
        let Some(handle) = self.behind.take() else {
            return Ok(());
        };
        match handle.join() {
            Ok((lock, mark, written, result)) => {
                self.lock = lock;
                self.mark = mark;
                self.written += written;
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

impl SaveWriter {
    /// Appends a segment at the end of the file as this writer left it: through the file
    /// it holds locked, which must still be the one under the name; a tail left by an
    /// append that failed is cut off first, and so is this one if it fails.
    fn append_now(&mut self, laid: &LaidOut) -> Result<(), SaveError> {
        let path = self.path.clone();
        let error = |source| write_error(&path, source);
        let target = WriteTarget::check(&self.path).map_err(error)?;
        let resolved = target.resolved().to_path_buf();
        let file = self
            .lock
            .as_ref()
            .ok_or(WriteError::Replaced)
            .map_err(error)?;
        let held = file
            .metadata()
            .map_err(WriteError::io("examine", &resolved))
            .map_err(error)?;
        let named = std::fs::metadata(&resolved)
            .map_err(WriteError::io("examine", &resolved))
            .map_err(error)?;
        if (held.dev(), held.ino()) != (named.dev(), named.ino()) {
            return Err(error(WriteError::Replaced));
        }
        let start = laid.mark.length - (laid.frame.len() + laid.payload.len()) as u64;
        let written = file
            .set_len(start)
            .and_then(|()| file.write_all_at(&laid.frame, start))
            .and_then(|()| file.write_all_at(&laid.payload, start + laid.frame.len() as u64))
            .and_then(|()| file.sync_data());
        if let Err(source) = written {
            // The file as it was (best effort: a failed cut leaves a cut segment, which the
            // reader sets aside).
            let _ = file.set_len(start);
            return Err(error(WriteError::io("append to", &resolved)(source)));
        }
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
        // Read and write: the writer may append to it (a plain resume adopts the file).
        let file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open(path)
            .map_err(WriteError::io("open", path))?;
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
