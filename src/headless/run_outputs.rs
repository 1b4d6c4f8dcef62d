//! The files a headless run writes into its folder (SPEC 5): `eval.csv` and
//! `episodes.csv` as the run goes, then `policy_sizes.csv`, `strategy_choices.csv`,
//! `summary.json` and the SVG figures at the end.

use std::fs::{File, OpenOptions};
use std::path::{Path, PathBuf};

use serde::Serialize;
use thiserror::Error;

use crate::eval::evaluation::Evaluation;
use crate::eval::policy_sizes::PolicySizeShare;
use crate::learner::{Episode, Learner};
use crate::math::Real;
use crate::space::{OutcomeSpace, format_point};

/// A run's outputs cannot be written.
#[derive(Debug, Error)]
pub enum OutputError {
    /// A file or folder.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// A CSV record.
    #[error("{path}: {source}")]
    Csv {
        /// The path.
        path: String,
        /// Why.
        source: csv::Error,
    },
    /// A figure.
    #[error("{0}")]
    Figure(String),
    /// An autosave.
    #[error(transparent)]
    Save(#[from] crate::session::SaveError),
}

/// The open CSV files of a run.
pub struct RunOutputs {
    folder: PathBuf,
    evaluations: csv::Writer<File>,
    episodes: csv::Writer<File>,
}

impl RunOutputs {
    /// Creates the folder and the two CSV files with their headers; with `append`, keeps
    /// existing files and adds to them (a resumed run writing into its own folder).
    pub fn open(folder: &Path, spaces: &[OutcomeSpace], append: bool) -> Result<Self, OutputError> {
        std::fs::create_dir_all(folder).map_err(|source| io_error(folder, source))?;
        let names: Vec<String> = spaces.iter().map(|s| s.name.clone()).collect();
        let mut eval_header = vec!["episode".to_string(), "global".to_string()];
        eval_header.extend(names.iter().cloned());
        eval_header.extend(names.iter().map(|n| format!("{n}_raw")));
        let mut episode_header: Vec<String> = [
            "episode",
            "strategy",
            "goal_space",
            "goal",
            "procedure",
            "policy_size",
            "duration_s",
            "cancelled",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        episode_header.extend(names);
        Ok(Self {
            folder: folder.to_path_buf(),
            evaluations: csv_file(&folder.join("eval.csv"), &eval_header, append)?,
            episodes: csv_file(&folder.join("episodes.csv"), &episode_header, append)?,
        })
    }

    /// The run's folder.
    pub fn folder(&self) -> &Path {
        &self.folder
    }

    /// One `eval.csv` row.
    pub fn evaluation(&mut self, evaluation: &Evaluation) -> Result<(), OutputError> {
        let mut row = vec![
            evaluation.episode.to_string(),
            evaluation.global.to_string(),
        ];
        row.extend(evaluation.per_space.iter().map(Real::to_string));
        row.extend(evaluation.per_space_raw.iter().map(Real::to_string));
        self.evaluations
            .write_record(&row)
            .and_then(|()| self.evaluations.flush().map_err(csv::Error::from))
            .map_err(|source| self.csv_error("eval.csv", source))
    }

    /// One `episodes.csv` row.
    pub fn episode(
        &mut self,
        learner: &Learner,
        number: usize,
        episode: &Episode,
    ) -> Result<(), OutputError> {
        let spaces = learner.memory().spaces();
        let (goal_space, goal) = match &episode.goal {
            Some(chosen) => (
                spaces[chosen.goal.space].name.clone(),
                format_point(&chosen.goal.point),
            ),
            None => (String::new(), String::new()),
        };
        let procedure = episode
            .procedure
            .as_ref()
            .map(|p| p.to_field(spaces))
            .unwrap_or_default();
        let mut row = vec![
            number.to_string(),
            learner.strategy_name(episode.strategy),
            goal_space,
            goal,
            procedure,
            episode.policy.len().to_string(),
            // Robot time (SPEC 1.3), empty in worlds that do not know it (the planar arm).
            episode
                .outcome
                .duration_s
                .map(|seconds| format!("{seconds:.3}"))
                .unwrap_or_default(),
            episode.outcome.cancelled.is_some().to_string(),
        ];
        row.extend(
            episode
                .outcome
                .points
                .iter()
                .map(|p| p.as_deref().map(format_point).unwrap_or_default()),
        );
        self.episodes
            .write_record(&row)
            .map_err(|source| self.csv_error("episodes.csv", source))
    }

    /// Flushes `episodes.csv` (done at each evaluation and at the end).
    pub fn flush(&mut self) -> Result<(), OutputError> {
        let path = self.folder.join("episodes.csv");
        self.episodes
            .flush()
            .map_err(|source| io_error(&path, source))
    }

    fn csv_error(&self, name: &str, source: csv::Error) -> OutputError {
        OutputError::Csv {
            path: self.folder.join(name).display().to_string(),
            source,
        }
    }
}

/// Writes `policy_sizes.csv`.
pub fn write_policy_sizes(
    folder: &Path,
    spaces: &[OutcomeSpace],
    shares: &[PolicySizeShare],
) -> Result<(), OutputError> {
    let path = folder.join("policy_sizes.csv");
    let mut writer = csv_file(
        &path,
        &["space".into(), "size".into(), "share".into()],
        false,
    )?;
    for share in shares {
        writer
            .write_record([
                spaces[share.space].name.clone(),
                share.size.to_string(),
                share.share.to_string(),
            ])
            .map_err(|source| OutputError::Csv {
                path: path.display().to_string(),
                source,
            })?;
    }
    writer.flush().map_err(|source| io_error(&path, source))
}

/// Writes `summary.json`.
pub fn write_summary<S: Serialize>(folder: &Path, summary: &S) -> Result<(), OutputError> {
    let path = folder.join("summary.json");
    let text = serde_json::to_string_pretty(summary).expect("a summary serialises");
    std::fs::write(&path, text + "\n").map_err(|source| io_error(&path, source))
}

/// A CSV writer on `path`, its header written unless `append` finds the file started.
pub(crate) fn csv_file(
    path: &Path,
    header: &[String],
    append: bool,
) -> Result<csv::Writer<File>, OutputError> {
    let existing = append && path.metadata().map(|m| m.len() > 0).unwrap_or(false);
    let file = OpenOptions::new()
        .create(true)
        .write(true)
        .append(existing)
        .truncate(!existing)
        .open(path)
        .map_err(|source| io_error(path, source))?;
    let mut writer = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(file);
    if !existing {
        writer
            .write_record(header)
            .map_err(|source| OutputError::Csv {
                path: path.display().to_string(),
                source,
            })?;
        writer.flush().map_err(|source| io_error(path, source))?;
    }
    Ok(writer)
}

/// An I/O error naming its path.
pub(crate) fn io_error(path: &Path, source: std::io::Error) -> OutputError {
    OutputError::Io {
        path: path.display().to_string(),
        source,
    }
}
