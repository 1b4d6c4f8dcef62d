//! Why a branch of a save cannot be made.

use thiserror::Error;

/// A branch that would change what it branches from, or that cannot be told apart from a
/// plain resume.
#[derive(Debug, Error)]
pub enum BranchError {
    /// The new save exists already: it may be another run's, or another branch's.
    #[error(
        "{new}: already exists; a branch of {save} starts a new save: name a file that does not exist yet, or remove this one"
    )]
    Exists {
        /// The new save as given.
        new: String,
        /// The save branched from.
        save: String,
    },
    /// The run folder given is the save's own, whose files the branch would replace.
    #[error(
        "{out}: is the run folder of {save}; a branch leaves it as it is: give another --out (by default runs/<name of the new save>)"
    )]
    OwnFolder {
        /// The folder as given.
        out: String,
        /// The save branched from.
        save: String,
    },
    /// A new generator for a run that continues the save itself (its continuation would no
    /// longer be the one its scenario makes).
    #[error(
        "--seed {seed}: --save names {save} itself, which continues it rather than branching it; a new random stream goes into a new save: name a file that does not exist yet"
    )]
    SeedWithoutBranch {
        /// The seed asked for.
        seed: u64,
        /// The save resumed.
        save: String,
    },
    /// The operator script saves into the save branched from.
    #[error(
        "{script}: actions[{action}].Save names {save}, the save branched from; a branch leaves it as it is: save into another file, or None for the branch's own save"
    )]
    ScriptSavesOver {
        /// The script file.
        script: String,
        /// The index of the action.
        action: usize,
        /// The save branched from.
        save: String,
    },
}
