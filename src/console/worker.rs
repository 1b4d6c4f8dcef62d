//! The console's worker: it owns the session's driver, applies the UI's commands between
//! episodes, runs episodes in slices of a few milliseconds (or at the operator's speed),
//! and makes the snapshots the UI draws from. It can be stepped synchronously (tests, the
//! console benchmark) or on its own thread ([`spawn`], in the child `worker_thread.rs`),
//! where a panic is caught and reported, the last save kept. The UI's commands are applied
//! in the child `worker_commands.rs`, the snapshots made in `worker_snapshot.rs`.

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use crate::console::command::{Speed, ViewSelection};
use crate::console::load_error::LoadError;
use crate::console::load_request::LoadRequest;
use crate::console::snapshot::RunState;
use crate::math::Real;
use crate::run::driver::{Driver, Progress};
use crate::run::run_summary::RunSummary;
use crate::session::SessionEvent;
use crate::session::answer_preview::AnswerPreview;
use crate::session::episode_view::EpisodeView;
use crate::world::World;

/// Episodes the strategy shares are measured over.
pub const RECENT_EPISODES: usize = 1_000;
/// Recent goals the interest panel marks.
pub const RECENT_GOALS: usize = 30;
/// The longest the worker runs before looking at its commands again.
pub const SLICE: Duration = Duration::from_millis(5);
/// How often an idle worker (paused, waiting, finished) publishes a snapshot when nothing
/// happened: only the clocks it shows ("saved 3 s ago", the pace falling to 0) change.
pub const IDLE_SNAPSHOT: Duration = Duration::from_secs(1);

/// What the worker tells the UI besides snapshots.
#[derive(Clone, Debug, PartialEq)]
pub enum WorkerEvent {
    /// A session event worth the log (episodes only when the operator made them).
    Session(Box<SessionEvent>),
    /// The preview of an answer, or why it cannot be used.
    Preview(Result<AnswerPreview, String>),
    /// An operator action or a load was refused (why); nothing changed.
    Refused(String),
    /// A save was loaded and replaces the session.
    Loaded(PathBuf),
    /// The run ended and its files were written (where they are), or could not be.
    Ended(Result<String, String>),
    /// The worker panicked; the last save is kept.
    Panicked(String),
    /// An episode the person made (an answer, after its `AnswerLanded`, or an injection),
    /// for the map to replay.
    Replay(Box<EpisodeView>),
}

/// The name of the worker's thread, by which the terminal's panic hook tells it from the
/// UI's.
pub const WORKER_THREAD: &str = "sgim-worker";

/// Builds the driver of a save the operator loads.
pub type Loader = Box<dyn Fn(&LoadRequest) -> Result<Driver, LoadError> + Send>;

/// The worker's state.
pub struct Worker {
    driver: Option<Driver>,
    loader: Loader,
    paused: bool,
    step_once: bool,
    speed: Speed,
    credit: Real,
    credited_at: Instant,
    view: ViewSelection,
    state: RunState,
    counts: Vec<Vec<usize>>,
    recent: VecDeque<usize>,
    recent_goals: VecDeque<(usize, Vec<Real>)>,
    last_episode: Option<usize>,
    /// The map's view of the last episode, made once per episode: it replays the episode's
    /// policy, and making it for every snapshot re-simulated a 2,000-point injection every
    /// 33 ms of an idle console (issue 21).
    /// (Kept behind a cell: a snapshot is taken from a shared worker.)
    episode_view: RefCell<Option<EpisodeView>>,
    /// Episode views made, for the tests of that cache.
    episode_views_made: Cell<usize>,
    rate: VecDeque<(Instant, usize)>,
    saved_at: Option<Instant>,
    saved_episodes: usize,
    quit: bool,
    summary: Option<RunSummary>,
    /// The learner's strategies (counted per episode without asking the driver).
    strategies: Vec<crate::learner::Strategy>,
}

impl Worker {
    /// A worker over `driver`, running at full speed.
    pub fn new(driver: Driver, loader: Loader) -> Self {
        let mut worker = Self {
            driver: None,
            loader,
            paused: false,
            step_once: false,
            speed: Speed::Max,
            credit: 0.0,
            credited_at: Instant::now(),
            view: ViewSelection::default(),
            state: RunState::Running,
            counts: Vec::new(),
            recent: VecDeque::new(),
            recent_goals: VecDeque::new(),
            last_episode: None,
            episode_view: RefCell::new(None),
            episode_views_made: Cell::new(0),
            rate: VecDeque::new(),
            saved_at: None,
            saved_episodes: 0,
            quit: false,
            summary: None,
            strategies: Vec::new(),
        };
        worker.take(driver);
        worker
    }

    /// Starts counting over a (new) driver's memory.
    fn take(&mut self, driver: Driver) {
        let learner = driver.session().learner();
        let spaces = driver.session().world().spaces().len();
        self.counts = vec![vec![0; learner.strategies().len()]; spaces];
        self.recent.clear();
        self.recent_goals.clear();
        let episodes = learner.memory().episodes();
        self.strategies = learner.strategies().to_vec();
        for episode in episodes {
            let goal = episode.goal.as_ref().map(|g| (g.goal.space, &g.goal.point));
            self.count(episode.strategy, goal);
        }
        self.last_episode = episodes.len().checked_sub(1);
        // Another driver's episode of the same number is another episode.
        self.episode_view = RefCell::new(None);
        self.saved_episodes = episodes.len();
        self.state = RunState::Running;
        self.driver = Some(driver);
    }

