//! What an experiment did, run by run: `experiment.json` in its folder (or
//! `experiment-shard-K-of-N.json` for a slice, so slices gathered into one folder keep
//! each its own record). The file is a log: each invocation (the first, a resume after a
//! kill, another mode added to the same folder) appends its record, so none is lost.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::experiment::experiment_error::ExperimentError;
use crate::experiment::shard::Shard;
use crate::session::save::atomic_write::{WriteTarget, write_atomically};

/// The record of an experiment without a shard.
pub const RECORD_FILE: &str = "experiment.json";

/// How one run went.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum RunOutcome {
    /// It ran to its budget.
    Ran {
        /// Episodes in its memory at the end.
        episodes: usize,
    },
    /// Its folder held it complete already.
    Skipped,
    /// It failed; the others went on.
    Failed {
        /// Why, as the error said it.
        message: String,
    },
}

/// One run's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// The run's name (its folder's).
    pub id: String,
    /// How it went.
    #[serde(flatten)]
    pub outcome: RunOutcome,
    /// Wall-clock seconds it took here (0 when skipped).
    pub seconds: f64,
}

/// An experiment's runs counted by how they ended.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RunTally {
    /// Ran to their budget.
    pub ran: usize,
    /// Already complete.
    pub skipped: usize,
    pub failed: usize,
}

/// What an experiment (or one slice of it) did.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExperimentRecord {
    /// The slice, as `K/N`, if one.
    pub shard: Option<String>,
    /// Runs at a time.
    pub jobs: usize,
    /// Wall-clock seconds of the whole.
    pub wall_seconds: f64,
    /// Every run of the slice, in the order they finished (skipped ones first).
    pub runs: Vec<RunResult>,
}

impl ExperimentRecord {
    /// How many runs ran, were already complete, failed.
    pub fn tally(&self) -> RunTally {
        let mut tally = RunTally::default();
        for run in &self.runs {
            match run.outcome {
                RunOutcome::Ran { .. } => tally.ran += 1,
                RunOutcome::Skipped => tally.skipped += 1,
                RunOutcome::Failed { .. } => tally.failed += 1,
            }
        }
        tally
    }

    /// The seconds of the runs made here, summed: the experiment's CPU time, about.
    pub fn run_seconds(&self) -> f64 {
        self.runs.iter().map(|r| r.seconds).sum()
    }

    /// The record's file in `folder` for `shard`.
    pub fn path(folder: &Path, shard: Option<Shard>) -> PathBuf {
        folder.join(shard.map_or_else(|| RECORD_FILE.to_string(), Shard::record_name))
    }

    /// Appends the record to the log in the experiment's folder. A log that cannot be
    /// read is refused, naming it, rather than overwritten.
    pub fn write(&self, folder: &Path, shard: Option<Shard>) -> Result<PathBuf, ExperimentError> {
        let path = Self::path(folder, shard);
        let mut log = if path.exists() {
            ExperimentLog::read(&path)?
        } else {
            ExperimentLog::default()
        };
        log.sessions.push(self.clone());
        let text = serde_json::to_string_pretty(&log).map_err(|source| ExperimentError::Io {
            path: path.clone(),
            source: source.into(),
        })?;
        // Atomically: a full disk or a kill mid-write must not cut the log and lose every
        // earlier record (issue 21).
        let text = text + "\n";
        let write_error = |source: crate::session::WriteError| ExperimentError::Io {
            path: path.clone(),
            source: std::io::Error::other(source.to_string()),
        };
        let target = WriteTarget::check(&path).map_err(write_error)?;
        write_atomically(&target, &[text.as_bytes()], false).map_err(write_error)?;
        Ok(path)
    }
}

/// An experiment record file: every invocation's record, oldest first.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ExperimentLog {
    /// The records.
    pub sessions: Vec<ExperimentRecord>,
}

impl ExperimentLog {
    /// Reads a record file.
    pub fn read(path: &Path) -> Result<Self, ExperimentError> {
        let text = crate::input_file::read_text(path, crate::input_file::MAX_TEXT_BYTES).map_err(
            |source| ExperimentError::Io {
                path: path.to_path_buf(),
                source,
            },
        )?;
        serde_json::from_str(&text).map_err(|error| ExperimentError::Io {
            path: path.to_path_buf(),
            source: std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!("not an experiment record: {error}"),
            ),
        })
    }
}
