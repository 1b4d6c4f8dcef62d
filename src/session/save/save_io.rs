//! Saves (SPEC 4): everything needed to continue a session exactly. Format 6: a RON head a
//! person can read, then checksummed segments, a base and the autosaves appended to it
//! ([`crate::session::save::segment_frame`]); written by a [`SaveWriter`], under a lock,
//! whole and atomically or by appending. Formats 3 to 5 (a RON header and one postcard
//! body) and format 2 (all RON) are still read; 2 and 3 resume in the waiting protocol
//! they were made in. The indices are rebuilt from the episodes on load; the load that
//! runs a save is `load_options`'s, on the reading here.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::learner::OperatorSettings;
use crate::session::save::encoded_save::{EncodedSave, map_paths};
use crate::session::save::legacy_save::{LEGACY_FORMAT_VERSION, parse_legacy};
use crate::session::save::output_marks::OutputMarks;
use crate::session::save::postcard_body::{INBOX_FORMAT_VERSION, decode};
use crate::session::save::save_check::{check_save, check_settings};
use crate::session::save::save_error::SaveError;
use crate::session::save::save_file::open_save_file;
use crate::session::save::save_frame::unframe;
use crate::session::save::save_header::SaveHeader;
use crate::session::save::save_record::SaveRecord;
use crate::session::save::save_worlds::SaveWorlds;
use crate::session::save::save_writer::SaveWriter;
use crate::session::save::segment_frame::TornTail;
use crate::session::save::segmented_save::read_segmented;
use crate::session::save::source_change::{SourceChange, changed_sources};
use crate::session::scenario::Scenario;
use crate::session::session::Session;

use crate::learner::LEGACY_MIMICRY_NOISE;
use crate::session::save::encoded_save::{MIMICRY_NOISE_FORMAT_VERSION, SEGMENTS_FORMAT_VERSION};
use crate::session::save::save_header::last_errors;

/// What `sgim inspect` shows.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SaveSummary {
    /// The format version of the file.
    pub format_version: u32,
    /// Scenario name.
    pub scenario: String,
    /// Algorithm name.
    pub algorithm: String,
    pub seed: u64,
    /// Episodes in memory.
    pub episodes: usize,
    /// The episode budget.
    pub budget: usize,
    /// Names of the spaces reached.
    pub spaces_reached: Vec<String>,
    /// The last evaluation's errors, `global` and per space.
    pub last_errors: BTreeMap<String, f64>,
    /// Episodes per strategy.
    pub strategy_counts: BTreeMap<String, usize>,
    /// Whether an operator request is open.
    pub pending_request: bool,
    /// The run folder recorded.
    pub run_folder: Option<PathBuf>,
    /// The cut segment set aside at the save's end, if any.
    pub torn: Option<TornTail>,
    /// The source files that differ from the save's record (a resume would refuse them).
    pub changed_sources: Vec<SourceChange>,
}

/// The bytes of a whole save of `session`. Paths in it are made absolute, so the save
/// resumes from any working folder.
pub fn save_bytes(
    session: &Session,
    run_folder: Option<&Path>,
    outputs: &OutputMarks,
    file: &str,
) -> Result<Vec<u8>, SaveError> {
    EncodedSave::of(session, run_folder, outputs, file, None)?.into_bytes()
}

/// Saves a session to `path` once (checked, locked, atomic); on failure the previous file
/// is untouched. A headless run keeps one [`SaveWriter`] instead.
pub fn save(session: &Session, path: &Path, run_folder: Option<&Path>) -> Result<(), SaveError> {
    let mut writer = SaveWriter::open(path)?;
    let bytes = save_bytes(
        session,
        run_folder,
        &OutputMarks::default(),
        &path.display().to_string(),
    )?;
    writer.write(&bytes)
}

/// Reads a save of either format without checking its content against a world: for tools
/// and tests that examine or edit a save as plain data. Use
/// [`load`](crate::session::save::load) to run it.
pub fn read_unchecked(path: &Path) -> Result<SaveRecord, SaveError> {
    read(path)
}

/// The header of a save of format 3 or later, checked (the body's checksum too). Of a
/// format-6 save, the header it would have as one body: the head's scenario and run folder
/// with the segments' episodes, budget, errors and marks (the save read whole).
pub fn read_header(path: &Path) -> Result<SaveHeader, SaveError> {
    let file = path.display().to_string();
    let opened = open_save_file(path)?;
    match opened.version {
        SEGMENTS_FORMAT_VERSION.. => {
            let length = opened.length;
            // Read as a resume reads it (relative paths taken from the save's folder),
            // from the file already open.
            let record = read_segmented(opened.reader, length, &file)?;
            let record = from_its_folder(record, path);
            Ok(SaveHeader {
                format_version: record.format_version,
                episodes: record.state.memory.episodes.len(),
                budget: record.budget,
                last_errors: last_errors(&record.state.memory.spaces, &record.evaluations),
                run_folder: record.run_folder,
                outputs: record.outputs.unwrap_or_default(),
                body_bytes: length,
                body_crc32: 0,
                scenario: record.scenario,
            })
        }
        FRAMED_FORMAT_VERSION.. => Ok(unframe(&opened.into_bytes(path)?, &file)?.0),
        found => Err(SaveError::NotASave {
            file,
            reason: format!("format {found} has no header; it is all RON"),
        }),
    }
}

