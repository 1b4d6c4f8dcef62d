//! What the UI draws from: a copy of the worker's state, made at most 30 times a second
//! (the latest one wins), so drawing never waits on the learner.

use std::path::PathBuf;

use crate::console::command::{Speed, ViewSelection};
use crate::learner::Strategy;
use crate::math::Real;
use crate::session::episode_view::EpisodeView;
use crate::session::interest_view::InterestView;
use crate::session::{AnswerRule, RequestView};
use crate::space::OutcomeSpace;
use crate::world::table::{Table, TablePoint};

/// What the worker is doing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RunState {
    /// Running episodes.
    #[default]
    Running,
    /// Paused by the operator.
    Paused,
    /// A request waits for the operator.
    Waiting,
    /// Evaluating the memory.
    Evaluating,
    /// The run has ended (budget spent, or quit).
    Finished,
}

impl RunState {
    /// The status line's word.
    pub fn label(self) -> &'static str {
        match self {
            Self::Running => "RUNNING",
            Self::Paused => "PAUSED",
            Self::Waiting => "WAITING",
            Self::Evaluating => "EVALUATING",
            Self::Finished => "FINISHED",
        }
    }
}

/// The table as the map draws it (the YuMi world only).
#[derive(Clone, Debug, PartialEq)]
pub struct MapGeometry {
    pub table: Table,
    /// The robot's base in table coordinates.
    pub base: TablePoint,
}

impl MapGeometry {
    /// The map's bounds in table coordinates: the table and the robot's base, with a margin.
    pub fn bounds(&self) -> ([Real; 2], [Real; 2]) {
        let [hx, hy] = self.table.half_extents();
        let margin = 0.05;
        let lower = [
            (-hx).min(self.base[0]) - margin,
            (-hy).min(self.base[1]) - margin,
        ];
        let upper = [hx.max(self.base[0]) + margin, hy.max(self.base[1]) + margin];
        (lower, upper)
    }
}

/// One evaluation, for the errors chart.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorPoint {
    /// Episodes when evaluated.
    pub episode: usize,
    /// The global error.
    pub global: Real,
    /// Per space (NaN where not evaluated).
    pub per_space: Vec<Real>,
}

/// A copy of the worker's state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Snapshot {
    /// Scenario name.
    pub scenario: String,
    /// Algorithm name.
    pub algorithm: String,
    pub seed: u64,
    /// What the worker does.
    pub state: RunState,
    /// Whether the operator paused (kept while waiting or saving).
    pub paused: bool,
    /// The worker's speed.
    pub speed: Option<Speed>,
    /// Episodes in the memory.
    pub episodes: usize,
    pub budget: usize,
    /// Episodes per second over the last seconds of running.
    pub episodes_per_second: Real,
    /// The save file, if any.
    pub save_path: Option<PathBuf>,
    /// Seconds since the last save, if one was made in this session.
    pub saved_ago_s: Option<Real>,
    /// Episodes run since the last save.
    pub unsaved: usize,
    /// The run's folder.
    pub out: PathBuf,
    /// The rule for requests.
    pub rule: AnswerRule,
    /// The scenario's operator timeout, seconds.
    pub timeout_s: Real,
    /// The open request, explained (the waiting protocol).
    pub request: Option<RequestView>,
    /// The inbox's requests, explained, best ranked first.
    pub inbox: Vec<RequestView>,
    /// The last episode, replayed for the map.
    pub episode: Option<EpisodeView>,
    /// The table (YuMi world).
    pub map: Option<MapGeometry>,
    /// The outcome spaces.
    pub spaces: Vec<OutcomeSpace>,
    /// What the interest panel shows.
    pub view: ViewSelection,
    /// The interest panel's leaves.
    pub interest: Option<InterestView>,
    /// Goals of recent episodes in the viewed space (own units).
    pub recent_goals: Vec<Vec<Real>>,
    /// The learner's strategies' names, in order.
    pub strategies: Vec<String>,
    /// The learner's strategies, in the same order.
    pub strategy_ids: Vec<Strategy>,
    /// Per space, per strategy: episodes with a goal.
    pub counts: Vec<Vec<usize>>,
    /// Per strategy: its share of the last 1,000 episodes.
    pub recent_shares: Vec<Real>,
    /// Every evaluation.
    pub errors: Vec<ErrorPoint>,
    /// A panic of the worker, if it died.
    pub panic: Option<String>,
}

impl Snapshot {
    /// A strategy's display name.
    pub fn strategy_name(&self, strategy: Strategy) -> String {
        self.strategy_ids
            .iter()
            .position(|s| *s == strategy)
            .and_then(|i| self.strategies.get(i).cloned())
            .unwrap_or_else(|| format!("{strategy:?}"))
    }
}
