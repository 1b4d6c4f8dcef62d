//! Saves that must be refused, each a fixture in `tests/fixtures/saves/` with its expected
//! message: format 2 (all RON, still read) and format 3 (RON header, postcard body) damaged
//! in every way a disk or a hand edit damages it. A refusal exits non-zero, names the file,
//! says the problem and leaves the file as it was.
//!
//! The format-3 fixtures are made by `regenerate_the_format_3_fixtures` (ignored; run it
//! with `cargo test --release --test broken_saves -- --ignored` after a format change).

use crate::common;

use common::{assert_refused, reframe, save_parts, sgim};

use std::path::{Path, PathBuf};

use sgim::session::{SaveError, inspect, load};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/saves")
        .join(name)
}

// ---- Either format -------------------------------------------------------------------------

#[test]
fn an_empty_save_is_refused() {
    assert_refused(&fixture("empty.ron"), &["the save is empty"]);
}

#[test]
fn garbage_is_refused_as_not_a_save() {
    assert_refused(&fixture("garbage.ron"), &["not a sgim save"]);
}

#[test]
fn a_ron_file_that_is_not_a_save_is_refused() {
    assert_refused(
        &fixture("not_a_save.ron"),
        &["not a sgim save", "format_version"],
    );
}

#[test]
fn a_save_of_a_newer_format_is_refused() {
    assert_refused(
        &fixture("newer_version.ron"),
        &["format version 99", "newer than this sgim reads (up to 6)"],
    );
}

#[test]
fn a_save_of_an_older_format_is_refused() {
    assert_refused(
        &fixture("older_version.ron"),
        &["format version 1", "older than this sgim reads (2 to 6)"],
    );
}

#[test]
fn a_folder_or_a_missing_file_is_refused_as_unreadable() {
    let dir = tempfile::tempdir().unwrap();
    assert_refused(
        dir.path(),
        &["cannot read the save: it is a folder, not a save file"],
    );
    let output = sgim(&["inspect", "tests/fixtures/saves/no_such_save.ron"]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert_eq!(
        message.trim_end(),
        "sgim: tests/fixtures/saves/no_such_save.ron: cannot read the save: No such file or directory (os error 2)",
        "the cause said once"
    );
}

#[test]
fn a_device_is_refused_without_being_read() {
    // Reading /dev/zero to its end would exhaust memory.
    let output = sgim(&["inspect", "/dev/zero"]);
    assert!(!output.status.success());
    assert_eq!(
        String::from_utf8_lossy(&output.stderr).trim_end(),
        "sgim: /dev/zero: cannot read the save: it is a device, not a save file"
    );
}

// ---- Format 2 (all RON) ------------------------------------------------------------------

#[test]
fn a_truncated_format_2_save_is_refused_with_its_position() {
    assert_refused(
        &fixture("truncated.ron"),
        &["truncated or corrupt", "truncated.ron:1:"],
    );
}

#[test]
fn a_format_2_save_with_the_header_but_another_body_is_refused_as_corrupt() {
    assert_refused(&fixture("corrupt_body.ron"), &["truncated or corrupt"]);
}

#[test]
fn a_format_2_save_whose_urdf_is_missing_is_refused_naming_the_urdf() {
    let file = fixture("missing_urdf.ron");
    let before = std::fs::read(&file).unwrap();
    let output = sgim(&[
        "resume",
        file.to_str().unwrap(),
        "--out",
        "/nonexistent-never-written",
    ]);
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains("missing_urdf.ron"), "{message}");
    assert!(
        message.contains("/nonexistent/sgim/arm.urdf: cannot read the URDF"),
        "{message}"
    );
    assert_eq!(std::fs::read(&file).unwrap(), before);
}

#[test]
fn inspect_summarises_a_format_2_save_without_resuming_it() {
    let output = sgim(&["inspect", fixture("valid.ron").to_str().unwrap()]);
    assert!(output.status.success());
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains("(format 2): scenario quick (sgim-pb), seed 7"),
        "{text}"
    );
    assert!(text.contains("episodes: 20 of a budget of 20"), "{text}");
    assert!(text.contains("last errors: global"), "{text}");
    assert!(text.contains("strategies: "), "{text}");
}

// ---- Format 3 (RON header, postcard body) --------------------------------------------------

#[test]
fn inspect_summarises_a_format_3_save() {
    let output = sgim(&["inspect", fixture("valid.save").to_str().unwrap()]);
    assert!(output.status.success());
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains("(format 3): scenario quick (sgim-pb), seed 7"),
        "{text}"
    );
    assert!(text.contains("episodes: 20 of a budget of 20"), "{text}");
    assert!(text.contains("run folder: /tmp/fx"), "{text}");
}

#[test]
fn a_format_3_save_cut_in_its_body_is_refused_as_truncated() {
    assert_refused(
        &fixture("truncated_body.save"),
        &["the save is damaged: truncated: the body has"],
    );
}

