//! The checksum of a save's header and body: CRC-32 (IEEE), the only crc32fast user.
//! CRC-32 catches every single-bit flip and every burst of up to 32 bits, which is what a
//! damaged disk block or a stray edit produces; it runs at several GB/s, so checking a
//! 60 MB body costs a few milliseconds.

/// The CRC-32 of `bytes`.
pub fn crc32(bytes: &[u8]) -> u32 {
    crc32fast::hash(bytes)
}

/// A CRC-32 over bytes given in parts.
#[derive(Default)]
pub struct Crc32(crc32fast::Hasher);

impl Crc32 {
    /// Nothing yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds `bytes`.
    pub fn update(&mut self, bytes: &[u8]) {
        self.0.update(bytes);
    }

    /// The CRC-32 of everything added.
    pub fn finalize(self) -> u32 {
        self.0.finalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_checksum_is_the_standard_crc32() {
        // The check value of CRC-32/ISO-HDLC.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    }

    #[test]
    fn the_checksum_in_parts_is_the_checksum_of_the_whole() {
        let mut crc = Crc32::new();
        crc.update(b"1234");
        crc.update(b"56789");
        assert_eq!(crc.finalize(), crc32(b"123456789"));
    }

    #[test]
    fn any_single_bit_flip_changes_the_checksum() {
        let bytes: Vec<u8> = (0..200u8).collect();
        let reference = crc32(&bytes);
        for bit in 0..bytes.len() * 8 {
            let mut flipped = bytes.clone();
            flipped[bit / 8] ^= 1 << (bit % 8);
            assert_ne!(crc32(&flipped), reference, "bit {bit}");
        }
    }
}
