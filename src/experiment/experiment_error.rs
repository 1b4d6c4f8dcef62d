//! Why an experiment cannot be planned or recorded (a run that fails is not one of these:
//! it is reported and the others go on).

use std::path::PathBuf;

use thiserror::Error;

use crate::session::{SaveError, ScenarioError};

/// An experiment cannot be planned or its record written.
#[derive(Debug, Error)]
pub enum ExperimentError {
    /// A scenario cannot be read, or the command line's changes make it invalid.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The save an experiment branches from cannot be read.
    #[error(transparent)]
    Save(#[from] SaveError),

    /// Nothing to run.
    #[error("the experiment has no runs: {why}")]
    Empty {
        /// Which option left nothing.
        why: String,
    },
    /// An option that does not fit the others.
    #[error("{option}: {message}")]
    Option {
        /// The option, as written on the command line.
        option: &'static str,
        /// What is wrong and how to fix it.
        message: String,
    },
    /// Two runs would share a folder.
    #[error("two runs would write into {}: give the scenarios different names", folder.display())]
    SameFolder { folder: PathBuf },
    /// The experiment folder or its record cannot be written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        source: std::io::Error,
    },
}
