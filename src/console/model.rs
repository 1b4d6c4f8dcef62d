//! The console's UI state and its update: every key, mouse event, tick and worker message
//! becomes a change of the model and, perhaps, commands for the worker. Pure: no terminal,
//! no thread, no clock (ticks carry the time that passed), so tests drive it directly.
//! Keys reach it as actions of their mode (`keymap.rs`); the keys of the form and of the
//! typed lines are applied in `form_keys.rs`, the normal mode's actions in
//! `model_actions.rs`, what the worker says in `model_events.rs`; the words of the log come
//! from `event_wording.rs`.

use std::collections::VecDeque;

use ratatui::layout::Rect;

use crate::console::command::{Command, Speed, ViewSelection};
use crate::console::countdown::Countdown;
use crate::console::keymap::{
    CONFIRM_KEYS, ConfirmAction, HELP_CLOSE_KEYS, NORMAL_KEYS, action_of,
};
use crate::console::map_hit;
use crate::console::message::{Key, Message, MouseKind};
use crate::console::mode::{Confirm, Mode, Panel};
use crate::console::pasted_text::{MAX_TYPED_LINE, PastedText};
use crate::console::replay::Replay;
use crate::console::snapshot::Snapshot;
use crate::math::Real;
use crate::session::{AnswerRule, OperatorAction};
use crate::teacher::ProceduralTeacherId;
use crate::world::table::TablePoint;

/// Lines the event log keeps.
pub const LOG_LINES: usize = 200;

/// Seconds a message shows above the keys.
pub const MESSAGE_S: Real = 5.0;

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
    /// Where the table map was last drawn (its inner area), as the view returned it, to
    /// turn cells into metres.
    pub map_area: Option<Rect>,
    /// The pointer's table coordinates, when over the map.
    pub pointer: Option<TablePoint>,
    /// The time left to answer the open request.
    pub countdown: Countdown,
    /// A message for the line above the keys: (text, is an error).
    pub message: Option<(String, bool)>,
    /// Seconds the message has shown; it fades after [`MESSAGE_S`] (an error after twice
    /// that), so an old `sent` never reads as the answer to a later action.
    pub message_age: Real,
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
    /// The inbox request chosen with the arrows or the mouse (its number).
    pub selected: Option<usize>,
    /// Where the inbox's list was last drawn, for clicks.
    pub inbox_area: Option<Rect>,
    /// An answer's episode being replayed on the map.
    pub replay: Option<Replay>,
    /// The episode of the last answer, whose own line the log leaves to what it did.
    pub answered_episode: Option<usize>,
    /// Where the cursor of the typed line stands: characters before its end (0: at the
    /// end). Kept here, not in the mode, so that every way of opening a line starts at 0.
    pub cursor_back: usize,
    /// Lines the event log is scrolled back from its newest (0: the newest shows; Tab to
    /// the log, then arrows, PageUp / PageDown, End).
    pub log_scroll: usize,
    /// Requests that expired unanswered in this session (the inbox's title counts them:
    /// at full speed they leave several a second, too many for the log).
    pub expired: usize,
}

impl Model {
    /// A model before the first snapshot.
    pub fn new(ascii: bool) -> Self {
        Self {
            ascii,
            speed: Some(Speed::Max),
            // Errors span 5 to 0.01: on a linear scale the later progress is flat.
            log_scale: true,
            ..Self::default()
        }
    }

    /// Adds a line to the event log.
    pub fn log_line(&mut self, line: impl Into<String>) {
        self.log.push_back(line.into());
        // Scrolled back, the view stays on the lines being read.
        if self.log_scroll > 0 {
            self.log_scroll = (self.log_scroll + 1).min(self.log.len().saturating_sub(1));
        }
        while self.log.len() > LOG_LINES {
            self.log.pop_front();
        }
    }

    pub(super) fn say(&mut self, text: impl Into<String>) {
        self.message = Some((text.into(), false));
        self.message_age = 0.0;
    }

    /// A routine message (an autosave done): shown unless a complaint is still showing, so
    /// that an error the person just caused is not replaced before it is read (the events
    /// panel has both).
    pub(super) fn note(&mut self, text: impl Into<String>) {
        let complaining = matches!(self.message, Some((_, true)));
        if !complaining {
            self.say(text);
        }
    }

