//! The operator's console (issue 11, SPEC 3): a terminal UI on ratatui and crossterm in
//! which a person watches the learner live and takes part: answers its requests, injects
//! procedures and pointings, changes the request rule, saves and loads. The learner runs
//! on a worker thread that owns the session's driver; the UI thread draws snapshots and
//! sends commands, applied between episodes and journaled.
//!
//! May import: `run` and everything below it (the worker steps the same driver headless
//! runs do). Never `headless`, `bench`, `experiment` or `report`. The only folder, with the
//! binary, that uses ratatui or crossterm (feature `tui`).

pub mod app;
pub mod command;
pub mod command_line;
pub mod command_line_error;
pub mod countdown;
pub mod event_wording;
pub mod form;
mod form_keys;
mod inbox_choice;
pub mod key_help;
pub mod keymap;
pub mod load_error;
pub mod load_request;
pub mod map_hit;
pub mod message;
pub mod mode;
pub mod model;
mod model_actions;
mod model_events;
pub mod panels;
pub mod pasted_text;
pub mod replay;
pub mod snapshot;
pub mod terminal;
pub mod view;
pub mod worker;

pub use app::{ConsoleExit, run};
pub use command::{Command, Speed, ViewSelection};
pub use load_request::LoadRequest;
pub use message::{Key, Message, MouseKind};
pub use mode::{Confirm, Mode, Panel, PathPurpose};
pub use model::Model;
pub use snapshot::{RunState, Snapshot};
pub use worker::{Loader, Worker, WorkerEvent};

#[cfg(test)]
mod console_tests;