/// Summarises a save without restoring it (checked as
/// [`load`](crate::session::save::load) checks it).
pub fn inspect(path: &Path) -> Result<SaveSummary, SaveError> {
    inspect_with(path, &mut SaveWorlds::default())
}

/// [`inspect`], checking against worlds kept in `worlds` from earlier saves of the same
/// scenario.
pub fn inspect_with(path: &Path, worlds: &mut SaveWorlds) -> Result<SaveSummary, SaveError> {
    let file = path.display().to_string();
    let mut save = read(path)?;
    save.scenario.source = file.clone();
    check_settings(&save.scenario, &file)?;
    let world = worlds
        .of(&save.scenario)
        .map_err(|source| SaveError::Scenario {
            file: file.clone(),
            source: Box::new(source),
        })?;
    check_save(&save, &world, &file)?;
    let changed_sources = save
        .sources
        .as_deref()
        .map(changed_sources)
        .unwrap_or_default();
    let state = save.state.into_state(save.scenario.learner.inverse);
    let memory = &state.memory;
    let spaces = memory.spaces();
    let algorithm = save.scenario.algorithm;
    let mut strategy_counts = BTreeMap::new();
    for episode in memory.episodes() {
        *strategy_counts
            .entry(episode.strategy.label(algorithm.policy_teacher_names()))
            .or_insert(0) += 1;
    }
    Ok(SaveSummary {
        format_version: save.format_version,
        scenario: save.scenario.name.clone(),
        algorithm: algorithm.name().to_string(),
        seed: save.scenario.seed,
        episodes: memory.len(),
        budget: save.budget,
        spaces_reached: (0..spaces.len())
            .filter(|&s| memory.reached(s))
            .map(|s| spaces[s].name.clone())
            .collect(),
        last_errors: last_errors(spaces, &save.evaluations),
        strategy_counts,
        pending_request: state.pending.is_some(),
        run_folder: save.run_folder,
        torn: save.torn,
        changed_sources,
    })
}

/// The first format with a RON header and a binary body.
const FRAMED_FORMAT_VERSION: u32 = 3;

/// A save made before the inbox (format 2 or 3) was made in the waiting protocol, the only
/// one there was, and one made before mimicry's noise was a setting (format 4 and older)
/// with the noise of 0.02 there was: it resumes with both, so it continues exactly.
fn older_protocol(mut scenario: Scenario, version: u32) -> Scenario {
    if version < INBOX_FORMAT_VERSION {
        scenario.operator = OperatorSettings::wait();
    }
    if version < MIMICRY_NOISE_FORMAT_VERSION {
        scenario.learner.mimicry_noise = LEGACY_MIMICRY_NOISE;
    }
    scenario
}

/// Reads and checks a save of either format; relative paths in it are taken from the
/// save's own folder.
pub(super) fn read(path: &Path) -> Result<SaveRecord, SaveError> {
    let file = path.display().to_string();
    let opened = open_save_file(path)?;
    let version = opened.version;
    if version >= SEGMENTS_FORMAT_VERSION {
        let save = read_segmented(opened.reader, opened.length, &file)?;
        return Ok(from_its_folder(save, path));
    }
    let bytes = opened.into_bytes(path)?;
    let save = match version {
        FRAMED_FORMAT_VERSION.. => {
            let (header, body) = unframe(&bytes, &file)?;
            let body = decode(body, version).map_err(|error| SaveError::Damaged {
                file: file.clone(),
                reason: format!("the body does not decode: {error}"),
            })?;
            if body.state.memory.episodes.len() != header.episodes {
                return Err(SaveError::Damaged {
                    file,
                    reason: format!(
                        "the header says {} episodes, the body holds {}",
                        header.episodes,
                        body.state.memory.episodes.len()
                    ),
                });
            }
            SaveRecord {
                format_version: version,
                scenario: older_protocol(header.scenario, version),
                budget: header.budget,
                run_folder: header.run_folder,
                outputs: Some(header.outputs),
                evaluations: body.evaluations,
                state: body.state,
                torn: None,
                layout: None,
                sources: None,
                accepted_changes: Vec::new(),
            }
        }
        _ => {
            let legacy = parse_legacy(&bytes, &file)?;
            SaveRecord {
                format_version: LEGACY_FORMAT_VERSION,
                scenario: older_protocol(legacy.scenario, LEGACY_FORMAT_VERSION),
                budget: legacy.budget,
                run_folder: legacy.run_folder,
                outputs: None,
                evaluations: legacy.evaluations,
                state: legacy.state,
                torn: None,
                layout: None,
                sources: None,
                accepted_changes: Vec::new(),
            }
        }
    };
    Ok(from_its_folder(save, path))
}

/// `save` with the relative paths in it taken from the folder of its file `path`.
fn from_its_folder(mut save: SaveRecord, path: &Path) -> SaveRecord {
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let from_folder = |p: &Path| {
        if p.is_relative() {
            folder.join(p)
        } else {
            p.to_path_buf()
        }
    };
    save.scenario = map_paths(&save.scenario, from_folder);
    save.run_folder = save.run_folder.as_deref().map(from_folder);
    save
}
