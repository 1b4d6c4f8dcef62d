//! The console's UI loop: it owns the terminal, reads input until the next frame is due,
//! takes the worker's latest snapshot and events, and draws at most 30 times a second,
//! only when something changed. The loop is generic over the terminal's backend and the
//! input, so `sgim bench console` runs the same loop on ratatui's TestBackend.

use std::time::{Duration, Instant};

use ratatui::Terminal;
use ratatui::backend::Backend;

use crate::console::command::Command;
use crate::console::message::Message;
use crate::console::model::Model;
use crate::console::snapshot::RunState;
use crate::console::terminal::{TerminalGuard, next_message};
use crate::console::view;
use crate::console::worker::{Worker, WorkerHandle, spawn};

/// Frames per second, at most.
pub const FRAMES_PER_SECOND: u32 = 30;
/// Worker events taken per frame, at most (the rest wait for the next frame).
pub const EVENTS_PER_FRAME: usize = 256;
/// Makes the UI thread panic after this many milliseconds (the terminal-hygiene test).
pub const PANIC_AFTER_VARIABLE: &str = "SGIM_CONSOLE_PANIC_AFTER_MS";

/// How the console ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConsoleExit {
    /// The operator quit; the run's files were written (where, if the worker said).
    Quit(Option<String>),
    /// The learner's thread panicked; the last save is kept.
    WorkerPanicked(String),
}

/// Where the loop's input comes from: the terminal, or a benchmark's script.
pub trait Input {
    /// The next message within `timeout`, if any.
    fn next(&mut self, timeout: Duration) -> std::io::Result<Option<Message>>;
}

/// The terminal's input, through the crossterm adapter.
pub struct TerminalInput;

impl Input for TerminalInput {
    fn next(&mut self, timeout: Duration) -> std::io::Result<Option<Message>> {
        next_message(timeout)
    }
}

/// What the loop measures for the benchmark.
#[derive(Clone, Debug, Default)]
pub struct LoopTimes {
    /// Milliseconds of each frame's drawing.
    pub frames_ms: Vec<f64>,
    /// Milliseconds from each key's arrival to the end of the frame that showed it.
    pub key_to_frame_ms: Vec<f64>,
}

/// How the loop runs.
pub struct LoopSettings {
    /// The interval between frames.
    pub frame: Duration,
    /// Return once the run has finished (the benchmark), instead of waiting for a quit.
    pub exit_when_finished: bool,
}

/// Runs the console over `worker` until the operator quits.
pub fn run(worker: Worker, ascii: bool) -> std::io::Result<ConsoleExit> {
    let frame = Duration::from_secs(1) / FRAMES_PER_SECOND;
    let handle = spawn(worker, frame)?;
    let mut guard = TerminalGuard::enter()?;
    let mut model = Model::new(ascii);
    let settings = LoopSettings {
        frame,
        exit_when_finished: false,
    };
    let exit = ui_loop(
        &mut guard.terminal,
        &mut TerminalInput,
        &handle,
        &mut model,
        &settings,
        &mut LoopTimes::default(),
    );
    drop(guard);
    let WorkerHandle {
        commands, thread, ..
    } = handle;
    drop(commands);
    let _ = thread.join();
    exit.map(|()| match model.snapshot.panic {
        Some(message) => ConsoleExit::WorkerPanicked(message),
        None => ConsoleExit::Quit(model.closing.clone()),
    })
}

/// The loop itself: events and snapshots in, input in, frames out.
pub fn ui_loop<B: Backend>(
    terminal: &mut Terminal<B>,
    input: &mut impl Input,
    handle: &WorkerHandle,
    model: &mut Model,
    settings: &LoopSettings,
    times: &mut LoopTimes,
) -> std::io::Result<()>
where
    B::Error: std::fmt::Display,
{
    let frame = settings.frame;
    let mut dirty = true;
    let mut last_draw = Instant::now() - frame;
    let mut last_tick = Instant::now();
    let mut keys_waiting: Vec<Instant> = Vec::new();
    // For the terminal-hygiene test (tests/it/console_terminal.rs): the UI thread panics
    // after this many milliseconds, and the terminal must come back in cooked mode.
    let panic_at = std::env::var(PANIC_AFTER_VARIABLE)
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
        .map(|ms| Instant::now() + Duration::from_millis(ms));
    loop {
        for event in handle.events.try_iter().take(EVENTS_PER_FRAME) {
            send(handle, model.update(Message::Worker(Box::new(event))));
            dirty = true;
        }
        let snapshot = handle.snapshot.lock().ok().and_then(|mut slot| slot.take());
        if let Some(snapshot) = snapshot {
            let panic = model.snapshot.panic.clone();
            send(handle, model.update(Message::Snapshot(Box::new(snapshot))));
            if model.snapshot.panic.is_none() {
                model.snapshot.panic = panic;
            }
            dirty = true;
        }
        let now = Instant::now();
        let elapsed = now.duration_since(last_tick).as_secs_f64();
        last_tick = now;
        let countdown = model.countdown.left();
        let replaying = model.replay.is_some();
        send(handle, model.update(Message::Tick(elapsed)));
        if model.countdown.left().map(|c| c.ceil()) != countdown.map(|c| c.ceil()) || replaying {
            dirty = true;
        }
        if model.exit || (settings.exit_when_finished && model.snapshot.state == RunState::Finished)
        {
            return Ok(());
        }
        #[allow(clippy::panic)] // the test's forced panic, asked for by name
        if panic_at.is_some_and(|at| Instant::now() >= at) {
            panic!("{PANIC_AFTER_VARIABLE} asked the console to panic");
        }
        if dirty && last_draw.elapsed() >= frame {
            let started = Instant::now();
            let mut drawn = view::Drawn::default();
            terminal
                .draw(|f| drawn = view::draw(f, model))
                .map_err(|e| std::io::Error::other(e.to_string()))?;
            model.map_area = drawn.map;
            model.inbox_area = drawn.inbox;
            let done = Instant::now();
            times
                .frames_ms
                .push(done.duration_since(started).as_secs_f64() * 1e3);
            times.key_to_frame_ms.extend(
                keys_waiting
                    .drain(..)
                    .map(|at| done.duration_since(at).as_secs_f64() * 1e3),
            );
            last_draw = done;
            dirty = false;
        }
        let wait = frame
            .saturating_sub(last_draw.elapsed())
            .max(Duration::from_millis(1));
        if let Some(message) = input.next(wait)? {
            if matches!(message, Message::Key(_)) {
                keys_waiting.push(Instant::now());
            }
            send(handle, model.update(message));
            dirty = true;
            // Input drawn at once, so a key shows within a frame.
            while let Some(message) = input.next(Duration::ZERO)? {
                send(handle, model.update(message));
            }
        }
    }
}

fn send(handle: &WorkerHandle, commands: Vec<Command>) {
    for command in commands {
        let _ = handle.commands.send(command);
    }
}
