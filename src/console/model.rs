//! The console's UI state and its update: every key, mouse event, tick and worker message
//! becomes a change of the model and, perhaps, commands for the worker. Pure: no terminal,
//! no thread, no clock (ticks carry the time that passed), so tests drive it directly.

use std::collections::VecDeque;
use std::path::PathBuf;

use ratatui::layout::Rect;

use crate::console::command::{Command, Speed, ViewSelection};
use crate::console::command_line::{TypedCommand, parse_command};
use crate::console::form::{Form, FormKind, FormPurpose};
use crate::console::panels::point_text as format_point;
use crate::console::snapshot::{RunState, Snapshot};
use crate::console::worker::WorkerEvent;
use crate::learner::{OperatorRequest, Strategy};
use crate::math::Real;
use crate::session::answer_preview::validate;
use crate::session::interest_view::StrategyFilter;
use crate::session::{AnswerRule, DeclinedBy, OperatorAction, SessionEvent};
use crate::world::table::TablePoint;

/// Lines the event log keeps.
pub const LOG_LINES: usize = 200;

/// A key, as the console reads it (the terminal adapter translates crossterm's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// A printable character.
    Char(char),
    /// Enter.
    Enter,
    /// Escape.
    Esc,
    /// Backspace.
    Backspace,
    /// Tab.
    Tab,
    /// Shift-Tab.
    BackTab,
    /// Arrow up.
    Up,
    /// Arrow down.
    Down,
    /// Arrow left.
    Left,
    /// Arrow right.
    Right,
    /// Ctrl-C.
    CtrlC,
    /// Ctrl-D.
    CtrlD,
}

/// A mouse event at a terminal cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MouseKind {
    /// The pointer moved.
    Moved,
    /// The left button was pressed.
    Click,
}

/// What the model is told.
#[derive(Clone, Debug, PartialEq)]
pub enum Message {
    /// A key.
    Key(Key),
    /// A mouse event at (column, row).
    Mouse(MouseKind, u16, u16),
    /// Time passed, seconds.
    Tick(Real),
    /// A new snapshot.
    Snapshot(Box<Snapshot>),
    /// A worker event.
    Worker(Box<WorkerEvent>),
}

/// The panels `Tab` cycles through (the reduced layout shows one of them beside the map).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Panel {
    /// The interest map.
    #[default]
    Interest,
    /// Strategy choices.
    Strategies,
    /// The errors chart.
    Errors,
    /// The event log.
    Log,
}

impl Panel {
    fn next(self) -> Self {
        match self {
            Self::Interest => Self::Strategies,
            Self::Strategies => Self::Errors,
            Self::Errors => Self::Log,
            Self::Log => Self::Interest,
        }
    }

    fn previous(self) -> Self {
        match self {
            Self::Interest => Self::Log,
            Self::Strategies => Self::Interest,
            Self::Errors => Self::Strategies,
            Self::Log => Self::Errors,
        }
    }
}

/// A path typed for saving as or loading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathPurpose {
    /// Save as.
    SaveAs,
    /// Load.
    Load,
}

/// What the operator confirms.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Confirm {
    /// Loading this save discards the unsaved episodes.
    Load(PathBuf),
    /// Quitting (the run is saved on quit; the question is whether to stop).
    Quit,
}

/// What the keys go to.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Mode {
    /// The panels.
    #[default]
    Normal,
    /// The help screen.
    Help,
    /// The answer or injection form.
    Form(Form),
    /// The command line, with the last error.
    CommandLine(String, Option<String>),
    /// A path being typed, with the last error.
    Path(PathPurpose, String, Option<String>),
    /// A question waiting for y or n.
    Confirm(Confirm),
}

