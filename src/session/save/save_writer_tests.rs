//! Tests of `save_writer`.

use super::*;

#[test]
fn a_second_writer_of_the_same_save_is_refused_until_the_first_ends() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.save");
    let mut first = SaveWriter::open(&path).unwrap();
    first.write(b"one").unwrap();
    let refused = SaveWriter::open(&path).unwrap_err();
    assert!(
        matches!(
            refused,
            SaveError::Write {
                source: WriteError::Locked,
                ..
            }
        ),
        "{refused:?}"
    );
    first.write(b"two").unwrap();
    assert!(
        SaveWriter::open(&path).is_err(),
        "the new file is locked too"
    );
    drop(first);
    let mut second = SaveWriter::open(&path).unwrap();
    second.write(b"three").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"three");
}

#[test]
fn a_writer_that_finds_the_save_made_by_another_takes_its_lock_or_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.save");
    let mut late = SaveWriter::open(&path).unwrap();
    let mut early = SaveWriter::open(&path).unwrap();
    early.write(b"early").unwrap();
    assert!(late.write(b"late").is_err());
    assert_eq!(std::fs::read(&path).unwrap(), b"early");
}
