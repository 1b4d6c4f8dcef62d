//! The segments of a format-6 save, after its RON head: each a fixed frame (magic, length,
//! the payload's checksum, the frame's own checksum) and its postcard payload. The first
//! segment is the base (the whole state at the last full write); each autosave after it
//! appends one segment with what changed (issue 20).
//!
//! ```text
//! "SGS6" | payload length: u64 LE | payload crc32: u32 LE | crc32 of the 16 bytes before: u32 LE
//! <payload>
//! ```
//!
//! A process killed while appending leaves a prefix of its segment at the end of the
//! file: the reader stops before it and says so ([`TornTail`]), so the save is the state
//! of its last complete segment. Anything else is refused: a frame whose own checksum
//! fails (a flipped length cannot pass for a cut), a payload whose checksum fails, a base
//! cut short, any byte after the frames that is not the start of a cut one.

use crate::session::save::checksum::{Crc32, crc32};

/// The first bytes of every frame.
pub const MAGIC: &[u8; 4] = b"SGS6";
/// Bytes of a frame before its payload.
pub const FRAME_BYTES: usize = 20;

/// The frame of `payload`, to be written before it.
pub fn frame(payload: &[u8]) -> [u8; FRAME_BYTES] {
    frame_of(payload.len() as u64, crc32(payload))
}

/// The frame of a payload of `length` bytes whose CRC-32 is `crc`: for a payload streamed
/// into its file, whose frame is written last, in the place kept for it.
pub fn frame_of(length: u64, crc: u32) -> [u8; FRAME_BYTES] {
    let mut frame = [0u8; FRAME_BYTES];
    frame[..4].copy_from_slice(MAGIC);
    frame[4..12].copy_from_slice(&length.to_le_bytes());
    frame[12..16].copy_from_slice(&crc.to_le_bytes());
    let mut own = Crc32::new();
    own.update(&frame[..16]);
    frame[16..].copy_from_slice(&own.finalize().to_le_bytes());
    frame
}

/// The end of a save cut inside its last segment: an append that did not finish.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct TornTail {
    /// The segment that was cut (0-based; the base is 0).
    pub segment: usize,
    /// Where it starts in the file's segments, bytes.
    pub offset: usize,
    /// Bytes of it that are there.
    pub present: usize,
    /// Bytes it would have (frame and payload), when its frame is whole.
    pub expected: Option<usize>,
}

impl std::fmt::Display for TornTail {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "its last segment ({}) is cut, {} ",
            self.segment, self.present
        )?;
        match self.expected {
            Some(expected) => write!(f, "of its {expected} bytes there")?,
            None => write!(f, "bytes of its frame there")?,
        }
        write!(f, " (an autosave interrupted)")
    }
}

/// The segments of a save read one at a time from the bytes after its head, so that a
/// load holds one payload at a time rather than the whole file (a million-episode save is
/// a gigabyte: read whole, it was on top of the state decoded from it, issue 20).
pub struct SegmentReader<R> {
    source: R,
    /// Bytes after the head not read yet (a payload longer than this is cut, never
    /// allocated).
    remaining: u64,
    /// Where the next segment starts, bytes after the head.
    at: usize,
    /// Segments read whole.
    read: usize,
    /// The cut segment the reader stopped at, if it did.
    torn: Option<TornTail>,
}

impl<R: std::io::Read> SegmentReader<R> {
    /// A reader of the `length` bytes of `source` after a format-6 head.
    pub fn new(source: R, length: u64) -> Self {
        Self {
            source,
            remaining: length,
            at: 0,
            read: 0,
            torn: None,
        }
    }

    /// The next whole segment's payload, its checksum checked; `None` at the end, or at a
    /// cut last segment ([`SegmentReader::torn`]). A cut base is an error (there is no
    /// state before it), and so is any byte after the frames that is not the start of one.
    pub fn next_payload(&mut self) -> Result<Option<Vec<u8>>, String> {
        if self.torn.is_some() || self.remaining == 0 {
            return if self.read == 0 {
                Err("no segment follows the head: truncated".to_string())
            } else {
                Ok(None)
            };
        }
        let segment = self.read;
        let mut frame = [0u8; FRAME_BYTES];
        let present = self.fill(&mut frame)?;
        if present < FRAME_BYTES {
            if !MAGIC.starts_with(&frame[..present.min(4)]) {
                return Err(format!("segment {segment}: not a segment frame"));
            }
            return self.cut(present, None);
        }
        let (head, own) = frame.split_at(16);
        if &head[..4] != MAGIC {
            return Err(format!("segment {segment}: not a segment frame"));
        }
        if crc32(head) != le_u32(own) {
            return Err(format!(
                "segment {segment}: its frame's checksum fails (the frame was changed or damaged)"
            ));
        }
        let length = le_u64(&head[4..12]);
        let payload_crc = le_u32(&head[12..16]);
        if length > self.remaining {
            let expected = usize::try_from(length)
                .ok()
                .and_then(|l| l.checked_add(FRAME_BYTES));
            return self.cut(FRAME_BYTES + self.remaining as usize, expected);
        }
        // At most the file's own length, which the loader bounds.
        let mut payload = vec![0u8; length as usize];
        if self.fill(&mut payload)? < payload.len() {
            return Err(format!(
                "segment {segment}: the file ended while it was read"
            ));
        }
        let found = crc32(&payload);
        if found != payload_crc {
            return Err(format!(
                "segment {segment}: its checksum is {found:08x}, its frame says {payload_crc:08x} (the segment was changed or damaged)"
            ));
        }
        self.read += 1;
        self.at += FRAME_BYTES + payload.len();
        Ok(Some(payload))
    }