/// The console's state.
#[derive(Clone, Debug, Default)]
pub struct Model {
    /// The latest snapshot.
    pub snapshot: Snapshot,
    /// The event log, oldest first.
    pub log: VecDeque<String>,
    /// What the keys go to.
    pub mode: Mode,
    /// The focused panel (the one shown beside the map in the reduced layout).
    pub panel: Panel,
    /// What the interest panel shows.
    pub view: ViewSelection,
    /// The errors chart on a log scale.
    pub log_scale: bool,
    /// Where the table map was last drawn (its inner area), to turn cells into metres.
    pub map_area: Option<Rect>,
    /// The pointer's table coordinates, when over the map.
    pub pointer: Option<TablePoint>,
    /// Seconds left before the open request is declined.
    pub countdown: Option<Real>,
    /// The request the countdown belongs to (not its episode count: a decline adds no
    /// episode, so the next request may open at the same count and needs its own time).
    countdown_for: Option<OperatorRequest>,
    /// A message for the line above the keys: (text, is an error).
    pub message: Option<(String, bool)>,
    /// The speed asked for.
    pub speed: Option<Speed>,
    /// Whether the operator paused.
    pub paused: bool,
    /// Quit was asked; waiting for the worker to finish the run.
    pub quitting: bool,
    /// The UI should exit now.
    pub exit: bool,
    /// ASCII markers instead of braille.
    pub ascii: bool,
    /// Where the ended run's files are (said once the terminal is restored).
    pub closing: Option<String>,
}

impl Model {
    /// A model before the first snapshot.
    pub fn new(ascii: bool) -> Self {
        Self {
            ascii,
            speed: Some(Speed::Max),
            ..Self::default()
        }
    }

    /// Adds a line to the event log.
    pub fn log_line(&mut self, line: impl Into<String>) {
        self.log.push_back(line.into());
        while self.log.len() > LOG_LINES {
            self.log.pop_front();
        }
    }

    fn say(&mut self, text: impl Into<String>) {
        self.message = Some((text.into(), false));
    }

    fn complain(&mut self, text: impl Into<String>) {
        self.message = Some((text.into(), true));
    }

    /// Whether the operator is typing (the request's countdown pauses).
    pub fn typing(&self) -> bool {
        matches!(
            self.mode,
            Mode::Form(_) | Mode::CommandLine(..) | Mode::Path(..)
        )
    }

    /// Applies a message; returns the commands for the worker.
    pub fn update(&mut self, message: Message) -> Vec<Command> {
        let mut commands = Vec::new();
        match message {
            Message::Key(key) => self.key(key, &mut commands),
            Message::Mouse(kind, column, row) => self.mouse(kind, column, row),
            Message::Tick(seconds) => self.tick(seconds, &mut commands),
            Message::Snapshot(snapshot) => self.take_snapshot(*snapshot),
            Message::Worker(event) => self.worker_event(*event),
        }
        commands
    }

    fn take_snapshot(&mut self, snapshot: Snapshot) {
        match (&snapshot.request, &self.countdown_for) {
            (Some(view), shown) if shown.as_ref() != Some(&view.request) => {
                self.countdown = Some(snapshot.timeout_s);
                self.countdown_for = Some(view.request.clone());
            }
            (None, _) => {
                self.countdown = None;
                self.countdown_for = None;
            }
            _ => {}
        }
        self.snapshot = snapshot;
    }

    fn tick(&mut self, seconds: Real, commands: &mut Vec<Command>) {
        let asking = self.snapshot.rule == AnswerRule::Ask && self.snapshot.request.is_some();
        if !asking || self.typing() {
            return;
        }
        if let Some(left) = self.countdown.as_mut() {
            *left -= seconds;
            if *left <= 0.0 {
                self.countdown = Some(0.0);
                self.log_line("request timed out: declined");
                commands.push(Command::Act(OperatorAction::Decline));
                // Until the worker's next snapshot, do not decline again.
                self.countdown = None;
            }
        }
    }

    fn key(&mut self, key: Key, commands: &mut Vec<Command>) {
        if key == Key::CtrlC {
            self.quit(commands, true);
            return;
        }
        match std::mem::take(&mut self.mode) {
            Mode::Normal => self.normal_key(key, commands),
            Mode::Help => {
                if !matches!(key, Key::Esc | Key::Char('?' | 'q') | Key::Enter) {
                    self.mode = Mode::Help;
                }
            }
            Mode::Form(form) => self.form_key(form, key, commands),
            Mode::CommandLine(text, error) => self.command_key(text, error, key, commands),
            Mode::Path(purpose, text, error) => self.path_key(purpose, text, error, key, commands),
            Mode::Confirm(what) => match key {
                Key::Char('y' | 'Y') => match what {
                    Confirm::Load(path) => {
                        self.say(format!("loading {}", path.display()));
                        commands.push(Command::Load(path));
                    }
                    Confirm::Quit => self.quit(commands, true),
                },
                Key::Char('n' | 'N') | Key::Esc => self.say("cancelled"),
                _ => self.mode = Mode::Confirm(what),
            },
        }
    }

