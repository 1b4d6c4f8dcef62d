//! The head of a format-6 save: RON a person can read with `head`, saying what the save is
//! (its scenario, the run folder that wrote it, the episodes of its base). It is written
//! with the base, at every full write, and left as it is by the autosaves that append
//! segments after it: what changes with every autosave (the episode count, the budget,
//! the errors, where the outputs stood) is in the segments, and `sgim inspect` reads it
//! from there. An unknown key is refused, as in the header of formats 3 to 5.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::session::scenario::Scenario;

/// The head of a format-6 save.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SaveHead {
    /// The save format, first so that any version can be told from the first bytes.
    pub format_version: u32,
    /// The scenario, paths made absolute when written.
    pub scenario: Scenario,
    /// The run folder of the headless run that wrote it.
    pub run_folder: Option<PathBuf>,
    /// Episodes in the base segment; each later segment adds its own.
    pub base_episodes: usize,
}
