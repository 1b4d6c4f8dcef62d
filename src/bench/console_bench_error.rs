//! Why the console benchmark stops.

use crate::run::output_error::OutputError;
use crate::session::SessionError;
use thiserror::Error;

/// A benchmark that cannot run.
#[derive(Debug, Error)]
pub enum ConsoleBenchError {
    /// The session.
    #[error(transparent)]
    Session(#[from] SessionError),
    /// The scratch run folders.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// The scratch folder or the worker thread.
    #[error("{0}")]
    Io(#[from] std::io::Error),
}
