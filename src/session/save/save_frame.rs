//! The layout of a format-3 save: the RON header, a separator line carrying the header's
//! own checksum, then the binary body.
//!
//! ```text
//! (
//!     format_version: 3,
//!     ...
//!     body_bytes: 56612345,
//!     body_crc32: 2840578345,
//! )
//! // sgim save body follows: postcard, header crc32 0x1a2b3c4d
//! <body_bytes bytes of postcard>
//! ```
//!
//! The header checksum covers every byte before the separator line, the body checksum
//! every byte after it, and the separator line is parsed exactly, so a bit flipped
//! anywhere is refused. RON writes newlines inside strings as `\n`, so the separator is
//! the first line that starts with `//`.
//!
//! Format 6 has the same head and separator line (saying `segments follow`), then its
//! segments (`segment_frame`) in place of one body; its head holds what does not change
//! between full writes.

use crate::session::save::checksum::crc32;
use crate::session::save::save_error::SaveError;
use crate::session::save::save_header::SaveHeader;

/// The start of the separator line of formats 3 to 5.
const SEPARATOR: &str = "// sgim save body follows: postcard, header crc32 0x";
/// The start of the separator line of format 6, whose segments follow.
pub const SEGMENTS_SEPARATOR: &str = "// sgim save segments follow: postcard, header crc32 0x";
/// Hexadecimal digits of a CRC-32.
const CRC_DIGITS: usize = 8;

/// A head's RON text and the separator line `separator` carrying its checksum.
pub fn head_with_separator<T: serde::Serialize>(
    head: &T,
    separator: &str,
    file: &str,
) -> Result<Vec<u8>, SaveError> {
    let mut text =
        ron::ser::to_string_pretty(head, ron::ser::PrettyConfig::default()).map_err(|error| {
            SaveError::Encode {
                file: file.to_string(),
                reason: error.to_string(),
            }
        })?;
    text.push('\n');
    let line = format!("{separator}{:08x}\n", crc32(text.as_bytes()));
    text.push_str(&line);
    Ok(text.into_bytes())
}

/// Splits a format-3 save into its checked header and its body, whose length and checksum
/// match the header's.
pub fn unframe<'a>(bytes: &'a [u8], file: &str) -> Result<(SaveHeader, &'a [u8]), SaveError> {
    let damaged = |reason: String| SaveError::Damaged {
        file: file.to_string(),
        reason,
    };
    let (header, body): (SaveHeader, _) = split_head(bytes, SEPARATOR, file)?;
    let length = body.len() as u64;
    if length < header.body_bytes {
        return Err(damaged(format!(
            "truncated: the body has {length} of its {} bytes",
            header.body_bytes
        )));
    }
    if length > header.body_bytes {
        return Err(damaged(format!(
            "the body has {length} bytes, the header says {}",
            header.body_bytes
        )));
    }
    let body_crc = crc32(body);
    if body_crc != header.body_crc32 {
        return Err(damaged(format!(
            "the body's checksum is {body_crc}, the header says {}: the body was changed or damaged",
            header.body_crc32
        )));
    }
    Ok((header, body))
}

/// Splits a save at its separator line `separator`: the head, parsed and checked against
/// the checksum the line carries, and the bytes after the line.
pub fn split_head<'a, T: serde::de::DeserializeOwned>(
    bytes: &'a [u8],
    separator: &str,
    file: &str,
) -> Result<(T, &'a [u8]), SaveError> {
    let damaged = |reason: String| SaveError::Damaged {
        file: file.to_string(),
        reason,
    };
    let marker = format!("\n{separator}");
    let at = find(bytes, marker.as_bytes()).ok_or_else(|| {
        damaged(format!(
            "no body separator line (`{}`): truncated in its header",
            separator.split(':').next().unwrap_or(separator)
        ))
    })?;
    let header_bytes = &bytes[..at + 1];
    let after = &bytes[at + marker.len()..];
    let written_crc = after
        .get(..CRC_DIGITS + 1)
        .filter(|line| line[CRC_DIGITS] == b'\n')
        .and_then(|line| std::str::from_utf8(&line[..CRC_DIGITS]).ok())
        // Lower case only, as written: `A` and `a` would read the same, and a flipped
        // case bit must not pass.
        .filter(|digits| {
            digits
                .bytes()
                .all(|b| matches!(b, b'0'..=b'9' | b'a'..=b'f'))
        })
        .and_then(|digits| u32::from_str_radix(digits, 16).ok())
        .ok_or_else(|| damaged("the separator line is damaged".to_string()))?;
    let rest = &after[CRC_DIGITS + 1..];
    let text = std::str::from_utf8(header_bytes)
        .map_err(|_| damaged("the header is not text".to_string()))?;
    let head: T = ron::from_str(text).map_err(|error| SaveError::BadHeader {
        file: file.to_string(),
        line: error.span.start.line,
        column: error.span.start.col,
        message: error.code.to_string(),
    })?;
    let header_crc = crc32(header_bytes);
    if header_crc != written_crc {
        return Err(damaged(format!(
            "the header's checksum is {header_crc:08x}, the separator line says {written_crc:08x}: the header was changed or damaged"
        )));
    }
    Ok((head, rest))
}

/// The first position of `needle` in `haystack`.
fn find(haystack: &[u8], needle: &[u8]) -> Option<usize> {
    haystack
        .windows(needle.len())
        .position(|window| window == needle)
}
