//! A whole format-6 save written as it is encoded: the head, a frame kept in place, the
//! base segment's payload streamed through a [`PayloadWriter`], then the frame, now that
//! the payload's length and checksum are known. A file or a buffer alike: the save's
//! writer streams into a temporary file beside the save, tools and tests into memory.

use std::io::{Seek, SeekFrom, Write};
use std::path::Path;

use crate::session::save::body_error::BodyError;
use crate::session::save::payload_writer::PayloadWriter;
use crate::session::save::postcard_body::{SegmentParts, encode_segment_into};
use crate::session::save::save_error::SaveError;
use crate::session::save::segment_frame::{FRAME_BYTES, frame_of};
use crate::session::save::write_error::WriteError;

/// Writes the head's bytes and the base `segment` into `out`, from where it stands, and
/// gives `out` back with the bytes written. `file` names the save in errors and `into`
/// what was written (the temporary file).
pub fn write_whole<W: Write + Seek>(
    head: &[u8],
    segment: &SegmentParts<'_>,
    mut out: W,
    file: &str,
    into: &Path,
) -> Result<(W, u64), SaveError> {
    let io_error = |source: std::io::Error| SaveError::Write {
        file: file.to_string(),
        source: WriteError::io("write", into)(source),
    };
    let start = out.stream_position().map_err(io_error)?;
    out.write_all(head)
        .and_then(|()| out.write_all(&[0; FRAME_BYTES]))
        .map_err(io_error)?;
    let mut payload = PayloadWriter::new(out);
    if let Err(error) = encode_segment_into(segment, &mut payload) {
        return Err(match payload.take_error() {
            Some(source) => io_error(source),
            None => encode_error(file, &error),
        });
    }
    let (mut out, written) = payload.finish().map_err(io_error)?;
    let frame_at = start + head.len() as u64;
    out.seek(SeekFrom::Start(frame_at))
        .and_then(|_| out.write_all(&frame_of(written.length, written.crc)))
        .and_then(|()| out.seek(SeekFrom::End(0)))
        .map_err(io_error)?;
    Ok((out, head.len() as u64 + FRAME_BYTES as u64 + written.length))
}

fn encode_error(file: &str, error: &BodyError) -> SaveError {
    SaveError::Encode {
        file: file.to_string(),
        reason: error.to_string(),
    }
}