    fn normal_key(&mut self, key: Key, commands: &mut Vec<Command>) {
        let request_open = self.snapshot.request.is_some();
        match key {
            Key::Char(' ') => {
                self.paused = !self.paused;
                commands.push(Command::Pause(self.paused));
            }
            Key::Char('.') => {
                self.paused = true;
                commands.push(Command::StepOnce);
            }
            Key::Char('+') | Key::Char('=') => self.set_speed(true, commands),
            Key::Char('-') => self.set_speed(false, commands),
            Key::Char('a') if request_open => self.open_answer_form(false),
            Key::Char('a') => self.complain("no request is open: i or p injects instead"),
            Key::Char('t') if request_open => self.open_answer_form(true),
            Key::Char('t') => {
                self.complain("no request is open: the teacher's suggestion answers one")
            }
            Key::Char('d') | Key::CtrlD if request_open => {
                commands.push(Command::Act(OperatorAction::Decline));
            }
            Key::Char('d') | Key::CtrlD => self.complain("no request is open"),
            Key::Char('i') => {
                self.mode = Mode::Form(Form::new(FormPurpose::Inject, FormKind::Procedure));
            }
            Key::Char('p') => {
                self.mode = Mode::Form(Form::new(FormPurpose::Inject, FormKind::Pointing));
            }
            Key::Char('r') => {
                let next = next_rule(&self.snapshot.rule);
                self.say(format!("requests: {}", rule_label(&next)));
                commands.push(Command::Act(OperatorAction::Rule(next)));
            }
            Key::Char('s') if self.snapshot.save_path.is_some() => {
                commands.push(Command::Act(OperatorAction::Save(None)));
                self.say("saving");
            }
            Key::Char('s') | Key::Char('S') => {
                let text = self
                    .snapshot
                    .save_path
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default();
                self.mode = Mode::Path(PathPurpose::SaveAs, text, None);
            }
            Key::Char('o') => self.mode = Mode::Path(PathPurpose::Load, String::new(), None),
            Key::Char('q') => self.quit(commands, false),
            Key::Char('?') => self.mode = Mode::Help,
            Key::Char(':') => self.mode = Mode::CommandLine(String::new(), None),
            Key::Tab => self.panel = self.panel.next(),
            Key::BackTab => self.panel = self.panel.previous(),
            Key::Char(c @ '1'..='5') => {
                let space = c as usize - '1' as usize;
                if space < self.snapshot.spaces.len().max(1) {
                    self.view.space = space;
                    self.view.dims = [0, 1];
                    commands.push(Command::View(self.view));
                }
            }
            Key::Char(']') => self.cycle_strategy(1, commands),
            Key::Char('[') => self.cycle_strategy(-1, commands),
            Key::Char('>') => self.cycle_dims(1, commands),
            Key::Char('<') => self.cycle_dims(-1, commands),
            Key::Char('l') => self.log_scale = !self.log_scale,
            Key::Esc => self.message = None,
            _ => {}
        }
    }

    fn set_speed(&mut self, faster: bool, commands: &mut Vec<Command>) {
        let now = self.speed.unwrap_or(Speed::Max);
        let speed = if faster { now.faster() } else { now.slower() };
        self.speed = Some(speed);
        self.say(format!("speed {speed}"));
        commands.push(Command::Speed(speed));
    }

    fn cycle_strategy(&mut self, step: i64, commands: &mut Vec<Command>) {
        let strategies = self.strategy_list();
        // Position 0 is "best over strategies".
        let count = strategies.len() as i64 + 1;
        let now = match self.view.filter {
            StrategyFilter::Best => 0,
            StrategyFilter::Only(s) => strategies
                .iter()
                .position(|x| *x == s)
                .map_or(0, |i| i as i64 + 1),
        };
        let next = (now + step).rem_euclid(count);
        self.view.filter = if next == 0 {
            StrategyFilter::Best
        } else {
            StrategyFilter::Only(strategies[next as usize - 1])
        };
        commands.push(Command::View(self.view));
    }

    /// The learner's strategies that have a tree in the viewed space.
    fn strategy_list(&self) -> Vec<Strategy> {
        self.snapshot.strategy_ids.clone()
    }