    fn count(&mut self, strategy: crate::learner::Strategy, goal: Option<(usize, &Vec<Real>)>) {
        let Some(column) = self.strategies.iter().position(|s| *s == strategy) else {
            return;
        };
        if let Some((space, point)) = goal {
            if let Some(cell) = self
                .counts
                .get_mut(space)
                .and_then(|row| row.get_mut(column))
            {
                *cell += 1;
            }
            self.recent_goals.push_back((space, point.clone()));
            if self.recent_goals.len() > RECENT_GOALS * 8 {
                self.recent_goals.pop_front();
            }
        }
        self.recent.push_back(column);
        if self.recent.len() > RECENT_EPISODES {
            self.recent.pop_front();
        }
    }

    /// The driver, while the run goes on.
    pub fn driver(&self) -> Option<&Driver> {
        self.driver.as_ref()
    }

    /// Whether the worker has nothing to do until a command comes.
    pub fn idle(&self) -> bool {
        self.driver.is_none()
            || (self.paused && !self.step_once)
            || matches!(self.state, RunState::Waiting | RunState::Finished)
    }

    /// Whether the run has ended and its files are written.
    pub fn ended(&self) -> bool {
        self.quit
    }

    /// The end-of-run summary, once ended.
    pub fn summary(&self) -> Option<&RunSummary> {
        self.summary.as_ref()
    }

    /// Runs for at most `slice` of wall time: as many episodes as the speed allows, one
    /// when stepping once, none when idle.
    pub fn work(&mut self, slice: Duration, events: &mut Vec<WorkerEvent>) {
        let started = Instant::now();
        let mut session_events = Vec::new();
        while !self.idle() {
            if let Speed::PerSecond(rate) = self.speed
                && !self.step_once
            {
                let now = Instant::now();
                let gained = now.duration_since(self.credited_at).as_secs_f64() * rate as Real;
                self.credited_at = now;
                self.credit = (self.credit + gained).min(rate as Real * 0.25 + 1.0);
                if self.credit < 1.0 {
                    break;
                }
            }
            let Some(driver) = self.driver.as_mut() else {
                break;
            };
            let before = driver.episodes();
            let progress = match driver.step(&mut session_events) {
                Ok(progress) => progress,
                Err(error) => {
                    session_events.push(SessionEvent::Error(format!(
                        "the run's outputs cannot be written ({error}); paused"
                    )));
                    self.paused = true;
                    break;
                }
            };
            let ran = driver.episodes() > before;
            self.state = match progress {
                Progress::Ran => RunState::Running,
                Progress::Waiting => RunState::Waiting,
                Progress::Finished => RunState::Finished,
            };
            self.absorb(std::mem::take(&mut session_events), events, false);
            if ran {
                self.credit -= 1.0;
                if self.step_once {
                    self.step_once = false;
                }
            }
            if started.elapsed() >= slice {
                break;
            }
        }
        self.absorb(session_events, events, false);
    }

    /// Keeps the counters current and passes on what the log shows; `person`: the events
    /// of the operator's own action, whose episode the map replays (a rule's answers and a
    /// script's injections, made while the learner runs, are not replayed).
    fn absorb(
        &mut self,
        session_events: Vec<SessionEvent>,
        events: &mut Vec<WorkerEvent>,
        person: bool,
    ) {
        for event in session_events {
            match &event {
                SessionEvent::Episode(report) => {
                    let goal = report.goal.as_ref().map(|g| (g.space, &g.point));
                    self.count(report.strategy, goal);
                    self.last_episode = Some(report.number);
                    let now = Instant::now();
                    self.rate.push_back((now, report.number + 1));
                    while self
                        .rate
                        .front()
                        .is_some_and(|(t, _)| now.duration_since(*t) > Duration::from_secs(3))
                    {
                        self.rate.pop_front();
                    }
                    if report.operator_made {
                        events.push(WorkerEvent::Session(Box::new(event)));
                    }
                }
                SessionEvent::Saved(report) => {
                    self.saved_at = Some(Instant::now());
                    self.saved_episodes = report.episodes;
                    events.push(WorkerEvent::Session(Box::new(event)));
                }
                _ => {
                    // What the person made is replayed on the map: an answer (after what
                    // it did is said) and an injection.
                    let made = match &event {
                        SessionEvent::AnswerLanded(effect) if person => Some(effect.episode),
                        SessionEvent::Injected { episode } if person => Some(*episode),
                        _ => None,
                    };
                    let view = made.and_then(|number| self.driver.as_ref()?.episode_view(number));
                    events.push(WorkerEvent::Session(Box::new(event)));
                    if let Some(view) = view {
                        events.push(WorkerEvent::Replay(Box::new(view)));
                    }
                }
            }
        }
    }

    /// Previews up to `most` inbox requests not previewed yet ([`Driver::preview_inbox`]).
    pub fn preview_inbox(&mut self, most: usize) -> usize {
        self.driver.as_mut().map_or(0, |d| d.preview_inbox(most))
    }

    /// How many episode views the worker has made (one per episode drawn, however many
    /// snapshots show it).
    pub fn episode_views_made(&self) -> usize {
        self.episode_views_made.get()
    }
}

#[path = "worker_commands.rs"]
mod commands;

#[path = "worker_snapshot.rs"]
mod snapshot_of;

#[path = "worker_thread.rs"]
mod thread;
pub use thread::{WorkerHandle, spawn};
