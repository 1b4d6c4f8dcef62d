//! Reading the files a user hands us (scenarios, URDFs, meshes, benchmarks, operator
//! scripts): regular files only, and no larger than a cap, so that a FIFO never hangs a
//! command and `/dev/zero` never fills the memory.

use std::fs::File;
use std::io::{Error, ErrorKind, Read};
use std::path::Path;

/// The largest text file read (scenarios, URDFs, benchmarks, scripts): 64 MiB, far above
/// any real one.
pub const MAX_TEXT_BYTES: u64 = 64 << 20;
/// The largest mesh file read: 64 MiB, a binary STL of 1.4 million triangles (a robot's
/// collision meshes have hundreds to thousands). Reading one takes about 4 s on the 2-core
/// machine; at the 256 MiB this was, a mesh of points on a sphere took 18 s and 1.6 GB
/// (issue 21).
pub const MAX_MESH_BYTES: u64 = 64 << 20;

/// Opens `path` for reading if it is a regular file of at most `cap` bytes; the error
/// says what it is instead.
pub fn open_regular(path: &Path, cap: u64) -> std::io::Result<File> {
    // Looked at before opening: opening a FIFO for reading waits for a writer.
    check_regular(&std::fs::metadata(path)?, cap)?;
    let file = File::open(path)?;
    check_regular(&file.metadata()?, cap)?;
    Ok(file)
}

/// What a path that is not a regular file is instead (`None` for a regular file): the one
/// description every reader of user files gives, saves included.
pub fn not_regular(metadata: &std::fs::Metadata) -> Option<&'static str> {
    use std::os::unix::fs::FileTypeExt;
    let kind = metadata.file_type();
    if kind.is_file() {
        None
    } else if kind.is_dir() {
        Some("a folder")
    } else if kind.is_fifo() {
        Some("a FIFO")
    } else if kind.is_char_device() || kind.is_block_device() {
        Some("a device")
    } else {
        Some("not a regular file")
    }
}

fn check_regular(metadata: &std::fs::Metadata, cap: u64) -> std::io::Result<()> {
    match not_regular(metadata) {
        None => {}
        Some("a folder") => {
            return Err(Error::new(
                ErrorKind::InvalidInput,
                "it is a folder, not a file",
            ));
        }
        Some(kind) => {
            return Err(Error::new(
                ErrorKind::InvalidInput,
                format!("it is not a regular file ({kind})"),
            ));
        }
    }
    if metadata.len() > cap {
        return Err(too_large(cap));
    }
    Ok(())
}

/// The text of `path` if it is a regular UTF-8 file of at most `cap` bytes.
pub fn read_text(path: &Path, cap: u64) -> std::io::Result<String> {
    let file = open_regular(path, cap)?;
    let mut text = String::new();
    // A file that grows while it is read stops at the cap too.
    file.take(cap + 1).read_to_string(&mut text)?;
    if text.len() as u64 > cap {
        return Err(too_large(cap));
    }
    Ok(text)
}

fn too_large(cap: u64) -> Error {
    Error::new(
        ErrorKind::InvalidInput,
        format!("it is larger than {} MiB, the most read", cap >> 20),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folders_special_files_and_large_files_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let error = read_text(dir.path(), MAX_TEXT_BYTES).unwrap_err();
        assert_eq!(error.to_string(), "it is a folder, not a file");
        let error = read_text(Path::new("/dev/zero"), MAX_TEXT_BYTES).unwrap_err();
        assert!(error.to_string().contains("not a regular file"), "{error}");
        let big = dir.path().join("big.ron");
        std::fs::write(&big, vec![b' '; 2048]).unwrap();
        let error = read_text(&big, 1024).unwrap_err();
        assert!(error.to_string().contains("larger than"), "{error}");
        assert_eq!(read_text(&big, 4096).unwrap().len(), 2048);
        // A FIFO is refused without waiting for a writer.
        let fifo = dir.path().join("fifo");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|s| s.success()) {
            let error = read_text(&fifo, MAX_TEXT_BYTES).unwrap_err();
            assert!(error.to_string().contains("not a regular file"), "{error}");
        }
    }
}
