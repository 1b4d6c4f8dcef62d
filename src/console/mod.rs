//! The operator's console (issue 11, SPEC 3): a terminal UI on ratatui and crossterm in
//! which a person watches the learner live and takes part: answers its requests, injects
//! procedures and pointings, changes the request rule, saves and loads. The learner runs
//! on a worker thread that owns the session's driver; the UI thread draws snapshots and
//! sends commands, applied between episodes and journaled.

pub mod app;
pub mod command;
pub mod command_line;
pub mod form;
pub mod model;
pub mod panels;
pub mod snapshot;
pub mod terminal;
pub mod view;
pub mod worker;

pub use app::{ConsoleExit, run};
pub use command::{Command, Speed, ViewSelection};
pub use model::{Key, Message, Model, MouseKind};
pub use snapshot::{RunState, Snapshot};
pub use worker::{Loader, Worker, WorkerEvent};

#[cfg(test)]
mod console_tests;
