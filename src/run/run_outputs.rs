//! The files a headless run writes into its folder (SPEC 5): `eval.csv` and
//! `episodes.csv` as the run goes, then `policy_sizes.csv`, `strategy_choices.csv`,
//! `summary.json` and the SVG figures at the end. A save records how far the two growing
//! CSVs had got ([`OutputMarks`]); a resumed run cuts them back to that point, so they are
//! never ahead of the save they continue.

use std::fs::{File, OpenOptions};
use std::path::{Path, PathBuf};

use serde::Serialize;

pub use crate::run::output_error::OutputError;

use crate::eval::evaluation::{Evaluation, error_field};
use crate::eval::policy_sizes::PolicySizeShare;
use crate::learner::{Episode, Learner};
use crate::run::folder_lock::{FolderLock, LockKind};
use crate::session::OutputMarks;
use crate::session::save::atomic_write::{WriteTarget, write_atomically};
use crate::space::{OutcomeSpace, format_point};

/// The CSV of the evaluations.
pub const EVAL_CSV: &str = "eval.csv";
/// The CSV of the episodes.
pub const EPISODES_CSV: &str = "episodes.csv";
/// Every file a run writes into its folder (a save must not take one of these names).
pub const OUTPUT_FILES: [&str; 8] = [
    EVAL_CSV,
    EPISODES_CSV,
    "policy_sizes.csv",
    "strategy_choices.csv",
    "summary.json",
    "evaluation.svg",
    "strategies.svg",
    "policy_sizes.svg",
];
/// The files that grow as a run goes, whose lengths a save records.
const GROWING: [&str; 2] = [EVAL_CSV, EPISODES_CSV];

/// How a run starts its CSV files.
#[derive(Clone, Debug, PartialEq)]
pub enum OutputStart {
    /// Anew, with their headers (the caller then writes the session's history).
    Fresh,
    /// Continuing files cut back to where a save recorded them.
    Continue(OutputMarks),
}

/// The open CSV files of a run, and its folder's lock, held for as long as they are.
pub struct RunOutputs {
    folder: PathBuf,
    _lock: FolderLock,
    evaluations: csv::Writer<File>,
    episodes: csv::Writer<File>,
}

impl RunOutputs {
    /// Whether a run can continue the CSVs in `folder` from `marks`: each exists and is at
    /// least as long as recorded.
    pub fn can_continue(folder: &Path, marks: &OutputMarks) -> bool {
        GROWING.iter().all(|name| match marks.get(name) {
            Some(mark) => std::fs::metadata(folder.join(name))
                .map(|meta| meta.is_file() && meta.len() >= mark)
                .unwrap_or(false),
            None => false,
        })
    }

    /// Creates the folder and the two CSV files: anew with their headers, or continuing
    /// files cut back to their marks (a resumed run writing into its own folder).
    pub fn open(
        folder: &Path,
        spaces: &[OutcomeSpace],
        start: &OutputStart,
    ) -> Result<Self, OutputError> {
        if folder.exists() && !folder.is_dir() {
            return Err(OutputError::NotAFolder {
                path: folder.display().to_string(),
            });
        }
        std::fs::create_dir_all(folder).map_err(|source| io_error(folder, source))?;
        // Before the first byte: a second writer of the folder stops here.
        let lock = FolderLock::take(folder, LockKind::Exclusive, "this run folder")?;
        refuse_links(folder)?;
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
        let open = |name: &str, header: &[String]| {
            let path = folder.join(name);
            match start {
                OutputStart::Fresh => csv_file(&path, header, false),
                OutputStart::Continue(marks) => {
                    cut_back(&path, marks.get(name).unwrap_or(0))?;
                    csv_file(&path, header, true)
                }
            }
        };
        Ok(Self {
            folder: folder.to_path_buf(),
            _lock: lock,
            evaluations: open(EVAL_CSV, &eval_header)?,
            episodes: open(EPISODES_CSV, &episode_header)?,
        })
    }

    /// Flushes the CSVs and returns their lengths, for a save.
    pub fn marks(&mut self) -> Result<OutputMarks, OutputError> {
        self.flush()?;
        let eval_path = self.folder.join(EVAL_CSV);
        self.evaluations
            .flush()
            .map_err(|source| io_error(&eval_path, source))?;
        let mut marks = OutputMarks::default();
        for (name, writer) in [
            (EVAL_CSV, &self.evaluations),
            (EPISODES_CSV, &self.episodes),
        ] {
            let path = self.folder.join(name);
            let length = writer
                .get_ref()
                .metadata()
                .map_err(|source| io_error(&path, source))?
                .len();
            marks.set(name, length);
        }
        Ok(marks)
    }

    /// The run's folder.
    pub fn folder(&self) -> &Path {
        &self.folder
    }

    /// One `eval.csv` row.
    pub fn evaluation(&mut self, evaluation: &Evaluation) -> Result<(), OutputError> {
        let mut row = vec![
            evaluation.episode.to_string(),
            error_field(evaluation.global),
        ];
        row.extend(evaluation.per_space.iter().copied().map(error_field));
        row.extend(evaluation.per_space_raw.iter().copied().map(error_field));
        self.evaluations
            .write_record(&row)
            .and_then(|()| self.evaluations.flush().map_err(csv::Error::from))
            .map_err(|source| self.csv_error(EVAL_CSV, source))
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
            .map_err(|source| self.csv_error(EPISODES_CSV, source))
    }

    /// Flushes `episodes.csv` (done at each evaluation and at the end).
    pub fn flush(&mut self) -> Result<(), OutputError> {
        let path = self.folder.join(EPISODES_CSV);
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
    let text = serde_json::to_string_pretty(summary).map_err(|source| OutputError::Io {
        path: path.display().to_string(),
        source: source.into(),
    })?;
    // Written last and atomically: an experiment takes a run whose summary parses as
    // complete, so a kill mid-write must not leave half a file under the name.
    let write_error = |source| OutputError::Write {
        path: path.display().to_string(),
        source,
    };
    let target = WriteTarget::check(&path).map_err(write_error)?;
    write_atomically(&target, &[text.as_bytes(), b"\n"], false)
        .map(drop)
        .map_err(write_error)
}

/// Cuts `path` back to `mark` bytes; a file shorter than that is refused.
fn cut_back(path: &Path, mark: u64) -> Result<(), OutputError> {
    let file = OpenOptions::new()
        .write(true)
        .open(path)
        .map_err(|source| io_error(path, source))?;
    let length = file
        .metadata()
        .map_err(|source| io_error(path, source))?
        .len();
    if length < mark {
        return Err(OutputError::Behind {
            path: path.display().to_string(),
            length,
            mark,
        });
    }
    file.set_len(mark)
        .and_then(|()| file.sync_all())
        .map_err(|source| io_error(path, source))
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

/// Refuses a run folder whose outputs (or journals) include a symbolic link: writing
/// through it would cut or replace a file elsewhere (a resume truncating the target of a
/// linked `eval.csv`, issue 21).
fn refuse_links(folder: &Path) -> Result<(), OutputError> {
    let entries = std::fs::read_dir(folder).map_err(|source| io_error(folder, source))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let ours =
            OUTPUT_FILES.contains(&name.as_ref()) || crate::run::journal::is_journal_name(&name);
        if ours && entry.file_type().is_ok_and(|t| t.is_symlink()) {
            return Err(OutputError::Link {
                path: entry.path().display().to_string(),
            });
        }
    }
    Ok(())
}