    fn cycle_dims(&mut self, step: i64, commands: &mut Vec<Command>) {
        let dims = self
            .snapshot
            .spaces
            .get(self.view.space)
            .map_or(2, |s| s.dims());
        let pairs: Vec<[usize; 2]> = (0..dims)
            .flat_map(|a| ((a + 1)..dims).map(move |b| [a, b]))
            .collect();
        if pairs.len() <= 1 {
            return;
        }
        let now = pairs.iter().position(|p| *p == self.view.dims).unwrap_or(0) as i64;
        self.view.dims = pairs[(now + step).rem_euclid(pairs.len() as i64) as usize];
        commands.push(Command::View(self.view));
    }

    fn open_answer_form(&mut self, suggested: bool) {
        let Some(request) = &self.snapshot.request else {
            return;
        };
        let kind = match request.request.strategy {
            Strategy::OperatorPolicy => FormKind::Pointing,
            _ => FormKind::Procedure,
        };
        let form = match (&request.suggestion, suggested) {
            (Some(answer), true) => {
                Form::filled(FormPurpose::Answer, answer, &self.snapshot.spaces)
            }
            (None, true) => {
                self.complain("no teacher's suggestion for this request");
                Form::new(FormPurpose::Answer, kind)
            }
            _ => Form::new(FormPurpose::Answer, kind),
        };
        self.mode = Mode::Form(form);
    }

    fn form_key(&mut self, mut form: Form, key: Key, commands: &mut Vec<Command>) {
        match key {
            Key::Esc => {
                if form.purpose == FormPurpose::Answer {
                    self.say("form closed; the request stays open (a answers, d declines)");
                }
                return;
            }
            Key::CtrlD if form.purpose == FormPurpose::Answer => {
                commands.push(Command::Act(OperatorAction::Decline));
                return;
            }
            Key::Char(c @ '0'..='3') => form.set_tag(c as usize - '0' as usize),
            Key::Char('p') => form.toggle_kind(),
            Key::Char('t') if form.purpose == FormPurpose::Answer => {
                if let Some(answer) = self
                    .snapshot
                    .request
                    .as_ref()
                    .and_then(|r| r.suggestion.clone())
                {
                    form = Form::filled(FormPurpose::Answer, &answer, &self.snapshot.spaces);
                }
            }
            Key::Char(' ') => form.add_point(form.crosshair),
            Key::Backspace => form.remove_last(),
            Key::Up => form.move_crosshair(0, 1),
            Key::Down => form.move_crosshair(0, -1),
            Key::Left => form.move_crosshair(-1, 0),
            Key::Right => form.move_crosshair(1, 0),
            Key::Enter => {
                let answer = form.answer(&self.snapshot.spaces);
                let table = self.snapshot.map.as_ref().map(|m| &m.table);
                if let Err(error) = validate(&answer, &self.snapshot.spaces, table) {
                    form.error = Some(error.to_string());
                    form.preview = None;
                } else if form.preview.is_some() {
                    let action = match form.purpose {
                        FormPurpose::Answer => OperatorAction::Answer(answer),
                        FormPurpose::Inject => OperatorAction::Inject(answer),
                    };
                    commands.push(Command::Act(action));
                    self.say("sent");
                    return;
                } else {
                    form.error = None;
                    commands.push(Command::Preview(answer));
                }
            }
            // In a form, other keys are the form's: a `q` does not quit.
            _ => {}
        }
        self.mode = Mode::Form(form);
    }

    fn command_key(
        &mut self,
        mut text: String,
        error: Option<String>,
        key: Key,
        commands: &mut Vec<Command>,
    ) {
        match key {
            Key::Esc => return,
            Key::Enter => match parse_command(&text) {
                Ok(typed) => {
                    self.typed(typed, commands);
                    return;
                }
                Err(problem) => {
                    self.mode = Mode::CommandLine(text, Some(problem.to_string()));
                    return;
                }
            },
            Key::Backspace if text.pop().is_none() => return,
            Key::Char(c) => text.push(c),
            _ => {}
        }
        let error = if key == Key::Enter { error } else { None };
        self.mode = Mode::CommandLine(text, error);
    }

