//! Reading a file that should be a save: only a regular file is read (a FIFO would block
//! for ever, `/dev/zero` would exhaust memory), up to a size no save reaches, and its first
//! bytes must name a format version this build reads.

use std::fs::File;
use std::io::{BufReader, Read, Seek, SeekFrom};
use std::path::Path;

use crate::input_file::not_regular;
use crate::session::save::encoded_save::SAVE_FORMAT_VERSION;
use crate::session::save::legacy_save::LEGACY_FORMAT_VERSION;
use crate::session::save::save_error::SaveError;

/// How far into the file the format version must appear.
const HEADER_WINDOW: usize = 256;
/// The largest file read as a save: far above any real one (about 25 MB per 25,000
/// episodes), far below what would exhaust memory.
const MAX_SAVE_BYTES: u64 = 8 << 30;
/// The read buffer of a save: large reads, and one payload at a time besides it.
const READ_BUFFER: usize = 1 << 20;

/// A save file opened for reading: a regular file of at most [`MAX_SAVE_BYTES`], not
/// empty, whose first bytes name a format version this build reads. Format 6 is read from
/// it segment by segment; the older formats, whole.
pub struct OpenedSave {
    /// The file, at its first byte.
    pub reader: BufReader<File>,
    /// Its length, bytes.
    pub length: u64,
    /// Its format version.
    pub version: u32,
}

impl OpenedSave {
    /// The whole file's bytes (formats 2 to 5, one body each).
    pub fn into_bytes(mut self, path: &Path) -> Result<Vec<u8>, SaveError> {
        let mut bytes = Vec::with_capacity(usize::try_from(self.length).unwrap_or(0));
        self.reader
            .read_to_end(&mut bytes)
            .map_err(|source| SaveError::Read {
                file: path.display().to_string(),
                source,
            })?;
        Ok(bytes)
    }
}

/// Opens a save file (see [`OpenedSave`]).
pub fn open_save_file(path: &Path) -> Result<OpenedSave, SaveError> {
    let file = path.display().to_string();
    let read_error = |source| SaveError::Read {
        file: file.clone(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(read_error)?;
    if let Some(kind) = not_regular(&meta) {
        return Err(SaveError::NotAFile { file, kind });
    }
    if meta.len() > MAX_SAVE_BYTES {
        return Err(SaveError::TooLarge {
            file,
            bytes: meta.len(),
            limit: MAX_SAVE_BYTES,
        });
    }
    let mut opened = File::open(path).map_err(read_error)?;
    let mut start = Vec::with_capacity(HEADER_WINDOW);
    (&mut opened)
        .take(HEADER_WINDOW as u64)
        .read_to_end(&mut start)
        .map_err(read_error)?;
    if start.iter().all(u8::is_ascii_whitespace) && meta.len() <= HEADER_WINDOW as u64 {
        return Err(SaveError::Empty { file });
    }
    let version = format_version(&start, &file)?;
    opened.seek(SeekFrom::Start(0)).map_err(read_error)?;
    Ok(OpenedSave {
        reader: BufReader::with_capacity(READ_BUFFER, opened),
        length: meta.len(),
        version,
    })
}

/// The format version of a save's first bytes: one this build reads, or why not.
fn format_version(bytes: &[u8], file: &str) -> Result<u32, SaveError> {
    let start = String::from_utf8_lossy(&bytes[..bytes.len().min(HEADER_WINDOW)]);
    let version = header_version(&start).ok_or_else(|| SaveError::NotASave {
        file: file.to_string(),
        reason: "it does not start with `(format_version: N`".to_string(),
    })?;
    if version > SAVE_FORMAT_VERSION {
        return Err(SaveError::NewerVersion {
            file: file.to_string(),
            found: version,
            supported: SAVE_FORMAT_VERSION,
        });
    }
    if version < LEGACY_FORMAT_VERSION {
        return Err(SaveError::OlderVersion {
            file: file.to_string(),
            found: version,
            oldest: LEGACY_FORMAT_VERSION,
            supported: SAVE_FORMAT_VERSION,
        });
    }
    Ok(version)
}

/// The format version written at the very start of a save, if the text starts like one.
fn header_version(text: &str) -> Option<u32> {
    let start: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    let rest = start.strip_prefix("(format_version:")?;
    let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
    digits.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_version_is_read_from_the_first_bytes_only() {
        assert_eq!(header_version("(format_version:1,scenario:()"), Some(1));
        assert_eq!(header_version("(\n  format_version: 12,\n"), Some(12));
        assert_eq!(header_version("(name: \"quick\")"), None);
        assert_eq!(header_version("garbage"), None);
    }
}
