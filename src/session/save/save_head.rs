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
//!
//! `accepted_changes` lists the changes a resume of this save's history was told to
//! carry on with (`--accept-changed`), oldest first: `sources` then records the files as
//! they are, so without it a later resume could no longer say, in its `summary.json`,
//! that the run's world changed. It is left out when empty (so a save without accepted
//! changes is as before), and a head written before it was added reads as none.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::session::save::source_change::SourceChange;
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
    /// The changes of source files accepted at the resumes of this save's history.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub accepted_changes: Vec<SourceChange>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::session::save::file_digest::FileDigest;

    fn head(accepted_changes: Vec<SourceChange>) -> SaveHead {
        let mut scenario = Scenario::embedded_default();
        // Not written: a loaded scenario names the file it was read from.
        scenario.source = String::new();
        SaveHead {
            format_version: 6,
            scenario,
            run_folder: None,
            base_episodes: 0,
            sources: Some(Vec::new()),
            accepted_changes,
        }
    }

    #[test]
    fn a_head_without_accepted_changes_is_written_and_read_as_before_they_were_added() {
        let text = ron::ser::to_string_pretty(&head(Vec::new()), Default::default()).unwrap();
        assert!(!text.contains("accepted_changes"), "{text}");
        let read: SaveHead = ron::from_str(&text).unwrap();
        assert_eq!(read, head(Vec::new()));
    }

    #[test]
    fn accepted_changes_are_read_back() {
        let change = SourceChange {
            file: PathBuf::from("/lab/arm.urdf"),
            was: Some(FileDigest {
                bytes: 10,
                crc32: 1,
            }),
            now: Some(FileDigest {
                bytes: 12,
                crc32: 2,
            }),
            unreadable: None,
        };
        let written = head(vec![change]);
        let text = ron::ser::to_string_pretty(&written, Default::default()).unwrap();
        assert_eq!(ron::from_str::<SaveHead>(&text).unwrap(), written);
    }
}
