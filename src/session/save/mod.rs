//! The save format (SPEC 4): everything needed to continue a session exactly. Format 6 is
//! a RON head a person can read (`save_head`, `save_frame`), then checksummed segments
//! (`segment_frame`): a base written whole and the autosaves appended after it
//! (`encoded_save`, `save_mark`, streamed by `whole_write`, read by `segmented_save`); checked field by field
//! against the world that would run it (`save_check` and its `*_check` parts) and written
//! under a lock, whole and atomically or by appending (`save_writer`, `atomic_write`).
//! Formats 3 to 5 (one postcard body, `save_header`) and 2 (all RON, `legacy_save`) are
//! still read. A format-6 head lists the files the world, teachers and benchmark were
//! read from with their digests (`source_digest`, `file_digest`); a load refuses a changed
//! one unless told to accept it (`source_change`). A resume loads through `load_options`.
//!
//! May import: the session (the state it encodes), `learner`, `eval` and below. Never `run`
//! or a front end: who writes a save is the caller's business, what a save is is ours.

pub mod atomic_write;
pub mod body_error;
pub mod checksum;
pub mod encoded_save;
mod field_check;
pub mod file_digest;
mod history_check;
mod interest_check;
pub mod legacy_save;
pub mod load_options;
mod memory_check;
pub mod output_marks;
mod payload_writer;
pub mod postcard_body;
pub mod save_check;
pub mod save_check_error;
pub mod save_error;
pub mod save_file;
pub mod save_frame;
pub mod save_head;
pub mod save_header;
pub mod save_io;
mod save_lock;
pub mod save_mark;
mod save_parts;
pub mod save_record;
pub mod save_world;
pub mod save_worlds;
pub mod save_writer;
pub mod segment_frame;
pub mod segmented_save;
pub mod source_change;
pub mod source_digest;
mod whole_write;
pub mod write_error;

pub use encoded_save::{EncodedSave, SAVE_FORMAT_VERSION};
pub use file_digest::FileDigest;
pub use load_options::{LoadOptions, Restored, load, load_with};
pub use output_marks::OutputMarks;
pub use save_check_error::SaveCheckError;
pub use save_error::SaveError;
pub use save_header::SaveHeader;
pub use save_io::{
    SaveSummary, inspect, inspect_with, read_header, read_unchecked, save, save_bytes,
};
pub use save_record::SaveRecord;
pub use save_world::SaveWorld;
pub use save_worlds::SaveWorlds;
pub use save_writer::SaveWriter;
pub use source_change::SourceChange;
pub use source_digest::SourceDigest;
pub use write_error::WriteError;
