//! A source file that is not what a save recorded (issue 21, class 7): edited, replaced or
//! gone since the save, or read now where the save read nothing (a mesh found in another
//! package folder). A resume refuses to carry on with a changed world unless told to
//! (`--accept-changed`), and then the run's summary lists what it accepted.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::session::save::file_digest::FileDigest;
use crate::session::save::save_error::SaveError;
use crate::session::save::source_digest::SourceDigest;

/// A file whose digest differs from the save's.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SourceChange {
    /// The file.
    pub file: PathBuf,
    /// What the save recorded (`None`: the save did not read it).
    pub was: Option<FileDigest>,
    /// What it holds now (`None`: it cannot be read, `unreadable` says why).
    pub now: Option<FileDigest>,
    /// Why it cannot be read now.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unreadable: Option<String>,
}

/// The recorded files that differ from the files on disk now, in the recorded order.
pub fn changed_sources(recorded: &[SourceDigest]) -> Vec<SourceChange> {
    recorded
        .iter()
        .filter_map(|source| {
            let (now, unreadable) = match FileDigest::of(&source.path) {
                Ok(digest) if digest == source.digest() => return None,
                Ok(digest) => (Some(digest), None),
                Err(error) => (None, Some(error.to_string())),
            };
            Some(SourceChange {
                file: source.path.clone(),
                was: Some(source.digest()),
                now,
                unreadable,
            })
        })
        .collect()
}

/// The files a session read now that the save did not record, neither by path nor by
/// content: a copy of a recorded file under another name (a hand-edited save pointing at
/// it) builds the same world, a mesh found in another package folder need not.
pub fn unrecorded_sources(recorded: &[SourceDigest], read: &[SourceDigest]) -> Vec<SourceChange> {
    read.iter()
        .filter(|source| {
            !recorded
                .iter()
                .any(|r| r.path == source.path || r.digest() == source.digest())
        })
        .map(|source| SourceChange {
            file: source.path.clone(),
            was: None,
            now: Some(source.digest()),
            unreadable: None,
        })
        .collect()
}

/// Refuses `changes` for the save `file`, unless `accept` (the person resuming knows).
pub fn refuse_changes(changes: &[SourceChange], accept: bool, file: &str) -> Result<(), SaveError> {
    if changes.is_empty() || accept {
        return Ok(());
    }
    Err(SaveError::SourcesChanged {
        file: file.to_string(),
        changes: changes
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("; "),
    })
}

impl std::fmt::Display for SourceChange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: ", self.file.display())?;
        match (&self.was, &self.now) {
            (Some(was), Some(now)) if was.bytes != now.bytes => write!(
                f,
                "changed since the save (its length was {} bytes, now {})",
                was.bytes, now.bytes
            ),
            (Some(was), Some(now)) => write!(
                f,
                "changed since the save (same length, {} bytes, but its CRC-32 was {:08x}, now {:08x})",
                was.bytes, was.crc32, now.crc32
            ),
            (Some(was), None) => write!(
                f,
                "gone since the save ({was} then; now {})",
                self.unreadable.as_deref().unwrap_or("it cannot be read")
            ),
            (None, Some(now)) => write!(f, "read now ({now}) but not when the save was made"),
            (None, None) => write!(f, "not read then, not readable now"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn recorded(path: &std::path::Path) -> SourceDigest {
        SourceDigest::of(path).unwrap()
    }

    #[test]
    fn unchanged_files_are_no_change() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("arm.urdf");
        std::fs::write(&path, "<robot/>").unwrap();
        assert!(changed_sources(&[recorded(&path)]).is_empty());
    }

    #[test]
    fn an_edit_is_said_with_the_lengths() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("arm.urdf");
        std::fs::write(&path, "<robot/>").unwrap();
        let saved = recorded(&path);
        std::fs::write(&path, "<robot name=\"x\"/>").unwrap();
        let changes = changed_sources(std::slice::from_ref(&saved));
        assert_eq!(changes.len(), 1);
        let text = changes[0].to_string();
        assert!(
            text.contains("arm.urdf: changed since the save (its length was 8 bytes, now 17)"),
            "{text}"
        );
    }

    #[test]
    fn a_replacement_of_the_same_length_is_said_with_the_checksums() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("benchmark.csv");
        std::fs::write(&path, "a,1\n").unwrap();
        let saved = recorded(&path);
        std::fs::write(&path, "a,2\n").unwrap();
        let text = changed_sources(&[saved])[0].to_string();
        assert!(
            text.contains("same length, 4 bytes, but its CRC-32 was"),
            "{text}"
        );
    }

    #[test]
    fn a_deleted_file_is_gone() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("mesh.stl");
        std::fs::write(&path, "solid").unwrap();
        let saved = recorded(&path);
        std::fs::remove_file(&path).unwrap();
        let changes = changed_sources(&[saved]);
        assert_eq!(changes[0].now, None);
        let text = changes[0].to_string();
        assert!(
            text.contains("mesh.stl: gone since the save (5 bytes"),
            "{text}"
        );
    }

    #[test]
    fn a_file_read_now_and_not_then_is_unrecorded() {
        let dir = tempfile::tempdir().unwrap();
        let (old, new) = (dir.path().join("a.stl"), dir.path().join("b.stl"));
        std::fs::write(&old, "a").unwrap();
        std::fs::write(&new, "b").unwrap();
        let changes = unrecorded_sources(&[recorded(&old)], &[recorded(&old), recorded(&new)]);
        assert_eq!(changes.len(), 1);
        assert_eq!(changes[0].was, None);
        assert!(changes[0].file.ends_with("b.stl"));
        // A copy of a recorded file under another name is the same content.
        std::fs::write(&new, "a").unwrap();
        assert!(unrecorded_sources(&[recorded(&old)], &[recorded(&new)]).is_empty());
    }
}