    pub(super) fn complain(&mut self, text: impl Into<String>) {
        self.message = Some((text.into(), true));
        self.message_age = 0.0;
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
            Message::Paste(text) => self.paste(&text),
            Message::Snapshot(snapshot) => {
                self.countdown.follow(&snapshot);
                self.snapshot = *snapshot;
            }
            Message::Worker(event) => self.worker_event(*event),
        }
        commands
    }

    /// The log's scrolling keys, while it has the focus; whether `key` was one.
    fn scroll_log(&mut self, key: Key) -> bool {
        let page = 10;
        let most = self.log.len().saturating_sub(1);
        self.log_scroll = match key {
            Key::Up => self.log_scroll + 1,
            Key::Down => self.log_scroll.saturating_sub(1),
            Key::PageUp => self.log_scroll + page,
            Key::PageDown => self.log_scroll.saturating_sub(page),
            Key::End => 0,
            _ => return false,
        }
        .min(most);
        true
    }

    /// Pasted text goes into the line being typed, at once, on one line (a pasted newline
    /// never runs the line: Enter does), up to the line's cap; what was cut is said beside
    /// the line, where the eye is.
    fn paste(&mut self, text: &str) {
        self.replay = None;
        match &mut self.mode {
            Mode::CommandLine(line, error) | Mode::Path(_, line, error) => {
                let pasted = PastedText::append(line, text);
                *error = (pasted.cut > 0).then(|| {
                    format!(
                        "paste cut: {} of its {} bytes left out (a typed line holds at most {MAX_TYPED_LINE})",
                        pasted.cut,
                        pasted.kept + pasted.cut
                    )
                });
            }
            _ => self.complain("nothing to paste into: `:` opens the command line, S a path"),
        }
    }

    fn tick(&mut self, seconds: Real, commands: &mut Vec<Command>) {
        if let Some(replay) = &mut self.replay
            && !replay.advance(seconds)
        {
            self.replay = None;
        }
        if let Some((_, error)) = &self.message {
            self.message_age += seconds;
            let lasts = if *error { 2.0 * MESSAGE_S } else { MESSAGE_S };
            if self.message_age >= lasts {
                self.message = None;
            }
        }
        let asking = self.snapshot.rule == AnswerRule::Ask && self.snapshot.request.is_some();
        // Paused, the person is not being waited for: the countdown stops too.
        if !asking || self.typing() || self.paused {
            return;
        }
        if self.countdown.run(seconds) {
            self.log_line("request timed out: declined");
            commands.push(Command::Act(OperatorAction::Decline));
        }
    }

    fn key(&mut self, key: Key, commands: &mut Vec<Command>) {
        self.line_key(key, commands);
        if !matches!(self.mode, Mode::CommandLine(..) | Mode::Path(..)) {
            self.cursor_back = 0;
        }
    }

    fn line_key(&mut self, key: Key, commands: &mut Vec<Command>) {
        // Any key ends a replay, and still does what it does: nothing typed is lost.
        self.replay = None;
        if key == Key::CtrlC {
            self.quit(commands, true);
            return;
        }
        match std::mem::take(&mut self.mode) {
            Mode::Normal => {
                if self.panel == Panel::Log && self.scroll_log(key) {
                    return;
                }
                if let Some(action) = action_of(NORMAL_KEYS, key) {
                    self.normal(action, commands);
                }
            }
            Mode::Help => {
                if !HELP_CLOSE_KEYS.contains(&key) {
                    self.mode = Mode::Help;
                }
            }
            Mode::Form(form) => self.form_key(form, key, commands),
            Mode::CommandLine(text, error) => self.command_key(text, error, key, commands),
            Mode::Path(purpose, text, _) => self.path_key(purpose, text, key, commands),
            Mode::RuleMenu => match rule_of_key(key) {
                Some(rule) => {
                    self.say(format!("requests: {}", rule_label(&rule)));
                    commands.push(Command::Act(OperatorAction::Rule(rule)));
                }
                None if key == Key::Esc || key == Key::Char('r') => {
                    self.say(format!(
                        "requests: still {}",
                        rule_label(&self.snapshot.rule)
                    ));
                }
                None => self.mode = Mode::RuleMenu,
            },
            Mode::Confirm(what) => match action_of(CONFIRM_KEYS, key) {
                Some(ConfirmAction::Yes) => match what {
                    Confirm::Load(request) => {
                        self.say(format!("loading {}", request.path.display()));
                        commands.push(Command::Load(request));
                    }
                    Confirm::Quit => self.quit(commands, true),
                },
                // q q quits, as the help says.
                None if key == Key::Char('q') && what == Confirm::Quit => {
                    self.quit(commands, true);
                }
                Some(ConfirmAction::No) => self.say("cancelled"),
                None => self.mode = Mode::Confirm(what),
            },
        }
    }

    fn mouse(&mut self, kind: MouseKind, column: u16, row: u16) {
        let point = self.table_point(column, row);
        self.pointer = point;
        if kind == MouseKind::Click
            && let (Some(point), Mode::Form(form)) = (point, &mut self.mode)
        {
            form.add_point(point);
        }
        if kind == MouseKind::Click
            && let Some(area) = self.inbox_area
            && (area.x..area.x + area.width).contains(&column)
            && (area.y..area.y + area.height).contains(&row)
        {
            self.select_row(usize::from(row - area.y));
        }
    }

    /// The table coordinates under a terminal cell of the map, if it is one.
    pub fn table_point(&self, column: u16, row: u16) -> Option<TablePoint> {
        let map = self.snapshot.map.as_ref()?;
        map_hit::table_point(self.map_area?, map, column, row)
    }
}

/// The rule a key of the `r` menu chooses: `a` ask me, `1`-`4` a procedural teacher's
/// rule, `d` decline all.
fn rule_of_key(key: Key) -> Option<AnswerRule> {
    match key {
        Key::Char('a') => Some(AnswerRule::Ask),
        Key::Char('d') => Some(AnswerRule::Decline),
        Key::Char(digit) => {
            let number = digit.to_digit(10)? as usize;
            ProceduralTeacherId::all()
                .find(|id| id.number() == number)
                .map(AnswerRule::Teacher)
        }
        _ => None,
    }
}

/// A rule as the status line says it.
pub fn rule_label(rule: &AnswerRule) -> String {
    match rule {
        AnswerRule::Ask => "ask me".to_string(),
        AnswerRule::Decline => "decline all".to_string(),
        AnswerRule::Teacher(id) => format!("rule {id}"),
        AnswerRule::Fixed(answers) => format!("{} fixed answers", answers.len()),
        AnswerRule::Top { every, max } => format!("top every {every} (max {max})"),
    }
}
