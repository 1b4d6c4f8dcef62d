//! One file a session's world, teachers or benchmark were read from, with what it held
//! when the session was built. A format-6 save's head lists them (`sources`); a resume
//! compares each with the file as it is now ([`crate::session::save::SourceChange`]).

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::session::save::file_digest::FileDigest;

/// A source file and its digest.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SourceDigest {
    /// The file, absolute.
    pub path: PathBuf,
    /// Its length in bytes.
    pub bytes: u64,
    /// The CRC-32 of its bytes.
    pub crc32: u32,
}

impl SourceDigest {
    /// The digest of the file at `path` as it is now (the path made absolute, so that it
    /// names the same file from any working folder).
    pub fn of(path: &Path) -> std::io::Result<Self> {
        let digest = FileDigest::of(path)?;
        Ok(Self {
            path: std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()),
            bytes: digest.bytes,
            crc32: digest.crc32,
        })
    }

    /// The length and checksum.
    pub fn digest(&self) -> FileDigest {
        FileDigest {
            bytes: self.bytes,
            crc32: self.crc32,
        }
    }
}
