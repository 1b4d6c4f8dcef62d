//! Why `sgim bench` with no target stops.

#[cfg(feature = "tui")]
use crate::bench::console_bench_error::ConsoleBenchError;
use crate::session::{SaveError, ScenarioError, SessionError};
use thiserror::Error;

/// A benchmark that cannot run.
#[derive(Debug, Error)]
pub enum AllBenchError {
    /// The scenario's world (the world benchmark needs an arm before a table).
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The session.
    #[error(transparent)]
    Session(#[from] SessionError),
    /// Saving the learner's session, or the save benchmark.
    #[error(transparent)]
    Save(#[from] SaveError),
    /// The temporary folder of the save.
    #[error("cannot make a temporary folder for the save benchmark: {0}")]
    Scratch(std::io::Error),
    /// The console benchmark.
    #[cfg(feature = "tui")]
    #[error(transparent)]
    Console(#[from] ConsoleBenchError),
}
