//! Why one planned run failed (the experiment records it and goes on with the others).

use std::path::PathBuf;

use thiserror::Error;

use crate::run::output_error::OutputError;
use crate::run::prepare_error::PrepareError;
use crate::session::ScenarioError;

/// A planned run that could not be made.
#[derive(Debug, Error)]
pub enum PlannedRunError {
    /// Its scenario, or its operator script, cannot be read or changed as planned.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// Its run cannot be set up (a new or a branched one).
    #[error(transparent)]
    Prepare(#[from] PrepareError),
    /// Its outputs cannot be written.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A file left by an earlier attempt cannot be removed.
    #[error("{}: {source}", path.display())]
    Remove {
        path: PathBuf,
        source: std::io::Error,
    },
}
