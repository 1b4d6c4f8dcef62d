//! A save as read from either format, before any check: the scenario and the learner
//! state as plain data. [`crate::session::save::load`] checks it against its world
//! ([`crate::session::save::save_check`]) before it builds anything from it.

use std::path::PathBuf;

use crate::eval::evaluation::Evaluation;
use crate::learner::LearnerRecord;
use crate::session::save::output_marks::OutputMarks;
use crate::session::save::segment_frame::TornTail;
use crate::session::save::source_change::SourceChange;
use crate::session::save::source_digest::SourceDigest;
use crate::session::scenario::Scenario;

/// What either save format holds, as read.
#[derive(Clone, Debug)]
pub struct SaveRecord {
    /// The format version read.
    pub format_version: u32,
    pub scenario: Scenario,
    /// The episode budget.
    pub budget: usize,
    /// The run folder recorded.
    pub run_folder: Option<PathBuf>,
    /// Where the run's outputs stood (format 3 only).
    pub outputs: Option<OutputMarks>,
    /// Every evaluation.
    pub evaluations: Vec<Evaluation>,
    /// The learner state, not checked.
    pub state: LearnerRecord,
    /// The cut segment set aside at the end of a format-6 save (an append interrupted).
    pub torn: Option<TornTail>,
    /// The files the session was built from, as the save recorded them (format 6 only;
    /// `None` when not recorded, and then not checked).
    pub sources: Option<Vec<SourceDigest>>,
    /// The changes of source files accepted at earlier resumes (format 6 only; none
    /// before they were recorded).
    pub accepted_changes: Vec<SourceChange>,
    /// How a format-6 file is laid out, for a writer that appends to it.
    pub layout: Option<SegmentLayout>,
}

/// The layout of a format-6 file as read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SegmentLayout {
    /// Bytes of the head and the complete segments (a cut segment after them excluded).
    pub length: u64,
    /// Bytes of the head and the base segment.
    pub base_bytes: u64,
    /// Bytes of the file as read.
    pub file_bytes: u64,
}
