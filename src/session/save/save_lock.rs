//! The lock of a save already on disk: an advisory lock (`File::try_lock`, an `flock` on
//! Linux) taken without waiting, on the file the name still points at, since writers
//! replace the file by renames and a lock belongs to an inode.

use std::fs::{File, TryLockError};
use std::os::unix::fs::MetadataExt;

use crate::session::save::atomic_write::WriteTarget;
use crate::session::save::write_error::WriteError;

/// Tries at taking the lock of a file that writers keep replacing.
const LOCK_TRIES: usize = 3;

/// Opens the file of `target` and takes its lock without waiting; the lock must be on the
/// file that the name still points at.
pub fn lock_existing(target: &WriteTarget) -> Result<File, WriteError> {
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
