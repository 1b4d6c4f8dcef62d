//! One finished run, read back from its folder: `summary.json`, `eval.csv`,
//! `policy_sizes.csv`, `strategy_choices.csv`, and, when kept, what `episodes.csv` says
//! about reach and goal spaces over time. The report reads nothing else, so run folders
//! from `sgim run`, `sgim experiment` or another machine's plan lines are alike.

use crate::input_file::{MAX_TEXT_BYTES, open_regular, read_text};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

use crate::report::report_error::ReportError;
use crate::run::run_summary::RunSummary;

/// Episodes per window of the goal spaces over time (Fig. 6, right).
pub const GOAL_WINDOW: usize = 1_000;

/// One evaluation of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct EvaluationPoint {
    /// Episodes done.
    pub episode: usize,
    /// The global error.
    pub global: f64,
    /// Each space's error, in the run's space order.
    pub per_space: Vec<f64>,
}

/// What `episodes.csv` says, reduced.
#[derive(Clone, Debug, PartialEq)]
pub struct EpisodeCounts {
    /// Episodes in the file.
    pub episodes: usize,
    /// Per space, the episodes whose outcome reached it.
    pub reached: Vec<usize>,
    /// Per space, the distinct outcomes reached (as written in the file).
    pub distinct: Vec<usize>,
    /// Per window of [`GOAL_WINDOW`] episodes, per space, the episodes aiming at it.
    pub goals: Vec<Vec<usize>>,
    /// Per space, the first episode whose outcome reached it (`None`: never).
    pub first_reached: Vec<Option<usize>>,
}

/// A finished run.
#[derive(Clone, Debug, PartialEq)]
pub struct RunRecord {
    pub folder: PathBuf,
    pub summary: RunSummary,
    /// Its space names, in order (from `eval.csv`'s header).
    pub spaces: Vec<String>,
    /// Its evaluations, in episode order.
    pub evaluations: Vec<EvaluationPoint>,
    /// `(space, size) -> share` of L's chosen policy sizes.
    pub policy_sizes: BTreeMap<(String, usize), f64>,
    /// The episodes aiming at each space with each strategy, in the file's order.
    pub choices: Vec<Choice>,
    /// From `episodes.csv`, when the folder keeps it.
    pub episode_counts: Option<EpisodeCounts>,
}

#[derive(serde::Deserialize)]
struct SizeRow {
    space: String,
    size: usize,
    share: f64,
}

/// A row of `strategy_choices.csv`: the episodes aiming at a space with a strategy.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
pub struct Choice {
    /// The goal space.
    pub space: String,
    pub strategy: String,
    /// Episodes whose goal was drawn uniformly.
    pub uniform: usize,
    /// Episodes whose goal region was drawn by interest.
    pub interest: usize,
}

impl RunRecord {
    /// Whether `folder` holds a finished run (its summary is written last).
    pub fn is_run_folder(folder: &Path) -> bool {
        folder.join("summary.json").is_file()
    }

    /// Reads the run in `folder`.
    pub fn read(folder: &Path) -> Result<Self, ReportError> {
        let path = folder.join("summary.json");
        let text =
            read_text(&path, MAX_TEXT_BYTES).map_err(|source| ReportError::io(&path, source))?;
        let summary: RunSummary =
            serde_json::from_str(&text).map_err(|error| ReportError::Invalid {
                path: path.clone(),
                message: error.to_string(),
            })?;
        let (spaces, evaluations) = read_evaluations(&folder.join("eval.csv"))?;
        let sizes_path = folder.join("policy_sizes.csv");
        let size_rows = read_rows::<SizeRow>(&sizes_path)?;
        if let Some((line, row)) = size_rows.iter().enumerate().find(|(_, row)| {
            row.size > MAX_REPORTED_POLICY_SIZE || !(0.0..=1.0).contains(&row.share)
        }) {
            return Err(ReportError::Invalid {
                path: sizes_path,
                message: format!(
                    "row {}: size {} with share {}: a size is at most {MAX_REPORTED_POLICY_SIZE} primitives and a share between 0 and 1",
                    line + 2,
                    row.size,
                    row.share
                ),
            });
        }
        let policy_sizes = size_rows
            .into_iter()
            .map(|row| ((row.space, row.size), row.share))
            .collect();
        let choices = read_rows::<Choice>(&folder.join("strategy_choices.csv"))?;
        let episodes = folder.join("episodes.csv");
        // Optional, but when it is there it is read as the others are (a FIFO is refused).
        let episode_counts = if episodes.exists() {
            Some(read_episodes(&episodes, &spaces)?)
        } else {
            None
        };
        Ok(Self {
            folder: folder.to_path_buf(),
            summary,
            spaces,
            evaluations,
            policy_sizes,
            choices,
            episode_counts,
        })
    }

