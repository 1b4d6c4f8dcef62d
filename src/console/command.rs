//! What the console's UI thread asks of its worker. Operator actions go through the
//! session's driver (and its journal); the rest steers the worker (pause, speed, what the
//! snapshots show) and changes no result.

use crate::console::load_request::LoadRequest;
use crate::session::interest_view::StrategyFilter;
use crate::session::{OperatorAction, ScriptAnswer};

/// How fast the worker runs episodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Speed {
    /// At most this many episodes a second (slow speeds animate each episode).
    PerSecond(u32),
    /// As fast as the machine goes.
    Max,
}

/// The speed steps `+` and `-` move through.
pub const SPEED_STEPS: [u32; 10] = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];

impl Speed {
    /// The next step up (`+`).
    pub fn faster(self) -> Self {
        match self {
            Self::PerSecond(now) => SPEED_STEPS
                .iter()
                .find(|s| **s > now)
                .map_or(Self::Max, |s| Self::PerSecond(*s)),
            Self::Max => Self::Max,
        }
    }

    /// The next step down (`-`).
    pub fn slower(self) -> Self {
        match self {
            Self::PerSecond(now) => Self::PerSecond(
                SPEED_STEPS
                    .iter()
                    .rev()
                    .find(|s| **s < now)
                    .copied()
                    .unwrap_or(SPEED_STEPS[0]),
            ),
            Self::Max => Self::PerSecond(SPEED_STEPS[SPEED_STEPS.len() - 1]),
        }
    }
}

impl std::fmt::Display for Speed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::PerSecond(n) => write!(f, "{n}/s"),
            Self::Max => write!(f, "max"),
        }
    }
}

/// What the interest panel shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewSelection {
    pub space: usize,
    /// One strategy's trees, or the best over strategies.
    pub filter: StrategyFilter,
    /// The two dimensions drawn.
    pub dims: [usize; 2],
}

impl Default for ViewSelection {
    fn default() -> Self {
        Self {
            space: 0,
            filter: StrategyFilter::Best,
            dims: [0, 1],
        }
    }
}

/// A request to the worker.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// An operator action, applied between episodes and journaled.
    Act(OperatorAction),
    /// Preview an answer (the reply is a [`crate::console::worker::WorkerEvent::Preview`]).
    Preview(ScriptAnswer),
    /// Pause or resume.
    Pause(bool),
    /// Run one episode, then pause.
    StepOnce,
    /// Change the speed.
    Speed(Speed),
    /// Change what the interest panel shows.
    View(ViewSelection),
    /// Replace the session by a save's (the UI has confirmed).
    Load(LoadRequest),
    /// Finish the run (last evaluation, save, end-of-run files) and stop.
    Quit,
}
