//! The writer a whole save's base segment is streamed through on its way into the file:
//! it gathers the payload in chunks, checksums and counts each chunk as it passes it on,
//! and keeps the first error of the file. Before (issue 20), a whole save was encoded into
//! one buffer the size of the save, so a branch of a million-episode save held the state
//! and a gigabyte of bytes at once (3.72 GB peak).
//!
//! Postcard flushes its writer after every value it writes (each episode), so this one's
//! `flush` does nothing: a file write per episode would cost a system call each.
//! [`PayloadWriter::finish`] passes on the rest.

use std::io::{self, Write};

use crate::session::save::checksum::Crc32;

/// Bytes gathered before a chunk is checksummed and passed on: writes and checksum
/// updates stay few, and the chunk small beside any state worth streaming.
const CHUNK_BYTES: usize = 1 << 20;

/// A payload on its way into `out`.
pub struct PayloadWriter<W> {
    out: W,
    chunk: Vec<u8>,
    crc: Crc32,
    length: u64,
    /// The first error of `out`: postcard turns it into its own error, which says nothing
    /// of the cause (a full disk, say), so it is kept here for the message.
    error: Option<io::Error>,
}

/// What a finished payload was: its length and checksum, for its frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WrittenPayload {
    /// Bytes.
    pub length: u64,
    /// CRC-32 of them.
    pub crc: u32,
}

impl<W: Write> PayloadWriter<W> {
    /// A payload to be written into `out`.
    pub fn new(out: W) -> Self {
        Self {
            out,
            chunk: Vec::with_capacity(CHUNK_BYTES),
            crc: Crc32::new(),
            length: 0,
            error: None,
        }
    }

    /// Passes on the rest and gives `out` back with what the payload was, or the first
    /// error of `out`.
    pub fn finish(mut self) -> io::Result<(W, WrittenPayload)> {
        if let Some(error) = self.error.take() {
            return Err(error);
        }
        self.pass_on()?;
        let written = WrittenPayload {
            length: self.length,
            crc: self.crc.finalize(),
        };
        Ok((self.out, written))
    }

    /// The first error of `out`, if there was one: what a failed encode really failed on.
    pub fn take_error(&mut self) -> Option<io::Error> {
        self.error.take()
    }

    fn pass_on(&mut self) -> io::Result<()> {
        self.crc.update(&self.chunk);
        self.length += self.chunk.len() as u64;
        let result = self.out.write_all(&self.chunk);
        self.chunk.clear();
        result
    }
}

impl<W: Write> Write for PayloadWriter<W> {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        if let Some(error) = &self.error {
            return Err(io::Error::from(error.kind()));
        }
        self.chunk.extend_from_slice(bytes);
        if self.chunk.len() >= CHUNK_BYTES
            && let Err(error) = self.pass_on()
        {
            let kind = error.kind();
            self.error = Some(error);
            return Err(io::Error::from(kind));
        }
        Ok(bytes.len())
    }

    /// Nothing: see the module's note.
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::save::checksum::crc32;

    #[test]
    fn the_bytes_come_out_whole_in_order_with_their_length_and_checksum() {
        let bytes: Vec<u8> = (0..3 * CHUNK_BYTES + 17).map(|i| (i % 251) as u8).collect();
        let mut writer = PayloadWriter::new(Vec::new());
        for piece in bytes.chunks(7) {
            writer.write_all(piece).unwrap();
            writer.flush().unwrap();
        }
        let (out, written) = writer.finish().unwrap();
        assert_eq!(out, bytes);
        assert_eq!(written.length, bytes.len() as u64);
        assert_eq!(written.crc, crc32(&bytes));
    }

    /// A file that takes `room` bytes, then refuses as a full disk does.
    #[derive(Debug)]
    struct Full {
        room: usize,
    }

    impl Write for Full {
        fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
            if bytes.len() > self.room {
                return Err(io::Error::from_raw_os_error(28));
            }
            self.room -= bytes.len();
            Ok(bytes.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn the_first_error_of_the_file_is_kept_for_the_message() {
        let mut writer = PayloadWriter::new(Full { room: 10 });
        let refused = writer.write_all(&vec![1u8; CHUNK_BYTES]).unwrap_err();
        assert_eq!(refused.kind(), io::ErrorKind::StorageFull);
        assert!(writer.write_all(b"more").is_err(), "it stays refused");
        let kept = writer.take_error().unwrap();
        assert_eq!(kept.raw_os_error(), Some(28), "{kept}");
        let mut small = PayloadWriter::new(Full { room: 10 });
        small.write_all(&[2u8; 11]).unwrap();
        assert_eq!(small.finish().unwrap_err().raw_os_error(), Some(28));
    }
}