    fn typed(&mut self, typed: TypedCommand, commands: &mut Vec<Command>) {
        match typed {
            TypedCommand::Act(action) => {
                if let OperatorAction::Inject(answer) | OperatorAction::Answer(answer) = &action {
                    let table = self.snapshot.map.as_ref().map(|m| &m.table);
                    if let Err(error) = validate(answer, &self.snapshot.spaces, table) {
                        self.complain(error.to_string());
                        return;
                    }
                }
                commands.push(Command::Act(action));
            }
            TypedCommand::Load(path) => self.load(path, commands),
            TypedCommand::Speed(speed) => {
                self.speed = Some(speed);
                commands.push(Command::Speed(speed));
            }
            TypedCommand::Quit => self.quit(commands, false),
        }
    }

    fn path_key(
        &mut self,
        purpose: PathPurpose,
        mut text: String,
        _error: Option<String>,
        key: Key,
        commands: &mut Vec<Command>,
    ) {
        match key {
            Key::Esc => return,
            Key::Enter if text.trim().is_empty() => {
                self.mode = Mode::Path(purpose, text, Some("type a path".to_string()));
                return;
            }
            Key::Enter => {
                let path = text.trim().to_string();
                match purpose {
                    PathPurpose::SaveAs => {
                        commands.push(Command::Act(OperatorAction::Save(Some(path))));
                        self.say("saving");
                    }
                    PathPurpose::Load => self.load(PathBuf::from(path), commands),
                }
                return;
            }
            Key::Backspace => {
                text.pop();
            }
            Key::Char(c) => text.push(c),
            _ => {}
        }
        self.mode = Mode::Path(purpose, text, None);
    }

    fn load(&mut self, path: PathBuf, commands: &mut Vec<Command>) {
        if self.snapshot.unsaved > 0 {
            self.mode = Mode::Confirm(Confirm::Load(path));
        } else {
            commands.push(Command::Load(path));
        }
    }

    fn quit(&mut self, commands: &mut Vec<Command>, confirmed: bool) {
        if self.quitting || self.snapshot.state == RunState::Finished && self.snapshot.episodes == 0
        {
            // A second quit while the run finishes forces the exit.
            self.exit = true;
            return;
        }
        if !confirmed && self.snapshot.unsaved > 0 {
            self.mode = Mode::Confirm(Confirm::Quit);
            return;
        }
        self.quitting = true;
        self.say("finishing the run: last evaluation, save, figures...");
        commands.push(Command::Quit);
    }

    fn mouse(&mut self, kind: MouseKind, column: u16, row: u16) {
        let point = self.table_point(column, row);
        self.pointer = point;
        if kind == MouseKind::Click
            && let (Some(point), Mode::Form(form)) = (point, &mut self.mode)
        {
            form.add_point(point);
        }
    }

    /// The table coordinates under a terminal cell of the map, if it is one.
    pub fn table_point(&self, column: u16, row: u16) -> Option<TablePoint> {
        let area = self.map_area?;
        let map = self.snapshot.map.as_ref()?;
        if !(area.x..area.x + area.width).contains(&column)
            || !(area.y..area.y + area.height).contains(&row)
        {
            return None;
        }
        let (lower, upper) = crate::console::panels::table_map::bounds(map);
        let fx = (Real::from(column - area.x) + 0.5) / Real::from(area.width.max(1));
        let fy = (Real::from(row - area.y) + 0.5) / Real::from(area.height.max(1));
        let x = lower[0] + fx * (upper[0] - lower[0]);
        let y = upper[1] - fy * (upper[1] - lower[1]);
        let [hx, hy] = map.table.half_extents();
        (x.abs() <= hx && y.abs() <= hy).then_some([x, y])
    }

