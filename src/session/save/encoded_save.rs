//! A session encoded for saving, not yet checksummed nor laid out: the part of a save that
//! must happen between two episodes (the state changes with the next one). The rest, the
//! checksum, the head's text and the write, can follow on another thread.
//!
//! Format 6 (issue 20): a save is written whole (its head and a base segment holding the
//! whole state) the first time a writer writes it, and after that appended: one segment
//! with the episodes, interest points and evaluations made since, and the small state as
//! it stands. [`SaveMark`] says when appending is not possible (another session, a
//! changed scenario, points the log no longer holds) or not wise (five times the base
//! appended), and the save is written whole again.

use std::path::{Path, PathBuf};

use crate::eval::evaluation::Evaluation;
use crate::learner::interest::{InterestModel, LoggedPoints};
use crate::learner::{Episode, Inbox, OperatorRequest};
use crate::session::save::body_error::BodyError;
use crate::session::save::output_marks::OutputMarks;
use crate::session::save::postcard_body::{SegmentParts, encode_segment};
use crate::session::save::save_error::SaveError;
use crate::session::save::save_frame::{SEGMENTS_SEPARATOR, head_with_separator};
use crate::session::save::save_head::SaveHead;
use crate::session::save::save_mark::SaveMark;
use crate::session::save::save_record::SaveRecord;
use crate::session::save::segment_frame::{FRAME_BYTES, frame};
use crate::session::save::source_change::SourceChange;
use crate::session::save::source_digest::SourceDigest;
use crate::session::scenario::{Scenario, WorldSettings};
use crate::session::session::Session;
use crate::space::OutcomeSpace;
use rand_chacha::ChaCha8Rng;

/// The format this build writes. Version 3: a RON header and a postcard body; version 4
/// adds the operator's inbox to the body; version 5 has the scenario's
/// `learner.mimicry_noise` (older saves ran with 0.02 and resume with it); version 6 is
/// made of segments that autosaves append. It reads 5, 4, 3 and 2 (all RON).
pub const SAVE_FORMAT_VERSION: u32 = 6;

/// The first format whose scenario says its mimicry noise.
pub const MIMICRY_NOISE_FORMAT_VERSION: u32 = 5;

/// The first format made of segments.
pub const SEGMENTS_FORMAT_VERSION: u32 = 6;

/// A session's save, encoded: a whole file (a head and a base segment) or one segment to
/// append to the file its writer wrote last.
pub struct EncodedSave {
    /// The head of a whole file; `None` for a segment to append.
    head: Option<SaveHead>,
    payload: Vec<u8>,
    /// What the file holds once this is written (its length still without this save's
    /// bytes, which laying it out adds).
    mark: SaveMark,
    file: String,
}

/// A save laid out: the bytes to write, in order, and what the file then holds.
pub struct LaidOut {
    /// The head's text and separator line (empty for an append).
    pub head: Vec<u8>,
    /// The segment's frame.
    pub frame: [u8; FRAME_BYTES],
    /// The segment's payload.
    pub payload: Vec<u8>,
    /// Whether the bytes are appended to the file as it stands.
    pub append: bool,
    /// What the file holds once they are written.
    pub mark: SaveMark,
}

impl EncodedSave {
    /// Encodes `session`: as one segment appended to the file `mark` describes when it can
    /// be, else whole; `file` names the save in errors. Paths in the head are made
    /// absolute, so the save resumes from any working folder.
    pub fn of(
        session: &Session,
        run_folder: Option<&Path>,
        outputs: &OutputMarks,
        file: &str,
        mark: Option<SaveMark>,
    ) -> Result<Self, SaveError> {
        let learner = &session.learner().state;
        Self::of_parts(
            &Parts {
                scenario: session.scenario(),
                budget: session.budget(),
                evaluations: session.evaluations(),
                episodes: learner.memory.episodes(),
                spaces: learner.memory.spaces(),
                interest: &learner.interest,
                rng: &learner.rng,
                pending: &learner.pending,
                inbox: &learner.inbox,
                run_folder,
                outputs,
                sources: Some(session.sources()),
                accepted_changes: session.accepted_changes(),
            },
            file,
            mark,
        )
    }

    /// Encodes a save given as plain data, checked or not, whole: how tools and tests
    /// write the saves a hand edit or a defect could leave, to prove the loader refuses
    /// them.
    pub fn of_record(record: &SaveRecord, file: &str) -> Result<Self, SaveError> {
        let state = &record.state;
        Self::of_parts(
            &Parts {
                scenario: &record.scenario,
                budget: record.budget,
                evaluations: &record.evaluations,
                episodes: &state.memory.episodes,
                spaces: &state.memory.spaces,
                interest: &state.interest,
                rng: &state.rng,
                pending: &state.pending,
                inbox: &state.inbox,
                run_folder: record.run_folder.as_deref(),
                outputs: &record.outputs.clone().unwrap_or_default(),
                sources: record.sources.as_deref(),
                accepted_changes: &record.accepted_changes,
            },
            file,
            None,
        )
    }

