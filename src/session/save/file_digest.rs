//! What a file held, in two numbers: its length and its CRC-32 (issue 21, class 7). A save
//! records them for every file its world, teachers and benchmark were read from, so that a
//! resume can tell an edited or replaced URDF, mesh, benchmark or demonstration set from
//! the one the run learned on. CRC-32 detects edits and replacements, which is what
//! happens between a save and a resume; it is no defence against an adversary, who can
//! make another file of the same length and checksum on purpose.

use std::io::Read;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::input_file::{MAX_MESH_BYTES, open_regular};
use crate::session::save::checksum::Crc32;

/// A file's length and CRC-32.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct FileDigest {
    /// Its length in bytes.
    pub bytes: u64,
    /// The CRC-32 of its bytes.
    pub crc32: u32,
}

impl FileDigest {
    /// The digest of the file at `path`, read through: a regular file only (a FIFO put in
    /// a file's place never hangs a resume), no larger than the largest file the world
    /// reads (a mesh).
    pub fn of(path: &Path) -> std::io::Result<Self> {
        let mut file = open_regular(path, MAX_MESH_BYTES)?;
        let mut crc = Crc32::new();
        let mut bytes = 0u64;
        let mut buffer = vec![0u8; 64 << 10];
        loop {
            let read = file.read(&mut buffer)?;
            if read == 0 {
                break;
            }
            crc.update(&buffer[..read]);
            bytes += read as u64;
        }
        Ok(Self {
            bytes,
            crc32: crc.finalize(),
        })
    }
}

impl std::fmt::Display for FileDigest {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} bytes, CRC-32 {:08x}", self.bytes, self.crc32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_digest_is_the_length_and_the_crc32_of_the_bytes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("check.txt");
        std::fs::write(&path, b"123456789").unwrap();
        assert_eq!(
            FileDigest::of(&path).unwrap(),
            FileDigest {
                bytes: 9,
                crc32: 0xCBF4_3926
            }
        );
    }

    #[test]
    fn a_file_larger_than_the_buffer_is_read_through() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("large.bin");
        let bytes: Vec<u8> = (0..200_000u32).map(|i| (i % 251) as u8).collect();
        std::fs::write(&path, &bytes).unwrap();
        let digest = FileDigest::of(&path).unwrap();
        assert_eq!(digest.bytes, 200_000);
        assert_eq!(digest.crc32, crate::session::save::checksum::crc32(&bytes));
    }

    #[test]
    fn one_byte_edited_in_place_changes_the_digest() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("arm.urdf");
        std::fs::write(&path, b"<robot name=\"a\"/>").unwrap();
        let before = FileDigest::of(&path).unwrap();
        std::fs::write(&path, b"<robot name=\"b\"/>").unwrap();
        let after = FileDigest::of(&path).unwrap();
        assert_eq!(before.bytes, after.bytes);
        assert_ne!(before, after);
    }

    #[test]
    fn a_fifo_is_refused_without_waiting_for_a_writer() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("fifo");
        let made = std::process::Command::new("mkfifo")
            .arg(&path)
            .status()
            .unwrap();
        assert!(made.success());
        let message = FileDigest::of(&path).unwrap_err().to_string();
        assert!(message.contains("FIFO"), "{message}");
    }
}