#[test]
fn a_format_3_save_cut_in_its_header_is_refused() {
    assert_refused(
        &fixture("truncated_header.save"),
        &["the save is damaged: no body separator line"],
    );
}

#[test]
fn a_bit_flipped_in_the_body_is_refused_by_the_body_checksum() {
    assert_refused(
        &fixture("flipped_body_bit.save"),
        &["the save is damaged: the body's checksum is"],
    );
}

#[test]
fn a_bit_flipped_in_the_header_is_refused_by_the_header_checksum() {
    // The flip turns `seed: 7` into `seed: 6`: still a valid header.
    assert_refused(
        &fixture("flipped_header_bit.save"),
        &["the save is damaged: the header's checksum is"],
    );
}

#[test]
fn a_body_longer_than_the_header_says_is_refused() {
    assert_refused(
        &fixture("wrong_length.save"),
        &["the save is damaged: the body has", "the header says"],
    );
}

#[test]
fn an_unknown_key_in_the_header_is_refused_with_its_position() {
    assert_refused(
        &fixture("unknown_key.save"),
        &[
            "unknown_key.save:3:5: the save's header is not valid",
            "Unexpected field named `colour`",
        ],
    );
}

#[test]
fn a_framed_header_of_a_newer_version_is_refused() {
    assert_refused(
        &fixture("newer_header.save"),
        &["format version 7", "newer than this sgim reads (up to 6)"],
    );
}

/// Flips of single bits, each refused: every bit of the format version's line and of the
/// separator line, one seeded bit of every other header byte, and 1,000 seeded bits of the
/// body (every bit of every byte would take minutes of file writes for little more).
#[test]
fn every_single_bit_flip_is_refused() {
    let bytes = std::fs::read(fixture("valid.save")).unwrap();
    let (header, _) = save_parts(&bytes);
    let body_start = header.len() + common::SEPARATOR.len() + 8;
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut draw = |below: usize| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 33) as usize % below
    };
    // `(\n    format_version: 3,\n`
    let first_line = header.find(",\n").unwrap() + 2;
    let mut bits: Vec<usize> = (0..first_line * 8).collect();
    bits.extend((header.len() * 8)..(body_start * 8));
    for byte in first_line..header.len() {
        bits.push(byte * 8 + draw(8));
    }
    for _ in 0..1_000 {
        bits.push(body_start * 8 + draw((bytes.len() - body_start) * 8));
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flipped.save");
    let mut accepted = Vec::new();
    for bit in bits {
        let mut flipped = bytes.clone();
        flipped[bit / 8] ^= 1 << (bit % 8);
        std::fs::write(&path, &flipped).unwrap();
        if inspect(&path).is_ok() {
            accepted.push(bit);
        }
    }
    assert!(accepted.is_empty(), "flips accepted at bits {accepted:?}");
}

#[test]
fn a_refusal_says_its_cause_once() {
    let error = match load(&fixture("flipped_body_bit.save")) {
        Err(error) => error,
        Ok(_) => panic!("accepted"),
    };
    assert!(matches!(error, SaveError::Damaged { .. }), "{error:?}");
    assert!(std::error::Error::source(&error).is_none());
}

/// Remakes `valid.save` from a 20-episode run of `scenarios/quick.ron` (run folder
/// `/tmp/fx`) and every damaged fixture from it.
#[test]
#[ignore]
fn regenerate_the_format_3_fixtures() {
    let valid = fixture("valid.save");
    let _ = std::fs::remove_file(&valid);
    let output = sgim(&[
        "run",
        "scenarios/quick.ron",
        "--episodes",
        "20",
        "--eval-every",
        "10",
        "--save-every",
        "0",
        "--out",
        "/tmp/fx",
        "--save",
        valid.to_str().unwrap(),
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let bytes = std::fs::read(&valid).unwrap();
    let (header, body) = save_parts(&bytes);
    let write = |name: &str, bytes: &[u8]| std::fs::write(fixture(name), bytes).unwrap();
    write("truncated_body.save", &bytes[..bytes.len() - 100]);
    write("truncated_header.save", &bytes[..header.len() / 2]);
    let mut flipped = bytes.clone();
    let middle = header.len() + 80 + body.len() / 2;
    flipped[middle] ^= 0x10;
    write("flipped_body_bit.save", &flipped);
    let seed = header.find("seed: 7").unwrap() + "seed: ".len();
    let mut flipped = bytes.clone();
    flipped[seed] ^= 0x01;
    write("flipped_header_bit.save", &flipped);
    let mut longer = bytes.clone();
    longer.extend_from_slice(&[0; 8]);
    write("wrong_length.save", &longer);
    let unknown = header.replacen(
        "    format_version: 3,\n",
        "    format_version: 3,\n    colour: \"blue\",\n",
        1,
    );
    write("unknown_key.save", &reframe(&unknown, &body));
    // A version newer than this build reads (format 6 is the current one).
    let newer = header.replacen("format_version: 3,", "format_version: 7,", 1);
    write("newer_header.save", &reframe(&newer, &body));
}
