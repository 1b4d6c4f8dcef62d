//! Why a save the operator asked to load cannot take the running session's place; the
//! running session goes on.

use thiserror::Error;

use crate::run::output_error::OutputError;
use crate::run::prepare_error::PrepareError;
use crate::session::save::save_error::SaveError;

/// A save that cannot be loaded into the console.
#[derive(Debug, Error)]
pub enum LoadError {
    /// The save, its scenario or its run folder cannot be used.
    #[error(transparent)]
    Prepare(#[from] PrepareError),
    /// Its run's outputs cannot be opened.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// This console loads no saves (the benchmark's).
    #[error("{0}")]
    Unavailable(&'static str),
}

impl LoadError {
    /// What changed, when the save was refused because its world's files changed since (a
    /// load with `--accept-changed` would carry on).
    pub fn changed_world(&self) -> Option<&str> {
        match self {
            Self::Prepare(PrepareError::Save(SaveError::SourcesChanged { changes, .. })) => {
                Some(changes)
            }
            _ => None,
        }
    }
}