    fn worker_event(&mut self, event: WorkerEvent) {
        match event {
            WorkerEvent::Session(event) => self.session_event(*event),
            WorkerEvent::Preview(result) => {
                if let Mode::Form(form) = &mut self.mode {
                    match result {
                        Ok(preview) => {
                            let steps: Vec<String> = preview
                                .steps
                                .iter()
                                .map(|s| {
                                    format!(
                                        "{} (off by {:.3})",
                                        format_point(&s.adapted),
                                        s.distance
                                    )
                                })
                                .collect();
                            let adapted = if steps.is_empty() {
                                String::new()
                            } else {
                                format!("; adapted to {}", steps.join(" | "))
                            };
                            form.preview = Some(format!(
                                "policy of {} primitives{adapted}; Enter sends",
                                preview.policy_size
                            ));
                            form.error = None;
                        }
                        Err(message) => {
                            form.error = Some(message);
                            form.preview = None;
                        }
                    }
                }
            }
            WorkerEvent::Refused(message) => {
                if let Mode::Form(form) = &mut self.mode {
                    form.error = Some(message.clone());
                }
                self.log_line(format!("refused: {message}"));
                self.complain(message);
            }
            WorkerEvent::Loaded(path) => {
                self.log_line(format!("loaded {}", path.display()));
                self.say(format!("loaded {}", path.display()));
                self.quitting = false;
            }
            WorkerEvent::Ended(result) => {
                match result {
                    Ok(closing) => {
                        self.log_line(format!("run finished; {closing}"));
                        self.closing = Some(closing);
                    }
                    Err(message) => {
                        self.log_line(format!("the run's files could not be written: {message}"))
                    }
                }
                if self.quitting {
                    self.exit = true;
                }
            }
            WorkerEvent::Panicked(message) => {
                self.log_line(format!(
                    "the learner stopped: {message}; the last save is kept"
                ));
                self.complain(format!("the learner stopped: {message}"));
                self.snapshot.panic = Some(message);
            }
        }
    }

    fn session_event(&mut self, event: SessionEvent) {
        let line = match event {
            SessionEvent::Episode(report) => {
                let reached: Vec<String> = report
                    .outcomes
                    .iter()
                    .enumerate()
                    .filter_map(|(i, p)| {
                        let name = self.snapshot.spaces.get(i).map_or("?", |s| s.name.as_str());
                        p.as_ref().map(|p| format!("{name} {}", format_point(p)))
                    })
                    .collect();
                let distance = report
                    .goal_distance
                    .map(|d| format!(", {d:.3} from the goal"))
                    .unwrap_or_default();
                format!(
                    "episode {} ({}, {} primitives): {}{distance}",
                    report.number,
                    report.strategy_name,
                    report.policy_size,
                    if reached.is_empty() {
                        "nothing reached".to_string()
                    } else {
                        reached.join(", ")
                    }
                )
            }
            SessionEvent::RequestOpened(view) => format!(
                "request at episode {}: {} goal {} in {}",
                view.episode,
                view.strategy_name,
                format_point(&view.request.goal.point),
                view.space_name
            ),
            SessionEvent::Answered { episode } => format!("answered: episode {episode}"),
            SessionEvent::Declined(DeclinedBy::Operator) => "declined".to_string(),
            SessionEvent::Declined(DeclinedBy::Rule) => "declined by the rule".to_string(),
            SessionEvent::Declined(DeclinedBy::Refused) => {
                "the rule's answer was refused; declined".to_string()
            }
            SessionEvent::Injected { episode } => format!("injected: episode {episode}"),
            SessionEvent::Evaluated(evaluation) => format!(
                "evaluated at {}: global error {:.4}",
                evaluation.episode, evaluation.global
            ),
            SessionEvent::Saved(report) => {
                self.say(format!("saved {}", report.path.display()));
                format!(
                    "saved {} ({} episodes)",
                    report.path.display(),
                    report.episodes
                )
            }
            SessionEvent::RuleChanged => "request rule changed".to_string(),
            SessionEvent::BudgetChanged(budget) => format!("budget now {budget}"),
            SessionEvent::Error(message) => {
                self.complain(message.clone());
                format!("error: {message}")
            }
            SessionEvent::Finished => "finished".to_string(),
        };
        self.log_line(line);
    }
}

/// The request modes `r` cycles through: ask, each procedural teacher's rule, decline.
fn next_rule(rule: &AnswerRule) -> AnswerRule {
    let teacher = |n: usize| AnswerRule::Teacher(format!("ProceduralTeacher{n}"));
    match rule {
        AnswerRule::Ask => teacher(1),
        AnswerRule::Teacher(name) => match name
            .trim_start_matches("ProceduralTeacher")
            .parse::<usize>()
        {
            Ok(n @ 1..=3) => teacher(n + 1),
            _ => AnswerRule::Decline,
        },
        AnswerRule::Decline | AnswerRule::Fixed(_) => AnswerRule::Ask,
    }
}

/// A rule as the status line says it.
pub fn rule_label(rule: &AnswerRule) -> String {
    match rule {
        AnswerRule::Ask => "ask me".to_string(),
        AnswerRule::Decline => "decline all".to_string(),
        AnswerRule::Teacher(name) => format!("rule {name}"),
        AnswerRule::Fixed(answers) => format!("{} fixed answers", answers.len()),
    }
}