    /// The final error of `space` (`global` for the global one), if recorded.
    pub fn final_error(&self, space: &str) -> Option<f64> {
        self.summary.final_errors.get(space).copied()
    }
}

fn csv_error(path: &Path) -> impl Fn(csv::Error) -> ReportError + '_ {
    move |error| ReportError::Invalid {
        path: path.to_path_buf(),
        message: error.to_string(),
    }
}

/// A run's CSV, if it is a regular file of at most [`MAX_RUN_CSV_BYTES`] (a FIFO would
/// hang the report, `/dev/zero` exhaust it).
fn open(path: &Path) -> Result<csv::Reader<std::fs::File>, ReportError> {
    let file =
        open_regular(path, MAX_RUN_CSV_BYTES).map_err(|source| ReportError::io(path, source))?;
    Ok(csv::Reader::from_reader(file))
}

/// The largest CSV of a run a report reads: far above the `episodes.csv` of a
/// million-episode run (about 0.5 GB), which is read as a stream.
pub const MAX_RUN_CSV_BYTES: u64 = 16 << 30;
/// The largest policy size a report draws (Fig. 7 has a bar per size up to the largest):
/// far above any run's (the longest seen are tens of primitives).
pub const MAX_REPORTED_POLICY_SIZE: usize = 1_000;

fn read_rows<T: DeserializeOwned>(path: &Path) -> Result<Vec<T>, ReportError> {
    open(path)?
        .deserialize()
        .collect::<Result<Vec<T>, _>>()
        .map_err(csv_error(path))
}

/// `eval.csv`: `episode,global,<spaces>,<spaces>_raw`.
fn read_evaluations(path: &Path) -> Result<(Vec<String>, Vec<EvaluationPoint>), ReportError> {
    let mut reader = open(path)?;
    let header = reader.headers().map_err(csv_error(path))?.clone();
    let spaces: Vec<String> = header
        .iter()
        .skip(2)
        .filter(|name| !name.ends_with("_raw"))
        .map(str::to_string)
        .collect();
    if header.get(0) != Some("episode") || header.get(1) != Some("global") {
        return Err(ReportError::Invalid {
            path: path.to_path_buf(),
            message: "the header must start with `episode,global`".to_string(),
        });
    }
    let mut points = Vec::new();
    for (line, record) in reader.records().enumerate() {
        let record = record.map_err(csv_error(path))?;
        let number = |column: usize| -> Result<f64, ReportError> {
            record
                .get(column)
                .and_then(|field| field.parse().ok())
                .ok_or_else(|| ReportError::Invalid {
                    path: path.to_path_buf(),
                    message: format!("row {}: column {} is not a number", line + 2, column + 1),
                })
        };
        points.push(EvaluationPoint {
            episode: number(0)? as usize,
            global: number(1)?,
            per_space: (0..spaces.len())
                .map(|s| number(2 + s))
                .collect::<Result<_, _>>()?,
        });
    }
    points.sort_by_key(|p| p.episode);
    Ok((spaces, points))
}

/// `episodes.csv`: the goal space of each episode and the spaces its outcome reached.
fn read_episodes(path: &Path, spaces: &[String]) -> Result<EpisodeCounts, ReportError> {
    let mut reader = open(path)?;
    let header = reader.headers().map_err(csv_error(path))?.clone();
    let column = |name: &str| header.iter().position(|h| h == name);
    let goal_column = column("goal_space").ok_or_else(|| ReportError::Invalid {
        path: path.to_path_buf(),
        message: "no `goal_space` column".to_string(),
    })?;
    let space_columns: Vec<Option<usize>> = spaces.iter().map(|s| column(s)).collect();
    let mut counts = EpisodeCounts {
        episodes: 0,
        reached: vec![0; spaces.len()],
        distinct: vec![0; spaces.len()],
        goals: Vec::new(),
        first_reached: vec![None; spaces.len()],
    };
    let mut seen: Vec<std::collections::HashSet<String>> = vec![Default::default(); spaces.len()];
    let mut record = csv::StringRecord::new();
    while reader.read_record(&mut record).map_err(csv_error(path))? {
        let window = counts.episodes / GOAL_WINDOW;
        if counts.goals.len() <= window {
            counts.goals.push(vec![0; spaces.len()]);
        }
        if let Some(space) = record
            .get(goal_column)
            .and_then(|goal| spaces.iter().position(|s| s == goal))
        {
            counts.goals[window][space] += 1;
        }
        for (space, column) in space_columns.iter().enumerate() {
            if let Some(field) = column.and_then(|c| record.get(c))
                && !field.is_empty()
            {
                counts.reached[space] += 1;
                counts.first_reached[space].get_or_insert(counts.episodes);
                if !seen[space].contains(field) {
                    seen[space].insert(field.to_string());
                }
            }
        }
        counts.episodes += 1;
    }
    counts.distinct = seen.iter().map(|s| s.len()).collect();
    Ok(counts)
}
