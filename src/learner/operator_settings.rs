//! How the learner asks the operator (SPEC 3), a scenario's `operator: (...)`: into an
//! inbox the person reads when they like (the default), or by waiting for each answer, the
//! scripted protocol of the paper's teachers.

use serde::{Deserialize, Serialize};

/// Largest inbox a scenario may ask for: a person reads a handful of requests, and the
/// inbox is ranked by a sort at every filing.
pub const MAX_INBOX: usize = 100;

/// Whether the learner waits for the operator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum OperatorMode {
    /// A drawn operator strategy files a request into the inbox and the episode runs at
    /// once with the best autonomous strategy for the goal: the learner never waits.
    #[default]
    Inbox,
    /// The episode waits for the answer (a script gives it at once, a console within
    /// `operator_timeout_s`): the protocol of the paper's teachers, and the one every save,
    /// script and journal made before the inbox was written for.
    Wait,
}

/// The operator settings of a scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OperatorSettings {
    /// Inbox or wait.
    pub mode: OperatorMode,
    /// Requests the inbox keeps at most (1 to [`MAX_INBOX`]).
    pub inbox: usize,
    /// Episodes after which an unanswered request expires (at least 1).
    pub expire_episodes: usize,
}

impl Default for OperatorSettings {
    fn default() -> Self {
        Self {
            mode: OperatorMode::Inbox,
            inbox: 5,
            expire_episodes: 2_000,
        }
    }
}

impl OperatorSettings {
    /// The settings of the waiting protocol (old saves, scripts and tests of it).
    pub fn wait() -> Self {
        Self {
            mode: OperatorMode::Wait,
            ..Self::default()
        }
    }

    /// What is wrong with the settings, as (field, message), if anything.
    pub fn problem(&self) -> Option<(String, String)> {
        if !(1..=MAX_INBOX).contains(&self.inbox) {
            return Some((
                "operator.inbox".to_string(),
                format!("{} requests: the inbox keeps 1 to {MAX_INBOX}", self.inbox),
            ));
        }
        if self.expire_episodes == 0 {
            return Some((
                "operator.expire_episodes".to_string(),
                "0 episodes: a request must stay at least one episode".to_string(),
            ));
        }
        None
    }
}
