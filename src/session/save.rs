//! Saves (SPEC 4): everything needed to continue a session exactly, as RON behind a format
//! version, written atomically. The indices are rebuilt from the episodes on load.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::eval::evaluation::Evaluation;
use crate::learner::LearnerState;
use crate::session::atomic_write::write_atomically;
use crate::session::save_error::SaveError;
use crate::session::scenario::Scenario;
use crate::session::session::Session;

/// The format this build writes and the only one it reads. Version 2: episodes record how
/// their goal was chosen, operator requests too.
pub const SAVE_FORMAT_VERSION: u32 = 2;
/// How far into the file the format version must appear.
const HEADER_WINDOW: usize = 256;

#[derive(Serialize)]
struct SaveRef<'a> {
    format_version: u32,
    scenario: &'a Scenario,
    budget: usize,
    run_folder: Option<&'a Path>,
    evaluations: &'a [Evaluation],
    state: &'a LearnerState,
}

#[derive(Deserialize)]
struct SaveOwned {
    format_version: u32,
    scenario: Scenario,
    budget: usize,
    run_folder: Option<PathBuf>,
    evaluations: Vec<Evaluation>,
    state: LearnerState,
}

/// A loaded save: the restored session and where its run wrote its outputs.
pub struct Restored {
    /// The session, ready to step.
    pub session: Session,
    /// The run folder recorded in the save, if it came from a headless run.
    pub run_folder: Option<PathBuf>,
}

/// What `sgim inspect` shows.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SaveSummary {
    /// Scenario name.
    pub scenario: String,
    /// Algorithm name.
    pub algorithm: String,
    /// Seed.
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
}

impl<'a> SaveRef<'a> {
    fn of(session: &'a Session, run_folder: Option<&'a Path>) -> Self {
        Self {
            format_version: SAVE_FORMAT_VERSION,
            scenario: session.scenario(),
            budget: session.budget(),
            run_folder,
            evaluations: session.evaluations(),
            state: &session.learner().state,
        }
    }
}

/// The save text of a session.
pub fn save_text(session: &Session, run_folder: Option<&Path>) -> String {
    let mut text = ron::to_string(&SaveRef::of(session, run_folder)).expect("a session serialises");
    text.push('\n');
    text
}

/// Saves a session to `path` atomically; on failure the previous file is untouched.
pub fn save(session: &Session, path: &Path, run_folder: Option<&Path>) -> Result<(), SaveError> {
    write_atomically(path, save_text(session, run_folder).as_bytes()).map_err(|source| {
        SaveError::Write {
            file: path.display().to_string(),
            source,
        }
    })
}

/// The same save as a compact binary body (postcard), for the save benchmark's
/// comparison with RON.
pub fn save_bytes_binary(session: &Session, run_folder: Option<&Path>) -> Vec<u8> {
    postcard::to_allocvec(&SaveRef::of(session, run_folder)).expect("a session serialises")
}

/// Parses a binary body made by [`save_bytes_binary`] and restores its learner state and
/// history into a session (the benchmark's counterpart of [`load`]).
pub fn restore_binary(bytes: &[u8], file: &str) -> Result<Restored, SaveError> {
    let save: SaveOwned = postcard::from_bytes(bytes).map_err(|error| SaveError::NotASave {
        file: file.to_string(),
        reason: error.to_string(),
    })?;
    restore(save, file)
}

/// Loads a save and restores its session.
pub fn load(path: &Path) -> Result<Restored, SaveError> {
    let file = path.display().to_string();
    let save = read(path)?;
    restore(save, &file)
}

fn restore(save: SaveOwned, file: &str) -> Result<Restored, SaveError> {
    let mut scenario = save.scenario;
    scenario.source = file.to_string();
    let session = Session::restore(scenario, save.state, save.evaluations, save.budget).map_err(
        |source| SaveError::Scenario {
            file: file.to_string(),
            source: Box::new(source),
        },
    )?;
    Ok(Restored {
        session,
        run_folder: save.run_folder,
    })
}

/// Summarises a save without restoring it.
pub fn inspect(path: &Path) -> Result<SaveSummary, SaveError> {
    let save = read(path)?;
    let memory = &save.state.memory;
    let spaces = memory.spaces();
    let algorithm = save.scenario.algorithm;
    let mut strategy_counts = BTreeMap::new();
    for episode in memory.episodes() {
        *strategy_counts
            .entry(episode.strategy.label(algorithm))
            .or_insert(0) += 1;
    }
    let mut last_errors = BTreeMap::new();
    if let Some(last) = save.evaluations.last() {
        last_errors.insert("global".to_string(), last.global);
        for (space, error) in spaces.iter().zip(&last.per_space) {
            last_errors.insert(space.name.clone(), *error);
        }
    }
    Ok(SaveSummary {
        scenario: save.scenario.name.clone(),
        algorithm: algorithm.name().to_string(),
        seed: save.scenario.seed,
        episodes: memory.len(),
        budget: save.budget,
        spaces_reached: (0..spaces.len())
            .filter(|&s| memory.reached(s))
            .map(|s| spaces[s].name.clone())
            .collect(),
        last_errors,
        strategy_counts,
        pending_request: save.state.pending.is_some(),
        run_folder: save.run_folder,
    })
}

/// Reads and checks a save: readable, not empty, a sgim save, the version this build
/// reads, and a body that parses.
fn read(path: &Path) -> Result<SaveOwned, SaveError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| SaveError::Read {
        file: file.clone(),
        source,
    })?;
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Err(SaveError::Empty { file });
    }
    let text = String::from_utf8(bytes).map_err(|_| SaveError::NotASave {
        file: file.clone(),
        reason: "it is not text".to_string(),
    })?;
    let version = header_version(&text).ok_or_else(|| SaveError::NotASave {
        file: file.clone(),
        reason: "it does not start with `(format_version: N`".to_string(),
    })?;
    if version > SAVE_FORMAT_VERSION {
        return Err(SaveError::NewerVersion {
            file,
            found: version,
            supported: SAVE_FORMAT_VERSION,
        });
    }
    if version < SAVE_FORMAT_VERSION {
        return Err(SaveError::OlderVersion {
            file,
            found: version,
            supported: SAVE_FORMAT_VERSION,
        });
    }
    // Saves are written as plain RON (newtype variants wrapped), unlike hand-written
    // scenarios, so they are read without the scenario reader's extension.
    let save: SaveOwned = ron::from_str(&text).map_err(|error| SaveError::Corrupt {
        file: file.clone(),
        line: error.span.start.line,
        column: error.span.start.col,
        message: error.code.to_string(),
    })?;
    debug_assert_eq!(save.format_version, version);
    Ok(save)
}

/// The format version written at the very start of a save, if the text starts like one.
fn header_version(text: &str) -> Option<u32> {
    let start: String = text
        .chars()
        .take(HEADER_WINDOW)
        .filter(|c| !c.is_whitespace())
        .collect();
    let rest = start.strip_prefix("(format_version:")?;
    let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
    digits.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_version_is_read_from_the_first_bytes_only() {
        assert_eq!(header_version("(format_version:1,scenario:()"), Some(1));
        assert_eq!(header_version("(\n  format_version: 12,\n"), Some(12));
        assert_eq!(header_version("(name: \"quick\")"), None);
        assert_eq!(header_version("garbage"), None);
    }
}
