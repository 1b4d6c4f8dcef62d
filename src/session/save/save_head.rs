//! The head of a format-6 save: RON a person can read with `head`, saying what the save is
//! (its scenario, the run folder that wrote it, the episodes of its base). It is written
//! with the base, at every full write, and left as it is by the autosaves that append
//! segments after it: what changes with every autosave (the episode count, the budget,
//! the errors, where the outputs stood) is in the segments, and `sgim inspect` reads it
//! from there. An unknown key is refused, as in the header of formats 3 to 5.
//!
//! `sources` lists the files the session's world, teachers and benchmark were read from,
//! with their digests when the session was built (issue 21, class 7): a resume refuses a
//! changed one. It is written at every whole write, so a save resumed with changes
//! accepted records the new files at its next one. A head without it (written before it
//! was added) is not checked.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::session::save::source_digest::SourceDigest;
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
    /// The files the session was built from and their digests (`None` in a head written
    /// before they were recorded).
    #[serde(default)]
    pub sources: Option<Vec<SourceDigest>>,
}
