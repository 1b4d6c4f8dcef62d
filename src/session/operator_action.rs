//! The operator's one vocabulary (SPEC 3): what a script does at an episode, what the
//! console's keys and command line produce, and what the console journals, so that a
//! journal is a script and `sgim run --operator JOURNAL` replays a console session.

use serde::{Deserialize, Serialize};

use crate::math::Real;
use crate::teacher::ProceduralTeacherId;

/// An answer or an injection as the operator gives it: space names and table points, not
/// yet resolved against a world.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum ScriptAnswer {
    /// A procedure: steps as (space name, point in the space's own units).
    Procedure(Vec<(String, Vec<Real>)>),
    /// A policy by pointing: table points touched in order (YuMi world only).
    Pointing(Vec<[Real; 2]>),
    /// No answer.
    Decline,
}

/// How requests are answered when no timed answer is given for them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum AnswerRule {
    /// Every request is declined.
    #[default]
    Decline,
    /// This procedural teacher's rule answers (written `Teacher("ProceduralTeacher1")`
    /// ... `4`; any other name is refused when the script is read).
    Teacher(ProceduralTeacherId),
    /// These answers in order, then declines.
    Fixed(Vec<ScriptAnswer>),
    /// Requests wait for the person at the console ("ask me"). A headless run has no one to
    /// ask: there a request without a timed answer is declined (waiting protocol) or stays
    /// in the inbox until it expires.
    Ask,
    /// The stand-in operator of experiments: every `every` episodes, the top request of the
    /// inbox is answered with the procedural teacher's suggestion, in the kind whose
    /// preview lands nearer the goal (what a person reading the inbox would do), at most
    /// `max` times in the run (every answer of the run counts, whoever gave it). In the
    /// waiting protocol each request is answered so while the answers last, then declined.
    Top {
        /// Episodes between answers.
        every: usize,
        /// Answers at most.
        max: usize,
    },
}

impl AnswerRule {
    /// Whether the rule answers requests as they come (the waiting protocol's rules, which
    /// in the inbox answer each request as it is filed).
    pub fn answers_each(&self) -> bool {
        matches!(self, Self::Teacher(_) | Self::Fixed(_))
    }
}

/// What the operator does.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum OperatorAction {
    /// Runs an answer as an injected episode.
    Inject(ScriptAnswer),
    /// Answers the request open at this episode (a `Decline` answer declines it); in the
    /// inbox, its top request.
    Answer(ScriptAnswer),
    /// Declines the request open at this episode; in the inbox, dismisses its top request.
    Decline,
    /// Answers the inbox's request of this number (a `Decline` answer dismisses it).
    AnswerRequest(usize, ScriptAnswer),
    /// Dismisses the inbox's request of this number.
    Dismiss(usize),
    /// Saves now: into the run's save, or into this file, which becomes the run's save.
    Save(Option<String>),
    /// Ends the run there.
    Stop,
    /// Changes the rule that answers requests.
    Rule(AnswerRule),
    /// Sets the episode budget (the total the run goes to).
    Budget(usize),
}

impl OperatorAction {
    /// Whether the action answers the waiting protocol's request, and so waits for one to
    /// be open at its episode.
    pub fn answers(&self) -> bool {
        matches!(self, Self::Answer(_) | Self::Decline)
    }
}

/// An action and the episode count at which it happens.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimedAction {
    /// When the memory holds this many episodes.
    pub episode: usize,
    /// What to do.
    pub action: OperatorAction,
    /// Whether it was done while the request opened at this episode waited (a journal
    /// says so, so that its replay opens the request first: opening it draws from the
    /// learner's generator). Answers always wait for their request.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub while_asking: bool,
}

impl TimedAction {
    /// `action` at `episode`, not waiting for a request unless it answers one.
    pub fn at(episode: usize, action: OperatorAction) -> Self {
        Self {
            episode,
            action,
            while_asking: false,
        }
    }

    /// Whether it waits for a request to be open at its episode.
    pub fn waits_for_request(&self) -> bool {
        self.while_asking || self.action.answers()
    }
}
