//! Where each of a run's growing outputs stood when a save was written, so that a resumed
//! run cuts them back to that point and continues from exactly there: a crash between two
//! autosaves leaves CSV rows that the save does not know, and they must not stay.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// Byte length of each output file (by name, within the run folder) at the save.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct OutputMarks(pub BTreeMap<String, u64>);

impl OutputMarks {
    /// The recorded length of `name`, if the save recorded it.
    pub fn get(&self, name: &str) -> Option<u64> {
        self.0.get(name).copied()
    }

    /// Records `name` at `bytes`.
    pub fn set(&mut self, name: &str, bytes: u64) {
        self.0.insert(name.to_string(), bytes);
    }

    /// The recorded files and lengths.
    pub fn iter(&self) -> impl Iterator<Item = (&str, u64)> {
        self.0.iter().map(|(name, bytes)| (name.as_str(), *bytes))
    }
}
