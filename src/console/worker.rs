//! The console's worker: it owns the session's driver, applies the UI's commands between
//! episodes, runs episodes in slices of a few milliseconds (or at the operator's speed),
//! and makes the snapshots the UI draws from. It can be stepped synchronously (tests, the
//! console benchmark) or on its own thread ([`spawn`]), where a panic is caught and
//! reported, the last save kept.

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::panic::AssertUnwindSafe;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::console::command::{Command, Speed, ViewSelection};
use crate::console::load_error::LoadError;
use crate::console::load_request::{ACCEPT_CHANGED, LoadRequest};
use crate::console::snapshot::{ErrorPoint, MapGeometry, RunState, Snapshot};
use crate::math::Real;
use crate::run::driver::{Driver, Progress};
use crate::run::run_summary::RunSummary;
use crate::session::answer_preview::AnswerPreview;
use crate::session::episode_view::EpisodeView;
use crate::session::interest_view::InterestView;
use crate::session::{OperatorAction, SessionEvent};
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

    /// Applies one command.
    pub fn handle(&mut self, command: Command, events: &mut Vec<WorkerEvent>) {
        match command {
            Command::Act(action) => self.act(action, events),
            Command::Preview(answer) => {
                if let Some(driver) = &self.driver {
                    events.push(WorkerEvent::Preview(
                        driver.preview(&answer).map_err(|e| e.to_string()),
                    ));
                }
            }
            Command::Pause(paused) => {
                self.paused = paused;
                self.step_once = false;
                self.credited_at = Instant::now();
            }
            Command::StepOnce => {
                self.paused = true;
                self.step_once = true;
            }
            Command::Speed(speed) => {
                self.speed = speed;
                self.credit = 0.0;
                self.credited_at = Instant::now();
            }
            Command::View(view) => self.view = view,
            Command::Load(request) => self.load(&request, events),
            Command::Quit => self.end(events),
        }
    }

    fn act(&mut self, action: OperatorAction, events: &mut Vec<WorkerEvent>) {
        let Some(driver) = self.driver.as_mut() else {
            events.push(WorkerEvent::Refused("the run has ended".to_string()));
            return;
        };
        let stop = action == OperatorAction::Stop;
        let mut session_events = Vec::new();
        if let Err(error) = driver.apply(action, &mut session_events) {
            events.push(WorkerEvent::Refused(error.to_string()));
        }
        self.absorb(session_events, events, true);
        // A waiting worker looks again: the action may have answered the request (a step
        // finds out at once if it still waits).
        if self.state == RunState::Waiting {
            self.state = RunState::Running;
        }
        // A finished run given a larger budget goes on.
        if self.state == RunState::Finished
            && let Some(driver) = &self.driver
            && driver.episodes() < driver.session().budget()
        {
            self.state = RunState::Running;
        }
        if stop {
            self.end(events);
        }
    }

    fn load(&mut self, request: &LoadRequest, events: &mut Vec<WorkerEvent>) {
        let path = request.path.as_path();
        let same = self.driver.as_ref().and_then(|d| d.save_path()) == Some(path);
        // The save being written by this session is finished first (its lock released);
        // another one is loaded first, so a refused load leaves this session running.
        if same {
            self.end(events);
        }
        match (self.loader)(request) {
            Ok(driver) => {
                if !same {
                    self.end(events);
                }
                self.quit = false;
                self.summary = None;
                self.take(driver);
                events.push(WorkerEvent::Loaded(path.to_path_buf()));
            }
            Err(error) => {
                let path = path.display();
                // The save's own message names `sgim resume`'s option, and runs past the
                // message rows with a run's paths; here the command is named, first.
                let message = match error.changed_world() {
                    Some(changes) => format!(
                        "cannot load {path}: its world changed since the save ({changes}); nothing was loaded: `:load {path} {ACCEPT_CHANGED}` carries on with the files as they are now"
                    ),
                    None => format!("cannot load {path}: {error}"),
                };
                events.push(WorkerEvent::Refused(message));
            }
        }
    }

    /// Finishes the run: last evaluation, save, end-of-run files.
    fn end(&mut self, events: &mut Vec<WorkerEvent>) {
        if let Some(driver) = self.driver.take() {
            self.state = RunState::Finished;
            let closing = format!(
                "outputs in {}, save {}, journal {}",
                driver.out().display(),
                driver
                    .save_path()
                    .map_or_else(|| "none".to_string(), |p| p.display().to_string()),
                driver
                    .journal()
                    .map_or_else(|| "none".to_string(), |j| j.path().display().to_string()),
            );
            match driver.finish() {
                Ok((_, summary)) => {
                    self.summary = Some(summary);
                    events.push(WorkerEvent::Ended(Ok(closing)));
                }
                Err(error) => events.push(WorkerEvent::Ended(Err(error.to_string()))),
            }
        }
        self.quit = true;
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

    /// The share of each strategy (by column) among the recent episodes.
    fn recent_shares(&self, strategies: usize) -> Vec<Real> {
        let mut shares = vec![0.0; strategies];
        for column in &self.recent {
            if let Some(share) = shares.get_mut(*column) {
                *share += 1.0;
            }
        }
        let total = self.recent.len().max(1) as Real;
        shares.iter_mut().for_each(|s| *s /= total);
        shares
    }

    /// The recent pace; none after a second without an episode (paused, waiting).
    fn episodes_per_second(&self) -> Real {
        match (self.rate.front(), self.rate.back()) {
            (_, Some((t1, _))) if t1.elapsed() > Duration::from_secs(1) => 0.0,
            (Some((t0, n0)), Some((t1, n1))) if t1 > t0 => {
                (n1 - n0) as Real / t1.duration_since(*t0).as_secs_f64()
            }
            _ => 0.0,
        }
    }

    /// Previews up to `most` inbox requests not previewed yet ([`Driver::preview_inbox`]).
    pub fn preview_inbox(&mut self, most: usize) -> usize {
        self.driver.as_mut().map_or(0, |d| d.preview_inbox(most))
    }

    /// The view of the last episode, made only when the last episode is another than the
    /// one last made (a copy of the kept one otherwise).
    fn last_episode_view(&self) -> Option<EpisodeView> {
        let number = self.last_episode?;
        let mut kept = self.episode_view.borrow_mut();
        if kept.as_ref().is_none_or(|view| view.number != number) {
            *kept = self.driver.as_ref()?.episode_view(number);
            self.episode_views_made
                .set(self.episode_views_made.get() + 1);
        }
        kept.clone()
    }

    /// How many episode views the worker has made (one per episode drawn, however many
    /// snapshots show it).
    pub fn episode_views_made(&self) -> usize {
        self.episode_views_made.get()
    }

    /// A copy of the state for drawing.
    pub fn snapshot(&self) -> Snapshot {
        let episode = self.last_episode_view();
        let Some(driver) = &self.driver else {
            return Snapshot {
                state: RunState::Finished,
                ..Snapshot::default()
            };
        };
        let session = driver.session();
        let scenario = session.scenario();
        let learner = session.learner();
        let spaces = session.world().spaces().to_vec();
        let strategies: Vec<String> = learner
            .strategies()
            .iter()
            .map(|s| learner.strategy_name(*s))
            .collect();
        let shares = self.recent_shares(strategies.len());
        let episodes_per_second = self.episodes_per_second();
        let state = match self.state {
            RunState::Running if self.paused => RunState::Paused,
            RunState::Running if session.evaluation_due() => RunState::Evaluating,
            other => other,
        };
        Snapshot {
            scenario: scenario.name.clone(),
            algorithm: scenario.algorithm.name().to_string(),
            seed: scenario.seed,
            state,
            paused: self.paused,
            speed: Some(self.speed),
            episodes: learner.memory().len(),
            budget: session.budget(),
            episodes_per_second,
            save_path: driver.save_path().map(Path::to_path_buf),
            saved_ago_s: self.saved_at.map(|t| t.elapsed().as_secs_f64()),
            unsaved: learner.memory().len().saturating_sub(self.saved_episodes),
            out: driver.out().to_path_buf(),
            rule: driver.rule().clone(),
            timeout_s: scenario.operator_timeout_s,
            request: driver.pending_request(),
            inbox: driver.inbox().to_vec(),
            episode,
            map: session.world().yumi().map(|yumi| MapGeometry {
                table: yumi.table().clone(),
                base: yumi.table().to_table(0.0, 0.0),
            }),
            interest: InterestView::of(
                learner,
                &spaces,
                self.view.space,
                self.view.filter,
                self.view.dims,
            ),
            recent_goals: self
                .recent_goals
                .iter()
                .filter(|(space, _)| *space == self.view.space)
                .rev()
                .take(RECENT_GOALS)
                .map(|(_, point)| point.clone())
                .collect(),
            spaces,
            view: self.view,
            strategies,
            strategy_ids: learner.strategies().to_vec(),
            counts: self.counts.clone(),
            recent_shares: shares,
            errors: session
                .evaluations()
                .iter()
                .map(|e| ErrorPoint {
                    episode: e.episode,
                    global: e.global,
                    per_space: e.per_space.clone(),
                })
                .collect(),
            panic: None,
        }
    }
}

