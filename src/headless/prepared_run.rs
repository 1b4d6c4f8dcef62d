//! A run made ready before its first episode, for `sgim run`, `sgim resume` and the
//! console alike: the session, where it writes, its save writer (the lock taken), every
//! path checked against the others. Nothing is learned until all of it holds.

use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::headless::branch::BranchError;
use crate::headless::path_collision::PathCollision;
use crate::headless::run_outputs::OutputStart;
use crate::session::RunProvenance;
use crate::session::{
    DriverSettings, OperatorScript, SaveError, SaveWriter, Scenario, Session, SessionError,
};

pub use crate::headless::resume_run::{ResumeRun, Resumed, prepare_resume};

/// A run that cannot be made ready.
#[derive(Debug, Error)]
pub enum PrepareError {
    /// The session (scenario, world, benchmark, demonstrations).
    #[error(transparent)]
    Session(#[from] SessionError),
    /// The save (reading it, or taking its lock).
    #[error(transparent)]
    Save(#[from] SaveError),
    /// The save would replace an input or an output.
    #[error(transparent)]
    Collision(#[from] PathCollision),
    /// A branch would change what it branches from.
    #[error(transparent)]
    Branch(#[from] BranchError),
    /// The operator script answers requests that the resumed learner never makes.
    #[error(
        "{script}: `{field}` answers the learner's requests, but the learner of {save} was made without the operator strategies and never asks; a resumed learner keeps its strategies (the save's interest model has a region tree per strategy), so keep to injections, saves, Stop, Budget and the Decline rule, or start the run with the operator strategies (`sgim run --operator`, or `learner: (operator: true)` in its scenario)"
    )]
    NoOperatorStrategies {
        /// The script file.
        script: String,
        /// The part of the script that answers requests.
        field: String,
        /// The save resumed.
        save: String,
    },
    /// The default save folder cannot be made.
    #[error("{folder}: cannot make the save folder: {source}")]
    SaveFolder {
        /// The folder.
        folder: String,
        /// Why.
        source: std::io::Error,
    },
    /// A new run asked for more episodes than a run may have.
    #[error(
        "{episodes} episodes: a run may have at most {}",
        crate::range::MAX_EPISODES
    )]
    Episodes {
        /// Asked for.
        episodes: usize,
    },
    /// More episodes than can be counted.
    #[error(
        "--episodes {more}: with the {done} episodes saved, that is more than the {} a run may have",
        crate::range::MAX_EPISODES
    )]
    TooMany {
        /// Asked for.
        more: usize,
        /// Already run.
        done: usize,
    },
}

/// A run ready to drive.
pub struct PreparedRun {
    /// The session.
    pub session: Session,
    /// Where and how it writes.
    pub settings: DriverSettings,
    /// Its save, locked.
    pub writer: SaveWriter,
    /// For a resumed run: the episodes saved, the format read, whether the CSVs continue.
    pub resumed: Option<Resumed>,
}

/// What a new run is made from.
pub struct NewRun<'a> {
    /// The scenario, its command-line changes made.
    pub scenario: Scenario,
    /// The scenario's file, if it came from one.
    pub scenario_path: Option<&'a Path>,
    /// The operator's script and its file.
    pub operator: Option<(OperatorScript, &'a Path)>,
    /// The run folder (`runs/<scenario>-<seed>` when omitted).
    pub out: Option<PathBuf>,
    /// The save (`saves/<scenario>-<seed>.save` when omitted, the folder made).
    pub save: Option<PathBuf>,
    /// Autosave every N episodes (the scenario's when omitted).
    pub save_every: Option<usize>,
    /// A person at the console answers requests.
    pub live: bool,
}

/// The run folder a scenario's runs go to by default.
pub fn default_out(scenario: &Scenario) -> PathBuf {
    PathBuf::from(format!("runs/{}-{}", scenario.name, scenario.seed))
}

/// Prepares a new run; it saves before its first episode.
pub fn prepare_new(run: NewRun<'_>) -> Result<PreparedRun, PrepareError> {
    let scenario = run.scenario;
    if scenario.episodes > crate::range::MAX_EPISODES {
        return Err(PrepareError::Episodes {
            episodes: scenario.episodes,
        });
    }
    let out = run.out.unwrap_or_else(|| default_out(&scenario));
    let save_every = run.save_every.unwrap_or(scenario.autosave_every);
    let save_path = match run.save {
        Some(path) => path,
        None => {
            // The default folder is made; a folder the user names must exist.
            let folder = Path::new("saves");
            std::fs::create_dir_all(folder).map_err(|source| PrepareError::SaveFolder {
                folder: folder.display().to_string(),
                source,
            })?;
            folder.join(format!("{}-{}.save", scenario.name, scenario.seed))
        }
    };
    let mut inputs: Vec<(&'static str, &Path)> = Vec::new();
    if let Some(path) = run.scenario_path {
        inputs.push(("the scenario", path));
    }
    if let Some(path) = &scenario.evaluation.benchmark {
        inputs.push(("the benchmark", path));
    }
    if let Some((_, path)) = &run.operator {
        inputs.push(("the operator script", path));
    }
    PathCollision::check(&save_path, &inputs, &out)?;
    let operator_script = run.operator.as_ref().map(|(_, path)| *path);
    let writer = SaveWriter::open(&save_path)?;
    let session = Session::new(scenario)?;
    Ok(PreparedRun {
        session,
        settings: DriverSettings {
            out,
            start: OutputStart::Fresh,
            operator: run.operator.map(|(script, _)| script),
            live: run.live,
            save_every,
            save_at_start: true,
            provenance: RunProvenance {
                operator_script: operator_script.map(|p| p.display().to_string()),
                branched_from: None,
            },
        },
        writer,
        resumed: None,
    })
}
