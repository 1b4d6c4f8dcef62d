//! Reading a file that should be a save: only a regular file is read (a FIFO would block
//! for ever, `/dev/zero` would exhaust memory), up to a size no save reaches, and its first
//! bytes must name a format version this build reads.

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

/// The bytes of a save file and its format version: a regular file of at most
/// [`MAX_SAVE_BYTES`], not empty, starting with a format version this build reads.
pub fn read_save_file(path: &Path) -> Result<(Vec<u8>, u32), SaveError> {
    let bytes = read_bytes(path)?;
    let version = format_version(&bytes, &path.display().to_string())?;
    Ok((bytes, version))
}

/// The bytes of a regular file of at most [`MAX_SAVE_BYTES`], not empty.
fn read_bytes(path: &Path) -> Result<Vec<u8>, SaveError> {
    let file = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|source| SaveError::Read {
        file: file.clone(),
        source,
    })?;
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
    let bytes = std::fs::read(path).map_err(|source| SaveError::Read {
        file: file.clone(),
        source,
    })?;
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Err(SaveError::Empty { file });
    }
    Ok(bytes)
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