    /// The cut segment the reader stopped at, once [`SegmentReader::next_payload`] gave
    /// `None`.
    pub fn torn(&self) -> Option<&TornTail> {
        self.torn.as_ref()
    }

    /// Reads into `buffer` as far as the bytes go (no further than `remaining`); the count
    /// read.
    fn fill(&mut self, buffer: &mut [u8]) -> Result<usize, String> {
        let wanted = buffer
            .len()
            .min(usize::try_from(self.remaining).unwrap_or(usize::MAX));
        let mut filled = 0;
        while filled < wanted {
            match self.source.read(&mut buffer[filled..wanted]) {
                Ok(0) => break,
                Ok(n) => filled += n,
                Err(error) if error.kind() == std::io::ErrorKind::Interrupted => {}
                Err(error) => return Err(format!("segment {}: {error}", self.read)),
            }
        }
        self.remaining -= filled as u64;
        Ok(filled)
    }

    /// The segment being read is cut, `present` of its bytes there: the end of an
    /// interrupted append, unless it is the base.
    fn cut(&mut self, present: usize, expected: Option<usize>) -> Result<Option<Vec<u8>>, String> {
        if self.read == 0 {
            return Err(format!(
                "truncated: the base segment has {present} of its {} bytes",
                expected.map_or_else(|| "(unknown)".to_string(), |e| e.to_string())
            ));
        }
        self.torn = Some(TornTail {
            segment: self.read,
            offset: self.at,
            present,
            expected,
        });
        Ok(None)
    }
}

/// The little-endian number in the first 4 bytes of `bytes`.
fn le_u32(bytes: &[u8]) -> u32 {
    let mut number = [0; 4];
    number.copy_from_slice(&bytes[..4]);
    u32::from_le_bytes(number)
}

/// The little-endian number in the first 8 bytes of `bytes`.
fn le_u64(bytes: &[u8]) -> u64 {
    let mut number = [0; 8];
    number.copy_from_slice(&bytes[..8]);
    u64::from_le_bytes(number)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every whole payload of `bytes` and the cut segment after them, or the first error.
    fn segments(bytes: &[u8]) -> Result<(Vec<Vec<u8>>, Option<TornTail>), String> {
        let mut reader = SegmentReader::new(bytes, bytes.len() as u64);
        let mut payloads = Vec::new();
        while let Some(payload) = reader.next_payload()? {
            payloads.push(payload);
        }
        Ok((payloads, reader.torn().cloned()))
    }

    fn file(payloads: &[&[u8]]) -> Vec<u8> {
        let mut bytes = Vec::new();
        for payload in payloads {
            bytes.extend_from_slice(&frame(payload));
            bytes.extend_from_slice(payload);
        }
        bytes
    }

    #[test]
    fn whole_segments_read_back_in_order() {
        let bytes = file(&[b"base", b"", b"third"]);
        let (payloads, torn) = segments(&bytes).unwrap();
        assert_eq!(payloads, vec![b"base".to_vec(), vec![], b"third".to_vec()]);
        assert_eq!(torn, None);
    }

    #[test]
    fn a_cut_at_every_byte_of_the_last_segment_is_a_torn_tail_and_of_the_base_an_error() {
        let bytes = file(&[b"base payload", b"the appended one"]);
        let base_end = FRAME_BYTES + 12;
        for cut in base_end + 1..bytes.len() {
            let (payloads, torn) = segments(&bytes[..cut]).unwrap();
            assert_eq!(payloads, vec![b"base payload".to_vec()], "cut at {cut}");
            let torn = torn.unwrap();
            assert_eq!((torn.segment, torn.offset), (1, base_end));
            assert_eq!(torn.present, cut - base_end);
        }
        for cut in 0..base_end {
            assert!(segments(&bytes[..cut]).is_err(), "cut at {cut}");
        }
    }

    #[test]
    fn every_flipped_bit_is_refused() {
        let bytes = file(&[b"base payload", b"the appended one"]);
        for bit in 0..bytes.len() * 8 {
            let mut flipped = bytes.clone();
            flipped[bit / 8] ^= 1 << (bit % 8);
            assert!(segments(&flipped).is_err(), "bit {bit} accepted");
        }
    }
}
