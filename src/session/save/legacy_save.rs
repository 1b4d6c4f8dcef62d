//! Format 2: the whole save as one RON text (the format before the binary body). Still
//! read, so saves made by earlier builds resume (converted to format 3 by the next save);
//! still written by the save benchmark, to compare.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::eval::evaluation::Evaluation;
use crate::learner::{LearnerRecord, LearnerState};
use crate::session::save::save_error::SaveError;
use crate::session::scenario::Scenario;
use crate::session::session::Session;

/// The version of this format.
pub const LEGACY_FORMAT_VERSION: u32 = 2;

#[derive(Serialize)]
struct LegacySaveRef<'a> {
    format_version: u32,
    scenario: &'a Scenario,
    budget: usize,
    run_folder: Option<&'a Path>,
    evaluations: &'a [Evaluation],
    state: &'a LearnerState,
}

/// A format-2 save as read.
#[derive(Deserialize)]
pub struct LegacySave {
    /// Always [`LEGACY_FORMAT_VERSION`].
    pub format_version: u32,
    pub scenario: Scenario,
    /// The episode budget.
    pub budget: usize,
    pub run_folder: Option<PathBuf>,
    /// Every evaluation.
    pub evaluations: Vec<Evaluation>,
    /// The learner state, as plain data (checked before use).
    pub state: LearnerRecord,
}

/// The format-2 text of a session.
pub fn legacy_text(
    session: &Session,
    run_folder: Option<&Path>,
    file: &str,
) -> Result<String, SaveError> {
    let save = LegacySaveRef {
        format_version: LEGACY_FORMAT_VERSION,
        scenario: session.scenario(),
        budget: session.budget(),
        run_folder,
        evaluations: session.evaluations(),
        state: &session.learner().state,
    };
    let mut text = ron::to_string(&save).map_err(|error| SaveError::Encode {
        file: file.to_string(),
        reason: error.to_string(),
    })?;
    text.push('\n');
    Ok(text)
}

/// Parses format-2 text. Saves are plain RON (newtype variants wrapped), unlike
/// hand-written scenarios, so they are read without the scenario reader's extension.
pub fn parse_legacy(bytes: &[u8], file: &str) -> Result<LegacySave, SaveError> {
    let text = std::str::from_utf8(bytes).map_err(|_| SaveError::NotASave {
        file: file.to_string(),
        reason: "a format-2 save is text, and this is not".to_string(),
    })?;
    ron::from_str(text).map_err(|error| SaveError::Corrupt {
        file: file.to_string(),
        line: error.span.start.line,
        column: error.span.start.col,
        message: error.code.to_string(),
    })
}