/// The UI's end of a worker thread.
pub struct WorkerHandle {
    /// Commands to the worker.
    pub commands: Sender<Command>,
    /// Events from the worker.
    pub events: Receiver<WorkerEvent>,
    /// The latest snapshot (taken by the UI; the worker replaces it).
    pub snapshot: Arc<Mutex<Option<Snapshot>>>,
    pub thread: JoinHandle<()>,
}

/// Runs `worker` on its own thread; snapshots at most every `frame` (every 100 ms at full
/// speed, where heavy panels need not follow each episode; every [`IDLE_SNAPSHOT`] while
/// idle, once the inbox is previewed), and at once after a request, an evaluation, a
/// command, or when the worker goes idle or wakes.
pub fn spawn(worker: Worker, frame: Duration) -> std::io::Result<WorkerHandle> {
    let (commands, command_rx) = std::sync::mpsc::channel();
    let (event_tx, events) = std::sync::mpsc::channel();
    let snapshot = Arc::new(Mutex::new(None));
    let slot = Arc::clone(&snapshot);
    let body = move || {
        let panic_tx = event_tx.clone();
        let result = std::panic::catch_unwind(AssertUnwindSafe(move || {
            worker_loop(worker, &command_rx, &event_tx, &slot, frame);
        }));
        if let Err(payload) = result {
            let message = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "the worker panicked".to_string());
            let _ = panic_tx.send(WorkerEvent::Panicked(message));
        }
    };
    let thread = std::thread::Builder::new()
        .name(WORKER_THREAD.to_string())
        .spawn(body)?;
    Ok(WorkerHandle {
        commands,
        events,
        snapshot,
        thread,
    })
}

