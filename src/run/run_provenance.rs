//! Where a run comes from beyond its scenario: the operator script that taught it, for
//! a branch the save it continued, and for a resume told `--accept-changed` the files of
//! its world that changed since a save (issue 21, class 7), at this resume or an earlier
//! one of its history. `summary.json` records it, so that `sgim report` tells the arms of
//! a "what if" comparison apart (one learner, taught two ways, from one save).

use serde::{Deserialize, Serialize};

use crate::session::SourceChange;

/// The save a branch continued.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BranchOrigin {
    /// The save, as given.
    pub save: String,
    /// Its episodes: the branch's history up to here is the save's.
    pub episodes: usize,
    /// The seed of the branch's fresh generator, if it was given one.
    pub seed: Option<u64>,
}

/// What a run was made from besides its scenario.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunProvenance {
    /// The operator script's file, as given.
    #[serde(default)]
    pub operator_script: Option<String>,
    /// For a branch, the save it continued.
    #[serde(default)]
    pub branched_from: Option<BranchOrigin>,
    /// The files the world, teachers or benchmark were built from that changed since a
    /// save this run resumed, carried on with because the person said so: the run's
    /// results after it come from another world than those before it. Every resume's,
    /// oldest first, carried by the save, so a later resume still lists them.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub accepted_changes: Vec<SourceChange>,
}

impl RunProvenance {
    /// The script's file name without its extension (`teach` for `scripts/teach.ron`).
    pub fn teaching(&self) -> Option<String> {
        let script = self.operator_script.as_deref()?;
        let path = std::path::Path::new(script);
        Some(
            path.file_stem()
                .map_or_else(|| script.to_string(), |s| s.to_string_lossy().into_owned()),
        )
    }
}
