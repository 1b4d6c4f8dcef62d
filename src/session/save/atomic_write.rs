//! Writing a file so that a crash at any moment leaves either the old file or the new one,
//! and never writing through what is not a regular file: a temporary file with a unique
//! name, created exclusively (`O_EXCL`) in the target's own folder, written and synced,
//! then renamed over the target (rename is atomic within a file system) and the folder
//! synced. A symbolic link is followed, so its target is replaced and the link kept. A
//! failed write removes its temporary; one killed mid-write leaves it, and the next writer
//! holding the save's lock removes it ([`remove_stale_temporaries`]).

use std::fs::{File, Permissions};
use std::io::Write;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

use crate::session::save::write_error::WriteError;

/// Mode of a file that did not exist before (the usual `rw-r--r--`).
const NEW_FILE_MODE: u32 = 0o644;
/// Symbolic links followed before giving up (Linux's own limit).
const MAX_LINKS: usize = 40;

/// A path checked for writing: where the bytes really go (symbolic links followed) and
/// that it is a regular, writable file or nothing yet, in a folder that exists.
#[derive(Clone, Debug)]
pub struct WriteTarget {
    resolved: PathBuf,
    folder: PathBuf,
    mode: Option<u32>,
}

impl WriteTarget {
    /// Checks `path`: its folder exists, and it is a writable regular file or does not
    /// exist; a symbolic link is followed to its target.
    pub fn check(path: &Path) -> Result<Self, WriteError> {
        let resolved = follow_links(path)?;
        let folder = match resolved.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
            _ => PathBuf::from("."),
        };
        match std::fs::metadata(&folder) {
            Ok(meta) if meta.is_dir() => {}
            Ok(_) => return Err(WriteError::NotAFolder { folder }),
            Err(error) if error.kind() == std::io::ErrorKind::NotFound => {
                return Err(WriteError::FolderMissing { folder });
            }
            Err(error) if error.kind() == std::io::ErrorKind::NotADirectory => {
                return Err(WriteError::NotAFolder { folder });
            }
            Err(error) => return Err(WriteError::io("examine", folder)(error)),
        }
        let mode = match std::fs::symlink_metadata(&resolved) {
            Ok(meta) => {
                let kind = meta.file_type();
                if !kind.is_file() {
                    return Err(WriteError::NotRegular {
                        kind: kind_name(&kind),
                    });
                }
                let mode = meta.permissions().mode();
                if mode & 0o222 == 0 {
                    return Err(WriteError::ReadOnly);
                }
                Some(mode & 0o7777)
            }
            Err(error) if error.kind() == std::io::ErrorKind::NotFound => None,
            Err(error) => return Err(WriteError::io("examine", resolved)(error)),
        };
        Ok(Self {
            resolved,
            folder,
            mode,
        })
    }

    /// Where the bytes go: the path with its symbolic links followed.
    pub fn resolved(&self) -> &Path {
        &self.resolved
    }

    /// The folder of [`Self::resolved`], where the temporary file is made.
    pub fn folder(&self) -> &Path {
        &self.folder
    }

    /// Whether the file existed when checked.
    pub fn exists(&self) -> bool {
        self.mode.is_some()
    }

    /// The prefix and suffix of this target's temporary files.
    fn temporary_affixes(&self) -> (String, &'static str) {
        let name = self
            .resolved
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        (format!(".{name}."), ".tmp")
    }
}

/// Writes `parts`, one after the other, to the checked target atomically and returns the
/// new file, still open:
/// with `lock`, it holds the file's advisory lock, taken before the file appears under
/// its name, so another process never finds the name unlocked.
pub fn write_atomically(
    target: &WriteTarget,
    parts: &[&[u8]],
    lock: bool,
) -> Result<File, WriteError> {
    let mut temporary = create_temporary(target)?;
    let path = temporary.path().to_path_buf();
    parts
        .iter()
        .try_for_each(|part| temporary.write_all(part))
        .map_err(WriteError::io("write", &path))?;
    commit(target, temporary, lock)
}

/// A new temporary file of `target`, in its folder, for the caller to write and then
/// [`commit`]; dropped instead, it is removed.
pub fn create_temporary(target: &WriteTarget) -> Result<NamedTempFile, WriteError> {
    let (prefix, suffix) = target.temporary_affixes();
    tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(suffix)
        .tempfile_in(&target.folder)
        .map_err(WriteError::io("create a temporary file in", &target.folder))
}

/// Syncs a written temporary file of `target` and renames it onto the target (`lock`: see
/// [`write_atomically`]), then syncs the folder; returns the new file, still open.
pub fn commit(
    target: &WriteTarget,
    mut temporary: NamedTempFile,
    lock: bool,
) -> Result<File, WriteError> {
    let path = temporary.path().to_path_buf();
    temporary
        .flush()
        .and_then(|()| temporary.as_file().sync_all())
        .map_err(WriteError::io("write", &path))?;
    let mode = target.mode.unwrap_or(NEW_FILE_MODE);
    temporary
        .as_file()
        .set_permissions(Permissions::from_mode(mode))
        .map_err(WriteError::io("set the permissions of", &path))?;
    if lock {
        temporary
            .as_file()
            .try_lock()
            .map_err(|error| WriteError::io("lock", &path)(error.into()))?;
    }
    // On failure the temporary comes back inside the error and is removed as it drops.
    let file = temporary.persist(&target.resolved).map_err(|error| {
        WriteError::io("rename a temporary file onto", &target.resolved)(error.error)
    })?;
    // Make the rename itself durable.
    File::open(&target.folder)
        .and_then(|folder| folder.sync_all())
        .map_err(WriteError::io("sync the folder", &target.folder))?;
    Ok(file)
}

/// Removes temporaries of `target` left by writers killed mid-write. Only for a caller
/// that holds the target's lock, so no other writer can be using one.
pub fn remove_stale_temporaries(target: &WriteTarget) {
    let (prefix, suffix) = target.temporary_affixes();
    let Ok(entries) = std::fs::read_dir(&target.folder) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let ours = name.starts_with(&prefix)
            && name.ends_with(suffix)
            && name.len() > prefix.len() + suffix.len();
        if ours && entry.file_type().map(|t| t.is_file()).unwrap_or(false) {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// `path` with its symbolic links followed (relative link targets taken from the link's
/// folder); a path that does not exist is returned as it is.
fn follow_links(path: &Path) -> Result<PathBuf, WriteError> {
    let mut current = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&current) {
            Ok(meta) if meta.file_type().is_symlink() => {
                let link = std::fs::read_link(&current)
                    .map_err(WriteError::io("read the symbolic link", &current))?;
                current = match current.parent() {
                    Some(parent) if link.is_relative() => parent.join(link),
                    _ => link,
                };
            }
            _ => return Ok(current),
        }
    }
    Err(WriteError::SymlinkLoop)
}

/// What a file type is, in words.
fn kind_name(kind: &std::fs::FileType) -> &'static str {
    if kind.is_dir() {
        "a folder"
    } else if kind.is_fifo() {
        "a FIFO"
    } else if kind.is_char_device() {
        "a character device"
    } else if kind.is_block_device() {
        "a block device"
    } else if kind.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    }
}

#[cfg(test)]
#[path = "atomic_write_tests.rs"]
mod tests;
