//! Why a run cannot be set up (new, resumed or branched): the scenario, the save, the
//! script or the paths.

use crate::run::branch_error::BranchError;
use crate::run::existing_run::ExistingRun;
use crate::run::path_collision::PathCollision;
use crate::session::{SaveError, SessionError};
use thiserror::Error;

/// A run that cannot be made ready.
#[derive(Debug, Error)]
pub enum PrepareError {
    /// The session (scenario, world, benchmark, demonstrations).
    #[error(transparent)]
    Session(#[from] SessionError),
    /// The save (reading it, or taking its lock).
    #[error(transparent)]
    Save(#[from] SaveError),
    /// The save would replace an input or an output.
    #[error(transparent)]
    Collision(#[from] PathCollision),
    /// A branch would change what it branches from.
    #[error(transparent)]
    Branch(#[from] BranchError),
    /// The operator script answers requests that the resumed learner never makes.
    #[error(
        "{script}: `{field}` answers the learner's requests, but the learner of {save} was made without the operator strategies and never asks; a resumed learner keeps its strategies (the save's interest model has a region tree per strategy), so keep to injections, saves, Stop, Budget and the Decline rule, or start the run with the operator strategies (`sgim run --operator`, or `learner: (operator: true)` in its scenario)"
    )]
    NoOperatorStrategies {
        /// The script file.
        script: String,
        /// The part of the script that answers requests.
        field: String,
        /// The save resumed.
        save: String,
    },
    /// A new run would replace a run already there.
    #[error(
        "{0}; nothing was changed: continue it with `sgim resume {save}`, give the new run another --save and --out, or replace it with --overwrite (an operator's journal is kept beside)",
        save = .0.save.as_ref().map_or_else(|| "SAVE".to_string(), |(p, _)| p.display().to_string())
    )]
    WouldReplace(ExistingRun),
    /// The default save folder cannot be made.
    #[error("{folder}: cannot make the save folder: {source}")]
    SaveFolder {
        folder: String,
        source: std::io::Error,
    },
    /// A new run asked for more episodes than a run may have (a scenario's own `episodes`
    /// is refused when read, so this is the command line's).
    #[error(
        "--episodes {episodes}: a run may have at most {} episodes",
        crate::range::MAX_EPISODES
    )]
    Episodes {
        /// Asked for.
        episodes: usize,
    },
    /// More episodes than can be counted.
    #[error(
        "--episodes {more}: with the {done} episodes saved, that is more than the {} a run may have",
        crate::range::MAX_EPISODES
    )]
    TooMany {
        /// Asked for.
        more: usize,
        /// Already run.
        done: usize,
    },
}
