//! Why the driver refuses an operator's action; nothing changed.

use crate::learner::AnswerError;
use crate::range::MAX_EPISODES;
use crate::run::output_error::OutputError;
use crate::session::save::save_error::SaveError;
use crate::session::script_answer_error::ScriptAnswerError;
use thiserror::Error;

/// An operator action that could not be done; the session is unchanged and goes on.
#[derive(Debug, Error)]
pub enum ActionError {
    /// The answer or injection, refused by the learner.
    #[error(transparent)]
    Answer(#[from] AnswerError),
    /// The answer or injection, as given, cannot be used.
    #[error(transparent)]
    Script(#[from] ScriptAnswerError),
    /// Writing outputs or the journal.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A save.
    #[error(transparent)]
    Save(#[from] SaveError),
    /// The save named would replace one of the run's inputs or outputs.
    #[error(transparent)]
    SaveTarget(#[from] crate::run::path_collision::PathCollision),
    /// A save was asked for and the session has no save file.
    #[error("this session has no save file yet: save as, with a path")]
    NoSaveFile,
    /// A budget below what has run, or beyond the largest.
    #[error(
        "budget {asked}: give a total between the {done} episodes already run and {MAX_EPISODES}"
    )]
    Budget {
        /// The budget asked for.
        asked: usize,
        /// Episodes already run.
        done: usize,
    },
    /// The run was stopped.
    #[error("the run has stopped")]
    Stopped,
    /// An answer or injection once the budget is spent (a replay of the journal would
    /// never reach it).
    #[error("the budget of {0} episodes is spent: raise it (:budget N) to teach on")]
    BudgetSpent(usize),
}
