//! What a running session tells its callers, one event per change: the console's log and
//! panels are drawn from these, headless runs count them.

use std::path::PathBuf;

use crate::eval::evaluation::Evaluation;
use crate::learner::interest::ChoiceMode;
use crate::learner::{Departure, Goal, Strategy};
use crate::math::Real;
use crate::session::answer_effect::AnswerEffect;
use crate::session::request_view::RequestView;

/// One episode as the console shows it.
#[derive(Clone, Debug, PartialEq)]
pub struct EpisodeReport {
    /// Its number in the memory.
    pub number: usize,
    /// The strategy that built its policy.
    pub strategy: Strategy,
    /// The strategy's display name.
    pub strategy_name: String,
    /// The goal, if the strategy had one.
    pub goal: Option<Goal>,
    /// How the goal was chosen, if there was one.
    pub choice: Option<ChoiceMode>,
    /// The leaf of the (goal space, strategy) region tree that holds the goal after the
    /// episode (an id into [`crate::learner::interest::RegionTree`]; `None` without a goal
    /// or a tree).
    pub region: Option<usize>,
    /// Per space, the point reached, if any.
    pub outcomes: Vec<Option<Vec<Real>>>,
    /// The normalised distance from the goal to what the episode reached in the goal's
    /// space (`None` without a goal or when that space was not reached).
    pub goal_distance: Option<Real>,
    /// Primitives in its policy.
    pub policy_size: usize,
    /// Robot time of the policy, seconds, where the world knows it.
    pub duration_s: Option<Real>,
    /// Whether the operator made it (an answer or an injection).
    pub operator_made: bool,
    /// Whether the policy was cancelled (a collision, a limit).
    pub cancelled: bool,
}

/// A save written.
#[derive(Clone, Debug, PartialEq)]
pub struct SaveReport {
    pub path: PathBuf,
    /// Episodes it holds.
    pub episodes: usize,
    /// Seconds the session waited for it.
    pub seconds: Real,
    /// Whether it is being written on the save writer's thread (an autosave).
    pub behind: bool,
}

/// Who declined a request.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeclinedBy {
    /// The operator (a key, the command line, a script's timed decline, a timeout).
    Operator,
    /// The answer rule (`Decline`, or `Ask` with no one to ask).
    Rule,
    /// The rule's answer was refused by the learner, so the request was declined.
    Refused,
}

/// One change.
#[derive(Clone, Debug, PartialEq)]
pub enum SessionEvent {
    /// An episode ran.
    Episode(EpisodeReport),
    /// The learner asks the operator and waits (the waiting protocol; sent once per
    /// request).
    RequestOpened(Box<RequestView>),
    /// The learner filed a request into the inbox (its episode ran at once and follows as
    /// an `Episode`).
    RequestFiled(Box<RequestView>),
    /// A request left the inbox.
    RequestLeft {
        /// Its number.
        id: usize,
        /// Why.
        departure: Departure,
    },
    /// The open request was answered; its episode follows as an `Episode`.
    Answered {
        /// The answer's episode.
        episode: usize,
    },
    /// What an answer's episode did (after its `Episode`): where it landed against the
    /// goal, the spaces it reached, new or known, and its region's interest change.
    AnswerLanded(Box<AnswerEffect>),
    /// The open request was declined.
    Declined(DeclinedBy),
    /// An operator injection ran; its episode follows as an `Episode`.
    Injected {
        /// The injection's episode.
        episode: usize,
    },
    /// An evaluation was made.
    Evaluated(Evaluation),
    /// A save was written (or handed to the writer's thread).
    Saved(SaveReport),
    /// The answer rule changed.
    RuleChanged,
    /// The budget changed.
    BudgetChanged(usize),
    /// Something the operator asked for could not be done; the session goes on.
    Error(String),
    /// The budget is spent and evaluated, or the run was stopped.
    Finished,
}