    fn of_parts(parts: &Parts<'_>, file: &str, mark: Option<SaveMark>) -> Result<Self, SaveError> {
        let encode_error = |error: BodyError| SaveError::Encode {
            file: file.to_string(),
            reason: error.to_string(),
        };
        let log = parts.interest.log();
        let next = |previous: Option<&SaveMark>| SaveMark {
            lineage: log.lineage(),
            episodes: parts.episodes.len(),
            points: log.end(),
            evaluations: parts.evaluations.len(),
            scenario: parts.scenario.clone(),
            run_folder: parts.run_folder.map(Path::to_path_buf),
            length: previous.map_or(0, |m| m.length),
            base_bytes: previous.map_or(0, |m| m.base_bytes),
        };
        if let Some((previous, points)) = appendable(mark, parts) {
            let payload = encode_segment(&parts.segment(
                previous.episodes,
                previous.evaluations,
                None,
                &points,
            ))
            .map_err(encode_error)?;
            return Ok(Self {
                head: None,
                payload,
                mark: next(Some(&previous)),
                file: file.to_string(),
            });
        }
        let none = LoggedPoints::default();
        let payload =
            encode_segment(&parts.segment(0, 0, Some((parts.spaces, parts.interest)), &none))
                .map_err(encode_error)?;
        let head = SaveHead {
            format_version: SAVE_FORMAT_VERSION,
            scenario: map_paths(parts.scenario, absolute),
            run_folder: parts.run_folder.map(absolute),
            base_episodes: parts.episodes.len(),
            sources: parts.sources.map(<[SourceDigest]>::to_vec),
            accepted_changes: parts.accepted_changes.to_vec(),
        };
        Ok(Self {
            head: Some(head),
            payload,
            mark: next(None),
            file: file.to_string(),
        })
    }

    /// Whether this is a segment to append (else a whole file).
    pub fn is_append(&self) -> bool {
        self.head.is_none()
    }

    /// The interest log's sequence number up to which the save holds the points: the
    /// session may forget those before it.
    pub fn points_through(&self) -> u64 {
        self.mark.points
    }

    /// Checksums the segment and lays the save out.
    pub fn lay_out(self) -> Result<LaidOut, SaveError> {
        let head = match &self.head {
            Some(head) => head_with_separator(head, SEGMENTS_SEPARATOR, &self.file)?,
            None => Vec::new(),
        };
        let frame = frame(&self.payload);
        let mut mark = self.mark;
        let written = (head.len() + FRAME_BYTES + self.payload.len()) as u64;
        mark.length += written;
        if self.head.is_some() {
            mark.base_bytes = written;
        }
        Ok(LaidOut {
            head,
            frame,
            payload: self.payload,
            append: self.head.is_none(),
            mark,
        })
    }

    /// The bytes to write in one buffer: the whole file, or the segment to append.
    pub fn into_bytes(self) -> Result<Vec<u8>, SaveError> {
        let laid = self.lay_out()?;
        let mut bytes = laid.head;
        bytes.extend_from_slice(&laid.frame);
        bytes.extend_from_slice(&laid.payload);
        Ok(bytes)
    }
}

/// The mark and the points to append with, when the save can be appended to the file the
/// mark describes: the same session's model (its log's lineage) with the points since the
/// mark still logged, the memory and the evaluations grown from the mark's, the same
/// scenario and run folder, and not so much appended already that a full write is due.
fn appendable(mark: Option<SaveMark>, parts: &Parts<'_>) -> Option<(SaveMark, LoggedPoints)> {
    let mark = mark?;
    let same = mark.lineage == parts.interest.log().lineage()
        && mark.episodes <= parts.episodes.len()
        && mark.evaluations <= parts.evaluations.len()
        && mark.scenario == *parts.scenario
        && mark.run_folder.as_deref() == parts.run_folder
        && !mark.wants_compaction();
    if !same {
        return None;
    }
    let points = parts.interest.logged_since(mark.points)?;
    Some((mark, points))
}

/// What a save is encoded from.
struct Parts<'a> {
    scenario: &'a Scenario,
    budget: usize,
    evaluations: &'a [Evaluation],
    episodes: &'a [Episode],
    spaces: &'a [OutcomeSpace],
    interest: &'a InterestModel,
    rng: &'a ChaCha8Rng,
    pending: &'a Option<OperatorRequest>,
    inbox: &'a Inbox,
    run_folder: Option<&'a Path>,
    outputs: &'a OutputMarks,
    sources: Option<&'a [SourceDigest]>,
    accepted_changes: &'a [SourceChange],
}

impl Parts<'_> {
    /// The segment holding the episodes and evaluations from the given numbers on.
    fn segment<'b>(
        &'b self,
        first_episode: usize,
        first_evaluation: usize,
        base: Option<(&'b [OutcomeSpace], &'b InterestModel)>,
        points: &'b LoggedPoints,
    ) -> SegmentParts<'b> {
        SegmentParts {
            first_episode,
            episodes: &self.episodes[first_episode..],
            base,
            points,
            first_evaluation,
            evaluations: &self.evaluations[first_evaluation..],
            rng: self.rng,
            pending: self.pending,
            inbox: self.inbox,
            budget: self.budget,
            outputs: self.outputs,
        }
    }
}

/// The scenario with `change` applied to its file paths: the URDF, the demonstration
/// folder, the package folders and the benchmark, every path the world is read from (the
/// demonstration and package folders were left as given, so a save made from a relative
/// scenario path named them relative to the working folder of its run, and a resume from
/// another one did not find them).
pub(crate) fn map_paths(scenario: &Scenario, change: impl Fn(&Path) -> PathBuf) -> Scenario {
    let mut scenario = scenario.clone();
    if let WorldSettings::Arm(settings) = &mut scenario.world {
        for path in [settings.urdf.as_mut(), settings.demos.as_mut()]
            .into_iter()
            .flatten()
            .chain(settings.package_paths.iter_mut())
        {
            *path = change(path);
        }
    }
    if let Some(benchmark) = scenario.evaluation.benchmark.as_mut() {
        *benchmark = change(benchmark);
    }
    scenario
}

/// `path` made absolute from the working folder (kept as it is if that fails).
fn absolute(path: &Path) -> PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}
