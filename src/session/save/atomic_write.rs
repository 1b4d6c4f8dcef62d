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
    let (prefix, suffix) = target.temporary_affixes();
    let mut temporary = tempfile::Builder::new()
        .prefix(&prefix)
        .suffix(suffix)
        .tempfile_in(&target.folder)
        .map_err(WriteError::io("create a temporary file in", &target.folder))?;
    let path = temporary.path().to_path_buf();
    parts
        .iter()
        .try_for_each(|part| temporary.write_all(part))
        .and_then(|()| temporary.flush())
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
mod tests {
    use super::*;

    fn names(folder: &Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(folder)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn the_target_gets_the_new_bytes_and_no_temporary_is_left() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("state.save");
        write_atomically(&WriteTarget::check(&path).unwrap(), &[b"old"], false).unwrap();
        write_atomically(&WriteTarget::check(&path).unwrap(), &[b"new"], false).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        assert_eq!(names(dir.path()), ["state.save"]);
        let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o644);
    }

    #[test]
    fn a_folder_that_does_not_exist_is_refused_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("missing").join("state.save");
        let error = WriteTarget::check(&path).unwrap_err();
        assert!(
            matches!(error, WriteError::FolderMissing { .. }),
            "{error:?}"
        );
        assert_eq!(
            error.to_string(),
            format!(
                "the folder {} does not exist; make it first",
                dir.path().join("missing").display()
            )
        );
    }

    #[test]
    fn a_symbolic_link_is_followed_and_kept() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real");
        std::fs::create_dir(&real).unwrap();
        std::fs::write(real.join("target.save"), b"old").unwrap();
        let link = dir.path().join("link.save");
        std::os::unix::fs::symlink("real/target.save", &link).unwrap();
        let target = WriteTarget::check(&link).unwrap();
        assert_eq!(target.resolved(), real.join("target.save"));
        write_atomically(&target, &[b"new"], false).unwrap();
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(real.join("target.save")).unwrap(), b"new");
        assert_eq!(names(&real), ["target.save"]);
    }

    #[test]
    fn a_folder_and_a_read_only_file_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let error = WriteTarget::check(dir.path()).unwrap_err();
        assert_eq!(
            error.to_string(),
            "it is a folder; sgim writes only regular files"
        );
        let file = dir.path().join("kept.save");
        std::fs::write(&file, b"kept").unwrap();
        std::fs::set_permissions(&file, Permissions::from_mode(0o444)).unwrap();
        assert!(matches!(
            WriteTarget::check(&file).unwrap_err(),
            WriteError::ReadOnly
        ));
        assert_eq!(std::fs::read(&file).unwrap(), b"kept");
    }

    #[test]
    fn a_write_that_fails_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("state.save");
        let target = WriteTarget::check(&path).unwrap();
        // A folder takes the name between the check and the rename: the rename fails.
        std::fs::create_dir(&path).unwrap();
        let error = write_atomically(&target, &[b"new"], false).unwrap_err();
        assert!(
            error
                .to_string()
                .starts_with("cannot rename a temporary file onto"),
            "{error}"
        );
        assert_eq!(names(dir.path()), ["state.save"]);
        assert!(path.is_dir());
    }

    #[test]
    fn a_loop_of_links_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a"), dir.path().join("b"));
        std::os::unix::fs::symlink(&b, &a).unwrap();
        std::os::unix::fs::symlink(&a, &b).unwrap();
        assert!(matches!(
            WriteTarget::check(&a).unwrap_err(),
            WriteError::SymlinkLoop
        ));
    }

    #[test]
    fn stale_temporaries_of_the_target_only_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("state.save");
        for name in [
            ".state.save.abc123.tmp",
            ".other.save.abc123.tmp",
            "state.save.tmp",
        ] {
            std::fs::write(dir.path().join(name), b"").unwrap();
        }
        remove_stale_temporaries(&WriteTarget::check(&path).unwrap());
        assert_eq!(
            names(dir.path()),
            [".other.save.abc123.tmp", "state.save.tmp"]
        );
    }
}
