//! What a save writer knows its file holds after its last write: enough to tell whether
//! the next save can be appended as one segment (the same session, its memory, points and
//! evaluations only grown, the same scenario and run folder, not too many bytes appended
//! since the base) or must be written whole.

use std::path::PathBuf;

use crate::session::scenario::Scenario;

/// Appended bytes, as a multiple of the base's, past which the next save is written whole:
/// a full write every time the file has grown five-fold keeps all the bytes written by a
/// run within about 2.25 times its final save (every byte appended once, the full writes a
/// geometric series of ratio 1/5), and the segments a load reads few.
pub const COMPACT_AFTER: u64 = 4;

/// What a save file holds, as its writer last wrote it.
#[derive(Clone, Debug, PartialEq)]
pub struct SaveMark {
    /// The interest model's log lineage (which session's model).
    pub lineage: u64,
    /// Episodes in the file.
    pub episodes: usize,
    /// The log's sequence number of the first point not in the file.
    pub points: u64,
    /// Evaluations in the file.
    pub evaluations: usize,
    /// The scenario of the file's head, as the session had it.
    pub scenario: Scenario,
    /// The run folder of the file's head.
    pub run_folder: Option<PathBuf>,
    /// Bytes of the file once written.
    pub length: u64,
    /// Bytes of its head and base segment.
    pub base_bytes: u64,
}

impl SaveMark {
    /// Whether enough has been appended since the base to write the next save whole.
    pub fn wants_compaction(&self) -> bool {
        self.length.saturating_sub(self.base_bytes) > COMPACT_AFTER * self.base_bytes
    }
}
