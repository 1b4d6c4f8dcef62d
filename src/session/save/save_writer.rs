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
//! snapshot ([`SaveWriter::encode`]: a whole save is streamed into a temporary file beside
//! the save then, so it is never held in memory), a thread appends it or syncs and
//! renames it while learning goes on, and the next save (or [`SaveWriter::finish`]) waits
//! for it and reports its error. Syncing 25 MB costs tens of milliseconds that the
//! learner need not wait for (docs/performance.md).
//!
//! After its first write the writer appends (format 6, issue 20): a save encoded as a
//! segment is written at the end of the file the writer made, which it holds open and
//! locked, then synced; a process killed meanwhile leaves a cut segment that the reader
//! sets aside, so the save is the one before. A failed append is cut off again and the
//! next save is written whole, atomically, as is any save after the file was replaced.

use std::fs::File;
use std::os::unix::fs::{FileExt, MetadataExt};
use std::path::{Path, PathBuf};
use std::thread::JoinHandle;

use crate::session::save::atomic_write::{
    WriteTarget, commit, remove_stale_temporaries, write_atomically,
};
use crate::session::save::encoded_save::{EncodedBytes, EncodedSave};
use crate::session::save::output_marks::OutputMarks;
use crate::session::save::save_error::SaveError;
use crate::session::save::save_lock::lock_existing;
use crate::session::save::save_mark::SaveMark;
use crate::session::save::save_record::SegmentLayout;
use crate::session::save::write_error::WriteError;
use crate::session::session::Session;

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

    /// Writes `save` (see [`Self::write_encoded`]) on a thread of its own, after the
    /// write behind before it has ended (whose error, if any, is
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

    /// Encodes `session`'s save for this file, once any write behind has ended: a segment
    /// to append when the file allows it, else the whole save, streamed into a temporary
    /// file beside this one (see [`EncodedSave::staged`]).
    pub fn encode(
        &mut self,
        session: &Session,
        run_folder: Option<&Path>,
        outputs: &OutputMarks,
    ) -> Result<EncodedSave, SaveError> {
        let mark = self.take_mark()?;
        let target =
            WriteTarget::check(&self.path).map_err(|source| write_error(&self.path, source))?;
        let file = self.path.display().to_string();
        EncodedSave::staged(session, run_folder, outputs, &file, mark, &target)
    }

    /// Writes `save` now: replaces the file with it, or appends its segment; on success
    /// the writer knows what the file holds, for the next save.
    pub fn write_encoded(&mut self, save: EncodedSave) -> Result<(), SaveError> {
        self.finish()?;
        self.mark = None;
        let written = save.written_bytes();
        let (bytes, mark) = save.into_parts();
        match bytes {
            EncodedBytes::Segment { frame, payload } => {
                let start = mark.length - written;
                self.append_now(&frame, &payload, start)?;
            }
            EncodedBytes::Whole(bytes) => {
                self.replace_now(|target| write_atomically(target, &[&bytes], true))?;
            }
            EncodedBytes::Staged(temporary) => {
                self.replace_now(|target| commit(target, temporary, true))?;
            }
        }
        self.written += written;
        self.mark = Some(mark);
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
        self.replace_now(|target| write_atomically(target, &[bytes], true))
    }

    /// Replaces the save by `replace` (which writes a locked file atomically onto the
    /// target it is given), taking the lock of a save another process made meanwhile.
    fn replace_now(
        &mut self,
        replace: impl FnOnce(&WriteTarget) -> Result<File, WriteError>,
    ) -> Result<(), SaveError> {
        let path = self.path.clone();
        let error = |source| write_error(&path, source);
        // Checked again: the path may have been replaced since the last write.
        let target = WriteTarget::check(&self.path).map_err(error)?;
        if self.lock.is_none() && target.exists() {
            // Another process made the save since this one opened it.
            self.lock = Some(lock_existing(&target).map_err(error)?);
        }
        let file = replace(&target).map_err(error)?;
        self.lock = Some(file);
        Ok(())
    }
}

impl SaveWriter {
    /// Appends a segment (`frame`, `payload`) at `start`, the end of the file as this
    /// writer left it: through the file it holds locked, which must still be the one under
    /// the name; a tail left by an append that failed is cut off first, and so is this one
    /// if it fails.
    fn append_now(&mut self, frame: &[u8], payload: &[u8], start: u64) -> Result<(), SaveError> {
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
        let written = file
            .set_len(start)
            .and_then(|()| file.write_all_at(frame, start))
            .and_then(|()| file.write_all_at(payload, start + frame.len() as u64))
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

#[cfg(test)]
#[path = "save_writer_tests.rs"]
mod tests;
