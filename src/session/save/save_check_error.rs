//! Why a save that reads (its checksums hold, its text parses) still cannot be used: it
//! disagrees with its world or with itself. One variant per class of fault; each names the
//! save file and the field at fault as a path into the save (`state.memory.episodes[3]`).

use thiserror::Error;

/// A save whose content cannot be trusted.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum SaveCheckError {
    /// A settings check of the saved scenario fails (the checks a scenario file passes).
    #[error("{file}: scenario.{field}: {message}")]
    Settings {
        /// The save.
        file: String,
        /// Dotted path of the setting.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The saved spaces are not the world's.
    #[error("{file}: state.memory.spaces: {reason}")]
    Spaces {
        /// The save.
        file: String,
        /// How they differ.
        reason: String,
    },
    /// A point, primitive or list has the wrong number of values.
    #[error("{file}: {field}: {found} values where {expected} are expected")]
    Dimension {
        /// The save.
        file: String,
        /// Path of the field.
        field: String,
        /// Values the world takes.
        expected: usize,
        /// Values found.
        found: usize,
    },
    /// A number is NaN or infinite.
    #[error("{file}: {field}: {value} is not a finite number")]
    NotFinite {
        /// The save.
        file: String,
        /// Path of the field.
        field: String,
        value: f64,
    },
    /// A number no learner could have produced (an outcome a million space widths away).
    #[error("{file}: {field}: {value:e} is out of range ({range})")]
    OutOfRange {
        /// The save.
        file: String,
        /// Path of the field.
        field: String,
        value: f64,
        /// The range allowed.
        range: String,
    },
    /// An index of an outcome space the world does not have.
    #[error("{file}: {field}: there is no outcome space {index} (the world has {count})")]
    SpaceIndex {
        /// The save.
        file: String,
        /// Path of the field.
        field: String,
        index: usize,
        /// Spaces of the world.
        count: usize,
    },
    /// A strategy the scenario's algorithm does not use, or a teacher it does not have.
    #[error("{file}: {field}: {strategy} is not a strategy of {algorithm} here")]
    Strategy {
        /// The save.
        file: String,
        /// Path of the field.
        field: String,
        /// The strategy, as written in the save.
        strategy: String,
        /// The scenario's algorithm.
        algorithm: String,
    },
    /// The region trees are those of another algorithm (the scenario's was edited).
    #[error(
        "{file}: state.interest: {reason}; the scenario's algorithm {algorithm} does not match the learner state"
    )]
    Algorithm {
        /// The save.
        file: String,
        /// The scenario's algorithm.
        algorithm: String,
        /// How the trees differ.
        reason: String,
    },
    /// A region tree breaks an invariant its walk relies on.
    #[error("{file}: state.interest.trees[{tree}].regions[{region}]: {reason}")]
    RegionTree {
        /// The save.
        file: String,
        /// The tree's index.
        tree: usize,
        /// The region's index.
        region: usize,
        /// What does not hold.
        reason: String,
    },
    /// The episode budget is more than a run may be asked for: resumed without
    /// `--episodes`, the session would run to it.
    #[error("{file}: budget: {budget} is out of range: a save's budget is at most {most} episodes")]
    Budget {
        /// The save.
        file: String,
        /// The budget saved.
        budget: usize,
        /// The largest budget allowed ([`crate::range::MAX_EPISODES`]).
        most: usize,
    },
    /// The inbox is not one a run could have left.
    #[error("{file}: state.inbox: {reason}")]
    Inbox {
        /// The save.
        file: String,
        /// What is wrong.
        reason: String,
    },
    /// The open operator request is not one this learner could have made.
    #[error("{file}: state.pending: {reason}")]
    Pending {
        /// The save.
        file: String,
        /// What is wrong.
        reason: String,
    },
    /// The evaluations are not those of this memory.
    #[error("{file}: evaluations[{index}]: {reason}")]
    Evaluation {
        /// The save.
        file: String,
        /// The evaluation's index.
        index: usize,
        /// What is wrong.
        reason: String,
    },
}
