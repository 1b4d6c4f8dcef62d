//! The header of a save (format 3): RON a person can read with `head`, saying what the
//! save is (scenario, episodes, budget, last errors, run folder, where the outputs stood)
//! and what its binary body must be (length and checksum). An unknown key is refused, so
//! a hand edit that misspells a key fails loudly instead of being dropped.

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::session::save::output_marks::OutputMarks;
use crate::session::scenario::Scenario;

/// The header of a format-3 save.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SaveHeader {
    /// The save format, first so that any version can be told from the first bytes.
    pub format_version: u32,
    /// The scenario, paths made absolute when written (relative ones, written by hand, are
    /// taken from the save's folder).
    pub scenario: Scenario,
    /// Episodes in the memory.
    pub episodes: usize,
    /// The episode budget.
    pub budget: usize,
    /// The last evaluation's errors, `global` and per space (empty before any).
    pub last_errors: BTreeMap<String, f64>,
    /// The run folder of the headless run that wrote it.
    pub run_folder: Option<PathBuf>,
    /// Where each growing output of the run stood (empty outside a headless run).
    pub outputs: OutputMarks,
    /// Length of the body, bytes.
    pub body_bytes: u64,
    /// CRC-32 of the body.
    pub body_crc32: u32,
}

/// The last evaluation's errors by name: `global` and one per space.
pub(crate) fn last_errors(
    spaces: &[crate::space::OutcomeSpace],
    evaluations: &[crate::eval::evaluation::Evaluation],
) -> BTreeMap<String, f64> {
    let mut errors = BTreeMap::new();
    if let Some(last) = evaluations.last() {
        errors.insert("global".to_string(), last.global);
        for (space, error) in spaces.iter().zip(&last.per_space) {
            errors.insert(space.name.clone(), *error);
        }
    }
    errors
}
