//! A session encoded for saving: the part of a save that must happen between two
//! episodes (the state changes with the next one). The write, sync and rename can follow
//! on another thread. A segment to append is encoded into memory (a thousand episodes, a
//! megabyte); a whole save is streamed into a temporary file beside the save, so that the
//! state is never held a second time as bytes (issue 20: a branch of a million-episode
//! save peaked at 3.72 GB when it was encoded into one buffer).
//!
//! Format 6 (issue 20): a save is written whole (its head and a base segment holding the
//! whole state) the first time a writer writes it, and after that appended: one segment
//! with the episodes, interest points and evaluations made since, and the small state as
//! it stands. [`SaveMark`] says when appending is not possible (another session, a
//! changed scenario, points the log no longer holds) or not wise (five times the base
//! appended), and the save is written whole again.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

use crate::learner::interest::LoggedPoints;
use crate::session::save::atomic_write::{WriteTarget, create_temporary};
use crate::session::save::body_error::BodyError;
use crate::session::save::output_marks::OutputMarks;
use crate::session::save::postcard_body::encode_segment;
use crate::session::save::save_error::SaveError;
use crate::session::save::save_frame::{SEGMENTS_SEPARATOR, head_with_separator};
use crate::session::save::save_head::SaveHead;
use crate::session::save::save_mark::SaveMark;
use crate::session::save::save_parts::SaveParts;
use crate::session::save::save_record::SaveRecord;
use crate::session::save::segment_frame::{FRAME_BYTES, frame};
use crate::session::save::source_digest::SourceDigest;
use crate::session::save::whole_write::write_whole;
use crate::session::save::write_error::WriteError;
use crate::session::scenario::{Scenario, WorldSettings};
use crate::session::session::Session;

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
    bytes: EncodedBytes,
    /// What the file holds once this is written.
    mark: SaveMark,
}

/// The bytes of an encoded save, and where they are.
pub enum EncodedBytes {
    /// A segment to append to the file as it stands: its frame and payload.
    Segment {
        frame: [u8; FRAME_BYTES],
        payload: Vec<u8>,
    },
    /// A whole file, in memory (tools and tests).
    Whole(Vec<u8>),
    /// A whole file already written into a temporary file beside the save, to be synced
    /// and renamed onto it: a save's writer streams a whole save there rather than hold
    /// it in memory beside the state (issue 20).
    Staged(NamedTempFile),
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
        Self::of_parts(
            &SaveParts::of_session(session, run_folder, outputs),
            file,
            mark,
            None,
        )
    }

    /// The same, a whole save streamed into a new temporary file of `target` (the save's
    /// own folder) instead of memory.
    pub fn staged(
        session: &Session,
        run_folder: Option<&Path>,
        outputs: &OutputMarks,
        file: &str,
        mark: Option<SaveMark>,
        target: &WriteTarget,
    ) -> Result<Self, SaveError> {
        Self::of_parts(
            &SaveParts::of_session(session, run_folder, outputs),
            file,
            mark,
            Some(target),
        )
    }

    /// Encodes a save given as plain data, checked or not, whole: how tools and tests
    /// write the saves a hand edit or a defect could leave, to prove the loader refuses
    /// them.
    pub fn of_record(record: &SaveRecord, file: &str) -> Result<Self, SaveError> {
        let state = &record.state;
        Self::of_parts(
            &SaveParts {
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
            None,
        )
    }

    /// Encodes `parts`: a segment to append to the file `mark` describes when it can be,
    /// else whole, into a temporary file of `staging` if given, else into memory.
    fn of_parts(
        parts: &SaveParts<'_>,
        file: &str,
        mark: Option<SaveMark>,
        staging: Option<&WriteTarget>,
    ) -> Result<Self, SaveError> {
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
            let mut mark = next(Some(&previous));
            mark.length += (FRAME_BYTES + payload.len()) as u64;
            return Ok(Self {
                bytes: EncodedBytes::Segment {
                    frame: frame(&payload),
                    payload,
                },
                mark,
            });
        }
        let head = SaveHead {
            format_version: SAVE_FORMAT_VERSION,
            scenario: map_paths(parts.scenario, absolute),
            run_folder: parts.run_folder.map(absolute),
            base_episodes: parts.episodes.len(),
            sources: parts.sources.map(<[SourceDigest]>::to_vec),
            accepted_changes: parts.accepted_changes.to_vec(),
        };
        let head = head_with_separator(&head, SEGMENTS_SEPARATOR, file)?;
        let none = LoggedPoints::default();
        let base = parts.segment(0, 0, Some((parts.spaces, parts.interest)), &none);
        let (bytes, length) = match staging {
            Some(target) => {
                let temporary = create_temporary(target).map_err(|source| SaveError::Write {
                    file: file.to_string(),
                    source,
                })?;
                let path = temporary.path().to_path_buf();
                let (temporary, length) = write_whole(&head, &base, temporary, file, &path)?;
                (EncodedBytes::Staged(temporary), length)
            }
            None => {
                let memory = Cursor::new(Vec::new());
                let (memory, length) = write_whole(&head, &base, memory, file, Path::new(file))?;
                (EncodedBytes::Whole(memory.into_inner()), length)
            }
        };
        let mut mark = next(None);
        mark.length = length;
        mark.base_bytes = length;
        Ok(Self { bytes, mark })
    }

    /// Whether this is a segment to append (else a whole file).
    pub fn is_append(&self) -> bool {
        matches!(self.bytes, EncodedBytes::Segment { .. })
    }

    /// The interest log's sequence number up to which the save holds the points: the
    /// session may forget those before it.
    pub fn points_through(&self) -> u64 {
        self.mark.points
    }

    /// Bytes this save writes: the segment appended, or the whole file.
    pub fn written_bytes(&self) -> u64 {
        match &self.bytes {
            EncodedBytes::Segment { payload, .. } => (FRAME_BYTES + payload.len()) as u64,
            EncodedBytes::Whole(_) | EncodedBytes::Staged(_) => self.mark.length,
        }
    }

    /// The bytes to write and what the file holds once they are written.
    pub fn into_parts(self) -> (EncodedBytes, SaveMark) {
        (self.bytes, self.mark)
    }

    /// The bytes to write in one buffer: the whole file, or the segment to append.
    pub fn into_bytes(self) -> Result<Vec<u8>, SaveError> {
        match self.bytes {
            EncodedBytes::Segment { frame, payload } => Ok([&frame[..], &payload].concat()),
            EncodedBytes::Whole(bytes) => Ok(bytes),
            EncodedBytes::Staged(temporary) => {
                std::fs::read(temporary.path()).map_err(|source| SaveError::Write {
                    file: temporary.path().display().to_string(),
                    source: WriteError::io("read back", temporary.path())(source),
                })
            }
        }
    }
}

/// The mark and the points to append with, when the save can be appended to the file the
/// mark describes: the same session's model (its log's lineage) with the points since the
/// mark still logged, the memory and the evaluations grown from the mark's, the same
/// scenario and run folder, and not so much appended already that a full write is due.
fn appendable(mark: Option<SaveMark>, parts: &SaveParts<'_>) -> Option<(SaveMark, LoggedPoints)> {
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