fn worker_loop(
    mut worker: Worker,
    commands: &Receiver<Command>,
    events: &Sender<WorkerEvent>,
    slot: &Mutex<Option<Snapshot>>,
    frame: Duration,
) {
    let mut out = Vec::new();
    let mut published = Instant::now() - frame * 4;
    let mut was_idle = worker.idle();
    // Whether the last snapshot previewed an inbox request (more may wait their turn).
    let mut previewing = false;
    loop {
        let mut urgent = false;
        let first = if worker.idle() {
            match commands.recv_timeout(frame) {
                Ok(command) => Some(command),
                Err(RecvTimeoutError::Timeout) => None,
                Err(RecvTimeoutError::Disconnected) => return,
            }
        } else {
            match commands.try_recv() {
                Ok(command) => Some(command),
                Err(TryRecvError::Empty) => None,
                Err(TryRecvError::Disconnected) => return,
            }
        };
        if let Some(command) = first {
            urgent = true;
            worker.handle(command, &mut out);
            while let Ok(command) = commands.try_recv() {
                worker.handle(command, &mut out);
            }
        }
        if worker.ended() {
            publish(&mut worker, slot);
            for event in out.drain(..) {
                let _ = events.send(event);
            }
            // Wait for a load or the UI to go away.
            match commands.recv() {
                Ok(command) => {
                    worker.handle(command, &mut out);
                    continue;
                }
                Err(_) => return,
            }
        }
        worker.work(SLICE, &mut out);
        urgent |= out.iter().any(|e| {
            matches!(
                e,
                WorkerEvent::Session(event)
                    if matches!(**event, SessionEvent::RequestOpened(_) | SessionEvent::Evaluated(_))
            )
        });
        for event in out.drain(..) {
            let _ = events.send(event);
        }
        // Going idle or waking is shown at once; idle, nothing changes but the clocks.
        let idle = worker.idle();
        urgent |= idle != was_idle;
        was_idle = idle;
        let interval = if idle && !previewing {
            IDLE_SNAPSHOT.max(frame)
        } else if worker.speed == Speed::Max && !idle {
            frame.max(Duration::from_millis(100))
        } else {
            frame
        };
        if urgent || published.elapsed() >= interval {
            previewing = publish(&mut worker, slot);
            published = Instant::now();
        }
    }
}

/// Publishes a snapshot; whether it previewed an inbox request.
fn publish(worker: &mut Worker, slot: &Mutex<Option<Snapshot>>) -> bool {
    // One request previewed per snapshot: what the person sees is previewed within a few
    // frames, and the learner's pace does not depend on how often it files.
    let previewed = worker.preview_inbox(1) > 0;
    let snapshot = worker.snapshot();
    if let Ok(mut slot) = slot.lock() {
        *slot = Some(snapshot);
    }
    previewed
}
