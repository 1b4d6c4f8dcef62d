//! The handlers of the binary's commands: clap has parsed the arguments; each handler calls
//! the library and prints what it returns. One file per command or family of commands.
//!
//! May import: every module of the library (the binary stands above its layers, see
//! `docs/architecture.md`) and `cli`.

pub(crate) mod bench;
pub(crate) mod check;
pub(crate) mod console;
pub(crate) mod demos;
#[cfg(feature = "tui")]
pub(crate) mod existing_prompt;
pub(crate) mod experiment;
pub(crate) mod inspect;
pub(crate) mod run;

use std::path::Path;

use anyhow::Result;
use sgim::session::Scenario;

/// The scenario at `path`, or the embedded default.
pub(crate) fn load(path: Option<&Path>) -> Result<Scenario> {
    Ok(match path {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::embedded_default(),
    })
}
